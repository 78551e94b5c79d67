#ifndef grainczm_commands_commands_h
#define grainczm_commands_commands_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace grainczm
{
  class ParameterFile;

  /**
   * The subcommands of the `grainczm` executable. Each is a short function
   * that reads like a deal.II tutorial's run(): declare, parse, build, do.
   */
  namespace Commands
  {
    struct Command
    {
      std::string name;
      std::string summary;
      /// Declares every entry the command reads, with the default material
      /// names (for --print-parameters).
      void (*declare_defaults)(dealii::ParameterHandler &prm);
      /// Runs the command on a parameter file.
      void (*run)(const ParameterFile &file);
    };

    const std::vector<Command> &
    all();

    /// The command called @p name; InputError listing the commands if none.
    const Command &
    find(const std::string &name);

    void
    declare_materials_defaults(dealii::ParameterHandler &prm);
    void
    run_materials(const ParameterFile &file);

    /// Subsection "Mesh output" (read by `mesh`; declared by `run` too so
    /// that one lab-test file serves both).
    void
    declare_mesh_output_parameters(dealii::ParameterHandler &prm);
    void
    declare_mesh_defaults(dealii::ParameterHandler &prm);
    void
    run_mesh(const ParameterFile &file);

    /// Every section of a lab-test or suite file besides Materials (what
    /// `run` reads; `materials` declares it too, so that it accepts any of
    /// the project's prm files and still refuses a misspelled entry).
    void
    declare_run_sections(dealii::ParameterHandler &prm);
    /// A run or suite file's parameters: declared, with @p file's
    /// materials, and parsed into @p prm.
    void
    read_run_file(dealii::ParameterHandler &prm, const ParameterFile &file);
    void
    declare_run_defaults(dealii::ParameterHandler &prm);
    void
    run_run(const ParameterFile &file);
    /// `run`, as with Run/Resume = true if @p resume.
    void
    run_run(const ParameterFile &file, const bool resume);
    /// The same on the processes of @p communicator only (a suite runs its
    /// tests side by side on groups of processes); @p console: echo the
    /// log to standard output (it always goes to the run's log.txt);
    /// @p label starts each progress line (the suite's test).
    void
    run_run(const ParameterFile &file,
            const bool           resume,
            const MPI_Comm       communicator,
            const bool           console,
            const std::string   &label = "");
    /// `resume`: run_run(file, true).
    void
    run_resume(const ParameterFile &file);

    /// What a run file's Output directory holds of that run.
    struct RunProgress
    {
      enum class State
      {
        none,    ///< nothing to go on from (see note)
        stopped, ///< a checkpoint it can be resumed from
        finished ///< a checkpoint of the run's end
      } state = State::none;
      std::string note; ///< why none
    };
    /// What a resumed suite or study says of a run it finds: "done
    /// before, its results are read back", "stopped before, resumed from
    /// its checkpoint" or "run anew (why)".
    std::string
    describe(const RunProgress &progress);
    /// Collective. Reads the checkpoint's record only; a checkpoint of
    /// other parameters or one that cannot be read counts as none.
    RunProgress
    run_progress(const ParameterFile &file);
    /// The same, collective over @p communicator.
    RunProgress
    run_progress(const ParameterFile &file, const MPI_Comm communicator);

    /// `suite`: the seed's test programme and the report (doc/lab.md).
    void
    declare_suite_defaults(dealii::ParameterHandler &prm);
    void
    run_suite(const ParameterFile &file);
    /// The same on the processes of @p communicator only (a study runs
    /// its cases side by side); @p console: echo the tests' logs (when
    /// they do not run side by side); @p label (the study's case) starts
    /// each test's line and progress line, and a labelled suite leaves the
    /// Table 4 comparison to its report, off the console.
    void
    run_suite(const ParameterFile &file,
              const MPI_Comm       communicator,
              const bool           console,
              const std::string   &label);

    /// `study`: a run or suite varied over entries, the results of every
    /// case in one table, mesh sequences, plots (doc/study.md).
    void
    declare_study_defaults(dealii::ParameterHandler &prm);
    void
    run_study(const ParameterFile &file);

    void
    declare_law_defaults(dealii::ParameterHandler &prm);
    void
    run_law(const ParameterFile &file);
  } // namespace Commands
} // namespace grainczm

#endif
