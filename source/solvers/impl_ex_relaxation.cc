#include <grainczm/solvers/impl_ex_relaxation.h>

namespace grainczm
{
  namespace Solvers
  {
    template <int dim>
    ImplExRelaxation<dim>::ImplExRelaxation(const unsigned int n_points)
        : n_points(n_points)
    {}

    template <int dim>
    void
    ImplExRelaxation<dim>::hold_damage(const double ratio)
    {
      extrapolation_ratio = ratio;
      if (ratio >= 0)
        damage_increments.resize(n_points, 0.);
    }

    template <int dim>
    void
    ImplExRelaxation<dim>::set_dashpot_factor(const double new_factor)
    {
      AssertThrow(new_factor >= 0,
                  dealii::ExcMessage("A relaxation factor is >= 0."));
      factor = new_factor;
      // (A state read from a checkpoint brings its dashpots along.)
      if (new_factor > 0 && committed_dashpot.size() != n_points)
        {
          committed_dashpot.assign(n_points, dealii::Tensor<1, dim>());
          trial_dashpot_traction = committed_dashpot;
        }
    }

    template <int dim>
    double
    ImplExRelaxation<dim>::held_damage(
      const unsigned int                index,
      const Model::InterfacePoint<dim> &point) const
    {
      if (extrapolation_ratio < 0)
        return -1.;
      return point.committed.max_damage +
             extrapolation_ratio * damage_increments[index];
    }

    template <int dim>
    double
    ImplExRelaxation<dim>::dashpot_factor() const
    {
      return factor;
    }

    template <int dim>
    double
    ImplExRelaxation<dim>::trial_dashpot(
      const unsigned int                      index,
      const CohesiveLaw::InterfaceProperties &properties,
      const dealii::Tensor<1, dim>           &moved,
      dealii::Tensor<1, dim>                 &stiffness,
      dealii::Tensor<1, dim>                 &traction)
    {
      for (unsigned int c = 0; c < dim; ++c)
        {
          stiffness[c] = factor * (c == 0 ? properties.normal_stiffness :
                                            properties.shear_stiffness);
          traction[c]  = stiffness[c] * moved[c];
        }
      trial_dashpot_traction[index] = traction;
      return (committed_dashpot[index] + traction) * moved;
    }

    template <int dim>
    void
    ImplExRelaxation<dim>::commit_point(const unsigned int                index,
                                        const Model::InterfacePoint<dim> &point)
    {
      if (extrapolation_ratio >= 0) // IMPL-EX: the next extrapolation
        damage_increments[index] =
          point.trial.max_damage - point.committed.max_damage;
      if (!committed_dashpot.empty()) // relaxation: the dashpots' tractions
        committed_dashpot[index] =
          factor > 0 ? trial_dashpot_traction[index] : dealii::Tensor<1, dim>();
    }

    template class ImplExRelaxation<2>;
  } // namespace Solvers
} // namespace grainczm
