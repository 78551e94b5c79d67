#ifndef grainczm_solvers_newton_h
#define grainczm_solvers_newton_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <grainczm/model/grain_model.h>
#include <grainczm/solvers/direct_solver.h>

#include <memory>
#include <string>
#include <vector>

namespace grainczm
{
  /**
   * Solvers that drive Model::GrainModel. Newton-Raphson under platen
   * displacement control with the consistent tangent, on Trilinos matrices
   * and vectors; the linear solver is a parallel direct one (MUMPS through
   * Amesos, the default) or GMRES with algebraic multigrid (ML). Subsections
   * "Newton" and "Linear solver".
   */
  namespace Solvers
  {
    struct LinearSolverParameters
    {
      enum class Type
      {
        direct,
        iterative
      } type = Type::direct;
      /// Amesos package of the direct solver (Amesos_Mumps, Amesos_Klu).
      std::string direct_package = "Amesos_Mumps";
      /// GMRES stops at |r| < tolerance x |b| [-].
      double       tolerance      = 1e-6;
      unsigned int max_iterations = 1000;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * The near-null space of the AMG hierarchy, as ML reads it (one block of
     * the locally owned entries per mode, in their order): the two
     * translations and the in-plane rotation. A grain held only by
     * softened interfaces turns almost freely; with the rotation GMRES needs
     * fewer iterations (doc/performance.md). For linear elements, whose
     * DoFs sit at the vertices.
     */
    std::vector<double>
    rigid_body_modes(const dealii::DoFHandler<2> &dof_handler);

    /**
     * Solves K x = b with the chosen method. The AMG hierarchy (near-null
     * space: the two translations and the rotation) is kept between solves and
     * rebuilt when GMRES needs half as many iterations again as just after the
     * last rebuild: the tangent changes little from one Newton iteration
     * (and, before cracking, from one step) to the next. The direct solver
     * keeps its symbolic analysis likewise (DirectSolver).
     */
    class LinearSolver
    {
    public:
      LinearSolver(const LinearSolverParameters &parameters,
                   const dealii::DoFHandler<2>  &dof_handler);
      ~LinearSolver();

      /// Returns the iterations (1 for the direct solver).
      unsigned int
      solve(const Model::MatrixType &matrix,
            Model::VectorType       &x,
            const Model::VectorType &b);

      /// K x1 = b1 and K x2 = b2 on one factorization (one hierarchy):
      /// the two right-hand sides of a bordered Newton iteration.
      unsigned int
      solve_two(const Model::MatrixType &matrix,
                Model::VectorType       &x1,
                const Model::VectorType &b1,
                Model::VectorType       &x2,
                const Model::VectorType &b2);

    private:
      LinearSolverParameters parameters;
      /// Keeps the symbolic analysis of the tangent between solves.
      DirectSolver direct;
      /// The AMG's near-null space (rigid_body_modes() in newton.cc).
      std::vector<double>                                        null_space;
      std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> amg;
      unsigned int iterations_after_rebuild = 0;
      unsigned int last_iterations          = 0;
    };

    struct NewtonParameters
    {
      double                 tolerance; ///< relative residual
      unsigned int           max_iterations;
      unsigned int           max_line_search_halvings = 6;
      LinearSolverParameters linear;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    struct NewtonResult
    {
      bool         converged;
      unsigned int iterations;
      /// Relative residual before each solve and after the last one.
      std::vector<double> residuals;
      /// Linear solver iterations, summed over the Newton iterations.
      unsigned int linear_iterations = 0;
    };

    /// Newton-Raphson for one load step at a time; keeps its linear
    /// solver (and so the AMG hierarchy) from step to step.
    template <int dim>
    class Newton
    {
    public:
      Newton(const Model::GrainModel<dim> &model,
             const NewtonParameters       &parameters);

      /// Solves one load step from @p u (updated in place) with the model's
      /// current platen position; commits nothing. With a @p timer, the
      /// assemblies and the linear solves are timed in its sections.
      NewtonResult
      solve_step(Model::GrainModel<dim> &model,
                 Model::VectorType      &u,
                 dealii::TimerOutput    *timer = nullptr);

    private:
      NewtonParameters parameters;
      LinearSolver     linear;
    };

    /// One step with a fresh Newton solver.
    template <int dim>
    NewtonResult
    newton_step(Model::GrainModel<dim> &model,
                Model::VectorType      &u,
                const NewtonParameters &parameters);
  } // namespace Solvers
} // namespace grainczm

#endif
