#ifndef grainczm_postprocess_postprocessor_h
#define grainczm_postprocess_postprocessor_h

#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/model/grain_model.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Materials
  {
    class MaterialLibrary;
  }

  namespace Postprocess
  {
    /// The committed state after a step, as the postprocessors see it.
    struct StepState
    {
      unsigned int             step;
      double                   platen_displacement; ///< [m]
      const Model::VectorType &displacement;
    };

    /**
     * A group of statistics columns measured after every step: the lab's
     * load and strains, the energies, the crack statistics, the gauges. The
     * run driver writes the columns of every postprocessor, then its
     * solver's own; whoever reads statistics.csv back names the columns by
     * Run::Columns. A new measurement is one class in this folder and one
     * line in make_postprocessors().
     */
    class Postprocessor
    {
    public:
      virtual ~Postprocessor() = default;
      /// Its columns' names, in the order append_values() fills them.
      virtual std::vector<std::string>
      columns() const = 0;
      /// Appends the values of columns() in @p state to @p row.
      /// Collective.
      virtual void
      append_values(const Model::GrainModel<2> &model,
                    const StepState            &state,
                    std::vector<double>        &row) = 0;
    };

    /// Every run's postprocessors, in the order of their columns; the
    /// load in N is per @p thickness [m] of the specimen.
    std::vector<std::unique_ptr<Postprocessor>>
    make_postprocessors(const Materials::MaterialLibrary &materials,
                        const double                      thickness);

    /// The interface points in each CohesiveLaw::CrackState (collective).
    std::array<unsigned int, CohesiveLaw::n_crack_states>
    crack_state_counts(const Model::GrainModel<2> &model);

    /**
     * Strains between gauge points inside the specimen, as strain gauges
     * on a lab specimen measure them, free of the platen contact: axial
     * (compression positive) between the points a quarter of the height
     * above and below the centre, lateral (expansion positive) between the
     * points a quarter of the width left and right of it; 0 without
     * platens. Collective.
     */
    class GaugeStrains
    {
    public:
      std::pair<double, double>
      measure(const Model::GrainModel<2> &model, const Model::VectorType &u);

    private:
      /// The gauge points' cells and reference coordinates, found once.
      std::vector<
        std::pair<typename dealii::DoFHandler<2>::active_cell_iterator,
                  dealii::Point<2>>>
        gauges;
    };
  } // namespace Postprocess
} // namespace grainczm

#endif
