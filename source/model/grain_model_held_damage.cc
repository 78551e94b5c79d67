// GrainModel's damage as a solver holds or integrates it: the point
// integration hook, IMPL-EX's implicit update of the converged jumps with
// its error, the secant tangent with every point's damage held, and the
// relaxation's measures (doc/path_following.md, doc/explicit.md).
#include <deal.II/base/mpi.h>

#include <grainczm/model/grain_model.h>

#include <algorithm>
#include <cmath>

namespace grainczm
{
  namespace Model
  {
    using namespace dealii;

    template <int dim>
    void
    GrainModel<dim>::set_point_integration(PointIntegration<dim> *integration)
    {
      Assert(!use_node_blocks || integration == nullptr,
             ExcMessage("A point integration keeps the mesh order of the "
                        "points."));
      point_integration = integration;
    }

    template <int dim>
    double
    GrainModel<dim>::update_damage_implicitly()
    {
      trial_dissipation_local = 0.;
      trial_release_local     = 0.;
      double largest          = 0.;
      // Enough for the trapezoid to integrate chi over a whole softening
      // branch crossed in one step to a fraction of a percent.
      constexpr unsigned int n_sub_steps = 32;
      for (const unsigned int index : owned_points)
        {
          auto                      &point = points[index];
          const auto                &law   = laws[point.law];
          CohesiveLaw::Response<dim> response;
          response.traction = law.traction(point.trial_jump,
                                           point.committed,
                                           response.history,
                                           &response.stored_energy,
                                           &response.frictional_dissipation);
          const double increment =
            response.history.max_damage - point.committed.max_damage;
          // (point.trial_traction is still the held one of the assembly.)
          // Normal part over f_t, shear part over the shear strength at
          // the current normal stress: under compression the shear
          // traction is many times f_t.
          const auto  &properties  = law.properties();
          const double compression = std::max(0., -response.traction[0]);
          const double shear_strength =
            std::max(properties.tensile_strength,
                     properties.cohesion +
                       compression * std::tan(properties.friction_angle));
          const Tensor<1, dim> difference =
            point.trial_traction - response.traction;
          double shear_difference = 0.;
          for (unsigned int c = 1; c < dim; ++c)
            shear_difference += difference[c] * difference[c];
          const double traction_error =
            std::max(std::abs(difference[0]) / properties.tensile_strength,
                     std::sqrt(shear_difference) / shear_strength);
          // The damage's error: how far the law's damage is from the one
          // held in the step (its increment where nothing was
          // extrapolated). A point whose damage grows steadily is
          // extrapolated well and does not hold the step back. (Both
          // errors are zero where the held and the implicit state agree:
          // below the peak, and where the damage grew as extrapolated.)
          const double held         = held_damage_of(index);
          const double damage_error = std::abs(
            response.history.max_damage -
            (held < 0 ? point.committed.max_damage : std::min(1., held)));
          largest = std::max({largest, damage_error, traction_error});
          if (increment == 0.)
            {
              book_trial_state(point, point.trial_jump, response, false);
              continue;
            }
          // The work along the straight path, in sub-steps that carry the
          // history, as the law would see the jump move.
          const Tensor<1, dim> from = point.committed_jump,
                               step = (point.trial_jump - from) / n_sub_steps;
          CohesiveLaw::History<dim> history  = point.committed;
          Tensor<1, dim>            traction = point.committed_traction;
          double                    work     = 0.;
          for (unsigned int k = 1; k <= n_sub_steps; ++k)
            {
              CohesiveLaw::History<dim> next;
              double                    stored, friction;
              const Tensor<1, dim> at = from + static_cast<double>(k) * step;
              const Tensor<1, dim> t =
                law.traction(at, history, next, &stored, &friction);
              work += 0.5 * (traction + t) * step;
              traction = t;
              history  = next;
            }
          work *= point.weight;
          book_trial_state(point, point.trial_jump, response, false, &work);
        }
      return Utilities::MPI::max(largest, communicator);
    }

    template <int dim>
    void
    GrainModel<dim>::assemble_secant_tangent(const VectorType &u)
    {
      hold_committed_damage = true;
      assemble(u, true);
      hold_committed_damage = false;
      assemble(u, false);
    }

    template <int dim>
    double
    GrainModel<dim>::relaxation_imbalance() const
    {
      if (!point_integration || point_integration->dashpot_factor() == 0.)
        return 0.;
      return relaxation_force.l2_norm() / force_scale();
    }

    template <int dim>
    double
    GrainModel<dim>::trial_relaxation_dissipation() const
    {
      return sum(trial_relaxation_local);
    }

    template void
    GrainModel<2>::set_point_integration(PointIntegration<2> *);
    template double
    GrainModel<2>::update_damage_implicitly();
    template void
    GrainModel<2>::assemble_secant_tangent(const VectorType &);
    template double
    GrainModel<2>::relaxation_imbalance() const;
    template double
    GrainModel<2>::trial_relaxation_dissipation() const;
  } // namespace Model
} // namespace grainczm
