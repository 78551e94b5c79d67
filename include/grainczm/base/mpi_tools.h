#ifndef grainczm_base_mpi_tools_h
#define grainczm_base_mpi_tools_h

#include <deal.II/base/mpi.h>

#include <functional>

namespace grainczm
{
  /// Whether this is process 0 of @p communicator, the one that writes
  /// logs, tables and single-file outputs.
  bool
  is_root(const MPI_Comm communicator);

  /**
   * Runs @p work on process 0 only and waits for it (collective). An
   * InputError thrown there is thrown on every process with the same
   * message, so that no process waits forever for one that has stopped.
   */
  void
  on_root(const MPI_Comm communicator, const std::function<void()> &work);
} // namespace grainczm

#endif
