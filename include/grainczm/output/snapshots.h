#ifndef grainczm_output_snapshots_h
#define grainczm_output_snapshots_h

#include <deal.II/lac/vector.h>

#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/model/grain_model.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grainczm
{
  namespace Output
  {
    /**
     * VTU snapshots of a run: the grains (displacement, mineral, grain, cell
     * stress) and the interfaces as line cells (damage, opening, slip,
     * tractions, crack state, type). The .pvd series are rewritten after
     * every snapshot, so that a run stopped early still opens in ParaView.
     * Collective: each process writes the grains it owns (one .vtu piece
     * each, joined by a .pvtu), the first one the interfaces and the series.
     */
    class Snapshots
    {
    public:
      explicit Snapshots(const std::filesystem::path &directory);

      void
      write(const unsigned int              step,
            const double                    time,
            Model::GrainModel<2>           &model,
            const Mesh::GrainMeshData      &data,
            const Model::VectorType        &u,
            const dealii::Triangulation<2> &triangulation);

      /// The (time, file) series of the .pvd files so far (process 0).
      using Series = std::vector<std::pair<double, std::string>>;
      const Series &
      grains() const;
      const Series &
      interfaces() const;
      /// Continues the series of a resumed run (process 0).
      void
      restore(const Series &grains, const Series &interfaces);

    private:
      std::filesystem::path                       directory;
      std::vector<std::pair<double, std::string>> grains_series,
        interfaces_series;
    };
  } // namespace Output
} // namespace grainczm

#endif
