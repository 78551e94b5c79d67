#ifndef grainczm_model_point_integration_h
#define grainczm_model_point_integration_h

#include <deal.II/base/tensor.h>

#include <grainczm/cohesive_law/interface_properties.h>

namespace grainczm
{
  namespace Model
  {
    template <int dim>
    struct InterfacePoint;

    /**
     * What a solver adds to the law at each interface point in a step: a
     * damage held instead of integrated (IMPL-EX) and a dashpot beside the
     * law (relaxation). GrainModel::assemble() asks it at every point it
     * evaluates, and GrainModel::commit() tells it before the points
     * commit. Without one (the explicit solver) each point's law integrates
     * its damage and no dashpot acts. The solver owns it
     * (Solvers::ImplExRelaxation is the implicit solver's).
     */
    template <int dim>
    class PointIntegration
    {
    public:
      virtual ~PointIntegration() = default;

      /// The damage point @p index is held at in this step (>= 0), or a
      /// negative value: the law integrates it.
      virtual double
      held_damage(const unsigned int         index,
                  const InterfacePoint<dim> &point) const = 0;

      /// The dashpots' viscosity over the step's pseudo-time, as a factor
      /// of each interface's elastic stiffness (0: no dashpots).
      virtual double
      dashpot_factor() const = 0;

      /**
       * The dashpot of point @p index in the trial state: its stiffness
       * diag(factor k_n, factor k_sh) from @p properties, its traction
       * for the jump @p moved since the committed state (returned in
       * @p stiffness and @p traction), kept as the point's trial dashpot.
       * Returns the energy it dissipates in the step per unit weight, the
       * trapezoid of its committed and trial traction over @p moved.
       */
      virtual double
      trial_dashpot(const unsigned int                      index,
                    const CohesiveLaw::InterfaceProperties &properties,
                    const dealii::Tensor<1, dim>           &moved,
                    dealii::Tensor<1, dim>                 &stiffness,
                    dealii::Tensor<1, dim>                 &traction) = 0;

      /// The step is accepted: point @p index goes from its committed to
      /// its trial state (called for every owned point before it commits).
      virtual void
      commit_point(const unsigned int         index,
                   const InterfacePoint<dim> &point) = 0;
    };
  } // namespace Model
} // namespace grainczm

#endif
