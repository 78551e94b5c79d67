#include <grainczm/solvers/viscous_loading.h>

#include <algorithm>

namespace grainczm
{
  namespace Solvers
  {
    ViscousLoading::ViscousLoading(const unsigned int first_spell,
                                   const double       imbalance_bound)
        : first_spell(first_spell)
        , imbalance_bound(imbalance_bound)
    {}

    unsigned int
    ViscousLoading::start_spell()
    {
      last_spell = last_spell == 0 ? first_spell : 2 * last_spell;
      steps_left = last_spell;
      return steps_left;
    }

    bool
    ViscousLoading::in_spell() const
    {
      return steps_left > 0;
    }

    bool
    ViscousLoading::loading(const double last_imbalance) const
    {
      return in_spell() &&
             (imbalance_bound == 0. || last_imbalance <= imbalance_bound);
    }

    double
    ViscousLoading::shorter_step(const double step,
                                 const double imbalance,
                                 const double shortest) const
    {
      if (imbalance_bound == 0. || imbalance <= 2 * imbalance_bound ||
          step <= shortest * (1 + 1e-12))
        return 0.;
      return std::max(shortest,
                      step * std::clamp(imbalance_bound / imbalance, 0.1, 0.5));
    }

    void
    ViscousLoading::relaxation_step_accepted(const bool moved_platen)
    {
      if (moved_platen && steps_left > 0)
        --steps_left;
    }

    void
    ViscousLoading::platen_step_accepted()
    {
      last_spell = 0;
    }
  } // namespace Solvers
} // namespace grainczm
