#include <grainczm/base/exceptions.h>
#include <grainczm/solvers/path_following.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace grainczm
{
  namespace Solvers
  {
    void
    PathFollowingParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Path following");
      prm.declare_entry(
        "Constraint",
        "displacement",
        Patterns::Selection(
          "displacement|dissipation|crisfield|automatic|jump"),
        "What each implicit step prescribes: displacement (the platen "
        "motion; stops at a snap-back), dissipation (the energy the "
        "interfaces dissipate, Gutierrez 2004; traces snap-backs), "
        "crisfield (the norm of the displacement increment, a reference), "
        "automatic (displacement until the interfaces dissipate, then "
        "dissipation, back to displacement when that cannot go on), jump "
        "(the mean opening or sliding across Controlled curve, e.g. a "
        "notch's crack-mouth opening).");
      prm.declare_entry("Controlled curve",
                        "",
                        Patterns::Anything(),
                        "Constraint = jump: the physical curve across whose "
                        "coincident faces (a cohesive curve, or the two free "
                        "faces of a notch or pre-crack) the jump is "
                        "prescribed step by step.");
      prm.declare_entry("Controlled jump",
                        "opening",
                        Patterns::Selection("opening|sliding"),
                        "Constraint = jump: the normal (opening) or the "
                        "tangential (sliding) component of the jump, "
                        "averaged over the curve by length.");
      prm.declare_entry("Jump increment (mm)",
                        "0",
                        Patterns::Double(0),
                        "Constraint = jump: the largest increment of the "
                        "controlled jump per step, in mm; steps shrink where "
                        "Newton needs more than Optimal iterations.");
      prm.declare_entry("Switch fraction",
                        "0.01",
                        Patterns::Double(0),
                        "automatic: switch to dissipation control after a "
                        "displacement step that dissipates more than this "
                        "fraction of the work done in it [-].");
      prm.declare_entry("Dissipation increment (J/m)",
                        "0",
                        Patterns::Double(0),
                        "First dissipation increment per step, per unit "
                        "thickness; 0: what the step before the switch "
                        "dissipated.");
      prm.declare_entry("Minimum dissipation increment (J/m)",
                        "0",
                        Patterns::Double(0),
                        "Lower bound of the adapted increment; 0: 1e-3 "
                        "times the first one.");
      prm.declare_entry("Maximum dissipation increment (J/m)",
                        "0",
                        Patterns::Double(0),
                        "Upper bound of the adapted increment; 0: 10 times "
                        "the first one.");
      prm.declare_entry("Arc length (mm)",
                        "0",
                        Patterns::Double(0),
                        "crisfield: norm of the displacement increment of a "
                        "step; 0: that of the first step.");
      prm.declare_entry("Optimal iterations",
                        "5",
                        Patterns::Integer(1),
                        "Newton iterations a step should take: the increment "
                        "is multiplied by 0.5^((n - optimal) / 4) [-].");
      prm.declare_entry("Maximum jump",
                        "10",
                        Patterns::Double(1),
                        "A dissipation step that moves the platen by more "
                        "than this many displacement increments is a jump "
                        "(elastic unloading or reloading): it is taken under "
                        "displacement control instead [-].");
      prm.declare_entry("Maximum load drop",
                        "0.1",
                        Patterns::Double(0),
                        "A displacement step that lowers the platen force by "
                        "more than this fraction of its peak has jumped over "
                        "a snap-back onto another equilibrium branch: it is "
                        "cut back, and under automatic control taken under "
                        "dissipation control instead [-].");
      prm.declare_entry("Constraint tolerance",
                        "1e-6",
                        Patterns::Double(0),
                        "Converged when the constraint is met to this "
                        "fraction of its increment [-].");
      prm.declare_entry(
        "Damage integration",
        "implicit",
        Patterns::Selection("implicit|impl-ex"),
        "implicit: the interface law as it is, in every Newton iteration. "
        "impl-ex (Oliver, Huespe & Cante 2008): in a step the damage of "
        "each interface point is held at its extrapolation from the last "
        "step, and updated by the law once the step has converged; Newton "
        "then meets no softening and converges where the implicit law "
        "does not (compression), at the price of an error of the order "
        "of the step, controlled through Target step error. Needs "
        "Constraint = displacement; it crosses a snap-back as a drop of "
        "the force at a nearly fixed platen.");
      prm.declare_entry(
        "Step control",
        "platen",
        Patterns::Selection("platen|lateral strain"),
        "impl-ex: what a step prescribes. platen: the platen's motion. "
        "lateral strain (a specimen with sides: UCS, biaxial): the "
        "platen's, until a step widens the specimen 1.25 times as fast "
        "against its shortening as the first step did, or cracks run at "
        "the shortest platen step; from then on the mean lateral strain, "
        "by the first step's ratio times a nominal platen step's axial "
        "strain per step (error-controlled), the platen free to go back: "
        "a brittle specimen's class II post-peak in equilibrium, as a "
        "laboratory follows it by the circumferential strain "
        "(doc/path_following.md).");
      prm.declare_entry("Target step error",
                        "0.05",
                        Patterns::Double(0),
                        "impl-ex: the error a step may make at an interface "
                        "point whose damage grows: the larger of the "
                        "difference between its held (extrapolated) and its "
                        "implicit damage, and of that between its held "
                        "and its implicit traction (normal part over f_t, "
                        "shear part over the shear strength at its normal "
                        "stress). The platen step shrinks after steps that "
                        "exceed it and grows, at most doubling, after steps "
                        "below it; a step with twice the error is redone "
                        "shorter [-].");
      prm.declare_entry("Minimum step fraction",
                        "1e-3",
                        Patterns::Double(0),
                        "impl-ex: the smallest platen step, as a fraction of "
                        "the nominal one (Run/Number of steps) [-].");
      prm.declare_entry(
        "Relaxation factor",
        "1",
        Patterns::Double(0),
        "impl-ex: where no platen step finds an equilibrium within the "
        "error (Newton fails, or even the shortest step errs by more than "
        "twice Target step error because cracks run at a fixed platen), "
        "the run goes on with relaxation steps: the shortest platen step "
        "with a dashpot beside the law at every interface point, whose "
        "stiffness is this factor times the interface's elastic stiffness "
        "at first, then adapts to the step error. It plays the part of the "
        "explicit solver's damped cycling at a fixed platen "
        "(doc/path_following.md). 0: no relaxation; the run stops there "
        "[-].");
      prm.declare_entry("Relaxation tolerance",
                        "1e-4",
                        Patterns::Double(0),
                        "impl-ex: relaxation ends, and platen steps resume, "
                        "once the dashpots carry less than this fraction of "
                        "the reactions [-].");
      prm.declare_entry(
        "Relaxation steps with loading",
        "20",
        Patterns::Integer(0),
        "impl-ex: where a platen step fails right after a relaxation ended "
        "(in equilibrium, yet none a platen step further: blocks that slide "
        "on broken boundaries), this many relaxation steps move the platen "
        "by the error-controlled step instead of the shortest (viscous "
        "loading), as long as the dashpots carry at most Viscous loading "
        "imbalance of the reactions; twice as many each time it recurs "
        "before a platen step succeeds. 0: never; such a run stops there "
        "(doc/path_following.md) [-].");
      prm.declare_entry(
        "Viscous loading imbalance",
        "1e-3",
        Patterns::Double(0),
        "impl-ex, viscous loading: a step of a spell moves the platen by the "
        "error-controlled step only while the dashpots carry at most this "
        "fraction of the reactions (and is redone shorter where they carry "
        "more than twice it after it); otherwise the platen waits, the "
        "shortest step, while the dashpots relax, as an explicit stage "
        "cycles before the platen moves on. It bounds the viscous "
        "overstress. 0: no bound [-].");
      prm.leave_subsection();
    }

    void
    PathFollowingParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Path following");
      const std::string name = prm.get("Constraint");
      constraint             = name == "dissipation" ? Constraint::dissipation :
                               name == "crisfield"   ? Constraint::crisfield :
                               name == "automatic"   ? Constraint::automatic :
                               name == "jump"        ? Constraint::jump :
                                                       Constraint::displacement;
      controlled_curve       = prm.get("Controlled curve");
      controlled_opening     = prm.get("Controlled jump") == "opening";
      jump_increment         = prm.get_double("Jump increment (mm)") * 1e-3;
      switch_fraction        = prm.get_double("Switch fraction");
      initial_dissipation    = prm.get_double("Dissipation increment (J/m)");
      minimum_dissipation =
        prm.get_double("Minimum dissipation increment (J/m)");
      maximum_dissipation =
        prm.get_double("Maximum dissipation increment (J/m)");
      arc_length            = prm.get_double("Arc length (mm)") * 1e-3;
      optimal_iterations    = prm.get_integer("Optimal iterations");
      maximum_jump          = prm.get_double("Maximum jump");
      constraint_tolerance  = prm.get_double("Constraint tolerance");
      maximum_load_drop     = prm.get_double("Maximum load drop");
      damage_integration    = prm.get("Damage integration") == "impl-ex" ?
                                DamageIntegration::impl_ex :
                                DamageIntegration::implicit;
      step_control          = prm.get("Step control") == "lateral strain" ?
                                StepControl::lateral_strain :
                                StepControl::platen;
      target_step_error     = prm.get_double("Target step error");
      minimum_step_fraction = prm.get_double("Minimum step fraction");
      relaxation_factor     = prm.get_double("Relaxation factor");
      relaxation_tolerance  = prm.get_double("Relaxation tolerance");
      viscous_loading_steps = prm.get_integer("Relaxation steps with loading");
      viscous_loading_imbalance = prm.get_double("Viscous loading imbalance");
      prm.leave_subsection();
      if (damage_integration == DamageIntegration::impl_ex)
        {
          if (constraint != Constraint::displacement)
            throw InputError(
              "Path following/Damage integration = impl-ex needs Constraint "
              "= displacement (the damage of an IMPL-EX step does not depend "
              "on its displacement, so a dissipation or arc-length "
              "constraint has nothing to act on).");
          if (!(target_step_error > 0 && target_step_error <= 1))
            throw InputError("Path following/Target step error must "
                             "lie in (0, 1].");
          if (!(minimum_step_fraction > 0 && minimum_step_fraction <= 1))
            throw InputError("Path following/Minimum step fraction must lie "
                             "in (0, 1].");
          if (relaxation_factor > 0 &&
              !(relaxation_tolerance > 0 && relaxation_tolerance < 1))
            throw InputError("Path following/Relaxation tolerance must lie "
                             "in (0, 1).");
          if (viscous_loading_steps > 0 && !(viscous_loading_imbalance < 1))
            throw InputError("Path following/Viscous loading imbalance must "
                             "lie in [0, 1) (0: no bound).");
        }
      if (step_control == StepControl::lateral_strain &&
          damage_integration != DamageIntegration::impl_ex)
        throw InputError(
          "Path following/Step control = lateral strain needs Damage "
          "integration = impl-ex (the implicit law's steps are controlled "
          "by Constraint).");
      if (!(constraint_tolerance > 0 && constraint_tolerance < 1))
        throw InputError(
          "Path following/Constraint tolerance must lie in (0, 1).");
      if (maximum_dissipation > 0 && minimum_dissipation > maximum_dissipation)
        throw InputError("Path following/Minimum dissipation increment (J/m) "
                         "exceeds the maximum one.");
      if (constraint == Constraint::jump &&
          (controlled_curve.empty() || !(jump_increment > 0)))
        throw InputError(
          "Path following/Constraint = jump needs a Controlled curve (a "
          "physical curve of the mesh) and a Jump increment (mm) > 0.");
      if (constraint == Constraint::dissipation && initial_dissipation == 0.)
        throw InputError(
          "Path following/Constraint = dissipation needs a Dissipation "
          "increment (J/m) > 0 (an intact specimen dissipates nothing, so "
          "there is no step to take it from; automatic starts under "
          "displacement control and measures it).");
    }

    const char *
    to_string(const PathFollowingParameters::Constraint constraint)
    {
      using C = PathFollowingParameters::Constraint;
      switch (constraint)
        {
          case C::displacement:
            return "displacement";
          case C::dissipation:
            return "dissipation";
          case C::crisfield:
            return "crisfield";
          case C::automatic:
            return "automatic";
          case C::jump:
            return "jump";
          case C::lateral_strain:
            return "lateral strain";
        }
      return "unknown";
    }

    template <int dim>
    PathFollowing<dim>::PathFollowing(Model::GrainModel<dim>        &model,
                                      const NewtonParameters        &newton,
                                      const PathFollowingParameters &parameters,
                                      const double       displacement_increment,
                                      const unsigned int max_cut_backs)
        : model(model)
        , point_integration(model.n_interface_points())
        , newton_parameters(newton)
        , parameters(parameters)
        , newton(model, newton)
        , linear(newton.linear, model.get_dof_handler())
        , displacement_increment(displacement_increment)
        , max_cut_backs(max_cut_backs)
        , active(parameters.constraint == Constraint::automatic ?
                   Constraint::displacement :
                   parameters.constraint)
        , lambda(model.platen_shortening())
        , arc_length(parameters.arc_length)
        , jump_target(parameters.jump_increment)
        , last_increment(model.create_vector())
        , viscous_loading(parameters.viscous_loading_steps,
                          parameters.viscous_loading_imbalance)
    {
      model.set_point_integration(&point_integration);
      if (parameters.initial_dissipation > 0)
        start_dissipation_control(parameters.initial_dissipation);
      if (parameters.constraint == Constraint::jump)
        jump_functional = model.jump_functional(parameters.controlled_curve,
                                                parameters.controlled_opening);
      if (parameters.step_control ==
            PathFollowingParameters::StepControl::lateral_strain &&
          !model.lateral_strain_form().empty())
        {
          lateral_control    = true;
          lateral_functional = model.create_vector();
          const auto &owned  = lateral_functional.locally_owned_elements();
          for (const auto &[dof, weight] : model.lateral_strain_form())
            if (owned.is_element(dof))
              lateral_functional[dof] = weight;
          lateral_functional.compress(dealii::VectorOperation::insert);
        }
    }

    template <int dim>
    PathFollowing<dim>::~PathFollowing()
    {
      model.set_point_integration(nullptr);
    }

    template <int dim>
    double
    PathFollowing<dim>::controlled_jump(const Model::VectorType &u) const
    {
      return parameters.constraint == Constraint::jump ? jump_functional * u :
                                                         0.;
    }

    template <int dim>
    void
    PathFollowing<dim>::start_dissipation_control(const double first)
    {
      dissipation_increment = first;
      minimum_dissipation   = parameters.minimum_dissipation > 0 ?
                                parameters.minimum_dissipation :
                                1e-3 * first;
      maximum_dissipation   = parameters.maximum_dissipation > 0 ?
                                parameters.maximum_dissipation :
                                10 * first;
    }

    template <int dim>
    void
    PathFollowing<dim>::set_displacement_increment(const double increment)
    {
      displacement_increment = increment;
    }

    template <int dim>
    std::string
    PathFollowing<dim>::solve_displacement(Model::VectorType   &trial,
                                           const double         increment,
                                           PathStep            &step,
                                           dealii::TimerOutput *timer,
                                           const double extrapolation_ratio)
    {
      // Predictor: the last increment scaled to this one, if that was a
      // displacement step too (after a snap-back it may point backwards).
      if (last_load_increment != 0. &&
          last_constraint == Constraint::displacement)
        trial.add(increment / last_load_increment, last_increment);
      else if (n_accepted == 0)
        model.homogeneous_compression(increment, trial);
      model.set_platen_shortening(lambda + increment);
      const bool impl_ex = parameters.damage_integration ==
                           PathFollowingParameters::DamageIntegration::impl_ex;
      step.step_error = 0.;
      if (impl_ex)
        // The damage grows as in the last step, scaled to this one's size
        // (at most doubled: the last step may have been a short one in
        // which a crack ran).
        point_integration.hold_damage(
          extrapolation_ratio >= 0 ?
            extrapolation_ratio :
          last_load_increment != 0. && last_relaxation == 0. ?
            std::min(2., std::abs(increment / last_load_increment)) :
            0.);
      const NewtonResult result = newton.solve_step(model, trial, timer);
      step.iterations           = result.iterations;
      step.linear_iterations += result.linear_iterations;
      step.path_increment = increment;
      if (!result.converged)
        {
          std::ostringstream reason;
          reason << "Newton fails (relative residual "
                 << result.residuals.front() << " -> "
                 << result.residuals.back() << " in " << result.iterations
                 << " iterations)";
          return reason.str();
        }
      // Newton may converge on the far side of a snap-back (the broken
      // branch at the same platen position): a continuous path cannot
      // lose that much force in one small step. (Under IMPL-EX the damage
      // of a step is given, so the force drops only where the cracks grew
      // in the steps before: that is the path.)
      if (impl_ex)
        {
          // The law's own damage at the converged jumps; whether the step
          // erred too much is the caller's to judge (advance_impl_ex()).
          step.step_error = model.update_damage_implicitly();
          return "";
        }
      const double peak =
        std::max(std::abs(peak_reaction), std::abs(model.top_reaction()));
      const double drop =
        (std::abs(committed_reaction) - std::abs(model.top_reaction()));
      if (peak > 0 && drop > parameters.maximum_load_drop * peak)
        {
          std::ostringstream reason;
          reason << "the step would drop the force by " << 100 * drop / peak
                 << " % of the peak at once (a snap-back jumped over)";
          return reason.str();
        }
      return "";
    }

    template <int dim>
    bool
    PathFollowing<dim>::solve_bordered(const Model::VectorType &u,
                                       Model::VectorType       &trial,
                                       const Constraint         constraint,
                                       const double             target,
                                       PathStep                &step,
                                       dealii::TimerOutput     *timer,
                                       const double             load_predictor)
    {
      const auto timed = [timer](const char *section) {
        return timer ?
                 std::make_unique<dealii::TimerOutput::Scope>(*timer, section) :
                 nullptr;
      };
      const bool dissipation = constraint == Constraint::dissipation;
      const bool lateral     = constraint == Constraint::lateral_strain;
      // The jump and the lateral strain are linear functionals of u.
      const bool               jump = constraint == Constraint::jump || lateral;
      const Model::VectorType &functional =
        lateral ? lateral_functional : jump_functional;
      Model::VectorType x_r = model.create_vector(), x_f = x_r, increment = x_r,
                        start = x_r;
      double load             = lambda + load_predictor;
      step.path_increment     = target;
      // (A lateral step may hold the strain, target 0: its tolerance is
      // that of a nominal step.)
      const double phi_tolerance = parameters.constraint_tolerance *
                                   (lateral             ? lateral_nominal :
                                    dissipation || jump ? target :
                                                          target * target);
      // Assembles at (trial, load); returns the relative residual and the
      // constraint phi, and leaves the increment from u in `increment`.
      const auto evaluate = [&](const bool with_tangent) {
        model.set_platen_shortening(load);
        model.apply_boundary_values(trial);
        {
          const auto scope = timed(with_tangent ? "assembly with tangent" :
                                                  "assembly of the residual");
          model.assemble(trial, with_tangent);
        }
        increment = trial;
        increment -= u;
        model.distribute_correction(increment);
        return std::make_pair(
          model.right_hand_side().l2_norm() / model.force_scale(),
          dissipation ? model.trial_energy_release() - target :
          jump        ? functional * trial - functional * u - target :
                        increment.norm_sqr() - target * target);
      };
      // (|r| / scale)^2 + (phi / its tolerance)^2, scaled alike.
      const auto merit_of = [&](const double r, const double p) {
        return r * r +
               p * p / (phi_tolerance * phi_tolerance) *
                 (newton_parameters.tolerance * newton_parameters.tolerance);
      };
      for (unsigned int iteration = 0;; ++iteration)
        {
          const auto [residual, phi] = evaluate(true);
          if (iteration > 0 && residual < newton_parameters.tolerance &&
              std::abs(phi) < phi_tolerance)
            {
              step.iterations = iteration;
              return true;
            }
          if (iteration == newton_parameters.max_iterations ||
              !std::isfinite(residual) || !std::isfinite(load))
            return false;
          {
            const auto scope = timed("linear solve");
            step.linear_iterations += linear.solve_two(model.tangent(),
                                                       x_r,
                                                       model.right_hand_side(),
                                                       x_f,
                                                       model.platen_load());
          }
          model.distribute_correction(x_r);
          model.distribute_correction(x_f);
          double d_load;
          if (jump)
            {
              // phi + c.(x_r + d_load (x_f + g)) = 0, g = du/dlambda on the
              // prescribed DoFs (a controlled curve may touch them).
              const double c_f =
                functional * x_f + functional * model.load_direction();
              if (!(std::abs(c_f) > 0))
                return false; // the load does not move the controlled jump
              d_load = -(phi + functional * x_r) / c_f;
            }
          else if (dissipation)
            {
              // phi + h.(x_r + d_load x_f) = 0, h = d(dissipation)/du.
              const auto  &h           = model.energy_release_gradient();
              const double h_f         = h * x_f;
              const double denominator = std::abs(h_f);
              if (!(denominator > 1e-14 * h.l2_norm() * x_f.l2_norm()) ||
                  h_f == 0.)
                return false; // nothing here can dissipate
              d_load = -(phi + h * x_r) / h_f;
            }
          else
            {
              // |increment + x_r + d_load x_f|^2 = target^2: pick the root
              // that keeps going the way the step (or the last one) went.
              Model::VectorType base = increment;
              base += x_r;
              const double a = x_f.norm_sqr(), b = 2 * (x_f * base),
                           c            = base.norm_sqr() - target * target;
              const double discriminant = b * b - 4 * a * c;
              if (!(a > 0) || discriminant < 0)
                return false;
              const double root_1  = (-b + std::sqrt(discriminant)) / (2 * a),
                           root_2  = (-b - std::sqrt(discriminant)) / (2 * a);
              const auto alignment = [&](const double root) {
                if (iteration == 0)
                  {
                    const double direction = n_accepted > 0 ?
                                               last_increment * x_f :
                                               displacement_increment;
                    return root * (direction >= 0 ? 1. : -1.);
                  }
                return base * increment + root * (x_f * increment);
              };
              d_load = alignment(root_1) >= alignment(root_2) ? root_1 : root_2;
            }
          // Backtracking on the merit (|r| / scale)^2 + (phi / tolerance
          // scale)^2: the full correction whenever it lowers the merit;
          // interface points and contact nodes that switch state otherwise
          // make the bordered iteration cycle between two states.
          const double merit  = merit_of(residual, phi);
          start               = trial;
          const double from   = load;
          double       length = 1.;
          for (unsigned int halving = 0;; ++halving)
            {
              trial = start;
              trial.add(length, x_r);
              trial.add(length * d_load, x_f);
              load = from + length * d_load;
              if (halving == newton_parameters.max_line_search_halvings)
                break;
              const auto [r, p] = evaluate(false);
              if (merit_of(r, p) < merit)
                break;
              length /= 2;
            }
        }
    }

    template <int dim>
    void
    PathFollowing<dim>::accept(Model::VectorType       &u,
                               const Model::VectorType &trial,
                               PathStep                &step)
    {
      step.converged = true;
      if (parameters.damage_integration ==
          PathFollowingParameters::DamageIntegration::impl_ex)
        {
          // The next platen step from this step's error
          // (the error control of IMPL-EX).
          const double largest = step.step_error;
          const double factor =
            largest > 0 ? parameters.target_step_error / largest : 2.;
          step_fraction =
            std::clamp(std::abs(step.path_increment / nominal_increment()) *
                         std::min(2., factor),
                       parameters.minimum_step_fraction,
                       1.);
        }
      last_relaxation     = step.relaxation_factor;
      last_imbalance      = step.imbalance;
      step.dissipation    = model.trial_dissipation_increment();
      step.energy_release = model.trial_energy_release();
      step.load_increment = model.platen_shortening() - lambda;
      last_increment      = trial;
      last_increment -= u;
      last_load_increment = step.load_increment;
      last_constraint     = step.constraint;
      u                   = trial;
      model.commit();
      lambda             = model.platen_shortening();
      step.load_factor   = lambda;
      committed_reaction = model.top_reaction();
      peak_reaction = std::max(peak_reaction, std::abs(committed_reaction));
      ++n_accepted;
    }

    template <int dim>
    PathStep
    PathFollowing<dim>::advance(Model::VectorType   &u,
                                dealii::TimerOutput *timer)
    {
      const PathStep step = advance_step(u, timer);
      if (step.converged)
        relaxation_work += step.relaxation_dissipation;
      return step;
    }

    template <int dim>
    PathStep
    PathFollowing<dim>::advance_step(Model::VectorType   &u,
                                     dealii::TimerOutput *timer)
    {
      if (parameters.damage_integration ==
          PathFollowingParameters::DamageIntegration::impl_ex)
        return advance_impl_ex(u, timer);
      PathStep           step;
      std::ostringstream notes;
      const bool automatic    = parameters.constraint == Constraint::automatic;
      Model::VectorType trial = model.create_vector();
      // Each mode gets its cut-backs; a mode change restarts them, at most
      // twice per step so that two failing modes cannot alternate forever.
      for (unsigned int mode_change = 0; mode_change < 3; ++mode_change)
        {
          const Constraint mode = active;
          bool             jump = false;
          if (mode == Constraint::displacement)
            {
              double increment = displacement_increment * step_fraction;
              for (unsigned int cut = 0; cut <= max_cut_backs; ++cut)
                {
                  trial = u;
                  const std::string failure =
                    solve_displacement(trial, increment, step, timer);
                  if (failure.empty())
                    {
                      const double work =
                        0.5 * (committed_reaction + model.top_reaction()) *
                        increment;
                      const double dissipated =
                        model.trial_dissipation_increment();
                      step.constraint = Constraint::displacement;
                      accept(u, trial, step);
                      if (automatic && dissipated > 0 &&
                          dissipated >
                            parameters.switch_fraction * std::abs(work))
                        {
                          active = Constraint::dissipation;
                          if (dissipation_increment == 0.)
                            start_dissipation_control(dissipated);
                          notes << "the step dissipated " << dissipated
                                << " J/m (" << dissipated / std::abs(work)
                                << " of its work): dissipation control, "
                                << dissipation_increment << " J/m per step\n";
                        }
                      step.notes = notes.str();
                      return step;
                    }
                  notes << "displacement control: " << failure << " for a "
                        << increment << " m step; halving it\n";
                  increment /= 2;
                }
              if (!automatic)
                break;
              // A snap-back (or a peak under load control): continue under
              // dissipation control, with a first increment taken from
              // what the interfaces have dissipated so far if none is set.
              if (dissipation_increment == 0.)
                {
                  const double so_far = model.dissipated_energy();
                  if (!(so_far > 0))
                    break;
                  start_dissipation_control(0.01 * so_far);
                }
              active = Constraint::dissipation;
              notes << "displacement control fails (a snap-back?): "
                       "dissipation control, "
                    << dissipation_increment << " J/m per step\n";
              continue;
            }

          // Dissipation or Crisfield arc length.
          if (mode == Constraint::crisfield && arc_length == 0.)
            {
              // The first step under displacement control sets the length.
              active = Constraint::displacement;
              for (unsigned int cut = 0; cut <= max_cut_backs; ++cut)
                {
                  trial = u;
                  if (solve_displacement(
                        trial, displacement_increment / (1 << cut), step, timer)
                        .empty())
                    {
                      Model::VectorType increment = trial;
                      increment -= u;
                      model.distribute_correction(increment);
                      arc_length      = increment.l2_norm();
                      step.constraint = Constraint::displacement;
                      accept(u, trial, step);
                      active = Constraint::crisfield;
                      notes << "arc length " << arc_length
                            << " m, from this first step\n";
                      step.notes = notes.str();
                      return step;
                    }
                }
              active = Constraint::crisfield;
              break;
            }
          double      &target        = mode == Constraint::dissipation ?
                                         dissipation_increment :
                                       mode == Constraint::jump ? jump_target :
                                                                  arc_length;
          const double smallest_jump = 1e-3 * parameters.jump_increment;
          for (unsigned int cut = 0; cut <= max_cut_backs; ++cut)
            {
              trial           = u;
              step.constraint = mode;
              if (solve_bordered(u, trial, mode, target, step, timer))
                {
                  const double moved = model.platen_shortening() - lambda;
                  if (mode == Constraint::dissipation &&
                      std::abs(moved) > parameters.maximum_jump *
                                          std::abs(displacement_increment))
                    {
                      notes << "dissipation control asks for a jump of the "
                               "platen by "
                            << moved << " m\n";
                      jump = true;
                      break;
                    }
                  accept(u, trial, step);
                  // Fewer iterations than wanted: a longer step next time.
                  const double factor =
                    std::pow(0.5,
                             (static_cast<double>(step.iterations) -
                              parameters.optimal_iterations) /
                               4.);
                  target *= factor;
                  if (mode == Constraint::dissipation)
                    target = std::clamp(target,
                                        minimum_dissipation,
                                        maximum_dissipation);
                  if (mode == Constraint::jump)
                    target = std::clamp(target,
                                        smallest_jump,
                                        parameters.jump_increment);
                  step.notes = notes.str();
                  return step;
                }
              notes << to_string(mode) << " control: no convergence with "
                    << target
                    << (mode == Constraint::dissipation ? " J/m" : " m")
                    << "; halving it\n";
              target /= 2;
              if (mode == Constraint::jump && target < smallest_jump)
                break;
              if (mode == Constraint::dissipation &&
                  target < minimum_dissipation)
                break;
            }
          if (mode == Constraint::dissipation && target < minimum_dissipation)
            target = minimum_dissipation;
          if (!automatic)
            break;
          active = Constraint::displacement;
          notes << (jump ? "" : "dissipation control cannot go on: ")
                << "displacement control\n";
        }
      step.notes     = notes.str();
      step.converged = false;
      return step;
    }

    template class PathFollowing<2>;
  } // namespace Solvers
} // namespace grainczm
