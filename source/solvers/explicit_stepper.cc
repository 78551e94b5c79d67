#include <grainczm/solvers/explicit_dynamics.h>
#include <grainczm/solvers/stepper.h>

#include <cmath>
#include <sstream>

namespace grainczm
{
  namespace Solvers
  {
    namespace
    {
      /// The explicit solver's stages behind the Stepper interface: the
      /// platens move by the nominal increment, then the model cycles.
      class ExplicitStepper : public Stepper
      {
      public:
        ExplicitStepper(Model::GrainModel<2>     &model,
                        const ExplicitParameters &parameters,
                        const Loading            &loading)
            : model(model)
            , solver(model, parameters)
            , loading(loading)
            , increment(loading.final_displacement / loading.n_steps)
        {}

        std::string
        step_name() const override
        {
          return "stage";
        }

        std::vector<std::string>
        columns() const override
        {
          return {"time_s",
                  "kinetic_energy_J_per_m",
                  "damping_work_J_per_m",
                  "energy_balance_error",
                  "kinetic_over_external_work",
                  "platen_force_difference",
                  "unbalanced_force_ratio",
                  "time_steps"};
        }

        std::string
        start_report() const override
        {
          std::ostringstream report;
          report << "Explicit: " << solver.time_step_report()
                 << "; K_grains u by " << model.grain_product() << "\n";
          return report.str();
        }

        bool
        reached_end(const unsigned int steps_done) const override
        {
          return steps_done >= loading.n_steps;
        }

        StepOutcome
        advance() override
        {
          const StageResult result =
            solver.run_stage(increment, progress_report);
          StepOutcome outcome;
          outcome.platen_displacement = solver.platen_displacement();
          const double external       = model.external_work();
          const double balance =
            external - (model.grain_energy(solver.displacement()) +
                        model.interface_work() + solver.kinetic_energy() +
                        solver.damping_work());
          outcome.columns = {solver.time(),
                             solver.kinetic_energy(),
                             solver.damping_work(),
                             external != 0 ? balance / external : 0.,
                             external != 0 ?
                               solver.kinetic_energy() / external :
                               0.,
                             result.platen_force_difference,
                             result.unbalanced_ratio,
                             static_cast<double>(solver.n_steps())};
          std::ostringstream details;
          details << "  steps " << result.moving_steps << " + "
                  << result.cycling_steps << " cycles, unbalanced "
                  << result.unbalanced_ratio
                  << (result.equilibrated ?
                        "" :
                        ", platen forces " +
                          std::to_string(result.platen_force_difference) +
                          " apart (cycle limit reached)");
          outcome.details = details.str();
          return outcome;
        }

        std::string
        fault(const StepOutcome &outcome) const override
        {
          // A sound run closes its energy balance to far better than this
          // and never holds more kinetic energy than the work done on it.
          const double balance = outcome.columns[3],
                       kinetic = outcome.columns[4];
          if (!(std::abs(balance) <= 0.1) || !(kinetic <= 1.))
            return "the explicit integration is unstable: the energy balance "
                   "error is " +
                   std::to_string(balance) +
                   " of the external work and the kinetic energy " +
                   std::to_string(kinetic) +
                   " of it (a sound run: below 1e-3); Explicit/Time step "
                   "safety factor or Time step update interval lower, or "
                   "the damping coefficients";
          return "";
        }

        const Model::VectorType &
        displacement() const override
        {
          return solver.displacement();
        }

        double
        snapshot_time() const override
        {
          return solver.time();
        }

        void
        write_state(std::ostream &out) const override
        {
          solver.write_state(out);
        }

        void
        read_state(std::istream &in, const std::string &source) override
        {
          solver.read_state(in, source);
          steps_at_start = solver.n_steps();
        }

        std::string
        resume_report() const override
        {
          return std::to_string(solver.n_steps()) + " time steps, ";
        }

        std::string
        end_summary(const double wall_time) const override
        {
          std::ostringstream report;
          report << solver.n_steps() << " time steps, "
                 << (solver.n_steps() - steps_at_start) * model.n_dofs() /
                      wall_time
                 << " DoF steps/s";
          return report.str();
        }

        std::string
        end_notes() override
        {
          return "";
        }

      private:
        Model::GrainModel<2> &model;
        ExplicitDynamics<2>   solver;
        Loading               loading;
        double                increment;
        unsigned long         steps_at_start = 0;
      };
    } // namespace

    void
    declare_explicit_stepper_parameters(dealii::ParameterHandler &prm)
    {
      ExplicitParameters::declare_parameters(prm);
    }

    std::unique_ptr<Stepper>
    make_explicit_stepper(Model::GrainModel<2>     &model,
                          dealii::ParameterHandler &prm,
                          const Loading            &loading)
    {
      ExplicitParameters parameters;
      parameters.parse_parameters(prm);
      return std::make_unique<ExplicitStepper>(model, parameters, loading);
    }
  } // namespace Solvers
} // namespace grainczm
