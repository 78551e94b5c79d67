#ifndef grainczm_solvers_direct_solver_h
#define grainczm_solvers_direct_solver_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>

class Amesos_BaseSolver;
class Epetra_CrsMatrix;
class Epetra_LinearProblem;

namespace grainczm
{
  namespace Solvers
  {
    /**
     * A sparse direct solver (Amesos: MUMPS or KLU) that keeps its symbolic
     * analysis (the fill-reducing ordering and the elimination tree) while
     * the matrix keeps its sparsity pattern, and factorizes only the values
     * anew. The grain model's tangent has one pattern for the whole run, and
     * the implicit runs factorize it thousands of times (doc/performance.md),
     * where deal.II's SolverDirect would redo the analysis each time.
     *
     * The pattern counts as the same while the matrix is the same object
     * with the same number of stored entries; the model changes only the
     * values of its tangent, never its pattern. Like deal.II's SolverDirect,
     * it keeps a pointer to the last matrix it factorized: that matrix must
     * outlive the solver (MUMPS asks it for its communicator when it frees
     * its factors).
     */
    class DirectSolver
    {
    public:
      /// @p package: an Amesos solver name, "Amesos_Mumps" or "Amesos_Klu".
      explicit DirectSolver(const std::string &package);
      ~DirectSolver();

      /// The numerical factorization of @p matrix (after the symbolic one,
      /// if the pattern is new).
      void
      factorize(const dealii::TrilinosWrappers::SparseMatrix &matrix);

      /// x = K^-1 b with the last factorization.
      void
      solve(dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b);

      /// Symbolic analyses done so far (1 for a run whose pattern is fixed).
      unsigned int
      n_symbolic_factorizations() const;

    private:
      std::string                           package;
      std::unique_ptr<Epetra_LinearProblem> problem;
      std::unique_ptr<Amesos_BaseSolver>    solver;
      const Epetra_CrsMatrix               *analysed_matrix   = nullptr;
      long long                             analysed_nonzeros = -1;
      unsigned int                          n_symbolic        = 0;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
