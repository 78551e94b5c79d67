#ifndef grainczm_postprocess_postprocessors_h
#define grainczm_postprocess_postprocessors_h

#include <grainczm/postprocess/postprocessor.h>

namespace grainczm
{
  namespace Postprocess
  {
    /// The step, the platen displacement, the lab's axial stress and
    /// strains (from the platens and the specimen's sides), the reactions
    /// and the load in N.
    class LoadAndStrains : public Postprocessor
    {
    public:
      explicit LoadAndStrains(const double thickness)
          : thickness(thickness)
      {}
      std::vector<std::string>
      columns() const override;
      void
      append_values(const Model::GrainModel<2> &model,
                    const StepState            &state,
                    std::vector<double>        &row) override;

    private:
      double thickness; ///< [m]
    };

    /// External work, grain energy, interface work, elastic and
    /// dissipated energy [J/m].
    class Energies : public Postprocessor
    {
    public:
      std::vector<std::string>
      columns() const override;
      void
      append_values(const Model::GrainModel<2> &model,
                    const StepState            &state,
                    std::vector<double>        &row) override;
    };

    /// The interface points in each crack state.
    class CrackStates : public Postprocessor
    {
    public:
      std::vector<std::string>
      columns() const override;
      void
      append_values(const Model::GrainModel<2> &model,
                    const StepState            &state,
                    std::vector<double>        &row) override;
    };

    /// GaugeStrains' axial and lateral strain.
    class Gauges : public Postprocessor
    {
    public:
      std::vector<std::string>
      columns() const override;
      void
      append_values(const Model::GrainModel<2> &model,
                    const StepState            &state,
                    std::vector<double>        &row) override;

    private:
      GaugeStrains gauges;
    };

    /// The length of interface cracked (softening or broken) in tension,
    /// in shear and in mixed mode, the tributary lengths of its points [m];
    /// then the cracked (damaged) points of each interface type.
    class CrackLengths : public Postprocessor
    {
    public:
      explicit CrackLengths(const unsigned int n_interface_types)
          : n_interface_types(n_interface_types)
      {}
      std::vector<std::string>
      columns() const override;
      void
      append_values(const Model::GrainModel<2> &model,
                    const StepState            &state,
                    std::vector<double>        &row) override;

    private:
      unsigned int n_interface_types;
    };
  } // namespace Postprocess
} // namespace grainczm

#endif
