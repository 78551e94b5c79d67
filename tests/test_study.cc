// Issue 23: the study command's pieces. The mesh-sequence analysis on
// sequences of known order; the study file's checks with named messages.
#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/commands/commands.h>
#include <grainczm/study/mesh_sequence.h>
#include <grainczm/study/study_parameters.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace grainczm;

namespace
{
  /// f = f* + C h^p on the given sizes.
  std::vector<double>
  known_order(const std::vector<double> &h,
              const double               f_star,
              const double               c,
              const double               p)
  {
    std::vector<double> f;
    for (const double x : h)
      f.push_back(f_star + c * std::pow(x, p));
    return f;
  }
} // namespace

TEST(MeshSequence, RecoversTheOrderAndTheLimitWithoutAConstantRatio)
{
  // 2, 3, 4, 6 elements across a grain: ratios 1.5, 1.33, 1.5.
  const std::vector<double> h = {1. / 2, 1. / 3, 1. / 4, 1. / 6};
  const auto a = Study::analyse_sequence(h, known_order(h, 3., 2., 1.7));
  ASSERT_TRUE(a.order.has_value());
  EXPECT_NEAR(*a.order, 1.7, 1e-8);
  EXPECT_NEAR(*a.extrapolated, 3., 1e-10);
  EXPECT_TRUE(a.monotone);
  ASSERT_EQ(a.relative_changes.size(), 3u);
  // (3 + 2 (1/3)^1.7) / (3 + 2 (1/2)^1.7) - 1 = 3.3092 / 3.6156 - 1, by
  // hand.
  EXPECT_NEAR(a.relative_changes[0],
              (2 * std::pow(1. / 3, 1.7) - 2 * std::pow(0.5, 1.7)) /
                (3 + 2 * std::pow(0.5, 1.7)),
              1e-14);
  EXPECT_NEAR(a.relative_changes[0], -0.0847, 1e-4);
}

TEST(MeshSequence, ConvergingFromBelowAndAtOrderTwoOnHalvedSizes)
{
  const std::vector<double> h = {0.4, 0.2, 0.1};
  const auto a = Study::analyse_sequence(h, known_order(h, 100., -50., 2.));
  ASSERT_TRUE(a.order.has_value());
  // Constant ratio 2: p = log2((f1 - f2) / (f2 - f3)) = log2(4).
  EXPECT_NEAR(*a.order, 2., 1e-8);
  EXPECT_NEAR(*a.extrapolated, 100., 1e-9);
}

TEST(MeshSequence, NoOrderWhereTheChangesDoNotShrinkOrSwitchSign)
{
  const std::vector<double> h = {0.5, 0.25, 0.125};
  const auto oscillating      = Study::analyse_sequence(h, {10., 12., 11.});
  EXPECT_FALSE(oscillating.monotone);
  EXPECT_FALSE(oscillating.order.has_value());
  // Growing changes (diverging): one sign, but no positive order.
  const auto diverging = Study::analyse_sequence(h, {10., 11., 13.});
  EXPECT_TRUE(diverging.monotone);
  EXPECT_FALSE(diverging.order.has_value());
  // Two levels: a change, nothing else.
  const auto two = Study::analyse_sequence({0.5, 0.25}, {10., 11.});
  EXPECT_EQ(two.relative_changes.size(), 1u);
  EXPECT_FALSE(two.order.has_value());
}

namespace
{
  /// Parses a Study subsection written into a temporary file; the base
  /// file is the tiny suite.
  Study::StudyParameters
  study_from(const std::string &body)
  {
    const std::string path =
      (std::filesystem::temp_directory_path() /
       ("grainczm_study_" + std::to_string(::getpid()) + ".prm"))
        .string();
    std::ofstream(path) << "subsection Study\n  set Base file = "
                        << GRAINCZM_SOURCE_DIR << "/tests/cli/suite_tiny.prm\n"
                        << body << "end\n";
    dealii::ParameterHandler prm;
    Study::StudyParameters::declare_parameters(prm);
    ParameterFile(path).parse(prm);
    Study::StudyParameters study;
    study.parse_parameters(prm, path);
    std::remove(path.c_str());
    return study;
  }

  /// resolve_and_check against the base suite file's declarations.
  void
  resolve(Study::StudyParameters &study)
  {
    dealii::ParameterHandler prm;
    Commands::read_run_file(prm, ParameterFile(study.base_file));
    Study::resolve_and_check(study.variations, study.base_is_suite, prm);
  }

  std::string
  message_of(const std::function<void()> &f)
  {
    try
      {
        f();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(StudyFile, ResolvesEntriesWhoseNamesHoldASlashAndFormsTheGrid)
{
  auto study =
    study_from("  set Entry = Mesh/Elements across a grain\n"
               "  set Values = 2, 3\n"
               "  set Second entry = Explicit/Viscous damping (1/s)\n"
               "  set Second values = 0; 10\n");
  resolve(study);
  ASSERT_EQ(study.variations.size(), 2u);
  EXPECT_EQ(study.variations[1].subsections,
            std::vector<std::string>({"Explicit"}));
  EXPECT_EQ(study.variations[1].entry, "Viscous damping (1/s)");
  const auto cases = Study::cases(study.variations);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[0].label, "elements_across_a_grain_2__viscous_damping_0");
  EXPECT_EQ(cases[1].values, std::vector<std::string>({"2", "10"}));
  EXPECT_EQ(cases[2].values, std::vector<std::string>({"3", "0"}));
  const std::string text = Study::case_parameters(study, cases[3], "/tmp/c");
  EXPECT_NE(text.find("subsection Explicit\n  set Viscous damping (1/s) = 10\n"
                      "end"),
            std::string::npos)
    << text;
  EXPECT_NE(text.find("set Report directory = /tmp/c"), std::string::npos);
}

TEST(StudyFile, BadStudyFilesGetNamedMessages)
{
  EXPECT_NE(message_of([] {
              study_from("  set Entry = Suite/Size factor\n  set Values =\n");
            }).find("Study/Values is empty"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              study_from("  set Entry = Suite/Size factor\n"
                         "  set Values = 1, 1\n");
            }).find("names a value twice"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              study_from("  set Entry = Mesh/Elements across a grain\n"
                         "  set Values = 2, three\n"
                         "  set Refinement = resolution\n");
            }).find("must be positive numbers, but one is 'three'"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              study_from("  set Entry = Suite/Size factor\n  set Values = 1\n"
                         "  set Second values = 2\n");
            }).find("Second entry is empty"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              auto s = study_from("  set Entry = Mesh/Elements acros\n"
                                  "  set Values = 2\n");
              resolve(s);
            }).find("'Mesh/Elements acros' is not an entry of a suite"),
            std::string::npos);
  const std::string pattern = message_of([] {
    auto s = study_from("  set Entry = Explicit/Damping\n"
                        "  set Values = local, sticky\n");
    resolve(s);
  });
  EXPECT_NE(pattern.find("Study/Values of 'Explicit/Damping': the value "
                         "'sticky' is not allowed"),
            std::string::npos)
    << pattern;
  EXPECT_NE(pattern.find("local|viscous|none"), std::string::npos) << pattern;
  EXPECT_NE(message_of([] {
              auto s = study_from("  set Entry = Suite/Report directory\n"
                                  "  set Values = a, b\n");
              resolve(s);
            }).find("is set by the study itself"),
            std::string::npos);
}
