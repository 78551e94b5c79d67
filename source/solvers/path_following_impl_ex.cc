#include <grainczm/base/exceptions.h>
#include <grainczm/solvers/path_following.h>
#include <grainczm/solvers/stepper.h>

#include <algorithm>
#include <cmath>
#include <sstream>

// PathFollowing's IMPL-EX step control: the error-controlled platen step
// and the relaxation steps (doc/path_following.md).
namespace grainczm
{
  namespace Solvers
  {
    template <int dim>
    double
    PathFollowing<dim>::nominal_increment() const
    {
      return holds_lateral ? lateral_nominal : displacement_increment;
    }

    template <int dim>
    PathFollowingParameters::Constraint
    PathFollowing<dim>::impl_ex_constraint() const
    {
      return holds_lateral ? Constraint::lateral_strain :
                             Constraint::displacement;
    }

    template <int dim>
    bool
    PathFollowing<dim>::holds_lateral_strain() const
    {
      return holds_lateral;
    }

    template <int dim>
    void
    PathFollowing<dim>::hold_lateral_strain(std::ostringstream &notes,
                                            const std::string  &why)
    {
      holds_lateral = true;
      // A nominal step widens the specimen as far as a nominal platen step
      // widened it while elastic.
      lateral_nominal =
        lateral_pace * std::abs(displacement_increment) / model.height();
      notes << "IMPL-EX: " << why
            << "; from now on the steps prescribe the lateral strain, "
            << lateral_nominal
            << " a nominal step (the first step's lateral over axial strain, "
            << lateral_pace << ", times a nominal platen step's)\n";
    }

    template <int dim>
    void
    PathFollowing<dim>::hold_lateral_strain(const double pace)
    {
      if (!lateral_control)
        throw InputError("Path following/Step control = lateral strain is "
                         "not in force, or the specimen has no sides.");
      lateral_pace = pace;
      std::ostringstream notes;
      hold_lateral_strain(notes, "switched by the caller");
    }

    template <int dim>
    void
    PathFollowing<dim>::watch_dilation(const PathStep     &step,
                                       std::ostringstream &notes)
    {
      if (!lateral_control || holds_lateral || step.relaxation_factor > 0 ||
          step.load_increment == 0.)
        return;
      const double axial   = std::abs(step.load_increment) / model.height(),
                   lateral = lateral_functional * last_increment;
      const double pace    = lateral / axial;
      if (!(lateral_pace > 0))
        {
          if (pace > 0)
            lateral_pace = pace;
          return;
        }
      if (pace >= lateral_control_dilation_onset * lateral_pace)
        hold_lateral_strain(notes,
                            "the step widened the specimen " +
                              std::to_string(pace / lateral_pace) +
                              " times as fast as the first");
    }

    template <int dim>
    std::string
    PathFollowing<dim>::solve_lateral(const Model::VectorType &u,
                                      Model::VectorType       &trial,
                                      const double             increment,
                                      PathStep                &step,
                                      dealii::TimerOutput     *timer,
                                      const double extrapolation_ratio,
                                      const double predictor_scale)
    {
      const double last = lateral_functional * last_increment;
      // The damage and the predictor as for a platen step, scaled by the
      // lateral increments (not the platen's, which may go back).
      const double ratio =
        last != 0. ? std::min(2., std::abs(increment / last)) : 0.;
      const double scale = predictor_scale >= 0  ? predictor_scale :
                           last_relaxation == 0. ? ratio :
                                                   0.;
      trial.add(scale, last_increment);
      point_integration.hold_damage(extrapolation_ratio >= 0 ?
                                      extrapolation_ratio :
                                    last_relaxation == 0. ? ratio :
                                                            0.);
      step.step_error = 0.;
      if (!solve_bordered(u,
                          trial,
                          Constraint::lateral_strain,
                          increment,
                          step,
                          timer,
                          scale * last_load_increment))
        return "Newton fails under lateral strain control";
      step.step_error = model.update_damage_implicitly();
      return "";
    }

    template <int dim>
    std::string
    PathFollowing<dim>::solve_impl_ex(const Model::VectorType &u,
                                      Model::VectorType       &trial,
                                      const double             increment,
                                      PathStep                &step,
                                      dealii::TimerOutput     *timer,
                                      const double extrapolation_ratio)
    {
      if (!holds_lateral)
        return solve_displacement(
          trial, increment, step, timer, extrapolation_ratio);
      // Newton's predictor at a held lateral strain in a relaxation: the
      // last relaxation step's motion, scaled as its damage is.
      const double predictor =
        increment == 0. && last_relaxation > 0 && extrapolation_ratio >= 0 ?
          extrapolation_ratio :
          -1.;
      return solve_lateral(
        u, trial, increment, step, timer, extrapolation_ratio, predictor);
    }

    template <int dim>
    PathStep
    PathFollowing<dim>::advance_impl_ex(Model::VectorType   &u,
                                        dealii::TimerOutput *timer)
    {
      std::ostringstream notes;
      if (relaxation_factor > 0)
        return relax(u, notes, timer, false);
      PathStep          step;
      Model::VectorType trial = model.create_vector();
      const double      shortest =
        parameters.minimum_step_fraction * std::abs(nominal_increment());
      const bool can_relax = parameters.relaxation_factor > 0;
      double     increment = nominal_increment() * step_fraction;
      for (unsigned int cut = 0; cut <= max_cut_backs; ++cut)
        {
          trial = u;
          const std::string failure =
            solve_impl_ex(u, trial, increment, step, timer);
          const bool at_shortest =
            std::abs(increment) <= shortest * (1 + 1e-12);
          const bool too_far =
            failure.empty() &&
            step.step_error > 2 * parameters.target_step_error;
          // Without relaxation the shortest step is taken whatever its
          // error: the cracks then run at a nearly fixed platen in steps
          // of that length.
          if (failure.empty() && (!too_far || (at_shortest && !can_relax)))
            {
              step.constraint = impl_ex_constraint();
              accept(u, trial, step);
              viscous_loading.platen_step_accepted();
              watch_dilation(step, notes);
              step.notes = notes.str();
              return step;
            }
          // Under lateral control, cracks that run at the shortest platen
          // step switch to it (the platen may then go back) before any
          // relaxation.
          if (lateral_control && !holds_lateral && lateral_pace > 0 &&
              (!failure.empty() || at_shortest))
            {
              hold_lateral_strain(notes,
                                  failure.empty() ?
                                    "the shortest platen step errs by " +
                                      std::to_string(step.step_error) :
                                    failure + " at a " +
                                      std::to_string(std::abs(increment)) +
                                      " m platen step");
              step_fraction         = parameters.minimum_step_fraction;
              PathStep lateral_step = advance_impl_ex(u, timer);
              lateral_step.notes    = notes.str() + lateral_step.notes;
              return lateral_step;
            }
          if (can_relax && (!failure.empty() || at_shortest))
            {
              // A relaxation just ended (the last accepted step relaxed) in
              // equilibrium, and there is none one platen step on: load
              // with the dashpots for a while.
              if (!failure.empty() && last_relaxation > 0)
                if (const unsigned int spell = viscous_loading.start_spell();
                    spell > 0)
                  notes << "IMPL-EX: a platen step fails right after a "
                           "relaxation; viscous loading: the next "
                        << spell
                        << " relaxation steps take the error-controlled "
                           "platen step\n";
              // No equilibrium near (a mechanism), or cracks that run at a
              // fixed platen: relaxation steps, as the explicit solver
              // cycles with the platen stopped.
              notes << "IMPL-EX: "
                    << (failure.empty() ? "the shortest step errs by " +
                                            std::to_string(step.step_error) :
                                          failure)
                    << "; relaxation steps with dashpots of "
                    << parameters.relaxation_factor
                    << " times the interface stiffness\n";
              relaxation_factor = parameters.relaxation_factor;
              return relax(u, notes, timer, true);
            }
          if (!failure.empty())
            {
              notes << "displacement control: " << failure << " for a "
                    << increment << " m step; halving it\n";
              increment /= 2;
              continue;
            }
          // Shorter by what the error asks, and the shortest step for the
          // last try.
          double next =
            std::abs(increment) *
            std::clamp(parameters.target_step_error / step.step_error,
                       0.1,
                       0.5);
          if (cut + 1 >= max_cut_backs || next < shortest)
            next = shortest;
          notes << "IMPL-EX: a " << std::abs(increment) << " m step errs by "
                << step.step_error
                << " (held against implicit damage or traction), more than "
                   "twice Target step error; "
                << next << " m instead\n";
          increment = std::copysign(next, increment);
        }
      step.notes     = notes.str();
      step.converged = false;
      return step;
    }

    template <int dim>
    PathStep
    PathFollowing<dim>::relax(Model::VectorType   &u,
                              std::ostringstream  &notes,
                              dealii::TimerOutput *timer,
                              const bool           first)
    {
      PathStep          step;
      Model::VectorType trial = model.create_vector();
      // The first step of a relaxation takes the shortest platen step that
      // erred; the platen then waits until the cracks have arrested, so that
      // the dashpots' pseudo-time is no loading rate. In viscous loading the
      // platen takes the step the error allows, but only once the dashpots
      // of the last step carry no more than the bound: a platen that moves
      // on while they hold the sliding boundaries reloads the specimen
      // almost elastically (doc/path_following.md).
      const double shortest =
        parameters.minimum_step_fraction * std::abs(nominal_increment());
      const bool   load   = viscous_loading.loading(last_imbalance);
      const double target = parameters.target_step_error;
      double       increment =
        std::copysign(load  ? step_fraction * std::abs(nominal_increment()) :
                      first ? shortest :
                              0.,
                      nominal_increment());
      // Beyond these the dashpots hold the interfaces rigid, or no longer
      // act.
      const double stiffest = 1e6 * parameters.relaxation_factor,
                   softest  = 1e-6 * parameters.relaxation_factor;
      for (;;)
        {
          point_integration.set_dashpot_factor(relaxation_factor);
          trial = u;
          // Newton's predictor at a held platen: the last relaxation
          // step's motion, scaled to this step's pseudo-time as its damage
          // is (the creep of a crack run goes on much as it went).
          if (!holds_lateral && increment == 0. && last_load_increment == 0. &&
              last_relaxation > 0)
            trial.add(std::min(2., last_relaxation / relaxation_factor),
                      last_increment);
          // A relaxation step's pseudo-time is in inverse proportion to
          // its dashpots' stiffness: the damage is extrapolated by the
          // ratio of the last step's factor to this one's (not at all
          // after a platen step, whose time is another).
          const std::string failure =
            solve_impl_ex(u,
                          trial,
                          increment,
                          step,
                          timer,
                          !(last_relaxation > 0) ?
                            0. :
                            std::min(2., last_relaxation / relaxation_factor));
          const bool too_far = failure.empty() && step.step_error > 2 * target;
          // A loading step after which the dashpots carry more than twice
          // the bound: shorter, with the same dashpots.
          if (load && failure.empty() && !too_far)
            if (const double imbalance = model.relaxation_imbalance(),
                next = viscous_loading.shorter_step(std::abs(increment),
                                                    imbalance,
                                                    shortest);
                next > 0.)
              {
                notes << "viscous loading: after a " << std::abs(increment)
                      << " m platen step the dashpots carry " << imbalance
                      << " of the reactions, more than twice Viscous "
                         "loading imbalance; "
                      << next << " m instead\n";
                increment = std::copysign(next, increment);
                continue;
              }
          if (failure.empty() && (!too_far || relaxation_factor >= stiffest))
            break;
          if (relaxation_factor >= stiffest)
            {
              notes << "relaxation: " << failure << " even with dashpots "
                    << relaxation_factor << " times the interface stiffness\n";
              point_integration.set_dashpot_factor(0.);
              step.notes     = notes.str();
              step.converged = false;
              return step;
            }
          const double growth =
            too_far ? std::max(2., step.step_error / target) : 4.;
          notes << "relaxation: "
                << (too_far ?
                      "the step errs by " + std::to_string(step.step_error) :
                      failure)
                << " with factor " << relaxation_factor << "; dashpots "
                << growth << " times stiffer\n";
          relaxation_factor = std::min(stiffest, relaxation_factor * growth);
        }
      step.constraint             = impl_ex_constraint();
      step.relaxation_factor      = relaxation_factor;
      step.imbalance              = model.relaxation_imbalance();
      step.relaxation_dissipation = model.trial_relaxation_dissipation();
      accept(u, trial, step);
      // Softer dashpots after steps well within the error: the jumps then
      // move further per step, and the relaxation ends sooner. (At most
      // halved: softer by more, the next step's extrapolation, in
      // proportion, errs too much and is redone.)
      relaxation_factor =
        std::max(softest,
                 relaxation_factor *
                   std::clamp(step.step_error / target, 0.5, 4.));
      // (A relaxation step of a viscous-loading spell never ends it; only
      // those that moved the platen count towards the spell's length, so a
      // spell whose platen waits for its dashpots still loads as far.)
      const bool in_spell = viscous_loading.in_spell();
      viscous_loading.relaxation_step_accepted(load);
      if (!in_spell && step.imbalance < parameters.relaxation_tolerance)
        {
          notes << "relaxation ends: the dashpots carry " << step.imbalance
                << " of the reactions; "
                << (holds_lateral ? "lateral" : "platen") << " steps again\n";
          relaxation_factor = 0.;
          point_integration.set_dashpot_factor(0.);
          step_fraction = parameters.minimum_step_fraction;
        }
      step.notes = notes.str();
      return step;
    }

    template double
    PathFollowing<2>::nominal_increment() const;
    template PathFollowingParameters::Constraint
    PathFollowing<2>::impl_ex_constraint() const;
    template bool
    PathFollowing<2>::holds_lateral_strain() const;
    template void
    PathFollowing<2>::hold_lateral_strain(std::ostringstream &,
                                          const std::string &);
    template void
    PathFollowing<2>::hold_lateral_strain(const double);
    template void
    PathFollowing<2>::watch_dilation(const PathStep &, std::ostringstream &);
    template std::string
    PathFollowing<2>::solve_lateral(const Model::VectorType &,
                                    Model::VectorType &,
                                    const double,
                                    PathStep &,
                                    dealii::TimerOutput *,
                                    const double,
                                    const double);
    template std::string
    PathFollowing<2>::solve_impl_ex(const Model::VectorType &,
                                    Model::VectorType &,
                                    const double,
                                    PathStep &,
                                    dealii::TimerOutput *,
                                    const double);
    template PathStep
    PathFollowing<2>::advance_impl_ex(Model::VectorType &,
                                      dealii::TimerOutput *);
    template PathStep
    PathFollowing<2>::relax(Model::VectorType &,
                            std::ostringstream &,
                            dealii::TimerOutput *,
                            const bool);
  } // namespace Solvers
} // namespace grainczm
