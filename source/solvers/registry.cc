#include <grainczm/base/exceptions.h>
#include <grainczm/solvers/stepper.h>

namespace grainczm
{
  namespace Solvers
  {
    const std::vector<SolverEntry> &
    solver_registry()
    {
      static const std::vector<SolverEntry> solvers = {
        {"explicit",
         "damped central differences with the seed's staged loading "
         "(subsection Explicit)",
         &declare_explicit_stepper_parameters,
         &make_explicit_stepper},
        {"implicit",
         "Newton under platen displacement control or path following "
         "(subsections Newton, Linear solver, Path following)",
         &declare_implicit_stepper_parameters,
         &make_implicit_stepper}};
      return solvers;
    }

    const SolverEntry &
    find_solver(const std::string &name)
    {
      std::string names;
      for (const auto &solver : solver_registry())
        {
          if (solver.name == name)
            return solver;
          names += (names.empty() ? "" : ", ") + solver.name;
        }
      throw InputError("Run/Solver: unknown solver '" + name +
                       "'; the solvers are: " + names + ".");
    }
  } // namespace Solvers
} // namespace grainczm
