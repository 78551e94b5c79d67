#ifndef grainczm_base_process_groups_h
#define grainczm_base_process_groups_h

#include <deal.II/base/mpi.h>

#include <string>

namespace grainczm
{
  /**
   * The processes of a communicator split into groups of equal size that
   * work side by side on a list of items (a suite's tests): item i belongs
   * to group i mod the number of groups. The assignment is fixed, so a
   * test always runs on the same processes and a rerun gives the same
   * numbers.
   */
  class ProcessGroups
  {
  public:
    /**
     * Collective. @p group_size 0 makes one group of all processes. An
     * InputError naming @p parameter if @p group_size does not divide the
     * number of processes.
     */
    ProcessGroups(const unsigned int group_size,
                  const MPI_Comm     communicator,
                  const std::string &parameter);
    ~ProcessGroups();
    ProcessGroups(const ProcessGroups &) = delete;
    ProcessGroups &
    operator=(const ProcessGroups &) = delete;

    /// The communicator of this process's group.
    MPI_Comm
    group() const;
    /// Whether item @p i is this group's.
    bool
    runs(const unsigned int i) const;
    /// Whether this process is its group's process 0.
    bool
    leads() const;
    /// More than one group.
    bool
    side_by_side() const;
    /// " on process 3" / " on processes 2-3" when side by side, else "".
    std::string
    description() const;
    /// The communicator the groups were split from.
    MPI_Comm
    whole() const;

  private:
    MPI_Comm     whole_communicator;
    unsigned int n_groups;
    unsigned int group_index;
    unsigned int first_rank, last_rank;
    MPI_Comm     communicator;
  };

} // namespace grainczm

#endif
