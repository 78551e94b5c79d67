#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/solvers/newton.h>

#include <Epetra_MultiVector.h>

#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <memory>

namespace grainczm
{
  namespace Solvers
  {
    std::vector<double>
    rigid_body_modes(const dealii::DoFHandler<2> &dof_handler)
    {
      const dealii::IndexSet &owned = dof_handler.locally_owned_dofs();
      const std::size_t       n     = owned.n_elements();
      std::vector<double>     modes(3 * n, 0.);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int c = 0; c < 2; ++c)
              {
                const auto dof = cell->vertex_dof_index(v, c);
                if (!owned.is_element(dof))
                  continue;
                const std::size_t       i = owned.index_within_set(dof);
                const dealii::Point<2> &x = cell->vertex(v);
                modes[c * n + i]          = 1.;
                modes[2 * n + i]          = c == 0 ? -x[1] : x[0];
              }
      return modes;
    }

    void
    LinearSolverParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Linear solver");
      prm.declare_entry(
        "Type",
        "direct",
        Patterns::Selection("direct|iterative"),
        "direct: a parallel sparse LU (robust after the peak, where the "
        "tangent is indefinite); iterative: GMRES preconditioned by "
        "algebraic multigrid (Trilinos ML), cheaper on large meshes.");
      prm.declare_entry("Direct solver package",
                        "Amesos_Mumps",
                        Patterns::Selection("Amesos_Mumps|Amesos_Klu"),
                        "The Amesos package of the direct solver: MUMPS "
                        "(parallel, the default) or KLU (serial).");
      prm.declare_entry("Tolerance",
                        "1e-6",
                        Patterns::Double(0),
                        "Iterative solver: converged when |K x - b| < "
                        "tolerance x |b| [-].");
      prm.declare_entry("Maximum iterations",
                        "1000",
                        Patterns::Integer(1),
                        "Iterative solver: GMRES iterations allowed [-].");
      prm.leave_subsection();
    }

    void
    LinearSolverParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      type = prm.get("Type") == "iterative" ? Type::iterative : Type::direct;
      direct_package = prm.get("Direct solver package");
      tolerance      = prm.get_double("Tolerance");
      max_iterations = prm.get_integer("Maximum iterations");
      prm.leave_subsection();
      if (!(tolerance > 0 && tolerance < 1))
        throw InputError("Linear solver/Tolerance must lie in (0, 1).");
    }

    LinearSolver::LinearSolver(const LinearSolverParameters &parameters,
                               const dealii::DoFHandler<2>  &dof_handler)
        : parameters(parameters)
        , direct(parameters.direct_package)
    {
      if (parameters.type == LinearSolverParameters::Type::iterative)
        null_space = rigid_body_modes(dof_handler);
    }

    LinearSolver::~LinearSolver() = default;

    unsigned int
    LinearSolver::solve(const Model::MatrixType &matrix,
                        Model::VectorType       &x,
                        const Model::VectorType &b)
    {
      if (parameters.type == LinearSolverParameters::Type::direct)
        {
          direct.factorize(matrix);
          direct.solve(x, b);
          return 1;
        }
      if (!amg || 2 * last_iterations > 3 * iterations_after_rebuild)
        {
          dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = true;
          data.aggregation_threshold = 1e-4;
          data.smoother_sweeps       = 2;
          amg = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
          Teuchos::ParameterList              list;
          std::unique_ptr<Epetra_MultiVector> modes;
          data.set_parameters(list, modes, matrix.trilinos_matrix());
          list.set("null space: type", "pre-computed");
          list.set("null space: dimension", 3);
          list.set("null space: vectors", null_space.data());
          amg->initialize(matrix, list);
          iterations_after_rebuild = 0;
        }
      dealii::SolverControl                 control(parameters.max_iterations,
                                    parameters.tolerance * b.l2_norm());
      dealii::TrilinosWrappers::SolverGMRES gmres(
        control,
        dealii::TrilinosWrappers::SolverGMRES::AdditionalData(false, 100));
      x = 0.;
      try
        {
          gmres.solve(matrix, x, b, *amg);
        }
      catch (const std::exception &)
        {
          // No convergence, or AztecOO's "loss of precision" once Newton's
          // residual is at round-off: Newton judges the correction by the
          // residual it gives (and cuts the step back if it is poor); the
          // next solve starts from a new hierarchy.
          amg.reset();
          return control.last_step();
        }
      last_iterations = control.last_step();
      if (iterations_after_rebuild == 0)
        iterations_after_rebuild = std::max(1u, last_iterations);
      return last_iterations;
    }

    unsigned int
    LinearSolver::solve_two(const Model::MatrixType &matrix,
                            Model::VectorType       &x1,
                            const Model::VectorType &b1,
                            Model::VectorType       &x2,
                            const Model::VectorType &b2)
    {
      if (parameters.type == LinearSolverParameters::Type::direct)
        {
          direct.factorize(matrix);
          direct.solve(x1, b1);
          direct.solve(x2, b2);
          return 2;
        }
      // The second solve reuses the hierarchy the first one left.
      const unsigned int first = solve(matrix, x1, b1);
      return first + solve(matrix, x2, b2);
    }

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
      LinearSolverParameters::declare_parameters(prm);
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
      linear.parse_parameters(prm);
    }

    template <int dim>
    Newton<dim>::Newton(const Model::GrainModel<dim> &model,
                        const NewtonParameters       &parameters)
        : parameters(parameters)
        , linear(parameters.linear, model.get_dof_handler())
    {}

    template <int dim>
    NewtonResult
    newton_step(Model::GrainModel<dim> &model,
                Model::VectorType      &u,
                const NewtonParameters &parameters)
    {
      Newton<dim> newton(model, parameters);
      return newton.solve_step(model, u);
    }

    template <int dim>
    NewtonResult
    Newton<dim>::solve_step(Model::GrainModel<dim> &model,
                            Model::VectorType      &u,
                            dealii::TimerOutput    *timer)
    {
      // A scope that is timed only when there is a timer.
      const auto timed = [timer](const char *section) {
        return timer ?
                 std::make_unique<dealii::TimerOutput::Scope>(*timer, section) :
                 nullptr;
      };
      NewtonResult result{false, 0, {}};
      model.apply_boundary_values(u);
      Model::VectorType du    = model.create_vector();
      Model::VectorType start = model.create_vector();
      for (unsigned int iteration = 0;; ++iteration)
        {
          {
            const auto scope = timed("assembly with tangent");
            model.assemble(u, true);
          }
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
          {
            const auto scope = timed("linear solve");
            result.linear_iterations +=
              linear.solve(model.tangent(), du, model.right_hand_side());
          }
          model.distribute_correction(du);
          // Backtracking line search on the residual norm: the full step is
          // taken whenever it reduces the residual (so quadratic convergence
          // is kept near the solution); stick-slip and open-close switches of
          // the platen contact otherwise make Newton cycle.
          const double before = model.right_hand_side().l2_norm();
          double       length = 1.;
          start               = u;
          for (unsigned int halving = 0;; ++halving)
            {
              u = start;
              u.add(length, du);
              if (halving == parameters.max_line_search_halvings)
                break;
              {
                const auto scope = timed("assembly of the residual");
                model.assemble(u, false);
              }
              if (model.right_hand_side().l2_norm() < before)
                break;
              length /= 2;
            }
        }
    }

    template class Newton<2>;
    template NewtonResult
    newton_step(Model::GrainModel<2> &,
                Model::VectorType &,
                const NewtonParameters &);
  } // namespace Solvers
} // namespace grainczm
