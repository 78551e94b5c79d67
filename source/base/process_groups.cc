#include <grainczm/base/exceptions.h>
#include <grainczm/base/process_groups.h>

namespace grainczm
{
  ProcessGroups::ProcessGroups(const unsigned int group_size,
                               const MPI_Comm     whole,
                               const std::string &parameter)
      : whole_communicator(whole)
  {
    const unsigned int n    = dealii::Utilities::MPI::n_mpi_processes(whole);
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(whole);
    const unsigned int size = group_size == 0 ? n : group_size;
    if (n % size != 0)
      {
        std::string divisors;
        for (unsigned int d = 1; d <= n; ++d)
          if (n % d == 0)
            divisors += ", " + std::to_string(d);
        throw InputError(parameter + " = " + std::to_string(group_size) +
                         " does not divide the " + std::to_string(n) +
                         " MPI processes of this run; allowed: 0 (all)" +
                         divisors + ".");
      }
    n_groups    = n / size;
    group_index = rank / size;
    first_rank  = group_index * size;
    last_rank   = first_rank + size - 1;
    // Ranks keep their order within a group, so a group of all processes
    // numbers them as the whole communicator does.
    const int status = MPI_Comm_split(whole, group_index, rank, &communicator);
    AssertThrowMPI(status);
  }

  ProcessGroups::~ProcessGroups()
  {
    MPI_Comm_free(&communicator);
  }

  MPI_Comm
  ProcessGroups::group() const
  {
    return communicator;
  }

  bool
  ProcessGroups::runs(const unsigned int i) const
  {
    return i % n_groups == group_index;
  }

  bool
  ProcessGroups::leads() const
  {
    return dealii::Utilities::MPI::this_mpi_process(communicator) == 0;
  }

  bool
  ProcessGroups::side_by_side() const
  {
    return n_groups > 1;
  }

  MPI_Comm
  ProcessGroups::whole() const
  {
    return whole_communicator;
  }

  std::string
  ProcessGroups::description() const
  {
    if (!side_by_side())
      return "";
    return first_rank == last_rank ?
             " on process " + std::to_string(first_rank) :
             " on processes " + std::to_string(first_rank) + "-" +
               std::to_string(last_rank);
  }

} // namespace grainczm
