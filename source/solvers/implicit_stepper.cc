#include <deal.II/base/timer.h>

#include <grainczm/model/vector_entries.h>
#include <grainczm/solvers/newton.h>
#include <grainczm/solvers/path_following.h>
#include <grainczm/solvers/stepper.h>

#include <cmath>
#include <sstream>

namespace grainczm
{
  namespace Solvers
  {
    namespace
    {
      using DamageIntegration = PathFollowingParameters::DamageIntegration;
      using Constraint        = PathFollowingParameters::Constraint;

      /// Implicit path following behind the Stepper interface: each
      /// advance is one accepted step, the last one ending on the final
      /// platen displacement.
      class ImplicitStepper : public Stepper
      {
      public:
        ImplicitStepper(Model::GrainModel<2>          &model,
                        const NewtonParameters        &newton,
                        const PathFollowingParameters &parameters,
                        const Loading                 &loading)
            : model(model)
            , newton(newton)
            , parameters(parameters)
            , loading(loading)
            , increment(loading.final_displacement / loading.n_steps)
            , solver(model,
                     newton,
                     parameters,
                     increment,
                     loading.max_cut_backs)
            , u(model.create_vector())
            , timers(model.get_communicator(),
                     timing,
                     dealii::TimerOutput::never,
                     dealii::TimerOutput::wall_times)
        {}

        std::string
        step_name() const override
        {
          return "step";
        }

        std::vector<std::string>
        columns() const override
        {
          std::vector<std::string> names = {"newton_iterations",
                                            "constraint",
                                            "path_increment",
                                            "step_dissipation_J_per_m",
                                            "relaxation_factor",
                                            "relaxation_dissipation_J_per_m"};
          if (parameters.constraint == Constraint::jump)
            names.push_back("controlled_jump_m");
          return names;
        }

        std::string
        start_report() const override
        {
          return "";
        }

        bool
        reached_end(const unsigned int) const override
        {
          // Under lateral control the platen may go back: the run also ends
          // once the lateral strain reaches the final axial strain.
          const double final_strain =
            std::abs(loading.final_displacement) / model.height();
          return std::abs(solver.load_factor()) >=
                   std::abs(loading.final_displacement) * (1 - 1e-12) ||
                 (solver.holds_lateral_strain() &&
                  model.lateral_strain(u) >= final_strain * (1 - 1e-12));
        }

        StepOutcome
        advance() override
        {
          const double displacement = solver.load_factor();
          // The last step ends on the final displacement (a lateral step's
          // nominal increment was fixed at the switch).
          if (!solver.holds_lateral_strain())
            solver.set_displacement_increment(
              std::abs(displacement + increment) >
                  std::abs(loading.final_displacement) ?
                loading.final_displacement - displacement :
                increment);
          const PathStep result = solver.advance(u, &timers);
          StepOutcome    outcome;
          outcome.notes     = result.notes;
          outcome.converged = result.converged;
          if (!result.converged)
            {
              // Where the last try's equilibrium fails most.
              const Model::LargestEntry worst =
                Model::largest_entry(model, model.right_hand_side());
              std::ostringstream where;
              where << " The last try's largest out-of-balance force, "
                    << worst.value << " N/m ("
                    << worst.value / model.force_scale()
                    << " of the force scale), is at "
                    << Model::describe_location(worst) << ".";
              outcome.failure = failure_reason() + where.str();
              return outcome;
            }
          outcome.platen_displacement = result.load_factor;
          outcome.columns             = {static_cast<double>(result.iterations),
                                         static_cast<double>(result.constraint),
                                         result.path_increment,
                                         result.dissipation,
                                         result.relaxation_factor,
                                         solver.relaxation_dissipation()};
          if (parameters.constraint == Constraint::jump)
            outcome.columns.push_back(solver.controlled_jump(u));
          std::ostringstream details;
          details << "  Newton " << result.iterations;
          if (newton.linear.type == LinearSolverParameters::Type::iterative)
            details << " (GMRES " << result.linear_iterations << ")";
          if (result.constraint != Constraint::displacement)
            details << "  [" << to_string(result.constraint) << " "
                    << result.path_increment << "]";
          if (parameters.damage_integration == DamageIntegration::impl_ex)
            {
              details << "  [impl-ex step " << result.path_increment
                      << (result.constraint == Constraint::lateral_strain ?
                            " of lateral strain" :
                            " m")
                      << ", error " << result.step_error << "]";
              if (result.relaxation_factor > 0)
                details << "  [relaxation: dashpots "
                        << result.relaxation_factor
                        << " x interface stiffness, carrying "
                        << result.imbalance << " of the reactions]";
            }
          outcome.details = details.str();
          return outcome;
        }

        const Model::VectorType &
        displacement() const override
        {
          return u;
        }

        double
        snapshot_time() const override
        {
          return solver.load_factor();
        }

        void
        write_state(std::ostream &out) const override
        {
          solver.write_state(out, u);
        }

        void
        read_state(std::istream &in, const std::string &source) override
        {
          solver.read_state(in, source, u);
        }

        std::string
        resume_report() const override
        {
          return "";
        }

        std::string
        end_summary(const double) const override
        {
          return "";
        }

        std::string
        end_notes() override
        {
          std::ostringstream notes;
          if (solver.relaxation_dissipation() > 0)
            notes << "Relaxation steps: their dashpots dissipated "
                  << solver.relaxation_dissipation() << " J/m, against "
                  << model.dissipated_energy()
                  << " J/m dissipated by the interfaces.\n";
          timers.print_wall_time_statistics(model.get_communicator());
          notes << timing.str();
          return notes.str();
        }

      private:
        /// Why no step converges, with what the user can do about it.
        std::string
        failure_reason() const
        {
          std::ostringstream reason;
          reason << "no step from platen displacement " << solver.load_factor()
                 << " m converges, even after " << loading.max_cut_backs
                 << " cut-backs";
          if (parameters.damage_integration == DamageIntegration::impl_ex)
            reason
              << (parameters.relaxation_factor > 0 ?
                    " at the smallest IMPL-EX step, and relaxation steps do "
                    "not converge even with the stiffest dashpots (Path "
                    "following/Relaxation factor; doc/path_following.md)" :
                    " at the smallest IMPL-EX step (there is no static "
                    "equilibrium near this state: past the peak, the cracks "
                    "have most likely joined into a mechanism that slides on "
                    "the residual friction; Path following/Relaxation "
                    "factor > 0 follows it as the explicit solver does)");
          else if (parameters.constraint == Constraint::displacement)
            reason << " (a snap-back: Path following/Constraint = automatic "
                      "traces it)";
          reason << ".";
          return reason.str();
        }

        Model::GrainModel<2>   &model;
        NewtonParameters        newton;
        PathFollowingParameters parameters;
        Loading                 loading;
        double                  increment;
        PathFollowing<2>        solver;
        Model::VectorType       u;
        /// Where the time goes, summed over the run (end_notes()).
        std::ostringstream  timing;
        dealii::TimerOutput timers;
      };
    } // namespace

    void
    declare_implicit_stepper_parameters(dealii::ParameterHandler &prm)
    {
      NewtonParameters::declare_parameters(prm);
      PathFollowingParameters::declare_parameters(prm);
    }

    std::unique_ptr<Stepper>
    make_implicit_stepper(Model::GrainModel<2>     &model,
                          dealii::ParameterHandler &prm,
                          const Loading            &loading)
    {
      NewtonParameters newton;
      newton.parse_parameters(prm);
      PathFollowingParameters parameters;
      parameters.parse_parameters(prm);
      return std::make_unique<ImplicitStepper>(model,
                                               newton,
                                               parameters,
                                               loading);
    }
  } // namespace Solvers
} // namespace grainczm
