#include <deal.II/lac/sparse_direct.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/solvers/newton.h>

#include <cstdio>
#include <cstdlib>

namespace grainczm
{
  namespace Solvers
  {
    void
    NewtonParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Newton");
      prm.declare_entry(
        "Tolerance",
        "1e-9",
        Patterns::Double(0),
        "Converged when |residual| < tolerance x |reactions| [-].");
      prm.declare_entry(
        "Maximum iterations",
        "25",
        Patterns::Integer(1),
        "Newton iterations before a step counts as failed [-].");
      prm.declare_entry("Maximum line search halvings",
                        "6",
                        Patterns::Integer(0),
                        "Times a Newton correction may be halved while it does "
                        "not reduce the residual [-].");
      prm.leave_subsection();
    }

    void
    NewtonParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Newton");
      tolerance      = prm.get_double("Tolerance");
      max_iterations = prm.get_integer("Maximum iterations");
      max_line_search_halvings =
        prm.get_integer("Maximum line search halvings");
      prm.leave_subsection();
      if (!(tolerance > 0))
        throw InputError("Newton/Tolerance must be > 0.");
    }

    template <int dim>
    NewtonResult
    newton_step(Model::GrainModel<dim> &model,
                dealii::Vector<double> &u,
                const NewtonParameters &parameters)
    {
      NewtonResult result{false, 0, {}};
      model.apply_boundary_values(u);
      dealii::Vector<double>      du(u.size());
      dealii::SparseDirectUMFPACK direct;
      for (unsigned int iteration = 0;; ++iteration)
        {
          model.assemble(u, true);
          const double residual =
            model.right_hand_side().l2_norm() / model.force_scale();
          result.residuals.push_back(residual);
          if (residual < parameters.tolerance)
            {
              result.converged  = true;
              result.iterations = iteration;
              return result;
            }
          if (iteration == parameters.max_iterations)
            {
              result.iterations = iteration;
              return result;
            }
          // After the peak the tangent is indefinite: a direct LU solve.
          direct.initialize(model.tangent());
          direct.vmult(du, model.right_hand_side());
          model.distribute_correction(du);
          // Backtracking line search on the residual norm: the full step is
          // taken whenever it reduces the residual (so quadratic convergence
          // is kept near the solution); stick-slip and open-close switches of
          // the platen contact otherwise make Newton cycle.
          const double           before = model.right_hand_side().l2_norm();
          double                 length = 1.;
          dealii::Vector<double> start(u);
          for (unsigned int halving = 0;; ++halving)
            {
              u = start;
              u.add(length, du);
              if (halving == parameters.max_line_search_halvings)
                break;
              model.assemble(u, false);
              if (model.right_hand_side().l2_norm() < before)
                break;
              length /= 2;
            }
        }
    }

    template NewtonResult
    newton_step(Model::GrainModel<2> &,
                dealii::Vector<double> &,
                const NewtonParameters &);
  } // namespace Solvers
} // namespace grainczm
