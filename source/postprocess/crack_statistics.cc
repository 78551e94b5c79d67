#include <deal.II/base/mpi.h>

#include <grainczm/postprocess/postprocessors.h>
#include <grainczm/run/statistics_columns.h>

namespace grainczm
{
  namespace Postprocess
  {
    std::array<unsigned int, CohesiveLaw::n_crack_states>
    crack_state_counts(const Model::GrainModel<2> &model)
    {
      std::array<unsigned int, CohesiveLaw::n_crack_states> counts{};
      for (const auto &point : model.interface_points())
        if (point.owned)
          ++counts[static_cast<unsigned int>(point.committed.crack_state())];
      for (auto &count : counts)
        count = dealii::Utilities::MPI::sum(count, model.get_communicator());
      return counts;
    }

    std::vector<std::string>
    CrackStates::columns() const
    {
      std::vector<std::string> names;
      for (unsigned int s = 0; s < CohesiveLaw::n_crack_states; ++s)
        names.push_back(
          Run::Columns::points_in(static_cast<CohesiveLaw::CrackState>(s)));
      return names;
    }

    void
    CrackStates::append_values(const Model::GrainModel<2> &model,
                               const StepState &,
                               std::vector<double> &row)
    {
      for (const unsigned int count : crack_state_counts(model))
        row.push_back(count);
    }

    std::vector<std::string>
    CrackLengths::columns() const
    {
      std::vector<std::string> names;
      for (const char *mode : Run::Columns::crack_modes)
        names.push_back(Run::Columns::crack_length(mode));
      for (unsigned int type = 1; type <= n_interface_types; ++type)
        names.push_back(Run::Columns::cracked_points_of_type(type));
      return names;
    }

    void
    CrackLengths::append_values(const Model::GrainModel<2> &model,
                                const StepState &,
                                std::vector<double> &row)
    {
      const MPI_Comm communicator = model.get_communicator();
      // Crack states come in threes (tensile, shear, mixed), softening
      // then broken.
      std::array<double, 3>     length{};
      std::vector<unsigned int> cracked(n_interface_types, 0);
      for (const auto &point : model.interface_points())
        if (point.owned)
          {
            const auto state =
              static_cast<unsigned int>(point.committed.crack_state());
            if (state > 0)
              length[(state - 1) % 3] += point.weight;
            if (point.committed.max_damage > 0)
              ++cracked[point.law];
          }
      for (const double l : length)
        row.push_back(dealii::Utilities::MPI::sum(l, communicator));
      for (const unsigned int count : cracked)
        row.push_back(dealii::Utilities::MPI::sum(count, communicator));
    }
  } // namespace Postprocess
} // namespace grainczm
