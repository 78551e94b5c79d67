#include <grainczm/base/exceptions.h>
#include <grainczm/cohesive_law/interface_properties.h>
#include <grainczm/cohesive_law/softening_function.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace grainczm
{
  namespace CohesiveLaw
  {
    SofteningLengthRule
    parse_softening_length_rule(const std::string &name)
    {
      if (name == "paper")
        return SofteningLengthRule::paper;
      if (name == "energy consistent")
        return SofteningLengthRule::energy_consistent;
      throw InputError("Softening length rule '" + name +
                       "' is unknown; allowed: paper | energy consistent");
    }

    std::string
    to_string(const SofteningLengthRule rule)
    {
      return rule == SofteningLengthRule::paper ? "paper" : "energy consistent";
    }

    namespace
    {
      // Length of the softening branch for fracture energy G and the strength
      // the branch starts from; see doc/theory.md, "Softening length".
      double
      softening_length(const SofteningLengthRule rule,
                       const double              energy,
                       const double              strength)
      {
        return rule == SofteningLengthRule::paper ?
                 3. * energy / strength :
                 energy / (SofteningFunction::integral * strength);
      }
    } // namespace

    double
    InterfaceProperties::peak_opening() const
    {
      return std::exp(1.) * tensile_strength / normal_stiffness;
    }

    double
    InterfaceProperties::mode_I_softening_length() const
    {
      return softening_length(softening_length_rule,
                              mode_I_energy,
                              tensile_strength);
    }

    double
    InterfaceProperties::shear_strength(
      const double compressive_normal_stress) const
    {
      const double sigma =
        std::max(compressive_normal_stress, -tensile_strength);
      return cohesion + sigma * std::tan(friction_angle);
    }

    double
    InterfaceProperties::residual_shear_strength(
      const double compressive_normal_stress) const
    {
      const double sigma =
        std::max(compressive_normal_stress, -tensile_strength);
      return std::max(0.,
                      residual_cohesion +
                        sigma * std::tan(residual_friction_angle));
    }

    double
    InterfaceProperties::peak_slip(const double compressive_normal_stress) const
    {
      return std::exp(1.) * shear_strength(compressive_normal_stress) /
             shear_stiffness;
    }

    double
    InterfaceProperties::mode_II_softening_length(
      const double compressive_normal_stress) const
    {
      const double f_sh = shear_strength(compressive_normal_stress);
      // The energy-consistent rule makes the work above residual friction
      // equal to G_IIc (eq. 12), hence the strength drop f_sh - f_res.
      const double drop =
        softening_length_rule == SofteningLengthRule::paper ?
          f_sh :
          f_sh - residual_shear_strength(compressive_normal_stress);
      return softening_length(softening_length_rule, mode_II_energy, drop);
    }

    void
    InterfaceProperties::check(const std::string &context) const
    {
      const auto require = [&](const bool ok, const std::string &what) {
        if (!ok)
          throw InputError(context + ": " + what);
      };
      const auto fmt = [](const double x) {
        std::ostringstream s;
        s << x;
        return s.str();
      };
      constexpr double degree = M_PI / 180.;
      require(normal_stiffness > 0,
              "the normal stiffness must be > 0 (got " + fmt(normal_stiffness) +
                " Pa/m)");
      require(shear_stiffness > 0,
              "the shear stiffness must be > 0 (got " + fmt(shear_stiffness) +
                " Pa/m)");
      require(tensile_strength > 0, "the tensile strength must be > 0");
      require(cohesion > 0, "the cohesion must be > 0");
      require(friction_angle >= 0 && friction_angle < 90 * degree,
              "the friction angle must lie in [0, 90) degrees (got " +
                fmt(friction_angle / degree) + ")");
      require(residual_friction_angle >= 0 &&
                residual_friction_angle < friction_angle,
              "the residual friction angle must lie in [0, friction angle)");
      require(residual_cohesion >= 0 && residual_cohesion < cohesion,
              "the residual cohesion must lie in [0, cohesion)");
      require(mode_I_energy > 0 && mode_II_energy > 0,
              "the fracture energies G_Ic and G_IIc must be > 0");
      require(maximum_closure > 0, "the maximum closure u_max must be > 0");
      require(closure_linearization_ratio > 0 &&
                closure_linearization_ratio < 1,
              "the closure linearization ratio must lie in (0, 1)");
      // The Coulomb line must stay positive up to the tension cut-off, or the
      // shear strength of an interface under tension would be negative.
      require(shear_strength(-tensile_strength) > 0,
              "cohesion c = " + fmt(cohesion * 1e-6) +
                " MPa must exceed f_t tan(phi) = " +
                fmt(tensile_strength * std::tan(friction_angle) * 1e-6) +
                " MPa so that the Coulomb line stays positive up to the "
                "tension cut-off (eq. 1, Fig. 5)");
      require(shear_strength(-tensile_strength) >
                residual_shear_strength(-tensile_strength),
              "the residual strength must stay below the peak strength at the "
              "tension cut-off");
    }
  } // namespace CohesiveLaw
} // namespace grainczm
