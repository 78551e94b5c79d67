#include <grainczm/solvers/newton.h>
#include <grainczm/solvers/static_correction.h>

namespace grainczm
{
  namespace Solvers
  {
    namespace
    {
      /// The linear solve's accuracy: tight enough that the step removes
      /// the slow modes to well below the stage's tolerance, which the
      /// cycles then reach (doc/explicit.md).
      constexpr double       linear_tolerance = 1e-6;
      constexpr unsigned int max_iterations   = 60;
      /// Halvings of a step that does not lower the ratio.
      constexpr unsigned int max_halvings = 2;
    } // namespace

    template <int dim>
    StaticCorrection<dim>::StaticCorrection(Model::GrainModel<dim> &model)
        : model(model)
    {}

    template <int dim>
    StaticCorrection<dim>::~StaticCorrection() = default;

    template <int dim>
    void
    StaticCorrection<dim>::start_stage()
    {
      linear.reset();
    }

    template <int dim>
    double
    StaticCorrection<dim>::try_step(Model::VectorType             &u,
                                    const std::function<double()> &ratio,
                                    const bool                     may_unload)
    {
      if (!linear)
        {
          LinearSolverParameters parameters;
          parameters.type           = LinearSolverParameters::Type::iterative;
          parameters.tolerance      = linear_tolerance;
          parameters.max_iterations = max_iterations;
          linear =
            std::make_unique<LinearSolver>(parameters, model.get_dof_handler());
        }
      model.assemble_secant_tangent(u);
      const double            before = ratio();
      const Model::VectorType force(model.right_hand_side());
      Model::VectorType       du = model.create_vector();
      iterations                 = linear->solve(model.tangent(), du, force);
      model.distribute_correction(du);
      Model::VectorType trial(u);
      for (unsigned int halvings = 0; halvings <= max_halvings; ++halvings)
        {
          trial = u;
          trial += du;
          model.assemble(trial, false);
          const double after = ratio();
          if (after < before &&
              (may_unload || !model.trial_unloads_a_softening_point()))
            {
              u = trial;
              return after;
            }
          du *= 0.5;
        }
      model.assemble(u, false);
      return -1.;
    }

    template <int dim>
    unsigned int
    StaticCorrection<dim>::last_iterations() const
    {
      return iterations;
    }

    template class StaticCorrection<2>;
  } // namespace Solvers
} // namespace grainczm
