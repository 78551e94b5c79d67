#ifndef grainczm_solvers_impl_ex_relaxation_h
#define grainczm_solvers_impl_ex_relaxation_h

#include <grainczm/model/grain_model.h>
#include <grainczm/model/point_integration.h>

#include <vector>

namespace grainczm
{
  namespace Solvers
  {
    /**
     * The implicit solver's integration of the interface points beside the
     * law (doc/path_following.md):
     * - IMPL-EX holds each point's damage in a step at its committed value
     *   plus a ratio times the increment of its last committed step, so
     *   that Newton meets no softening;
     * - relaxation puts a dashpot beside the law at every point, a
     *   backward-Euler step of a viscous regularisation whose viscosity
     *   over the step's pseudo-time is a factor times the interface's
     *   elastic stiffness: it makes the tangent positive definite where
     *   the cracks have joined into a mechanism, and its force vanishes
     *   once the jumps stop moving.
     * PathFollowing owns it and hands it to the model for its lifetime.
     */
    template <int dim>
    class ImplExRelaxation : public Model::PointIntegration<dim>
    {
    public:
      /// For a model of @p n_points interface points (mesh order).
      explicit ImplExRelaxation(const unsigned int n_points);

      /// From now on the damage is held at the committed damage plus
      /// @p ratio times the last step's increment (at most 1); a negative
      /// ratio goes back to the law's own integration.
      void
      hold_damage(const double ratio);
      /// From now on dashpots of @p factor times the interface stiffness
      /// act (0: none).
      void
      set_dashpot_factor(const double factor);

      double
      held_damage(const unsigned int                index,
                  const Model::InterfacePoint<dim> &point) const override;
      double
      dashpot_factor() const override;
      double
      trial_dashpot(const unsigned int                      index,
                    const CohesiveLaw::InterfaceProperties &properties,
                    const dealii::Tensor<1, dim>           &moved,
                    dealii::Tensor<1, dim>                 &stiffness,
                    dealii::Tensor<1, dim>                 &traction) override;
      void
      commit_point(const unsigned int                index,
                   const Model::InterfacePoint<dim> &point) override;

      /// The state for a checkpoint (boost serialization).
      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &extrapolation_ratio;
        archive &damage_increments;
        archive &factor;
        archive &committed_dashpot;
        archive &trial_dashpot_traction;
      }

    private:
      unsigned int n_points;
      /// IMPL-EX: the ratio of hold_damage() (negative: off), and each
      /// point's damage increment in its last committed step.
      double              extrapolation_ratio = -1.;
      std::vector<double> damage_increments;
      /// Relaxation: the dashpots' factor (0: off) and their traction at
      /// each point, committed and trial (kept apart from the points,
      /// whose size the explicit step's memory traffic feels).
      double                              factor = 0.;
      std::vector<dealii::Tensor<1, dim>> committed_dashpot,
        trial_dashpot_traction;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
