// Material data of seed Tables 1-3, the derived quantities (eqs. 9-15) and
// the messages for bad input.
#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/materials/material_library.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using grainczm::InputError;
using grainczm::ParameterFile;
using grainczm::Materials::MaterialLibrary;

namespace
{
  const std::string material_file =
    std::string(GRAINCZM_SOURCE_DIR) + "/prm/materials/lac_du_bonnet.prm";

  std::string
  read(const std::string &path)
  {
    std::ifstream      in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  MaterialLibrary
  load(const std::string &path)
  {
    const ParameterFile      file(path);
    dealii::ParameterHandler prm;
    MaterialLibrary::declare_parameters(prm, file);
    file.parse(prm);
    MaterialLibrary materials;
    materials.parse_parameters(prm);
    return materials;
  }

  // The Lac du Bonnet file with one text replacement, written to a new file.
  std::string
  edited(const std::string &from, const std::string &to)
  {
    std::string text = read(material_file);
    const auto  at   = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
    text.replace(at, from.size(), to);
    const std::string path =
      ::testing::TempDir() + "edited_" +
      std::to_string(std::hash<std::string>()(from + to)) + ".prm";
    std::ofstream(path) << text;
    return path;
  }

  // The message of the InputError that loading @p path throws.
  std::string
  error_of(const std::string &path)
  {
    try
      {
        load(path);
      }
    catch (const InputError &error)
      {
        return error.what();
      }
    ADD_FAILURE() << "no InputError for " << path;
    return "";
  }
} // namespace

TEST(Materials, TablesAreReadInSI)
{
  const MaterialLibrary materials = load(material_file);
  ASSERT_EQ(materials.n_minerals(), 4u);
  ASSERT_EQ(materials.n_interface_types(), 10u);
  const auto &quartz = materials.mineral(materials.mineral_index("Quartz"));
  EXPECT_DOUBLE_EQ(quartz.abundance, 0.29);
  EXPECT_DOUBLE_EQ(quartz.grain_size, 1.5e-3);
  EXPECT_DOUBLE_EQ(quartz.youngs_modulus, 94.5e9);
  EXPECT_DOUBLE_EQ(quartz.fracture_toughness, 8.68e6);
  // G_Ic = K_Ic^2 / E, eq. (15): 797.3 J/m^2 for quartz.
  EXPECT_NEAR(quartz.mode_I_energy(), 8.68e6 * 8.68e6 / 94.5e9, 1e-9);
  EXPECT_NEAR(quartz.mode_I_energy(), 797.3, 0.1);
}

TEST(Materials, Table2MappingIsSymmetricAndComplete)
{
  const MaterialLibrary          materials = load(material_file);
  const std::vector<std::string> names     = {"K-feldspar",
                                              "Plagioclase",
                                              "Quartz",
                                              "Biotite"};
  unsigned int                   expected  = 1;
  for (unsigned int a = 0; a < 4; ++a)
    for (unsigned int b = a; b < 4; ++b, ++expected)
      {
        const unsigned int ia = materials.mineral_index(names[a]);
        const unsigned int ib = materials.mineral_index(names[b]);
        EXPECT_EQ(materials.interface_type_between(ia, ib), expected);
        EXPECT_EQ(materials.interface_type_between(ib, ia), expected);
      }
}

TEST(Materials, DerivedInterfaceQuantities)
{
  const MaterialLibrary materials = load(material_file);
  // Type 3 joins K-feldspar (250.3 J/m^2) and quartz (797.3 J/m^2): the
  // default mixed-mineral rule takes the smaller.
  const auto   p3    = materials.interface_properties(3);
  const double G_kfs = 4.18e6 * 4.18e6 / 69.8e9;
  EXPECT_NEAR(p3.mode_I_energy, G_kfs, 1e-9);
  EXPECT_NEAR(p3.mode_II_energy, 2 * G_kfs, 1e-9);
  EXPECT_NEAR(p3.shear_stiffness, 0.65 * 270000e9, 1e-3);
  // eq. (9) and (13) for type 1: u_p = e f_t / k_n, u_res = u_p + 3 G / f_t.
  const auto p1 = materials.interface_properties(1);
  EXPECT_NEAR(p1.peak_opening(), std::exp(1.) * 35e6 / 230000e9, 1e-18);
  EXPECT_NEAR(p1.mode_I_softening_length(), 3 * G_kfs / 35e6, 1e-15);
  // eq. (10) and (14) at sigma_n = 20 MPa.
  const double f_sh = 110e6 + 20e6 * std::tan(62 * M_PI / 180);
  EXPECT_NEAR(p1.shear_strength(20e6), f_sh, 1e-6);
  EXPECT_NEAR(p1.peak_slip(20e6),
              std::exp(1.) * f_sh / (0.65 * 230000e9),
              1e-18);
  EXPECT_NEAR(p1.mode_II_softening_length(20e6), 3 * 2 * G_kfs / f_sh, 1e-15);
}

TEST(Materials, MixedMineralRulesAreSelectable)
{
  const double G_kfs = 4.18e6 * 4.18e6 / 69.8e9, G_q = 8.68e6 * 8.68e6 / 94.5e9;
  const std::string law = "subsection Interface law\n  set Mixed-mineral "
                          "toughness rule = ";
  for (const auto &[rule, expected] :
       std::vector<std::pair<std::string, double>>{
         {"arithmetic mean", 0.5 * (G_kfs + G_q)},
         {"harmonic mean", 2 * G_kfs * G_q / (G_kfs + G_q)}})
    {
      const std::string path = ::testing::TempDir() + "rule.prm";
      std::ofstream(path) << read(material_file) << law << rule << "\nend\n";
      EXPECT_NEAR(load(path).interface_mode_I_energy(3), expected, 1e-9)
        << rule;
      // A same-mineral interface keeps the mineral's own value.
      EXPECT_NEAR(load(path).interface_mode_I_energy(1), G_kfs, 1e-9) << rule;
    }
}

TEST(Materials, BadInputIsRejectedWithTheEntryNamed)
{
  struct Case
  {
    std::string from, to, expected_in_message;
  };
  const std::vector<Case> cases = {
    // negative stiffness
    {"set Normal stiffness (GPa/m)          = 230000",
     "set Normal stiffness (GPa/m)          = -5",
     "Normal stiffness (GPa/m)"},
    // friction angle of 90 degrees or more
    {"set Friction angle (degrees)          = 62",
     "set Friction angle (degrees)          = 90",
     "friction angle must lie in [0, 90)"},
    {"set Friction angle (degrees)          = 62",
     "set Friction angle (degrees)          = 95",
     "Friction angle (degrees)"},
    // abundances not summing to 100 %
    {"set Abundance (%)                         = 42",
     "set Abundance (%)                         = 50",
     "sum to 107 %"},
    // an interface type naming an unknown mineral
    {"set Minerals                          = Quartz, Biotite",
     "set Minerals                          = Quartz, Granite",
     "'Granite', which is not a mineral"},
    // a missing entry
    {"    set Cohesion (MPa)                    = 130\n", "", "Cohesion (MPa)"},
    // a misspelled entry
    {"set Cohesion (MPa)                    = 110",
     "set Cohesoin (MPa)                    = 110",
     "Cohesoin (MPa)"},
    // a pair given two types
    {"set Minerals                          = Biotite, Biotite",
     "set Minerals                          = Biotite, Quartz",
     "is already interface type 9"},
    // a negative grain size
    {"set Grain size (mm)                       = 1.5",
     "set Grain size (mm)                       = -1.5",
     "Grain size (mm)"},
    // a Poisson's ratio of 0.5
    {"set Poisson's ratio                       = 0.08",
     "set Poisson's ratio                       = 0.5",
     "Poisson's ratio must lie in (-1, 0.5)"},
    // a Coulomb line that turns negative before the tension cut-off
    {"set Cohesion (MPa)                    = 110",
     "set Cohesion (MPa)                    = 50",
     "must exceed f_t tan(phi)"}};
  for (const auto &c : cases)
    {
      const std::string message = error_of(edited(c.from, c.to));
      EXPECT_NE(message.find(c.expected_in_message), std::string::npos)
        << "expected '" << c.expected_in_message << "' in: " << message;
    }
}

TEST(Materials, MissingFileIsNamed)
{
  try
    {
      ParameterFile file("/nonexistent/rock.prm");
      FAIL() << "no error for a missing file";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("/nonexistent/rock.prm"),
                std::string::npos);
    }
}
