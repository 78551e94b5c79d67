// The explicit solver's static steps: the static corrections of a cycling
// stage and the elastic jumps of a stage's travel (doc/explicit.md), with
// the bookkeeping of the state they reach.
#include <grainczm/solvers/explicit_dynamics.h>
#include <grainczm/solvers/static_correction.h>

namespace grainczm
{
  namespace Solvers
  {
    namespace
    {
      /// Secant steps of one static correction at most.
      constexpr unsigned int max_secant_steps = 5;
      /// Bisections for the fraction of a stage's travel that stays elastic,
      /// the share of it an elastic jump takes, and the smallest share
      /// worth a jump [-].
      constexpr unsigned int jump_bisections = 8;
      constexpr double       jump_margin     = 0.9;
      constexpr double       smallest_jump   = 0.1;
    } // namespace

    template <int dim>
    double
    ExplicitDynamics<dim>::energy_balance() const
    {
      return model.external_work() -
             (model.grain_energy(u) + model.interface_work() + last_kinetic +
              damping_energy);
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::settle_after_static_steps(
      const double balance_before,
      const double ratio)
    {
      // The steps reach a state the cycles would have settled to: the
      // motion is dropped, and the energy released on the way (the work of
      // the out-of-balance force, and the kinetic energy) is booked as the
      // damping's, so that the balance stays closed.
      velocity     = 0.;
      last_kinetic = 0.;
      damping_energy += energy_balance() - balance_before;
      last_ratio = ratio;
      // The steps may have closed interfaces further (Bandis stiffening).
      update_time_step();
    }

    template <int dim>
    bool
    ExplicitDynamics<dim>::correct_statically()
    {
      // The histories committed at u, as the next step would commit them,
      // so that the energies before the step belong to one state.
      model.assemble_and_commit(u);
      const double balance_before = energy_balance();
      // A step whose interfaces dissipate (damage grows, friction slides)
      // found the equilibrium of the damage it held, not of the one it
      // led to: the next secant step goes on from there.
      double       ratio = -1.;
      unsigned int kept  = 0;
      for (; kept < max_secant_steps; ++kept)
        {
          const double next = corrector->try_step(u, [this]() {
            return assembled_unbalanced_ratio();
          });
          if (!(next >= 0))
            break;
          ratio                 = next;
          const bool dissipated = model.trial_dissipation_increment() > 0.;
          model.assemble_and_commit(u);
          if (!dissipated)
            {
              ++kept;
              break;
            }
        }
      if (kept == 0)
        return false;
      settle_after_static_steps(balance_before, ratio);
      return true;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::secant_steps_to_rest(const bool from_a_guess)
    {
      double ratio = -1.;
      for (unsigned int s = 0; s < max_secant_steps; ++s)
        {
          const double next = corrector->try_step(
            u,
            [this]() { return assembled_unbalanced_ratio(); },
            from_a_guess && s == 0);
          if (!(next >= 0))
            break;
          ratio = next;
          if (ratio < parameters.unbalanced_tolerance)
            break;
        }
      return ratio;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::jump_elastically(const double increment)
    {
      model.assemble_and_commit(u);
      const double            balance_before = energy_balance();
      const Model::VectorType start(u);
      const double            platen_start = platen;
      const auto              put_platen   = [&](const double fraction) {
        platen = platen_start + fraction * increment;
        model.set_platen_shortening(platen);
      };
      // Every trial is measured from the committed state at the stage's
      // start: dissipation anywhere between it and the trial shows.
      const auto elastic = [&](const double ratio) {
        return ratio >= 0 && !(model.trial_dissipation_increment() > 0.);
      };
      // The whole travel, from a guess: the state scaled with the load, as
      // an elastic specimen loaded from rest deforms (from rest, a uniform
      // axial strain), so that the residual the first step meets is
      // spread over the specimen, not only where the platens moved.
      put_platen(1.);
      if (platen_start != 0.)
        u *= platen / platen_start;
      else
        model.homogeneous_compression(platen, u);
      model.apply_boundary_values(u);
      double fraction = 1.;
      double ratio    = secant_steps_to_rest(true);
      if (!elastic(ratio) && ratio >= 0)
        {
          // Where along the way the first point would dissipate: the states
          // between the start and the whole travel's, interpolated, each a
          // residual's cost, bisected; the stage then jumps to somewhat
          // short of it and settles there.
          const Model::VectorType end(u);
          const auto              interpolated = [&](const double x) {
            u = end;
            u.sadd(x, 1. - x, start);
            put_platen(x);
            model.apply_boundary_values(u);
            model.assemble(u, false);
            return !(model.trial_dissipation_increment() > 0.);
          };
          double below = 0., above = 1.;
          for (unsigned int b = 0; b < jump_bisections; ++b)
            {
              const double middle                    = 0.5 * (below + above);
              (interpolated(middle) ? below : above) = middle;
            }
          fraction = jump_margin * below;
          ratio    = -1.;
          if (fraction >= smallest_jump)
            {
              interpolated(fraction);
              ratio = secant_steps_to_rest(true);
            }
        }
      if (!elastic(ratio))
        {
          u = start;
          put_platen(0.);
          model.apply_boundary_values(u);
          model.assemble(u, false);
          return 0.;
        }
      model.assemble_and_commit(u);
      settle_after_static_steps(balance_before, ratio);
      return fraction;
    }

    template class ExplicitDynamics<2>;
  } // namespace Solvers
} // namespace grainczm
