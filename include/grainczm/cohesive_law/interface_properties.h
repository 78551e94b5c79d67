#ifndef grainczm_cohesive_law_interface_properties_h
#define grainczm_cohesive_law_interface_properties_h

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace grainczm
{
  namespace CohesiveLaw
  {
    /**
     * How the length of the softening branch follows from the fracture energy
     * (doc/theory.md, "Softening length").
     */
    enum class SofteningLengthRule
    {
      /// Seed eqs. (13)-(14): u_res - u_p = 3 G / f. Dissipates 1.159 G.
      paper,
      /// u_res - u_p = G / (0.386307 f): the softening branch dissipates G.
      energy_consistent
    };

    SofteningLengthRule
    parse_softening_length_rule(const std::string &name);

    std::string
    to_string(const SofteningLengthRule rule);

    /**
     * Everything the law needs to know about one interface type, in SI units
     * (Pa, Pa/m, m, J/m^2, rad). Built by Materials::MaterialLibrary from the
     * parameter file; the law itself never reads parameters.
     */
    struct InterfaceProperties
    {
      double normal_stiffness;        ///< k_n (= k_t of eq. 4) [Pa/m]
      double shear_stiffness;         ///< k_sh [Pa/m]
      double tensile_strength;        ///< f_t [Pa]
      double cohesion;                ///< c [Pa], eq. (1)
      double friction_angle;          ///< phi [rad], eq. (1)
      double residual_cohesion;       ///< c_res [Pa]
      double residual_friction_angle; ///< phi_res [rad]
      double mode_I_energy;           ///< G_Ic [J/m^2], eq. (15)
      double mode_II_energy;          ///< G_IIc [J/m^2]
      double maximum_closure;         ///< u_max of eq. (16) [m]
      /// Closure ratio u/u_max beyond which eq. (16) is continued linearly.
      double              closure_linearization_ratio;
      SofteningLengthRule softening_length_rule;

      /// u_p = e f_t / k_n, eq. (9).
      double
      peak_opening() const;

      /// u_res - u_p, eq. (13) or its energy-consistent variant.
      double
      mode_I_softening_length() const;

      /// Shear strength f_sh = c + sigma_n tan(phi) of eq. (1) for a
      /// compressive normal stress sigma_n (negative in tension, down to the
      /// tension cut-off -f_t).
      double
      shear_strength(const double compressive_normal_stress) const;

      /// Residual friction f_res = c_res + sigma_n tan(phi_res), never < 0.
      double
      residual_shear_strength(const double compressive_normal_stress) const;

      /// s_p = e f_sh / k_sh, eq. (10).
      double
      peak_slip(const double compressive_normal_stress) const;

      /// s_res - s_p, eq. (14) or its energy-consistent variant.
      double
      mode_II_softening_length(const double compressive_normal_stress) const;

      /// Throws a clear message naming @p context if a value is impossible.
      void
      check(const std::string &context) const;
    };

    /**
     * The law's coefficients of one interface type as the parameter file
     * gives them (Table 3, SI units), declared and read here in the
     * interface type's subsection: a law with other coefficients changes
     * this folder only. The materials library adds what comes from the
     * minerals (the fracture energies, eq. 15).
     */
    struct TypeCoefficients
    {
      double tensile_strength          = 0.; ///< [Pa]
      double residual_tensile_strength = 0.; ///< [Pa], must be 0
      double cohesion                  = 0.; ///< [Pa]
      double residual_cohesion         = 0.; ///< [Pa]
      double friction_angle            = 0.; ///< [rad]
      double residual_friction_angle   = 0.; ///< [rad]
      double normal_stiffness          = 0.; ///< [Pa/m]
      double shear_to_normal_stiffness = 0.; ///< k_s / k_n [-]

      /// Declares the entries in the current subsection; @p required: the
      /// file must set each.
      static void
      declare_parameters(dealii::ParameterHandler &prm, const bool required);
      /// Reads them from the current subsection; InputError starting with
      /// @p where (the subsection's path) for a value the law cannot take.
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &where);
    };

    /// The law's options common to every interface type, in subsection
    /// "Interface law" (declared and read in the current subsection).
    struct LawOptions
    {
      SofteningLengthRule softening_length_rule    = SofteningLengthRule::paper;
      double              mode_II_to_mode_I_energy = 2.;    ///< [-]
      double              maximum_closure          = 0.;    ///< u_max [m]
      double              closure_linearization_ratio = 0.; ///< [-]

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// The properties of an interface type from its @p coefficients, the
    /// law's @p options and its mode I fracture energy [J/m^2].
    InterfaceProperties
    make_interface_properties(const TypeCoefficients &coefficients,
                              const LawOptions       &options,
                              const double            mode_I_energy);
  } // namespace CohesiveLaw
} // namespace grainczm

#endif
