#include <deal.II/base/parameter_handler.h>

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
    namespace
    {
      constexpr double MPa    = 1e6;
      constexpr double GPa    = 1e9;
      constexpr double um     = 1e-6;
      constexpr double degree = M_PI / 180.;
      namespace Patterns      = dealii::Patterns;
    } // namespace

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

    void
    TypeCoefficients::declare_parameters(dealii::ParameterHandler &prm,
                                         const bool                required)
    {
      prm.declare_entry("Tensile strength (MPa)",
                        "1",
                        Patterns::Double(0),
                        "sigma_t,c = f_t, in MPa (Table 3). Required.",
                        required);
      prm.declare_entry("Residual tensile strength (MPa)",
                        "0",
                        Patterns::Double(0),
                        "sigma_res,t,c, in MPa (Table 3). Only 0 is "
                        "supported: a broken interface carries no tension.",
                        required);
      prm.declare_entry("Cohesion (MPa)",
                        "1",
                        Patterns::Double(0),
                        "c_c of eq. (1), in MPa (Table 3). Required.",
                        required);
      prm.declare_entry("Residual cohesion (MPa)",
                        "0",
                        Patterns::Double(0),
                        "c_res,c, in MPa (Table 3). Required.",
                        required);
      prm.declare_entry("Friction angle (degrees)",
                        "0",
                        Patterns::Double(0, 90),
                        "phi_c of eq. (1), in degrees, in [0, 90) "
                        "(Table 3). Required.",
                        required);
      prm.declare_entry("Residual friction angle (degrees)",
                        "0",
                        Patterns::Double(0, 90),
                        "phi_res,c, in degrees, below phi_c (Table 3). "
                        "Required.",
                        required);
      prm.declare_entry("Normal stiffness (GPa/m)",
                        "1",
                        Patterns::Double(0),
                        "K_n,c = k_t of eq. (4) and k_n0 of eq. (16), in "
                        "GPa/m (Table 3). Required.",
                        required);
      prm.declare_entry("Shear to normal stiffness ratio",
                        "1",
                        Patterns::Double(0),
                        "k_sh,c / k_n,c (Table 3). Required.",
                        required);
    }

    void
    TypeCoefficients::parse_parameters(dealii::ParameterHandler &prm,
                                       const std::string        &where)
    {
      tensile_strength = prm.get_double("Tensile strength (MPa)") * MPa;
      residual_tensile_strength =
        prm.get_double("Residual tensile strength (MPa)") * MPa;
      cohesion          = prm.get_double("Cohesion (MPa)") * MPa;
      residual_cohesion = prm.get_double("Residual cohesion (MPa)") * MPa;
      friction_angle    = prm.get_double("Friction angle (degrees)") * degree;
      residual_friction_angle =
        prm.get_double("Residual friction angle (degrees)") * degree;
      normal_stiffness = prm.get_double("Normal stiffness (GPa/m)") * GPa;
      shear_to_normal_stiffness =
        prm.get_double("Shear to normal stiffness ratio");
      if (residual_tensile_strength != 0.)
        throw InputError(where + "Residual tensile strength (MPa) must be 0: a "
                                 "fully damaged interface carries no tension "
                                 "(doc/theory.md).");
    }

    void
    LawOptions::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Softening length rule",
                        "paper",
                        Patterns::Selection("paper|energy consistent"),
                        "Length of the softening branch: 'paper' uses eqs. "
                        "(13)-(14), u_res - u_p = 3 G/f (dissipates 1.159 G); "
                        "'energy consistent' uses G/(0.386307 f) (dissipates "
                        "G). The paper's rule is the default so that results "
                        "compare like for like with the DEM model.");
      prm.declare_entry("Mode II to mode I energy ratio",
                        "2",
                        Patterns::Double(0),
                        "G_IIc / G_Ic [-]; the seed uses 2.");
      prm.declare_entry("Maximum closure (um)",
                        "5",
                        Patterns::Double(0),
                        "u_max of the Bandis closure law, eq. (16), in "
                        "micrometres (the seed gives no value; see "
                        "doc/theory.md).");
      prm.declare_entry("Closure linearization ratio",
                        "0.95",
                        Patterns::Double(0, 1),
                        "Closure ratio u/u_max beyond which eq. (16) is "
                        "continued linearly with its tangent, so that a "
                        "closure beyond u_max stays defined [-], in (0, 1).");
    }

    void
    LawOptions::parse_parameters(dealii::ParameterHandler &prm)
    {
      softening_length_rule =
        parse_softening_length_rule(prm.get("Softening length rule"));
      mode_II_to_mode_I_energy =
        prm.get_double("Mode II to mode I energy ratio");
      maximum_closure = prm.get_double("Maximum closure (um)") * um;
      closure_linearization_ratio =
        prm.get_double("Closure linearization ratio");
    }

    InterfaceProperties
    make_interface_properties(const TypeCoefficients &coefficients,
                              const LawOptions       &options,
                              const double            mode_I_energy)
    {
      InterfaceProperties p;
      p.normal_stiffness = coefficients.normal_stiffness;
      p.shear_stiffness =
        coefficients.normal_stiffness * coefficients.shear_to_normal_stiffness;
      p.tensile_strength        = coefficients.tensile_strength;
      p.cohesion                = coefficients.cohesion;
      p.friction_angle          = coefficients.friction_angle;
      p.residual_cohesion       = coefficients.residual_cohesion;
      p.residual_friction_angle = coefficients.residual_friction_angle;
      p.mode_I_energy           = mode_I_energy;
      p.mode_II_energy  = options.mode_II_to_mode_I_energy * mode_I_energy;
      p.maximum_closure = options.maximum_closure;
      p.closure_linearization_ratio = options.closure_linearization_ratio;
      p.softening_length_rule       = options.softening_length_rule;
      return p;
    }
  } // namespace CohesiveLaw
} // namespace grainczm
