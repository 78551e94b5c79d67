#ifndef grainczm_run_driver_h
#define grainczm_run_driver_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <string>

namespace grainczm
{
  /**
   * A run from its parameters to its outputs: the grain specimen, the model,
   * the solver chosen by Run/Solver, and the loop that advances it step by
   * step (or stage by stage) with the statistics table, the log, snapshots,
   * the stop rules and checkpoints (doc/architecture.md).
   */
  namespace Run
  {
    /**
     * The outer loop of every run, once for all solvers:
     *
     *   while the solver has not reached the end and no stop rule holds:
     *     advance; record the statistics row; log; snapshot; checkpoint
     *
     * @p prm holds the parsed run file (Materials and every run section),
     * @p defaults the default of every entry (ShortPRM text, to check a
     * resume against a checkpoint of an older version). @p console: the
     * log goes to standard output too (else the progress line is plain
     * lines); @p label starts each progress line (a suite's test).
     */
    void
    run(dealii::ParameterHandler &prm,
        const std::string        &defaults,
        const MPI_Comm            communicator,
        const bool                console,
        const std::string        &label = "");
  } // namespace Run
} // namespace grainczm

#endif
