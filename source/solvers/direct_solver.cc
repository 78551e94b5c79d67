#include <deal.II/base/exceptions.h>
#include <deal.II/lac/exceptions.h>

#include <grainczm/solvers/direct_solver.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>

namespace grainczm
{
  namespace Solvers
  {
    DirectSolver::DirectSolver(const std::string &package)
        : package(package)
        , problem(std::make_unique<Epetra_LinearProblem>())
    {
      Amesos factory;
      AssertThrow(factory.Query(package.c_str()),
                  dealii::ExcMessage(
                    "Linear solver/Direct solver package: " + package +
                    " is not available in this Trilinos."));
    }

    DirectSolver::~DirectSolver() = default;

    void
    DirectSolver::factorize(
      const dealii::TrilinosWrappers::SparseMatrix &matrix)
    {
      const Epetra_CrsMatrix &epetra = matrix.trilinos_matrix();
      if (&epetra != analysed_matrix ||
          epetra.NumGlobalNonzeros64() != analysed_nonzeros)
        {
          // Amesos keeps a pointer to the operator; it is not modified.
          problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&epetra));
          Amesos factory;
          solver.reset(factory.Create(package.c_str(), *problem));
          AssertThrow(solver != nullptr,
                      dealii::ExcMessage("Amesos cannot create " + package));
          const int error = solver->SymbolicFactorization();
          AssertThrow(error == 0, dealii::ExcTrilinosError(error));
          analysed_matrix   = &epetra;
          analysed_nonzeros = epetra.NumGlobalNonzeros64();
          ++n_symbolic;
        }
      const int error = solver->NumericFactorization();
      AssertThrow(error == 0, dealii::ExcTrilinosError(error));
    }

    void
    DirectSolver::solve(dealii::TrilinosWrappers::MPI::Vector       &x,
                        const dealii::TrilinosWrappers::MPI::Vector &b)
    {
      Assert(solver != nullptr, dealii::ExcMessage("factorize() first"));
      problem->SetLHS(&x.trilinos_vector());
      problem->SetRHS(const_cast<Epetra_MultiVector *>(
        static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
      const int error = solver->Solve();
      AssertThrow(error == 0, dealii::ExcTrilinosError(error));
    }

    unsigned int
    DirectSolver::n_symbolic_factorizations() const
    {
      return n_symbolic;
    }
  } // namespace Solvers
} // namespace grainczm
