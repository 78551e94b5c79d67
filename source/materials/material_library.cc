#include <deal.II/base/utilities.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/materials/material_library.h>

#include <cmath>
#include <iomanip>
#include <set>

namespace grainczm
{
  namespace Materials
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    namespace
    {
      constexpr double MPa    = 1e6;
      constexpr double GPa    = 1e9;
      constexpr double mm     = 1e-3;
      constexpr double um     = 1e-6;
      constexpr double degree = M_PI / 180.;

      const std::vector<std::string> lac_du_bonnet_minerals = {"K-feldspar",
                                                               "Plagioclase",
                                                               "Quartz",
                                                               "Biotite"};

      std::string
      join(const std::vector<std::string> &names, const std::string &separator)
      {
        std::string result;
        for (const auto &name : names)
          result += (result.empty() ? "" : separator) + name;
        return result;
      }

      std::string
      mineral_section(const std::string &name)
      {
        return "Mineral " + name;
      }

      std::string
      interface_section(const unsigned int id)
      {
        return "Interface type " + std::to_string(id);
      }

      // The two entries that shape the rest of the Materials section.
      void
      declare_structure(ParameterHandler &prm)
      {
        prm.enter_subsection("Materials");
        prm.declare_entry(
          "Minerals",
          join(lac_du_bonnet_minerals, ", "),
          Patterns::List(Patterns::Anything(), 1),
          "Names of the mineral phases (seed Table 1). Each has "
          "its own subsection 'Mineral <name>'.");
        prm.declare_entry("Number of interface types",
                          "10",
                          Patterns::Integer(1),
                          "Number of interface types (seed Tables 2-3). Each "
                          "has a subsection 'Interface type <i>', i = 1..n.");
        prm.leave_subsection();
      }

      std::vector<std::string>
      split_names(const std::string &list)
      {
        std::vector<std::string> names =
          dealii::Utilities::split_string_list(list);
        for (auto &name : names)
          name = dealii::Utilities::trim(name);
        return names;
      }

      MixedToughnessRule
      parse_toughness_rule(const std::string &name)
      {
        if (name == "minimum")
          return MixedToughnessRule::minimum;
        if (name == "arithmetic mean")
          return MixedToughnessRule::arithmetic_mean;
        return MixedToughnessRule::harmonic_mean;
      }

      std::string
      format(const double x, const int precision = 4)
      {
        std::ostringstream s;
        s << std::setprecision(precision) << x;
        return s.str();
      }
    } // namespace

    double
    Mineral::mode_I_energy() const
    {
      return fracture_toughness * fracture_toughness / youngs_modulus;
    }

    void
    MaterialLibrary::declare_parameters(ParameterHandler &prm)
    {
      declare_parameters(prm, lac_du_bonnet_minerals, 10);
    }

    void
    MaterialLibrary::declare_parameters(ParameterHandler    &prm,
                                        const ParameterFile &file)
    {
      ParameterHandler first_pass;
      declare_structure(first_pass);
      file.parse(first_pass, /*skip_undefined=*/true);
      first_pass.enter_subsection("Materials");
      const std::vector<std::string> names =
        split_names(first_pass.get("Minerals"));
      const unsigned int n_types =
        first_pass.get_integer("Number of interface types");
      first_pass.leave_subsection();

      std::set<std::string> unique;
      for (const auto &name : names)
        {
          if (name.empty())
            throw InputError("In '" + file.path() +
                             "', Materials/Minerals contains an empty name.");
          if (!unique.insert(name).second)
            throw InputError("In '" + file.path() +
                             "', Materials/Minerals names '" + name +
                             "' twice; mineral names must be unique.");
        }
      declare_parameters(prm, names, n_types);
    }

    void
    MaterialLibrary::declare_parameters(ParameterHandler               &prm,
                                        const std::vector<std::string> &names,
                                        const unsigned int n_interface_types)
    {
      declare_structure(prm);
      const bool required = true;
      prm.enter_subsection("Materials");
      for (const auto &name : names)
        {
          prm.enter_subsection(mineral_section(name));
          prm.declare_entry("Abundance (%)",
                            "0",
                            Patterns::Double(0, 100),
                            "Area fraction of the mineral in the rock, in "
                            "percent (Table 1). Required.",
                            required);
          prm.declare_entry("Grain size (mm)",
                            "1",
                            Patterns::Double(0),
                            "Mean grain diameter d, in mm (Table 1). Required.",
                            required);
          prm.declare_entry("Density (kg/m^3)",
                            "1",
                            Patterns::Double(0),
                            "Density rho, in kg/m^3 (Table 1). Required.",
                            required);
          prm.declare_entry("Young's modulus (GPa)",
                            "1",
                            Patterns::Double(0),
                            "Young's modulus E of the grain, in GPa (Table 1). "
                            "Required.",
                            required);
          prm.declare_entry("Poisson's ratio",
                            "0",
                            Patterns::Double(-1, 0.5),
                            "Poisson's ratio nu of the grain, in (-1, 0.5) "
                            "(Table 1). Required.",
                            required);
          prm.declare_entry("Mode I fracture toughness (MPa m^1/2)",
                            "1",
                            Patterns::Double(0),
                            "K_Ic, in MPa m^1/2 (Table 1); G_Ic = K_Ic^2/E, "
                            "eq. (15). Required.",
                            required);
          prm.leave_subsection();
        }
      // Default pairs in the order of Table 2 (row by row, upper triangle).
      std::vector<std::string> default_pairs;
      for (unsigned int a = 0; a < names.size(); ++a)
        for (unsigned int b = a; b < names.size(); ++b)
          default_pairs.push_back(names[a] + ", " + names[b]);
      for (unsigned int id = 1; id <= n_interface_types; ++id)
        {
          prm.enter_subsection(interface_section(id));
          prm.declare_entry("Minerals",
                            id <= default_pairs.size() ?
                              default_pairs[id - 1] :
                              names[0] + ", " + names[0],
                            Patterns::List(Patterns::Anything(), 2, 2),
                            "The two minerals this interface type joins "
                            "(Table 2), e.g. 'Quartz, Biotite'. Required.",
                            required);
          CohesiveLaw::TypeCoefficients::declare_parameters(prm, required);
          prm.leave_subsection();
        }
      prm.leave_subsection();

      prm.enter_subsection("Interface law");
      CohesiveLaw::LawOptions::declare_parameters(prm);
      prm.declare_entry("Mixed-mineral toughness rule",
                        "minimum",
                        Patterns::Selection(
                          "minimum|arithmetic mean|harmonic mean"),
                        "G_Ic of an interface between two different minerals, "
                        "from the minerals' G_Ic = K_Ic^2/E (the seed is "
                        "silent; see doc/theory.md).");
      prm.leave_subsection();
    }

    void
    MaterialLibrary::parse_parameters(ParameterHandler &prm)
    {
      try
        {
          prm.assert_that_entries_have_been_set();
        }
      catch (...)
        {
          rethrow_as_input_error("Missing required entries");
        }

      prm.enter_subsection("Materials");
      const std::vector<std::string> names = split_names(prm.get("Minerals"));
      const unsigned int n_types = prm.get_integer("Number of interface types");

      minerals.clear();
      double total_abundance = 0;
      for (const auto &name : names)
        {
          prm.enter_subsection(mineral_section(name));
          Mineral mineral;
          mineral.name       = name;
          mineral.abundance  = prm.get_double("Abundance (%)") / 100.;
          mineral.grain_size = prm.get_double("Grain size (mm)") * mm;
          mineral.density    = prm.get_double("Density (kg/m^3)");
          mineral.youngs_modulus =
            prm.get_double("Young's modulus (GPa)") * GPa;
          mineral.poisson_ratio = prm.get_double("Poisson's ratio");
          mineral.fracture_toughness =
            prm.get_double("Mode I fracture toughness (MPa m^1/2)") * MPa;
          prm.leave_subsection();

          const std::string where = "Materials/" + mineral_section(name) + "/";
          if (!(mineral.grain_size > 0))
            throw InputError(where + "Grain size (mm) must be > 0.");
          if (!(mineral.density > 0))
            throw InputError(where + "Density (kg/m^3) must be > 0.");
          if (!(mineral.youngs_modulus > 0))
            throw InputError(where + "Young's modulus (GPa) must be > 0.");
          if (!(mineral.poisson_ratio > -1 && mineral.poisson_ratio < 0.5))
            throw InputError(where +
                             "Poisson's ratio must lie in (-1, 0.5), got " +
                             format(mineral.poisson_ratio) + ".");
          if (!(mineral.fracture_toughness > 0))
            throw InputError(
              where + "Mode I fracture toughness (MPa m^1/2) must be > 0.");
          total_abundance += mineral.abundance;
          minerals.push_back(mineral);
        }
      if (std::abs(total_abundance - 1.) > 0.01 + 1e-12)
        throw InputError("Materials: the abundances of the minerals sum to " +
                         format(100 * total_abundance) +
                         " %; they must sum to 100 % within 1 percentage "
                         "point (Table 1 sums to 99 %).");

      interface_types.clear();
      type_of_pair.assign(minerals.size(),
                          std::vector<unsigned int>(minerals.size(), 0));
      for (unsigned int id = 1; id <= n_types; ++id)
        {
          const std::string where = "Materials/" + interface_section(id) + "/";
          prm.enter_subsection(interface_section(id));
          const std::vector<std::string> pair =
            split_names(prm.get("Minerals"));
          InterfaceType type;
          type.id = id;
          for (unsigned int side = 0; side < 2; ++side)
            {
              bool found = false;
              for (unsigned int m = 0; m < minerals.size(); ++m)
                if (minerals[m].name == pair[side])
                  {
                    (side == 0 ? type.mineral_a : type.mineral_b) = m;
                    found                                         = true;
                  }
              if (!found)
                throw InputError(where + "Minerals names '" + pair[side] +
                                 "', which is not a mineral of "
                                 "Materials/Minerals (" +
                                 prm.get("Minerals") + " given; allowed: " +
                                 join(names, ", ") + ").");
            }
          type.law.parse_parameters(prm, where);
          prm.leave_subsection();

          unsigned int &slot = type_of_pair[type.mineral_a][type.mineral_b];
          if (slot != 0)
            throw InputError(where + "Minerals: the pair " + pair[0] + ", " +
                             pair[1] + " is already interface type " +
                             std::to_string(slot) +
                             "; each pair of minerals has exactly one type.");
          slot                                         = id;
          type_of_pair[type.mineral_b][type.mineral_a] = id;
          interface_types.push_back(type);
        }
      prm.leave_subsection();

      for (unsigned int a = 0; a < minerals.size(); ++a)
        for (unsigned int b = a; b < minerals.size(); ++b)
          if (type_of_pair[a][b] == 0)
            throw InputError("Materials: no interface type joins " +
                             minerals[a].name + " and " + minerals[b].name +
                             "; every pair of minerals needs one (Table 2).");

      prm.enter_subsection("Interface law");
      law_options.parse_parameters(prm);
      toughness_rule =
        parse_toughness_rule(prm.get("Mixed-mineral toughness rule"));
      prm.leave_subsection();

      // Every interface type must give a law that can be evaluated.
      for (const auto &type : interface_types)
        interface_properties(type.id).check("Materials/" +
                                            interface_section(type.id));
    }

    unsigned int
    MaterialLibrary::n_minerals() const
    {
      return minerals.size();
    }

    const Mineral &
    MaterialLibrary::mineral(const unsigned int index) const
    {
      return minerals.at(index);
    }

    unsigned int
    MaterialLibrary::mineral_index(const std::string &name) const
    {
      for (unsigned int m = 0; m < minerals.size(); ++m)
        if (minerals[m].name == name)
          return m;
      std::vector<std::string> names;
      for (const auto &m : minerals)
        names.push_back(m.name);
      throw InputError("No mineral is called '" + name +
                       "'; the minerals are: " + join(names, ", ") + ".");
    }

    unsigned int
    MaterialLibrary::n_interface_types() const
    {
      return interface_types.size();
    }

    const InterfaceType &
    MaterialLibrary::interface_type(const unsigned int id) const
    {
      if (id < 1 || id > interface_types.size())
        throw InputError("Interface type " + std::to_string(id) +
                         " does not exist; the types are 1.." +
                         std::to_string(interface_types.size()) + ".");
      return interface_types[id - 1];
    }

    unsigned int
    MaterialLibrary::interface_type_between(const unsigned int mineral_a,
                                            const unsigned int mineral_b) const
    {
      return type_of_pair.at(mineral_a).at(mineral_b);
    }

    double
    MaterialLibrary::interface_mode_I_energy(const unsigned int id) const
    {
      const InterfaceType &type = interface_type(id);
      const double         G_a  = minerals[type.mineral_a].mode_I_energy();
      const double         G_b  = minerals[type.mineral_b].mode_I_energy();
      switch (toughness_rule)
        {
          case MixedToughnessRule::minimum:
            return std::min(G_a, G_b);
          case MixedToughnessRule::arithmetic_mean:
            return 0.5 * (G_a + G_b);
          case MixedToughnessRule::harmonic_mean:
            return 2. * G_a * G_b / (G_a + G_b);
        }
      return G_a;
    }

    CohesiveLaw::InterfaceProperties
    MaterialLibrary::interface_properties(const unsigned int id) const
    {
      return CohesiveLaw::make_interface_properties(
        interface_type(id).law, law_options, interface_mode_I_energy(id));
    }

    void
    MaterialLibrary::print(std::ostream &out) const
    {
      out << "Minerals (seed Table 1) and G_Ic = K_Ic^2/E (eq. 15)\n";
      out << std::left << std::setw(14) << "mineral" << std::right
          << std::setw(10) << "abund.%" << std::setw(10) << "d [mm]"
          << std::setw(10) << "rho" << std::setw(10) << "E [GPa]"
          << std::setw(8) << "nu" << std::setw(12) << "K_Ic" << std::setw(14)
          << "G_Ic [J/m2]" << '\n';
      for (const auto &m : minerals)
        out << std::left << std::setw(14) << m.name << std::right
            << std::setw(10) << format(100 * m.abundance) << std::setw(10)
            << format(m.grain_size / mm) << std::setw(10) << format(m.density)
            << std::setw(10) << format(m.youngs_modulus / GPa) << std::setw(8)
            << format(m.poisson_ratio) << std::setw(12)
            << format(m.fracture_toughness / MPa) << std::setw(14)
            << format(m.mode_I_energy()) << '\n';

      out << "\nInterface types (Tables 2-3) and derived quantities "
             "(eqs. 9-14; s_p, s_res at sigma_n = 0)\n"
          << "softening length rule: "
          << to_string(law_options.softening_length_rule)
          << ", G_IIc/G_Ic = " << law_options.mode_II_to_mode_I_energy
          << ", u_max = " << format(law_options.maximum_closure / um)
          << " um\n";
      out << std::setw(4) << "id"
          << "  " << std::left << std::setw(26) << "minerals" << std::right
          << std::setw(8) << "f_t" << std::setw(8) << "c" << std::setw(6)
          << "phi" << std::setw(10) << "k_n" << std::setw(10) << "k_s"
          << std::setw(9) << "G_Ic" << std::setw(9) << "G_IIc" << std::setw(9)
          << "u_p" << std::setw(9) << "u_res" << std::setw(9) << "s_p"
          << std::setw(9) << "s_res" << '\n';
      out << std::setw(4) << ""
          << "  " << std::left << std::setw(26) << "" << std::right
          << std::setw(8) << "[MPa]" << std::setw(8) << "[MPa]" << std::setw(6)
          << "[deg]" << std::setw(10) << "[GPa/m]" << std::setw(10) << "[GPa/m]"
          << std::setw(9) << "[J/m2]" << std::setw(9) << "[J/m2]"
          << std::setw(9) << "[um]" << std::setw(9) << "[um]" << std::setw(9)
          << "[um]" << std::setw(9) << "[um]" << '\n';
      for (const auto &type : interface_types)
        {
          const auto p = interface_properties(type.id);
          out << std::setw(4) << type.id << "  " << std::left << std::setw(26)
              << (minerals[type.mineral_a].name + "-" +
                  minerals[type.mineral_b].name)
              << std::right << std::setw(8) << format(p.tensile_strength / MPa)
              << std::setw(8) << format(p.cohesion / MPa) << std::setw(6)
              << format(p.friction_angle / degree) << std::setw(10)
              << format(p.normal_stiffness / GPa, 6) << std::setw(10)
              << format(p.shear_stiffness / GPa, 6) << std::setw(9)
              << format(p.mode_I_energy) << std::setw(9)
              << format(p.mode_II_energy) << std::setw(9)
              << format(p.peak_opening() / um) << std::setw(9)
              << format((p.peak_opening() + p.mode_I_softening_length()) / um)
              << std::setw(9) << format(p.peak_slip(0.) / um) << std::setw(9)
              << format((p.peak_slip(0.) + p.mode_II_softening_length(0.)) / um)
              << '\n';
        }
    }

    void
    MaterialLibrary::write_interface_csv(std::ostream &out) const
    {
      out << "id,mineral_a,mineral_b,f_t_Pa,c_Pa,phi_rad,k_n_Pa_per_m,"
             "k_s_Pa_per_m,G_Ic_J_per_m2,G_IIc_J_per_m2,u_p_m,u_res_m,"
             "s_p0_m,s_res0_m\n";
      out << std::setprecision(10);
      for (const auto &type : interface_types)
        {
          const auto p = interface_properties(type.id);
          out << type.id << ',' << minerals[type.mineral_a].name << ','
              << minerals[type.mineral_b].name << ',' << p.tensile_strength
              << ',' << p.cohesion << ',' << p.friction_angle << ','
              << p.normal_stiffness << ',' << p.shear_stiffness << ','
              << p.mode_I_energy << ',' << p.mode_II_energy << ','
              << p.peak_opening() << ','
              << p.peak_opening() + p.mode_I_softening_length() << ','
              << p.peak_slip(0.) << ','
              << p.peak_slip(0.) + p.mode_II_softening_length(0.) << '\n';
        }
    }
  } // namespace Materials
} // namespace grainczm
