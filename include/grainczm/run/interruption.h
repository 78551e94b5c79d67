#ifndef grainczm_run_interruption_h
#define grainczm_run_interruption_h

#include <mpi.h>

#include <string>

namespace grainczm
{
  namespace Run
  {
    /**
     * SIGINT, SIGTERM and SIGUSR1 ask a run to stop after its current step
     * or stage: the driver then writes a checkpoint and throws Interrupted.
     * A second SIGINT or SIGTERM ends the process at once, leaving the last
     * complete checkpoint. Under mpirun, SIGUSR1 to mpirun (which forwards
     * it) or SIGTERM to the grainczm processes; mpirun itself answers
     * SIGINT and SIGTERM by killing the job within seconds.
     */
    void
    install_interruption_handlers();

    /// The signal that asked to stop, 0 if none, agreed by every process of
    /// @p communicator (collective, so that all stop after the same step).
    int
    requested_interruption(const MPI_Comm communicator);

    /// "SIGINT", "SIGTERM" or "SIGUSR1".
    std::string
    signal_name(const int signal);
  } // namespace Run
} // namespace grainczm

#endif
