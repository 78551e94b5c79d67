// The interface law, point by point, against the seed's equations and the
// closed-form results of ../shared/docs/numerics-notes.md (sections 1 and 5).
#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/cohesive_law/point_driver.h>
#include <grainczm/cohesive_law/softening_function.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace grainczm::CohesiveLaw;
using Tensor2 = dealii::Tensor<1, 2>;

namespace
{
  constexpr double MPa = 1e6;

  // Interface type 1 of Table 3 with G_Ic of K-feldspar (K_Ic^2/E).
  InterfaceProperties
  type_1(const SofteningLengthRule rule = SofteningLengthRule::paper)
  {
    InterfaceProperties p;
    p.normal_stiffness            = 2.3e14;
    p.shear_stiffness             = 0.65 * 2.3e14;
    p.tensile_strength            = 35 * MPa;
    p.cohesion                    = 110 * MPa;
    p.friction_angle              = 62 * M_PI / 180;
    p.residual_cohesion           = 0;
    p.residual_friction_angle     = 5 * M_PI / 180;
    p.mode_I_energy               = 4.18e6 * 4.18e6 / 69.8e9;
    p.mode_II_energy              = 2 * p.mode_I_energy;
    p.maximum_closure             = 5e-6;
    p.closure_linearization_ratio = 0.95;
    p.softening_length_rule       = rule;
    return p;
  }

  Tensor2
  jump(const double u, const double s)
  {
    Tensor2 t;
    t[0] = u;
    t[1] = s;
    return t;
  }

  // Closure at which the Bandis law carries sigma (below the linear part).
  double
  closure_for(const InterfaceProperties &p, const double sigma)
  {
    return sigma / (p.normal_stiffness + sigma / p.maximum_closure);
  }

  // A committed history reached by driving the point along a path.
  History<2>
  history_after(const Law<2> &law, const std::vector<Tensor2> &path)
  {
    PointDriver<2> driver(law);
    for (const auto &target : path)
      driver.move_to(target, 200);
    return driver.history();
  }
} // namespace

TEST(SofteningFunction, EndValuesSlopeAndIntegral)
{
  EXPECT_NEAR(SofteningFunction::chi(0.), 1., 1e-14);
  EXPECT_NEAR(SofteningFunction::chi(1.), 0., 1e-14);
  // chi'(0) = 0 makes the traction C1 at the peak.
  const double h = 1e-8;
  EXPECT_NEAR((SofteningFunction::chi(h) - 1.) / h, 0., 1e-5);
  // Simpson's rule, 2*10^4 intervals: error far below the 1e-5 asked.
  const unsigned int n   = 20000;
  double             sum = 0;
  for (unsigned int i = 0; i <= n; ++i)
    {
      const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += weight * SofteningFunction::chi(static_cast<double>(i) / n);
    }
  EXPECT_NEAR(sum / (3. * n), 0.386307, 1e-5);
  EXPECT_NEAR(sum / (3. * n), SofteningFunction::integral, 1e-6);
  // Tabulated samples of the numerics notes (3 digits given there).
  EXPECT_NEAR(SofteningFunction::chi(0.1), 0.878, 1e-3);
  EXPECT_NEAR(SofteningFunction::chi(0.5), 0.304, 1e-3);
  EXPECT_NEAR(SofteningFunction::chi(0.9), 0.061, 1e-3);
}

TEST(CohesiveLaw, PeakAtUpWithZeroSlope)
{
  const auto   p = type_1();
  const Law<2> law(p);
  const double u_p  = p.peak_opening();
  const auto   peak = law.evaluate(jump(u_p, 0.), History<2>());
  EXPECT_NEAR(peak.traction[0], p.tensile_strength, 1e-9 * p.tensile_strength);
  EXPECT_NEAR(u_p,
              std::exp(1.) * p.tensile_strength / p.normal_stiffness,
              1e-20);
  // Slope on both sides of the peak, relative to the initial stiffness.
  for (const double side : {-1e-6, 1e-6})
    {
      const auto r = law.evaluate(jump(u_p * (1 + side), 0.), History<2>());
      EXPECT_LT(std::abs(r.tangent[0][0]), 1e-5 * p.normal_stiffness);
    }
  EXPECT_NEAR(law.evaluate(jump(0., 0.), History<2>()).tangent[0][0],
              p.normal_stiffness,
              1e-9 * p.normal_stiffness);
}

TEST(CohesiveLaw, TractionContinuousAcrossBranches)
{
  const auto   p = type_1();
  const Law<2> law(p);
  const double u_p   = p.peak_opening();
  const double u_res = u_p + p.mode_I_softening_length();
  const double w_lin = p.closure_linearization_ratio * p.maximum_closure;
  const double s_p0  = p.peak_slip(0.);
  const double eps   = 1e-9;
  const auto   check = [&](const Tensor2 &at, const Tensor2 &direction) {
    const auto below = law.evaluate(at - eps * direction, History<2>());
    const auto above = law.evaluate(at + eps * direction, History<2>());
    EXPECT_LT((below.traction - above.traction).norm(),
              1e-5 * p.tensile_strength)
      << "at jump " << at;
  };
  const Tensor2 normal = jump(1e-6, 0.), tangential = jump(0., 1e-6);
  check(jump(u_p, 0.), normal);             // pre-peak -> softening, eq. (4)
  check(jump(u_res, 0.), normal);           // softening -> broken
  check(jump(0., 0.), normal);              // tension -> Bandis closure
  check(jump(-w_lin, 0.), normal);          // Bandis -> linear continuation
  check(jump(0., s_p0), tangential);        // shear pre-peak -> softening
  check(jump(0.3 * u_p, s_p0), tangential); // mixed, shear first
  check(jump(-closure_for(p, 20 * MPa), p.peak_slip(20 * MPa)), tangential);

  // Loading -> unloading switch: the same jump evaluated with the history
  // reached there gives the same traction as on the envelope.
  const Tensor2 turn =
    jump(u_p + 0.2 * p.mode_I_softening_length(), 0.3 * s_p0);
  const History<2> at_turn  = history_after(law, {turn});
  const auto       envelope = law.evaluate(turn, History<2>());
  const auto       inside   = law.evaluate(turn * (1 - 1e-9), at_turn);
  EXPECT_LT((envelope.traction - inside.traction).norm(),
            1e-5 * p.tensile_strength);
}

class WorkToSeparation : public ::testing::TestWithParam<SofteningLengthRule>
{};

TEST_P(WorkToSeparation, ModeIMatchesClosedForm)
{
  const auto     p = type_1(GetParam());
  const Law<2>   law(p);
  const double   f_t = p.tensile_strength, k = p.normal_stiffness;
  const double   u_p = p.peak_opening(), L = p.mode_I_softening_length();
  PointDriver<2> driver(law);
  driver.move_to(jump(u_p, 0.), 20000);
  const double pre_peak_work = driver.records().back().work;
  driver.move_to(jump(1.5 * (u_p + L), 0.), 40000);
  const double total_work = driver.records().back().work;

  const double pre_peak = (std::exp(2.) - 2 * std::exp(1.)) * f_t * f_t / k;
  EXPECT_NEAR(pre_peak, 1.9525 * f_t * f_t / k, 1e-4 * pre_peak);
  EXPECT_NEAR(pre_peak_work, pre_peak, 1e-3 * pre_peak);
  const double expected = pre_peak + 0.386307 * f_t * L;
  EXPECT_NEAR(total_work, expected, 1e-3 * expected);

  // Softening work: 1.159 G with eq. (13), G with the energy-consistent rule.
  const double softening_work = total_work - pre_peak_work;
  const double factor =
    GetParam() == SofteningLengthRule::paper ? 3 * 0.386307 : 1.;
  EXPECT_NEAR(softening_work, factor * p.mode_I_energy, 1e-3 * p.mode_I_energy);
  // Fully separated: no traction, crack state broken tensile.
  EXPECT_EQ(driver.records().back().traction[0], 0.);
  EXPECT_EQ(driver.history().crack_state(), CrackState::broken_tensile);
}

INSTANTIATE_TEST_SUITE_P(
  BothRules,
  WorkToSeparation,
  ::testing::Values(SofteningLengthRule::paper,
                    SofteningLengthRule::energy_consistent));

TEST(CohesiveLaw, ModeIIUnderConstantCompression)
{
  const auto   p = type_1();
  const Law<2> law(p);
  for (const double sigma_n : {10 * MPa, 50 * MPa})
    {
      const double   w = closure_for(p, sigma_n);
      PointDriver<2> driver(law);
      driver.move_to(jump(-w, 0.), 100);
      EXPECT_NEAR(-driver.records().back().traction[0],
                  sigma_n,
                  1e-9 * sigma_n);
      const double s_res =
        p.peak_slip(sigma_n) + p.mode_II_softening_length(sigma_n);
      driver.move_to(jump(-w, 1.5 * s_res), 30000);
      double peak = 0;
      for (const auto &r : driver.records())
        peak = std::max(peak, r.traction[1]);
      const double f_sh = p.cohesion + sigma_n * std::tan(p.friction_angle);
      EXPECT_NEAR(peak, f_sh, 1e-4 * f_sh) << "sigma_n = " << sigma_n;
      const double f_res = sigma_n * std::tan(p.residual_friction_angle);
      EXPECT_NEAR(driver.records().back().traction[1], f_res, 1e-9 * f_sh);
      EXPECT_EQ(driver.history().crack_state(), CrackState::broken_shear);
      // Normal stress unchanged by the shear damage (Bandis before and after).
      EXPECT_NEAR(-driver.records().back().traction[0],
                  sigma_n,
                  1e-9 * sigma_n);
    }
}

// Numerics notes section 1: on a path proportional in (D_I, D_II) at angle
// theta, both modes past their peaks, the softening branch dissipates
// G_I cos(theta) + G_II sin(theta) with the energy-consistent length (exact
// here: in tension f_sh is constant past u_p and f_res = 0).
TEST(CohesiveLaw, ProportionalMixedModeDissipation)
{
  const auto   p = type_1(SofteningLengthRule::energy_consistent);
  const Law<2> law(p);
  const double u_p = p.peak_opening(), L_I = p.mode_I_softening_length();
  const double sigma_cutoff = -p.tensile_strength;
  const double s_p          = p.peak_slip(sigma_cutoff);
  const double L_II         = p.mode_II_softening_length(sigma_cutoff);
  for (const double theta : {M_PI / 6, M_PI / 4, M_PI / 3})
    {
      PointDriver<2> driver(law);
      driver.move_to(jump(u_p, 0.), 2000);  // to the tensile peak
      driver.move_to(jump(u_p, s_p), 2000); // to the shear peak, in tension
      ASSERT_LT(driver.history().max_damage, 1e-12); // at both peaks
      const double before = driver.records().back().work;
      driver.move_to(jump(u_p + 1.2 * L_I * std::cos(theta),
                          s_p + 1.2 * L_II * std::sin(theta)),
                     40000);
      const double softening = driver.records().back().work - before;
      const double expected =
        p.mode_I_energy * std::cos(theta) + p.mode_II_energy * std::sin(theta);
      EXPECT_NEAR(softening, expected, 1e-3 * expected) << "theta " << theta;
      EXPECT_EQ(driver.history().crack_state(), CrackState::broken_mixed);
    }
}

TEST(CohesiveLaw, UnloadReloadFollowsSecantAndDamageStays)
{
  const auto       p = type_1();
  const Law<2>     law(p);
  const double     u_p = p.peak_opening(), L = p.mode_I_softening_length();
  const double     D_turn = 0.3, u_turn = u_p + D_turn * L;
  const History<2> turned = history_after(law, {jump(u_turn, 0.)});
  EXPECT_NEAR(turned.max_damage, D_turn, 1e-12);
  const double sigma_turn = SofteningFunction::chi(D_turn) * p.tensile_strength;
  for (const double fraction : {0.9, 0.5, 0.1})
    {
      const auto r = law.evaluate(jump(fraction * u_turn, 0.), turned);
      EXPECT_NEAR(r.traction[0], fraction * sigma_turn, 1e-9 * sigma_turn);
      EXPECT_NEAR(r.tangent[0][0],
                  sigma_turn / u_turn,
                  1e-9 * sigma_turn / u_turn);
      EXPECT_EQ(r.history.max_damage, D_turn);
    }
  // Unload to zero, reload beyond: back on the monotonic envelope.
  PointDriver<2> cycle(law), monotonic(law);
  cycle.move_to(jump(u_turn, 0.), 500);
  cycle.move_to(jump(0., 0.), 500);
  EXPECT_EQ(cycle.history().max_damage, D_turn);
  cycle.move_to(jump(u_turn + 0.2 * L, 0.), 1000);
  monotonic.move_to(jump(u_turn + 0.2 * L, 0.), 1000);
  EXPECT_NEAR(cycle.records().back().traction[0],
              monotonic.records().back().traction[0],
              1e-9 * p.tensile_strength);
}

TEST(CohesiveLaw, DamageNeverDecreasesOnRandomPaths)
{
  const auto                             p = type_1();
  const Law<2>                           law(p);
  std::mt19937                           random(42);
  std::uniform_real_distribution<double> du(-0.6, 1.0), ds(-1.0, 1.0);
  History<2>                             history;
  Tensor2                                current;
  for (unsigned int step = 0; step < 20000; ++step)
    {
      current[0] += du(random) * 0.05 * p.peak_opening();
      current[1] += ds(random) * 0.05 * p.peak_slip(0.);
      History<2> updated;
      law.traction(current, history, updated);
      ASSERT_GE(updated.max_damage, history.max_damage);
      ASSERT_LE(updated.max_damage, 1.);
      history = updated;
    }
  EXPECT_GT(history.max_damage, 0.);
}

TEST(CohesiveLaw, CrackStateTaggedByMode)
{
  const auto   p = type_1();
  const Law<2> law(p);
  const double u_p = p.peak_opening(), s_p = p.peak_slip(0.);
  EXPECT_EQ(history_after(law, {jump(0.5 * u_p, 0.5 * s_p)}).crack_state(),
            CrackState::intact);
  EXPECT_EQ(history_after(law, {jump(2 * u_p, 0.)}).crack_state(),
            CrackState::softening_tensile);
  EXPECT_EQ(history_after(law, {jump(0., 2 * s_p)}).crack_state(),
            CrackState::softening_shear);
  EXPECT_EQ(history_after(law, {jump(2 * u_p, 2 * s_p)}).crack_state(),
            CrackState::softening_mixed);
  EXPECT_EQ(history_after(law, {jump(0., 100 * s_p)}).crack_state(),
            CrackState::broken_shear);
}

// The consistent tangent against central finite differences of the traction,
// on every branch, with the committed history held fixed.
TEST(CohesiveLaw, TangentMatchesFiniteDifferences)
{
  for (const auto rule :
       {SofteningLengthRule::paper, SofteningLengthRule::energy_consistent})
    {
      auto p              = type_1(rule);
      p.residual_cohesion = 2 * MPa; // exercise friction in tension as well
      const Law<2> law(p);
      const double u_p = p.peak_opening(), L = p.mode_I_softening_length();
      const double s_p   = p.peak_slip(0.);
      const double w20   = closure_for(p, 20 * MPa);
      const double w_lin = p.closure_linearization_ratio * p.maximum_closure;

      struct Case
      {
        const char          *name;
        Tensor2              at;
        std::vector<Tensor2> history_path;
      };
      const std::vector<Case> cases = {
        {"pre-peak tension + shear", jump(0.4 * u_p, 0.3 * s_p), {}},
        {"pre-peak compression + shear", jump(-0.5 * w20, 0.4 * s_p), {}},
        {"Bandis linear continuation", jump(-1.1 * w_lin, 0.2 * s_p), {}},
        {"softening tensile", jump(u_p + 0.3 * L, 0.1 * s_p), {}},
        {"softening mixed", jump(u_p + 0.2 * L, 2 * s_p), {}},
        {"softening shear in compression", jump(-w20, 3 * s_p), {}},
        {"secant mode I",
         jump(u_p + 0.1 * L, 0.05 * s_p),
         {jump(u_p + 0.4 * L, 0.)}},
        {"secant mode II",
         jump(-0.1 * w20, 2 * s_p),
         {jump(-0.1 * w20, 4 * s_p)}},
        {"secant mixed",
         jump(u_p + 0.05 * L, 2.5 * s_p),
         {jump(u_p + 0.3 * L, 4 * s_p)}},
        {"friction sliding, broken",
         jump(-w20, 60 * s_p),
         {jump(-w20, 50 * s_p)}},
        {"friction sticking, damaged",
         jump(-w20, 7.9995 * s_p),
         {jump(-w20, 8 * s_p)}}};

      for (const auto &c : cases)
        {
          const History<2> committed = history_after(law, c.history_path);
          const auto       response  = law.evaluate(c.at, committed);
          double           scale     = 0;
          for (unsigned int i = 0; i < 2; ++i)
            for (unsigned int j = 0; j < 2; ++j)
              scale = std::max(scale, std::abs(response.tangent[i][j]));
          for (unsigned int j = 0; j < 2; ++j)
            {
              const double h    = 1e-7 * (j == 0 ? u_p : s_p);
              Tensor2      plus = c.at, minus = c.at;
              plus[j] += h;
              minus[j] -= h;
              History<2> ignored;
              const auto t_plus  = law.traction(plus, committed, ignored);
              const auto t_minus = law.traction(minus, committed, ignored);
              for (unsigned int i = 0; i < 2; ++i)
                {
                  const double fd = (t_plus[i] - t_minus[i]) / (2 * h);
                  EXPECT_LT(std::abs(fd - response.tangent[i][j]), 1e-6 * scale)
                    << c.name << ", K[" << i << "][" << j
                    << "] = " << response.tangent[i][j] << ", FD " << fd;
                }
            }
        }
    }
}

TEST(CohesiveLaw, ThreeDimensionalShearIsIsotropicInThePlane)
{
  const auto           p = type_1();
  const Law<2>         law2(p);
  const Law<3>         law3(p);
  const double         s = 2.5 * p.peak_slip(0.), u = 0.2 * p.peak_opening();
  dealii::Tensor<1, 3> j3;
  j3[0]         = u;
  j3[1]         = s * std::cos(0.7);
  j3[2]         = s * std::sin(0.7);
  const auto r2 = law2.evaluate(jump(u, s), History<2>());
  const auto r3 = law3.evaluate(j3, History<3>());
  EXPECT_NEAR(r3.traction[0], r2.traction[0], 1e-9 * p.tensile_strength);
  EXPECT_NEAR(std::hypot(r3.traction[1], r3.traction[2]),
              r2.traction[1],
              1e-9 * p.cohesion);
  EXPECT_NEAR(r3.traction[1] * std::sin(0.7) - r3.traction[2] * std::cos(0.7),
              0.,
              1e-9 * p.cohesion); // parallel to the slip
  EXPECT_NEAR(r3.damage, r2.damage, 1e-12);
}

TEST(CohesiveLaw, StoredEnergyIsWhatUnloadingGivesBack)
{
  // A damaged point: the energy it stores is what the traction gives back
  // on the way to zero jump (secant in opening, Bandis in closure, the
  // elastic part of the friction spring in shear), and its gradient is the
  // derivative (automatic differentiation against finite differences).
  const auto       p = type_1();
  const Law<2>     law(p);
  const double     u_p = p.peak_opening(), L = p.mode_I_softening_length();
  const History<2> damaged    = history_after(law, {jump(u_p + 0.3 * L, 0.)});
  const auto       given_back = [&](const Tensor2 &from) {
    // Midpoint rule along the straight line back to zero jump.
    const unsigned int n   = 20000;
    double             sum = 0.;
    for (unsigned int i = 0; i < n; ++i)
      {
        const Tensor2 at = (1. - (i + 0.5) / n) * from;
        History<2>    ignored;
        sum += law.traction(at, damaged, ignored) * (from / n);
      }
    return sum;
  };
  const double closed = closure_for(p, 60 * MPa);
  for (const Tensor2 &at : {jump(0.5 * (u_p + 0.3 * L), 0.),
                            jump(-closed, 0.),
                            jump(-closed, 0.2 * u_p)})
    {
      const auto r = law.evaluate(at, damaged);
      // Shear unloading at constant closure: the friction spring's part
      // unloads elastically, so the check holds where the path is elastic.
      if (at[1] == 0.)
        {
          EXPECT_NEAR(r.stored_energy,
                      given_back(at),
                      1e-6 * std::abs(r.stored_energy));
        }
      for (unsigned int c = 0; c < 2; ++c)
        {
          const double h     = 1e-6 * (std::abs(at[c]) + u_p);
          Tensor2      plus  = at;
          Tensor2      minus = at;
          plus[c] += h;
          minus[c] -= h;
          const double derivative =
            (law.evaluate(plus, damaged).stored_energy -
             law.evaluate(minus, damaged).stored_energy) /
            (2 * h);
          EXPECT_NEAR(r.stored_energy_gradient[c],
                      derivative,
                      1e-5 * (std::abs(derivative) + p.tensile_strength));
        }
    }
}

// IMPL-EX (held damage): the secant of the held damage, never softening.
TEST(CohesiveLaw, HeldDamageIsTheSecantOfThatDamage)
{
  const auto   p = type_1();
  const Law<2> law(p);
  const double f_t = p.tensile_strength, u_p = p.peak_opening();
  const double L_I = p.mode_I_softening_length();

  // Intact and below the peak: the pre-peak envelope itself.
  const Tensor2 pre_peak = jump(0.6 * u_p, 0.);
  const auto    intact   = law.evaluate(pre_peak, History<2>());
  const auto held_0 = law.evaluate_with_held_damage(pre_peak, History<2>(), 0.);
  EXPECT_DOUBLE_EQ(held_0.traction[0], intact.traction[0]);
  EXPECT_DOUBLE_EQ(held_0.tangent[0][0], intact.tangent[0][0]);

  // Intact beyond the peak with no damage held: the secant through the
  // peak, sigma = f_t u / u_p, above the strength (the step's error, which
  // the implicit update at commit corrects).
  const auto beyond =
    law.evaluate_with_held_damage(jump(1.5 * u_p, 0.), History<2>(), 0.);
  EXPECT_NEAR(beyond.traction[0], 1.5 * f_t, 1e-9 * f_t);
  EXPECT_NEAR(beyond.tangent[0][0], f_t / u_p, 1e-9 * f_t / u_p);
  EXPECT_EQ(beyond.history.max_damage, 0.); // the damage is not integrated

  // Damage 0.3 committed: held at it, inside the surface, the law unloads
  // along the same secant as without holding.
  const Tensor2    turn    = jump(u_p + 0.3 * L_I, 0.);
  const History<2> damaged = history_after(law, {turn});
  ASSERT_NEAR(damaged.max_damage, 0.3, 1e-6);
  const Tensor2 inside = 0.7 * turn;
  const auto    free   = law.evaluate(inside, damaged);
  const auto    held =
    law.evaluate_with_held_damage(inside, damaged, damaged.max_damage);
  EXPECT_NEAR(held.traction[0], free.traction[0], 1e-9 * f_t);
  EXPECT_NEAR(held.tangent[0][0], free.tangent[0][0], 1e-9 * f_t / u_p);

  // Held at 0.5 and opened beyond the 0.5 surface: still the secant of
  // 0.5, chi(0.5) f_t u / (u_p + 0.5 L_I), linear in the opening; the
  // implicit law there softens.
  const double D = 0.5;
  const double u = u_p + 0.8 * L_I;
  const auto   r = law.evaluate_with_held_damage(jump(u, 0.), damaged, D);
  const double k = SofteningFunction::chi(D) * f_t / (u_p + D * L_I);
  EXPECT_NEAR(r.traction[0], k * u, 1e-9 * f_t);
  EXPECT_NEAR(r.tangent[0][0], k, 1e-9 * k);
  EXPECT_LT(law.evaluate(jump(u, 0.), damaged).tangent[0][0], 0.);
  EXPECT_NEAR(r.damage, D, 1e-15);
  EXPECT_EQ(r.history.max_damage, damaged.max_damage);

  // A held damage below the committed one is the committed one.
  const auto low = law.evaluate_with_held_damage(inside, damaged, 0.1);
  EXPECT_NEAR(low.traction[0], free.traction[0], 1e-9 * f_t);

  // Shear beyond the peak under compression: the secant is stiffening,
  // not softening, in the slip (positive tangent).
  const double closure = closure_for(p, 10 * MPa);
  const double s_p     = p.peak_slip(10 * MPa);
  const auto   shear =
    law.evaluate_with_held_damage(jump(-closure, 2 * s_p), History<2>(), 0.);
  EXPECT_GT(shear.tangent[1][1], 0.);
  EXPECT_GT(shear.traction[1], 0.);
}
