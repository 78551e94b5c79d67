#ifndef grainczm_solvers_newton_h
#define grainczm_solvers_newton_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/vector.h>

#include <grainczm/model/grain_model.h>

#include <vector>

namespace grainczm
{
  /**
   * Solvers that drive Model::GrainModel. Newton-Raphson under platen
   * displacement control, consistent tangent, direct solver (UMFPACK for
   * now; Trilinos and MPI are the next step of issue 4). Subsection
   * "Newton".
   */
  namespace Solvers
  {
    struct NewtonParameters
    {
      double       tolerance; ///< relative residual
      unsigned int max_iterations;
      unsigned int max_line_search_halvings = 6;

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
    };

    /// Solves one load step from @p u (updated in place) with the model's
    /// current platen position; commits nothing.
    template <int dim>
    NewtonResult
    newton_step(Model::GrainModel<dim> &model,
                dealii::Vector<double> &u,
                const NewtonParameters &parameters);
  } // namespace Solvers
} // namespace grainczm

#endif
