#ifndef grainczm_solvers_stepper_h
#define grainczm_solvers_stepper_h

#include <deal.II/base/parameter_handler.h>

#include <grainczm/model/grain_model.h>
#include <grainczm/solvers/progress_report.h>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Solvers
  {
    /// What a run asks of its solver: where the platens go and in how many
    /// nominal steps (subsection Run).
    struct Loading
    {
      double       final_displacement = 0.; ///< [m], negative pulls
      unsigned int n_steps            = 1;  ///< nominal steps or stages
      unsigned int max_cut_backs      = 4;  ///< halvings of a failing step
    };

    /// Lateral strain control (Explicit/Stage control, Path following/Step
    /// control): a step or stage that widens the specimen this many times
    /// as fast against its shortening as the first, elastic one did starts
    /// it; the cracks' dilation has begun (doc/explicit.md).
    constexpr double lateral_control_dilation_onset = 1.25;

    /// One step (implicit) or stage (explicit) as the run driver records it.
    struct StepOutcome
    {
      /// False: no step could be taken; the run stops (see failure).
      bool   converged           = true;
      double platen_displacement = 0.; ///< after the step [m]
      /// The values of Stepper::columns(), in that order.
      std::vector<double> columns;
      /// Lines for the log before the step's line (switches, cut-backs).
      std::string notes;
      /// The end of the step's log line (iterations, cycles, ...).
      std::string details;
      /// Why the run stops, when not converged.
      std::string failure;
    };

    /**
     * A solver as the run driver (Run::Driver) sees it: it advances the
     * model by one step, names and fills its own statistics columns, and
     * writes and reads its state for checkpoints. A new solver implements
     * this class in one file and adds one line to the registry
     * (solvers/registry.cc).
     */
    class Stepper
    {
    public:
      virtual ~Stepper() = default;

      /// What one advance is called in the log ("stage", "step").
      virtual std::string
      step_name() const = 0;
      /// The solver's statistics columns, after the common ones.
      virtual std::vector<std::string>
      columns() const = 0;
      /// A line for the log before the first step (may be empty).
      virtual std::string
      start_report() const = 0;
      /// Whether the run has reached its end after @p steps_done steps.
      virtual bool
      reached_end(const unsigned int steps_done) const = 0;
      /// Takes and commits the next step.
      virtual StepOutcome
      advance() = 0;
      /// Why the state after @p outcome is no solution (an integration gone
      /// unstable), or "" (the driver itself refuses non-finite values).
      virtual std::string
      fault(const StepOutcome &outcome) const
      {
        (void)outcome;
        return "";
      }
      /// The committed displacement.
      virtual const Model::VectorType &
      displacement() const = 0;
      /// The time a snapshot is labelled with (physical or pseudo-time).
      virtual double
      snapshot_time() const = 0;
      /// The solver's part of a checkpoint (the model writes its own).
      virtual void
      write_state(std::ostream &out) const = 0;
      /// Restores what write_state() wrote; InputError naming @p source if
      /// it does not fit.
      virtual void
      read_state(std::istream &in, const std::string &source) = 0;
      /// What the log's "Resumed from the checkpoint of ..." line says of
      /// the solver's state ("" or text ending in ", ").
      virtual std::string
      resume_report() const = 0;
      /// What the log's "Done: ..." line says of the solver's work in this
      /// session of @p wall_time seconds ("": nothing).
      virtual std::string
      end_summary(const double wall_time) const = 0;
      /// Lines for the log after it (timings). Collective.
      virtual std::string
      end_notes() = 0;

      /// Where advance() reports how far a long step has got.
      void
      set_progress_report(const ProgressReport &report)
      {
        progress_report = report;
      }

    protected:
      ProgressReport progress_report;
    };

    /// A solver that Run/Solver can name.
    struct SolverEntry
    {
      std::string name;
      std::string summary;
      /// Declares the subsections the solver reads.
      void (*declare_parameters)(dealii::ParameterHandler &prm);
      /// Parses them from @p prm and builds the stepper on @p model.
      std::unique_ptr<Stepper> (*create)(Model::GrainModel<2>     &model,
                                         dealii::ParameterHandler &prm,
                                         const Loading            &loading);
    };

    /// Every solver, in the order Run/Solver lists them.
    const std::vector<SolverEntry> &
    solver_registry();

    /// The solver called @p name; InputError listing the solvers if none.
    const SolverEntry &
    find_solver(const std::string &name);

    /// The explicit and the implicit solver's steppers (registry.cc).
    std::unique_ptr<Stepper>
    make_explicit_stepper(Model::GrainModel<2>     &model,
                          dealii::ParameterHandler &prm,
                          const Loading            &loading);
    void
    declare_explicit_stepper_parameters(dealii::ParameterHandler &prm);
    std::unique_ptr<Stepper>
    make_implicit_stepper(Model::GrainModel<2>     &model,
                          dealii::ParameterHandler &prm,
                          const Loading            &loading);
    void
    declare_implicit_stepper_parameters(dealii::ParameterHandler &prm);
  } // namespace Solvers
} // namespace grainczm

#endif
