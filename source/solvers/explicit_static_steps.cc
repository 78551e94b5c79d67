// The explicit solver's static steps: the static corrections of a cycling
// stage (doc/explicit.md), with the bookkeeping of the state they reach.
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
    ExplicitDynamics<dim>::correct_statically(const bool may_unload)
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
          const double next = corrector->try_step(
            u, [this]() { return assembled_unbalanced_ratio(); }, may_unload);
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

    template class ExplicitDynamics<2>;
  } // namespace Solvers
} // namespace grainczm
