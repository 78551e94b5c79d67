// The laboratory measurements on synthetic curves whose answers are known:
// the 50 % tangent, the volumetric reversal, the crack onset (both ways),
// the Mohr-Coulomb fit, the plane-strain conversion, and bad input.
#include <grainczm/base/exceptions.h>
#include <grainczm/lab/measurements.h>
#include <grainczm/lab/report.h>
#include <grainczm/lab/suite.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace grainczm;
using namespace grainczm::Lab;

namespace
{
  constexpr double MPa = 1e6;

  // A compression curve: linear with E' and nu' up to sigma_ci, then the
  // lateral strain grows faster (cracks opening) so that the volumetric
  // strain turns at sigma_cd, a peak at 200 MPa, then softening. Tensile
  // cracks appear from sigma_ci on.
  LoadingCurve
  synthetic_curve(const double E,
                  const double nu,
                  const double sigma_ci,
                  const double sigma_cd)
  {
    LoadingCurve curve;
    const double peak = 200 * MPa;
    for (unsigned int i = 0; i <= 400; ++i)
      {
        // Pre-peak by stress, then 20 post-peak rows.
        const double sigma =
          i <= 380 ? peak * i / 380. : peak * (1 - 0.02 * (i - 380));
        const double axial   = sigma / E + (i > 380 ? 1e-4 * (i - 380) : 0.);
        double       lateral = nu * sigma / E;
        // Extra dilatancy past sigma_ci: quadratic, so that
        // d(eps_v)/d sigma = (1 - nu)/E - 2 k (sigma - sigma_ci) vanishes at
        // sigma_cd.
        const double k = (1 - nu) / E / (2 * (sigma_cd - sigma_ci));
        if (sigma > sigma_ci)
          lateral += k * (sigma - sigma_ci) * (sigma - sigma_ci);
        if (i > 380)
          lateral += 5e-4 * (i - 380);
        curve.axial_strain.push_back(axial);
        curve.lateral_strain.push_back(lateral);
        curve.axial_stress.push_back(sigma);
        curve.tensile_cracks.push_back(
          sigma > sigma_ci ? (sigma - sigma_ci) / MPa : 0);
        curve.shear_cracks.push_back(0);
      }
    return curve;
  }
} // namespace

TEST(Lab, LineFitIsExactOnALine)
{
  const auto line =
    fit_line({1e-3, 2e-3, 4e-3}, {3e8 + 2e5, 6e8 + 2e5, 12e8 + 2e5});
  EXPECT_NEAR(line.slope, 3e11, 1e-6 * 3e11);
  EXPECT_NEAR(line.intercept, 2e5, 1e-3 * 2e5);
  EXPECT_LT(line.rms_residual, 1e-6 * 3e8);
  EXPECT_THROW(fit_line({1.}, {2.}), InputError);
  EXPECT_THROW(fit_line({1., 1.}, {2., 3.}), InputError);
  // Weights: a point of weight 0 does not count.
  const auto weighted =
    fit_line({1., 2., 3., 2.}, {1., 2., 3., 50.}, {1., 1., 1., 0.});
  EXPECT_NEAR(weighted.slope, 1., 1e-12);
  EXPECT_NEAR(weighted.intercept, 0., 1e-12);
}

// Rows taken while cracks ran at a fixed platen (a drop and the recovery,
// many rows at one strain) do not bend the tangent: each row weighs the
// strain interval it stands for.
TEST(Lab, TangentIgnoresRowsCrowdedAtOneStrain)
{
  const double E = 64e9, nu = 1. / 3;
  LoadingCurve curve = synthetic_curve(E, nu, 130 * MPa, 175 * MPa);
  LoadingCurve crowded;
  for (unsigned int i = 0; i < curve.size(); ++i)
    {
      const auto add = [&](const double stress, const double lateral) {
        crowded.axial_strain.push_back(curve.axial_strain[i]);
        crowded.axial_stress.push_back(stress);
        crowded.lateral_strain.push_back(lateral);
        crowded.tensile_cracks.push_back(curve.tensile_cracks[i]);
        crowded.shear_cracks.push_back(0);
      };
      add(curve.axial_stress[i], curve.lateral_strain[i]);
      // Near the low end of the 40-60 % window: 40 rows falling by 5 %.
      if (i == 160)
        for (unsigned int k = 1; k <= 40; ++k)
          add(curve.axial_stress[i] * (1 - 0.05 * k / 40),
              curve.lateral_strain[i] * (1 + 0.2 * k / 40));
    }
  const auto unweighted = [&]() {
    std::vector<double> x, y;
    for (unsigned int i = 0; i < crowded.size(); ++i)
      if (std::abs(crowded.axial_stress[i] - 100 * MPa) <= 20 * MPa)
        {
          x.push_back(crowded.axial_strain[i]);
          y.push_back(crowded.axial_stress[i]);
        }
    return fit_line(x, y).slope;
  }();
  const auto apparent = tangent_constants(crowded, 200 * MPa);
  EXPECT_NEAR(apparent.modulus, E, 0.02 * E);
  EXPECT_NEAR(apparent.poisson, nu, 0.02 * nu);
  // (The plain fit is far off: what the weights are for.)
  EXPECT_LT(unweighted, 0.8 * E);
}

// A crack run between 50 % and 60 % of the peak (the stress falls at a held
// platen while the specimen dilates), after which the specimen reloads on a
// softer, dilating branch: the tangent at 50 % is the elastic branch's, so
// the window ends at the first fall above 50 % (the implicit quick UCS had
// 25.9 GPa and 0.62 from a window that took in such a run).
TEST(Lab, TangentConstantsEndAtACrackRunAboveHalfThePeak)
{
  const double E = 64e9, nu = 1. / 3, peak = 200 * MPa;
  LoadingCurve curve;
  const auto   add =
    [&](const double axial, const double stress, const double lateral) {
      curve.axial_strain.push_back(axial);
      curve.axial_stress.push_back(stress);
      curve.lateral_strain.push_back(lateral);
      curve.tensile_cracks.push_back(0);
      curve.shear_cracks.push_back(0);
    };
  // Elastic to 110 MPa in 2 MPa rows.
  for (double sigma = 0; sigma <= 110 * MPa + 1; sigma += 2 * MPa)
    add(sigma / E, sigma, nu * sigma / E);
  const double held = 110 * MPa / E, held_lateral = nu * held;
  // The run: 20 rows at the same axial strain, down 5 %, the sides out.
  for (unsigned int k = 1; k <= 20; ++k)
    add(held,
        110 * MPa * (1 - 0.05 * k / 20),
        held_lateral * (1 + 1.5 * k / 20));
  // Reloading at a third of the modulus, dilating at three times nu, to the
  // peak; then the fall that makes it one.
  for (double sigma = 106 * MPa; sigma <= peak + 1; sigma += 2 * MPa)
    {
      const double extra = (sigma - 104.5 * MPa) / (E / 3);
      add(held + extra, sigma, 2.5 * held_lateral + 3 * nu * extra);
    }
  add(curve.axial_strain.back() + 1e-4,
      0.5 * peak,
      curve.lateral_strain.back() + 1e-3);
  const auto found = find_peak(curve.axial_stress);
  ASSERT_TRUE(found.found);
  ASSERT_NEAR(found.stress, peak, 1e-6 * peak);
  const auto apparent = tangent_constants(curve, found.stress);
  EXPECT_NEAR(apparent.modulus, E, 1e-6 * E);
  EXPECT_NEAR(apparent.poisson, nu, 1e-6);
}

TEST(Lab, PeakOnlyWhenTheCurveFalls)
{
  EXPECT_FALSE(find_peak({1., 2., 3., 4.}).found);
  EXPECT_FALSE(find_peak({1., 2., 3., 2.95}).found); // within 5 %
  const auto peak = find_peak({1., 3., 4., 2.});
  EXPECT_TRUE(peak.found);
  EXPECT_EQ(peak.index, 2u);
  EXPECT_EQ(peak.stress, 4.);
  EXPECT_FALSE(peak.recovering);
  // Falls, then climbs back to 90 % or more and still rises at the end:
  // a peak that may not be the strength (the quick 15 MPa test at 1 %:
  // 381.4, 310.5, ..., 357.4, 363.7 MPa).
  EXPECT_TRUE(find_peak({300., 381.4, 310.5, 357.4, 363.7}).recovering);
  EXPECT_TRUE(find_peak({300., 381.4, 310.5, 357.4, 363.7}).found);
  // Below 90 %, or falling at the end: a peak as before.
  EXPECT_FALSE(find_peak({300., 381.4, 310.5, 330., 340.}).recovering);
  EXPECT_FALSE(find_peak({300., 381.4, 310.5, 370., 365.}).recovering);
  // No drop, no peak, nothing recovering.
  EXPECT_FALSE(find_peak({1., 2., 3., 4.}).recovering);
}

TEST(Lab, TangentConstantsAtHalfThePeak)
{
  const double E = 64e9, nu = 1. / 3;
  // Initiation above 60 % of the peak: the 50 % window (40-60 %) is
  // linear, so the tangent is exact.
  const auto curve = synthetic_curve(E, nu, 130 * MPa, 175 * MPa);
  const auto peak  = find_peak(curve.axial_stress);
  ASSERT_TRUE(peak.found);
  EXPECT_NEAR(peak.stress, 200 * MPa, 1e-9 * MPa);
  const auto apparent = tangent_constants(curve, peak.stress);
  EXPECT_NEAR(apparent.modulus, E, 1e-6 * E);
  EXPECT_NEAR(apparent.poisson, nu, 1e-6);
  // Plane strain back to 3D: E' = E/(1 - nu^2), nu' = nu/(1 - nu).
  const auto real = three_dimensional(apparent);
  EXPECT_NEAR(real.poisson, 0.25, 1e-6);
  EXPECT_NEAR(real.modulus, 60e9, 1e-6 * 60e9);
}

TEST(Lab, CrackThresholds)
{
  const double E = 64e9, nu = 1. / 3;
  const double sigma_ci = 86 * MPa, sigma_cd = 181 * MPa;
  const auto   curve = synthetic_curve(E, nu, sigma_ci, sigma_cd);
  const auto   peak  = find_peak(curve.axial_stress);
  // Volumetric reversal at sigma_cd (rows every 0.53 MPa).
  const auto cd = crack_damage_stress(curve, peak.index);
  ASSERT_TRUE(cd.has_value());
  EXPECT_NEAR(*cd, sigma_cd, 1 * MPa);
  // The seed's way: the first tensile crack.
  const auto ci = crack_initiation_from_cracks(curve, 1);
  ASSERT_TRUE(ci.has_value());
  EXPECT_NEAR(*ci, sigma_ci + 1 * MPa, 1 * MPa);
  // The lab's way: crack volumetric strain beyond 1 % of the elastic one.
  // With the quadratic dilatancy that is where k (s - s_ci)^2 = 0.01 (1 -
  // nu) s / E.
  const auto ci_volumetric =
    crack_initiation_from_volumetric_strain(curve, {E, nu}, peak.index, 0.01);
  ASSERT_TRUE(ci_volumetric.has_value());
  const double k = (1 - nu) / E / (2 * (sigma_cd - sigma_ci));
  // k x^2 = 0.01 (1 - nu) (sigma_ci + x) / E, solved for x.
  const double a = k, b = -0.01 * (1 - nu) / E, c = b * sigma_ci;
  const double x = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(*ci_volumetric, sigma_ci + x, 1 * MPa);
  // A curve still compacting at its end has no reversal.
  auto rising = curve;
  for (auto &l : rising.lateral_strain)
    l = 0;
  EXPECT_FALSE(crack_damage_stress(rising, rising.size() - 1).has_value());
}

TEST(Lab, MohrCoulombFitRecoversCohesionAndFriction)
{
  const double        c = 30 * MPa, phi = 59 * M_PI / 180;
  const double        q   = (1 + std::sin(phi)) / (1 - std::sin(phi));
  const double        ucs = 2 * c * std::cos(phi) / (1 - std::sin(phi));
  std::vector<double> s3  = {0, 5 * MPa, 10 * MPa, 15 * MPa}, s1;
  for (const double s : s3)
    s1.push_back(ucs + q * s);
  const auto fit = fit_mohr_coulomb(s3, s1);
  EXPECT_NEAR(fit.cohesion, c, 1e-6 * c);
  EXPECT_NEAR(fit.friction_angle, phi, 1e-9);
  EXPECT_LT(fit.rms_residual, 1e-3);
  // Fewer than two confining stresses: a named error.
  try
    {
      fit_mohr_coulomb({5 * MPa, 5 * MPa}, {300 * MPa, 310 * MPa});
      ADD_FAILURE() << "no error";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Confining stresses"),
                std::string::npos);
    }
  EXPECT_THROW(fit_mohr_coulomb({0, 10 * MPa}, {200 * MPa, 195 * MPa}),
               InputError);
}

TEST(Lab, BrazilianStrength)
{
  // P/t = 3.6e5 N/m on a 50 mm disc: 2 P / (pi D t) = 4.584 MPa.
  EXPECT_NEAR(brazilian_strength(3.6e5, 0.05), 2 * 3.6e5 / (M_PI * 0.05), 1e-6);
}

TEST(Lab, ReadsTheStatisticsTableOfARun)
{
  // The columns the suite reads, by name, in any order; optional ones
  // (gauges, crack lengths, types) when present.
  const std::string path = ::testing::TempDir() + "statistics_lab.csv";
  std::ofstream(path)
    << "step,axial_strain,lateral_strain,axial_stress_Pa,points_intact,"
       "points_softening_tensile,points_softening_shear,"
       "points_softening_mixed,points_broken_tensile,points_broken_shear,"
       "points_broken_mixed,gauge_axial_strain,gauge_lateral_strain,"
       "crack_length_tensile_m,crack_length_shear_m,crack_length_mixed_m,"
       "cracked_points_type_1,cracked_points_type_2\n"
       "1,1e-4,2e-5,7e6,10,0,0,0,0,0,0,0.9e-4,2.1e-5,0,0,0,0,0\n"
       "2,2e-4,4e-5,14e6,7,1,1,1,0,0,0,1.9e-4,4.1e-5,1e-4,2e-4,3e-4,2,1\n";
  const auto curve = Lab::read_curve(path, false);
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_EQ(curve.axial_stress[1], 14e6);
  EXPECT_EQ(curve.tensile_cracks[1], 2.); // softening tensile + mixed
  EXPECT_EQ(curve.n_points, 10.);
  ASSERT_EQ(curve.gauge_axial_strain.size(), 2u);
  EXPECT_EQ(curve.gauge_lateral_strain[1], 4.1e-5);
  ASSERT_EQ(curve.final_crack_length.size(), 3u);
  EXPECT_EQ(curve.final_crack_length[2], 3e-4);
  ASSERT_EQ(curve.final_cracked_by_type.size(), 2u);
  // The disc's P/D becomes 2P/(pi D).
  EXPECT_NEAR(Lab::read_curve(path, true).axial_stress[1],
              2 / M_PI * 14e6,
              1e-6);
  EXPECT_THROW(Lab::read_curve(path + ".missing", false), InputError);
}

// The strength envelope over the tests that peak, when one does not: the
// fit of the others, and the report says what was left out.
TEST(Lab, MohrCoulombFitOverTheTestsThatPeak)
{
  using Kind = TestSpecification::Kind;
  const auto test =
    [](const Kind kind, const double s3, const bool peak, const double stress) {
      TestResult r;
      r.test.kind             = kind;
      r.test.confining_stress = s3 * MPa;
      r.test.name             = "t" + std::to_string(static_cast<int>(s3));
      r.peak_found            = peak;
      r.peak_stress           = stress * MPa;
      r.largest_stress        = stress * MPa;
      r.three_d               = {60e9, 0.25};
      return r;
    };
  const std::vector<TestResult> results = {test(Kind::ucs, 0, true, 200),
                                           test(Kind::biaxial, 5, false, 321),
                                           test(Kind::biaxial, 10, true, 300),
                                           test(Kind::biaxial, 15, true, 350),
                                           test(Kind::brazilian, 0, true, 12)};
  SuiteParameters               suite;
  suite.n_realizations = 1;
  const auto report_of = [&suite](const std::vector<TestResult> &tests) {
    std::ostringstream report;
    write_report(report, suite, tests, "synthetic");
    return report.str();
  };
  const auto expect_in = [](const std::string &text, const std::string &part) {
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  };
  const auto fit_line = [](const MohrCoulomb &fit) {
    std::ostringstream line;
    line << "Mohr–Coulomb fit of peak σ₁ against σ₃: c = "
         << std::setprecision(4) << fit.cohesion / MPa;
    return line.str();
  };
  // The report of @p tests states the fit through (s3, s1) with @p note.
  const auto expect_fit = [&](const std::vector<TestResult> &tests,
                              const std::vector<double>     &s3,
                              const std::vector<double>     &s1,
                              const std::string             &note) {
    const std::string text = report_of(tests);
    expect_in(text, fit_line(fit_mohr_coulomb(s3, s1)));
    expect_in(text, note);
  };
  expect_fit(results,
             {0, 10 * MPa, 15 * MPa},
             {200 * MPa, 300 * MPa, 350 * MPa},
             "over the 3 compression tests with a peak; 1 without one (up to "
             "321 MPa) left out");

  // A peak that may not be the strength (the curve climbed back and was
  // still rising) is left out of the fit while two settled confinements
  // remain, and taken (said so) when they would not.
  std::vector<TestResult> unsettled = {test(Kind::ucs, 0, true, 200),
                                       test(Kind::biaxial, 5, true, 260),
                                       test(Kind::biaxial, 10, true, 300),
                                       test(Kind::biaxial, 15, true, 500)};
  unsettled[3].peak_recovering      = true;
  expect_fit(unsettled,
             {0, 5 * MPa, 10 * MPa},
             {200 * MPa, 260 * MPa, 300 * MPa},
             "over 3 compression tests; left out as well: t15, whose peak may "
             "not be the strength");
  unsettled[1].peak_recovering = true;
  unsettled[2].peak_recovering = true;
  expect_in(report_of(unsettled),
            "including t5, t10, t15, whose peak may not be the strength (too "
            "few settled peaks without it)");

  // Peaks at one confinement only: no fit, and why.
  expect_in(report_of({test(Kind::ucs, 0, true, 200),
                       test(Kind::biaxial, 5, false, 321)}),
            "No Mohr–Coulomb fit: peaks at fewer than two confinements (no "
            "peak in 1 compression test(s), up to 321 MPa)");
}

// Mesh/Element type = auto meshes the seed's full-size specimens with
// triangles; the quick ones, and any element type the suite file names,
// are left to the suite file.
TEST(Lab, FullResolutionTestsAreMeshedWithTrianglesUnlessTheSuiteFileSays)
{
  TestSpecification test;
  test.kind = TestSpecification::Kind::ucs;
  test.name = "ucs";
  SuiteParameters suite;
  suite.final_axial_strain     = 0.01;
  suite.final_brazilian_strain = 0.01;
  suite.n_steps                = 50;
  const auto element_type      = [&]() {
    const std::string text = test_parameters(test, suite, "suite.prm", "out");
    const auto        at   = text.find("set Element type = ");
    return at == std::string::npos ?
                  std::string("(the suite file's)") :
                  text.substr(at + 19, text.find('\n', at) - at - 19);
  };
  suite.full_resolution        = false;
  suite.automatic_element_type = true;
  EXPECT_EQ(element_type(), "(the suite file's)");
  suite.full_resolution = true;
  EXPECT_EQ(element_type(), "triangle");
  test.kind = TestSpecification::Kind::brazilian;
  EXPECT_EQ(element_type(), "triangle");
  suite.automatic_element_type = false;
  EXPECT_EQ(element_type(), "(the suite file's)");
}

// A disc's stages settle to a tenth of the suite file's tolerance (which
// stage splits depends on how far the cracks before it settled,
// doc/validation.md); the compression tests keep the suite file's.
namespace
{
  /// A suite whose tests' run files the tests below read: 1 % axial strain
  /// and 1 % of the diameter in 50 stages, tolerance 1e-5.
  SuiteParameters
  suite_for_run_files()
  {
    SuiteParameters suite;
    suite.final_axial_strain     = 0.01;
    suite.final_brazilian_strain = 0.01;
    suite.n_steps                = 50;
    suite.unbalanced_tolerance   = 1e-5;
    return suite;
  }
} // namespace

TEST(Lab, TheBrazilianTestSettlesToATenthOfTheTolerance)
{
  TestSpecification test;
  test.name                  = "t";
  SuiteParameters suite      = suite_for_run_files();
  suite.unbalanced_tolerance = 2e-5;
  const auto tolerance       = [&](const TestSpecification::Kind kind) {
    test.kind              = kind;
    const std::string text = test_parameters(test, suite, "suite.prm", "out");
    const std::string key  = "set Unbalanced force tolerance = ";
    const auto        at   = text.find(key);
    EXPECT_NE(at, std::string::npos);
    return std::stod(text.substr(at + key.size()));
  };
  EXPECT_DOUBLE_EQ(tolerance(TestSpecification::Kind::brazilian), 2e-6);
  EXPECT_DOUBLE_EQ(tolerance(TestSpecification::Kind::ucs), 2e-5);
  EXPECT_DOUBLE_EQ(tolerance(TestSpecification::Kind::biaxial), 2e-5);
}

// A compression test of a suite ends once its peak is confirmed, the strain
// past it turned into the platen travel of its specimen; a disc ends at its
// split instead (doc/lab.md).
TEST(Lab, ACompressionTestEndsAtTheStrainPastItsPeak)
{
  TestSpecification test;
  test.name             = "t";
  SuiteParameters suite = suite_for_run_files();
  suite.full_resolution = true;
  const std::string key = "set Stop at displacement past the peak (mm) = ";
  const auto        past_peak = [&](const TestSpecification::Kind kind) {
    test.kind              = kind;
    const std::string text = test_parameters(test, suite, "suite.prm", "out");
    const auto        at = text.find(key);
    return at == std::string::npos ? -1. :
                                            std::stod(text.substr(at + key.size()));
  };
  suite.strain_past_peak = 6e-4;
  // The full-size specimen is 100 mm high.
  EXPECT_DOUBLE_EQ(past_peak(TestSpecification::Kind::ucs), 0.06);
  EXPECT_DOUBLE_EQ(past_peak(TestSpecification::Kind::biaxial), 0.06);
  EXPECT_EQ(past_peak(TestSpecification::Kind::brazilian), -1.);
  suite.strain_past_peak = 0.;
  EXPECT_EQ(past_peak(TestSpecification::Kind::ucs), -1.);
}

// The report says when a peak is the end of an explicit stage that stopped
// at the cycle limit: the stress of such a stage can stand above the
// quasi-static peak (doc/validation.md). The peak row of the synthetic curve
// is row 380.
TEST(Lab, APeakOutsideEquilibriumIsSaidInTheReport)
{
  SuiteParameters suite;
  suite.crack_initiation_threshold = 0.01;
  suite.ucs = true, suite.biaxial = false, suite.brazilian = false;
  TestSpecification test;
  test.kind          = TestSpecification::Kind::ucs;
  test.name          = "ucs";
  LoadingCurve curve = synthetic_curve(60e9, 0.25, 90 * MPa, 170 * MPa);
  const auto   with  = [&](const double ratio, const double platens) {
    LoadingCurve c = curve;
    c.unbalanced_ratio.assign(c.size(), 9.9e-6);
    c.platen_force_difference.assign(c.size(), 0.001);
    c.unbalanced_ratio[380]        = ratio;
    c.platen_force_difference[380] = platens;
    return measure(test, c, suite);
  };
  EXPECT_FALSE(measure(test, curve, suite).peak_in_equilibrium.has_value());
  EXPECT_TRUE(*with(9.9e-6, -0.005).peak_in_equilibrium);
  EXPECT_FALSE(*with(3e-4, 0.005).peak_in_equilibrium);   // the ratio
  EXPECT_FALSE(*with(9.9e-6, -0.02).peak_in_equilibrium); // the platens
  const TestResult   capped = with(3e-4, 0.078);
  std::ostringstream report;
  write_report(report, suite, {capped}, "explicit");
  EXPECT_NE(report.str().find("ucs: the peak is the end of a stage that did "
                              "not reach equilibrium** (unbalanced force "
                              "ratio 0.0003 against 1e-05, platen forces 7.8 "
                              "% apart against 1 %)"),
            std::string::npos)
    << report.str();
  std::ostringstream settled;
  write_report(settled, suite, {with(9.9e-6, 0.005)}, "explicit");
  EXPECT_EQ(settled.str().find("did not reach equilibrium"), std::string::npos);
}
