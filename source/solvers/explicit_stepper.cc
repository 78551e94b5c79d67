#include <grainczm/base/exceptions.h>
#include <grainczm/run/statistics_columns.h>
#include <grainczm/solvers/explicit_dynamics.h>
#include <grainczm/solvers/stepper.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/deque.hpp>

#include <cmath>
#include <deque>
#include <functional>
#include <iomanip>
#include <sstream>

namespace grainczm
{
  namespace Solvers
  {
    namespace
    {
      /// Under lateral control a stage that ends in equilibrium lets the
      /// next one be twice as long, up to max_lateral_stretch stages; one
      /// that does not settle takes the next back to one.
      constexpr double max_lateral_stretch = 8.;

      /**
       * The explicit solver's stages behind the Stepper interface: the
       * platens move by the nominal increment, then the model cycles. A
       * stage that starts at the peak so far and ends well below it (the
       * specimen failed within it) is undone and taken again as two half
       * stages, down to Explicit/Peak refinements halvings, so that the
       * peak is found to a fraction of a stage.
       */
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
            , refinements(parameters.peak_refinements)
            , peak_drop(parameters.peak_drop)
            , lateral_control(parameters.lateral_control &&
                              model.has_platens() &&
                              !model.lateral_strain_form().empty())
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
                  Run::Columns::platen_force_difference,
                  Run::Columns::unbalanced_force_ratio,
                  "time_steps"};
        }

        std::string
        start_report() const override
        {
          std::ostringstream report;
          report << "Explicit: " << solver.time_step_report()
                 << "; K_grains u by " << model.grain_product() << "\n";
          if (lateral_control)
            report << "Explicit: stages under platen control until the "
                      "specimen dilates or falls from the peak, then under "
                      "lateral strain control\n";
          return report.str();
        }

        bool
        reached_end(const unsigned int) const override
        {
          // By the platen's position: refined stages are shorter. Under
          // lateral control the platen may go back: the run also ends once
          // the target lateral strain reaches the final axial strain.
          const double final_strain =
            std::abs(loading.final_displacement) / model.height();
          return pending.empty() &&
                 (std::abs(solver.platen_displacement()) >=
                    std::abs(loading.final_displacement) * (1 - 1e-9) ||
                  (solver.holds_lateral_strain() &&
                   solver.lateral_strain_target() >=
                     final_strain * (1 - 1e-9)));
        }

        StepOutcome
        advance() override
        {
          StepOutcome        outcome;
          std::ostringstream notes;
          StageResult        result;
          const double       platen_before = solver.platen_displacement();
          // What the dilation test compares, before the switch only.
          const bool watch_dilation =
            lateral_control && !solver.holds_lateral_strain();
          const double lateral_before =
            watch_dilation ? model.lateral_strain(solver.displacement()) : 0.;
          while (true)
            {
              double stage = increment;
              if (!pending.empty())
                {
                  stage = pending.front();
                  pending.pop_front();
                }
              // Only a stage from the peak so far, not yet the shortest,
              // may be taken again: its start is kept in memory.
              const double start_stress = std::abs(stress());
              const bool   can_halve =
                !solver.holds_lateral_strain() && refinements > 0 &&
                start_stress > 0 && start_stress >= peak * (1 - 1e-12) &&
                std::abs(stage) >
                  std::abs(increment) / std::pow(2., refinements) * (1 + 1e-9);
              std::stringstream start;
              if (can_halve)
                {
                  model.write_state(start);
                  solver.write_state(start);
                }
              const auto fell = [&]() {
                return std::abs(stress()) < (1 - peak_drop) * start_stress;
              };
              // A stage that will be taken again is not cycled to its end.
              result =
                solver.run_stage(solver.holds_lateral_strain() ?
                                   stage * lateral_stretch :
                                   stage,
                                 progress_report,
                                 can_halve ? std::function<bool()>(fell) :
                                             std::function<bool()>());
              const double end = std::abs(stress());
              if (!(can_halve && (result.abandoned || fell())))
                {
                  peak = std::max(peak, end);
                  break;
                }
              // Undone: the state at the stage's start comes back, and its
              // halves take its place.
              undone_steps += result.moving_steps + result.cycling_steps;
              notes << "stage taken again in halves: the axial stress fell "
                       "from the peak "
                    << start_stress * 1e-6 << " MPa to " << end * 1e-6
                    << " MPa within it (more than Explicit/Peak drop = "
                    << peak_drop << ")\n";
              model.read_state(start, "the state at the stage's start");
              solver.read_state(start, "the state at the stage's start");
              pending.push_front(stage / 2);
              pending.push_front(stage / 2);
            }
          if (solver.holds_lateral_strain())
            {
              lateral_stretch =
                result.equilibrated ?
                  std::min(2 * lateral_stretch, max_lateral_stretch) :
                  1.;
            }
          else if (watch_dilation)
            {
              // Dilation: the volumetric strain (axial less lateral) fell.
              const double axial =
                             (solver.platen_displacement() - platen_before) /
                             model.height(),
                           lateral =
                             model.lateral_strain(solver.displacement()) -
                             lateral_before;
              const double pace = axial > 0 ? lateral / axial : 0.;
              const bool   dilates =
                lateral_pace > 0 &&
                pace >= lateral_control_dilation_onset * lateral_pace;
              const bool fell = std::abs(stress()) < (1 - peak_drop) * peak;
              if (!(lateral_pace > 0) && pace > 0)
                lateral_pace = pace;
              else if (dilates || fell)
                {
                  solver.hold_lateral_strain(lateral_pace);
                  notes << "from the next stage on under lateral strain "
                           "control, each stage widening the specimen by "
                        << lateral_pace
                        << " of a stage's axial strain (the first stage's "
                           "ratio): the stage "
                        << (dilates ? "widened the specimen " +
                                        std::to_string(pace / lateral_pace) +
                                        " times as fast as the first" :
                                      std::string("fell from the peak"))
                        << "\n";
                }
            }
          outcome.notes               = notes.str();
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
                  << result.unbalanced_ratio << lateral_text()
                  << (result.corrections_tried > 0 ?
                        ", corrections " +
                          std::to_string(result.corrections_kept) + "/" +
                          std::to_string(result.corrections_tried) :
                        std::string())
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
          boost::archive::binary_oarchive archive(out);
          archive << pending << peak << undone_steps << lateral_pace
                  << lateral_stretch;
        }

        void
        read_state(std::istream &in, const std::string &source) override
        {
          solver.read_state(in, source);
          try
            {
              boost::archive::binary_iarchive archive(in);
              archive >> pending >> peak >> undone_steps >> lateral_pace >>
                lateral_stretch;
            }
          catch (const std::exception &error)
            {
              throw InputError("'" + source +
                               "' is not a readable stage state (truncated "
                               "or from another version: " +
                               error.what() + ").");
            }
          steps_at_start = solver.n_steps() + undone_steps;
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
          report << solver.n_steps() << " time steps";
          if (undone_steps > 0)
            report << " and " << undone_steps
                   << " of stages taken again in halves";
          report << ", "
                 << (solver.n_steps() + undone_steps - steps_at_start) *
                      model.n_dofs() / wall_time
                 << " DoF steps/s";
          return report.str();
        }

        std::string
        end_notes() override
        {
          return "";
        }

      private:
        /// Under lateral control: the lateral strain and its target.
        std::string
        lateral_text() const
        {
          if (!solver.holds_lateral_strain())
            return "";
          std::ostringstream text;
          text << std::scientific << std::setprecision(6) << ", lateral strain "
               << solver.lateral_strain() << " (target "
               << solver.lateral_strain_target() << ")";
          return text.str();
        }

        /// The axial stress now (collective).
        double
        stress() const
        {
          return model.top_reaction() / model.width();
        }

        Model::GrainModel<2> &model;
        ExplicitDynamics<2>   solver;
        Loading               loading;
        double                increment;
        unsigned int          refinements;
        double                peak_drop;
        /// Explicit/Stage control = lateral strain, on a specimen with sides.
        bool lateral_control;
        /// d epsilon_l / d epsilon_a of the first stage [-]; 0 before it.
        double lateral_pace = 0.;
        /// The next lateral stage's length in stages [-].
        double lateral_stretch = 1.;
        /// The halves still to take, first the next one [m].
        std::deque<double> pending;
        /// The largest |axial stress| at a stage's end so far [Pa].
        double        peak           = 0.;
        unsigned long undone_steps   = 0;
        unsigned long steps_at_start = 0;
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
