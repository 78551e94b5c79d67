#include <grainczm/solvers/viscous_loading.h>

namespace grainczm
{
  namespace Solvers
  {
    ViscousLoading::ViscousLoading(const unsigned int first_spell)
        : first_spell(first_spell)
    {}

    unsigned int
    ViscousLoading::start_spell()
    {
      last_spell = last_spell == 0 ? first_spell : 2 * last_spell;
      steps_left = last_spell;
      return steps_left;
    }

    bool
    ViscousLoading::loading() const
    {
      return steps_left > 0;
    }

    bool
    ViscousLoading::relaxation_step_accepted()
    {
      if (steps_left == 0)
        return false;
      --steps_left;
      return true;
    }

    void
    ViscousLoading::platen_step_accepted()
    {
      last_spell = 0;
    }
  } // namespace Solvers
} // namespace grainczm
