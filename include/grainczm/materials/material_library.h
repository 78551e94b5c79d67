#ifndef grainczm_materials_material_library_h
#define grainczm_materials_material_library_h

#include <deal.II/base/parameter_handler.h>

#include <grainczm/cohesive_law/interface_properties.h>

#include <ostream>
#include <string>
#include <vector>

namespace grainczm
{
  class ParameterFile;

  /**
   * The rock: minerals (seed Table 1), interface types (Tables 2-3) and the
   * quantities derived from them (eqs. 9-15). Parameter subsections
   * "Materials" and "Interface law". Values in the file use the paper's units
   * (named in each entry); everything stored here is SI.
   */
  namespace Materials
  {
    /// Toughness of an interface between two different minerals (the seed is
    /// silent; doc/theory.md gives the reasons for the default).
    enum class MixedToughnessRule
    {
      minimum,
      arithmetic_mean,
      harmonic_mean
    };

    struct Mineral
    {
      std::string name;
      double      abundance;          ///< area fraction [-]
      double      grain_size;         ///< mean grain diameter [m]
      double      density;            ///< [kg/m^3]
      double      youngs_modulus;     ///< E [Pa]
      double      poisson_ratio;      ///< nu [-]
      double      fracture_toughness; ///< K_Ic [Pa m^0.5]

      /// G_Ic = K_Ic^2 / E, eq. (15) [J/m^2].
      double
      mode_I_energy() const;
    };

    struct InterfaceType
    {
      unsigned int id; ///< 1-based, as in Tables 2-3
      unsigned int mineral_a, mineral_b;
      /// The law's coefficients (Table 3).
      CohesiveLaw::TypeCoefficients law;
    };

    class MaterialLibrary
    {
    public:
      /// Declares every entry, for the mineral names and number of interface
      /// types given (the defaults are Lac du Bonnet's).
      static void
      declare_parameters(dealii::ParameterHandler       &prm,
                         const std::vector<std::string> &mineral_names,
                         const unsigned int              n_interface_types);

      /// The Lac du Bonnet names and 10 types, for --print-parameters.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// First pass over @p file: learns the mineral names and the number
      /// of interface types, then declares everything for them.
      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const ParameterFile      &file);

      /// Reads and validates; throws InputError naming the entry at fault.
      void
      parse_parameters(dealii::ParameterHandler &prm);

      unsigned int
      n_minerals() const;

      const Mineral &
      mineral(const unsigned int index) const;

      /// Index of the mineral called @p name; InputError if none is.
      unsigned int
      mineral_index(const std::string &name) const;

      unsigned int
      n_interface_types() const;

      /// The interface type with 1-based @p id.
      const InterfaceType &
      interface_type(const unsigned int id) const;

      /// Table 2: the type id of the interface between two minerals.
      unsigned int
      interface_type_between(const unsigned int mineral_a,
                             const unsigned int mineral_b) const;

      /// G_Ic of an interface type: the mineral's own for a same-mineral
      /// interface, the mixed-mineral rule otherwise.
      double
      interface_mode_I_energy(const unsigned int id) const;

      /// Everything the cohesive law needs for interface type @p id.
      CohesiveLaw::InterfaceProperties
      interface_properties(const unsigned int id) const;

      /// Tables of the input and the derived quantities (`grainczm materials`).
      void
      print(std::ostream &out) const;

      /// The same derived quantities as CSV, one row per interface type.
      void
      write_interface_csv(std::ostream &out) const;

    private:
      std::vector<Mineral>       minerals;
      std::vector<InterfaceType> interface_types;
      /// type_of_pair[a][b] = interface type id (symmetric).
      std::vector<std::vector<unsigned int>> type_of_pair;

      MixedToughnessRule      toughness_rule;
      CohesiveLaw::LawOptions law_options;
    };
  } // namespace Materials
} // namespace grainczm

#endif
