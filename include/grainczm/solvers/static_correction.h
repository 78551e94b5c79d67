#ifndef grainczm_solvers_static_correction_h
#define grainczm_solvers_static_correction_h

#include <grainczm/model/grain_model.h>

#include <functional>
#include <memory>

namespace grainczm
{
  namespace Solvers
  {
    class LinearSolver;

    /**
     * The static corrections of an explicit stage's cycling: a Newton step
     * from the current state toward the static equilibrium at the stopped
     * platens, K du = f_ext - f_int(u). K is the tangent with every
     * interface point's damage held at its committed value (the secant of
     * the softening, so a step does not run along it); it is solved by GMRES
     * with algebraic multigrid. Local damping settles a large specimen's
     * slowest modes only after many wave transits; such a step removes
     * them at once, and the cycles after it settle what is left (the
     * nonlinear rest, friction, contact). A step is kept only if it lowers
     * the mean unbalanced-force ratio, at full length or halved once or
     * twice, and unloads no softening interface point: that would take
     * the point off its softening branch onto the elastic unloading one,
     * an equilibrium too, but not the one continued loading reaches
     * (doc/explicit.md, "Static corrections").
     */
    template <int dim>
    class StaticCorrection
    {
    public:
      explicit StaticCorrection(Model::GrainModel<dim> &model);
      ~StaticCorrection();

      /// A stage starts: its first correction builds the multigrid
      /// hierarchy anew, so that a run resumed at a stage's start repeats
      /// the uninterrupted one.
      void
      start_stage();

      /**
       * Tries a correction of @p u, whose prescribed entries stay as they
       * are; unless @p may_unload, a step that unloads a softening
       * interface point is not kept. @p assembled_ratio gives the unbalanced
       * ratio of the model's last assembly (collective). Returns the ratio
       * after the kept step, with @p u moved and the model assembled there; or
       * a negative value if no step lowered the ratio, with @p u unchanged and
       * the model assembled at it again.
       */
      double
      try_step(Model::VectorType             &u,
               const std::function<double()> &assembled_ratio,
               const bool                     may_unload);

      /// GMRES iterations of the last try.
      unsigned int
      last_iterations() const;

    private:
      Model::GrainModel<dim>       &model;
      std::unique_ptr<LinearSolver> linear;
      unsigned int                  iterations = 0;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
