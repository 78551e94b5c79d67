#include <grainczm/base/exceptions.h>
#include <grainczm/run/parameters.h>

namespace grainczm
{
  namespace Run
  {
    void
    Parameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      std::string names, documentation;
      for (const auto &entry : Solvers::solver_registry())
        {
          names += (names.empty() ? "" : "|") + entry.name;
          documentation += " " + entry.name + ": " + entry.summary + ".";
        }
      prm.enter_subsection("Run");
      prm.declare_entry("Mesh file",
                        "",
                        Patterns::Anything(),
                        "A grain mesh (.msh, meshes/README.md) to run on; "
                        "empty: generate one from the Specimen, Grain "
                        "structure and Mesh sections.");
      prm.declare_entry("Final platen displacement (mm)",
                        "0.1",
                        Patterns::Double(),
                        "Total approach of the platens, in mm (negative "
                        "pulls the specimen apart).");
      prm.declare_entry("Solver",
                        "explicit",
                        Patterns::Selection(names),
                        "The solver that advances the run." + documentation);
      prm.declare_entry("Number of steps",
                        "10",
                        Patterns::Integer(1),
                        "Equal platen displacement steps (implicit) or "
                        "stages (explicit) [-].");
      prm.declare_entry("Maximum step cut-backs",
                        "4",
                        Patterns::Integer(0),
                        "Times a step whose Newton iteration fails is "
                        "halved before the run stops [-].");
      prm.declare_entry("Maximum steps",
                        "0",
                        Patterns::Integer(0),
                        "Steps (implicit; path following can take many "
                        "more than Number of steps) or stages (explicit) "
                        "after which the run stops, to be resumed later "
                        "(Resume); 0: ten times Number of steps.");
      prm.declare_entry("Stop at fraction of peak stress",
                        "0",
                        Patterns::Double(0, 1),
                        "Stop once the axial stress has fallen below this "
                        "fraction of its peak (0.5: at 50 % post-peak), "
                        "checked after each step or stage; 0: never [-].");
      prm.declare_entry("Stop at drop within a step",
                        "0",
                        Patterns::Double(0, 1),
                        "Stop once the axial stress has fallen by more than "
                        "this fraction of its peak within one step or stage "
                        "(0.2: the splitting drop that ends a Brazilian "
                        "test, doc/lab.md); 0: never [-].");
      prm.declare_entry(
        "Stop at displacement past the peak (mm)",
        "0",
        Patterns::Double(0),
        "Stop once the platen is this far from where the peak stress was "
        "reached, no step or stage since has ended above it, and one has "
        "ended at least 5 % below it: the peak counts as confirmed (a "
        "compression test's end in a full-size suite, doc/lab.md); 0: "
        "never [mm].");
      prm.declare_entry("Snapshot every (steps)",
                        "5",
                        Patterns::Integer(0),
                        "Write solution-NNNN.vtu and interfaces-NNNN.vtu "
                        "(with .pvd series) every this many accepted "
                        "steps, and after the last; 0: after the last only.");
      prm.declare_entry(
        "Checkpoint every (stages)",
        "1",
        Patterns::Integer(0),
        "Write what a resumed run needs (the model's and the solver's "
        "state, the statistics so far) into <Output directory>/checkpoint "
        "every this many stages (explicit solver) or steps (implicit) and "
        "at the end; a new checkpoint replaces the old one only once it "
        "is whole. 0: never.");
      prm.declare_entry(
        "Resume",
        "false",
        Patterns::Bool(),
        "Continue the run whose checkpoint is in Output directory "
        "instead of starting anew; statistics, log and snapshots go on "
        "where it stopped, and the stages (explicit) or steps (implicit: "
        "on one process with the direct solver; MUMPS on several is not "
        "bitwise repeatable) come out as they would have in one run. "
        "Every parameter but Run/Maximum steps, Run/Checkpoint every "
        "(stages), Run/Resume, Run/Progress (and its interval) and "
        "Suite/Resume must be the checkpoint's, "
        "and so must the number of MPI processes.");
      prm.declare_entry("Progress",
                        "auto",
                        Patterns::Selection("auto|terminal|lines|off"),
                        "How the run shows where it is between its log "
                        "lines: terminal (one line rewritten in place: the "
                        "stage or step, how far it has got, the stress, "
                        "the cracks and the time left), lines (the same as "
                        "plain lines, one every Progress interval), off; "
                        "auto: terminal if standard output is one and the "
                        "run was not started by mpirun (which gives its "
                        "processes a pseudo-terminal whatever its own "
                        "output is), lines otherwise. Tests of a suite run "
                        "side by side show lines. May change on a resume.");
      prm.declare_entry("Progress interval (s)",
                        "10",
                        Patterns::Double(0),
                        "Seconds between two plain progress lines [s].");
      prm.declare_entry("Output directory",
                        "output/run",
                        Patterns::DirectoryName(),
                        "Where parameters.prm, log.txt, statistics.csv "
                        "and solution.vtu are written.");
      prm.leave_subsection();
    }

    void
    Parameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Run");
      mesh_file = prm.get("Mesh file");
      final_shortening =
        prm.get_double("Final platen displacement (mm)") * 1e-3;
      n_steps       = prm.get_integer("Number of steps");
      solver        = prm.get("Solver");
      max_cut_backs = prm.get_integer("Maximum step cut-backs");
      max_steps     = prm.get_integer("Maximum steps");
      stop_fraction = prm.get_double("Stop at fraction of peak stress");
      stop_drop     = prm.get_double("Stop at drop within a step");
      stop_past_peak =
        prm.get_double("Stop at displacement past the peak (mm)") * 1e-3;
      output_directory  = prm.get("Output directory");
      output_every      = prm.get_integer("Snapshot every (steps)");
      checkpoint_every  = prm.get_integer("Checkpoint every (stages)");
      resume            = prm.get_bool("Resume");
      progress          = prm.get("Progress");
      progress_interval = prm.get_double("Progress interval (s)");
      prm.leave_subsection();
      if (final_shortening == 0.)
        throw InputError("Run/Final platen displacement (mm) must not be 0: "
                         "the increment per step would be zero.");
    }

    Solvers::Loading
    Parameters::loading() const
    {
      return {final_shortening, n_steps, max_cut_backs};
    }

    unsigned int
    Parameters::step_limit() const
    {
      return max_steps > 0 ? max_steps : 10 * n_steps;
    }
  } // namespace Run
} // namespace grainczm
