// Path following against closed forms: a bar with one cohesive interface,
// longer than its snap-back length, pulled apart. Displacement control
// cannot pass the vertical tangent; dissipation control (alone and
// switched to automatically) traces u = sigma L / E' + w(sigma) through the
// snap-back to full separation, and the energy it dissipates is the law's
// work to separation. Also: the platen load vector against a finite
// difference, bad parameters, and the direct solver's reuse of its
// analysis.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/cohesive_law/softening_function.h>
#include <grainczm/solvers/direct_solver.h>
#include <grainczm/solvers/path_following.h>

#include "model_fixtures.h"
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace grainczm;
using namespace grainczm::test_fixtures;
using Constraint = Solvers::PathFollowingParameters::Constraint;

namespace
{
  // A 1 x 2 mm bar of two square grains of one mineral, one interface
  // across it at mid-height, frictionless platens: uniaxial stress.
  // f_t = 50 MPa, k_n = 2.3e14 Pa/m.
  constexpr double a = 1e-3, f_t = 50e6, k_n = 2.3e14;

  // (e^2 - 2e) f_t^2 / k_n is the exponential pre-peak's work (notes 1).
  constexpr double
  euler_e2_minus_2e()
  {
    return 2.718281828459045 * 2.718281828459045 - 2 * 2.718281828459045;
  }

  struct BarRun
  {
    std::vector<double> end_displacement, stress, opening, step_dissipation,
      step_release, path_increment;
    std::vector<Constraint> constraint;
    double                  dissipated = 0., work_to_separation = 0.;
    /// What relaxation steps' dashpots dissipated, how many steps relaxed,
    /// and the work the platens did [J/m].
    double            relaxation_dissipation = 0., external_work = 0.;
    unsigned int      relaxation_steps = 0;
    std::vector<bool> relaxing;
    bool              finished = false;
  };

  BarRun
  pull_bar(const Solvers::PathFollowingParameters &parameters,
           const double                            total_pull,
           const unsigned int                      max_steps)
  {
    Specimen    bar(1, 2, a, rock(k_n * 1e-9, f_t * 1e-6));
    const auto &properties = bar.materials.interface_properties(1);
    BarRun      run;
    run.work_to_separation = a * ((euler_e2_minus_2e()) * f_t * f_t / k_n +
                                  CohesiveLaw::SofteningFunction::integral *
                                    f_t * properties.mode_I_softening_length());
    const double              increment = -2e-7;
    Solvers::PathFollowing<2> solver(
      *bar.model, newton_parameters(1e-10, 25), parameters, increment, 4);
    for (unsigned int step = 0; step < max_steps; ++step)
      {
        const auto result = solver.advance(bar.u);
        if (!result.converged)
          {
            std::cout << "stopped: " << result.notes;
            break;
          }
        run.end_displacement.push_back(-result.load_factor);
        run.stress.push_back(-bar.model->top_reaction() / a);
        // Every interface point carries the same opening (uniform stress).
        double opening = 0.;
        for (const auto &point : bar.model->interface_points())
          if (point.owned)
            opening = point.committed_jump[0];
        run.opening.push_back(opening);
        run.step_dissipation.push_back(result.dissipation);
        run.step_release.push_back(result.energy_release);
        run.path_increment.push_back(result.path_increment);
        run.constraint.push_back(result.constraint);
        run.relaxation_dissipation += result.relaxation_dissipation;
        run.relaxing.push_back(result.relaxation_factor > 0);
        if (result.relaxation_factor > 0)
          ++run.relaxation_steps;
        if (-result.load_factor >= total_pull)
          {
            run.finished = true;
            break;
          }
      }
    run.dissipated    = bar.model->dissipated_energy();
    run.external_work = bar.model->external_work();
    return run;
  }

} // namespace

namespace
{
  // The closed form at crack opening w: the law's normal traction and the
  // end displacement sigma L / E' + w.
  struct Analytic
  {
    double u_p, L_I;
    double
    stress(const double w) const
    {
      if (w <= u_p)
        return k_n * w * std::exp(-w / u_p);
      const double damage = std::min(1., (w - u_p) / L_I);
      return f_t * CohesiveLaw::SofteningFunction::chi(damage);
    }
    double
    end_displacement(const double w) const
    {
      return stress(w) * 2 * a / E_plane + w;
    }
  };

  Analytic
  analytic()
  {
    const auto  materials  = rock(k_n * 1e-9, f_t * 1e-6);
    const auto &properties = materials.interface_properties(1);
    return {properties.peak_opening(), properties.mode_I_softening_length()};
  }

  // Checks every step of a run against the closed form at its opening;
  // returns the largest errors in stress (of f_t) and in end displacement.
  std::pair<double, double>
  compare_with_closed_form(const BarRun &run)
  {
    const Analytic closed       = analytic();
    double         stress_error = 0., displacement_error = 0.;
    for (unsigned int i = 0; i < run.stress.size(); ++i)
      {
        const double w = run.opening[i];
        stress_error =
          std::max(stress_error,
                   std::abs(run.stress[i] - closed.stress(w)) / f_t);
        displacement_error = std::max(displacement_error,
                                      std::abs(run.end_displacement[i] -
                                               closed.end_displacement(w)) /
                                        closed.end_displacement(w));
      }
    return {stress_error, displacement_error};
  }

  // Whether the run went back on itself: the end displacement decreased
  // while the stress fell (the snap-back branch).
  bool
  traced_snap_back(const BarRun &run)
  {
    for (unsigned int i = 1; i < run.stress.size(); ++i)
      if (run.end_displacement[i] < run.end_displacement[i - 1] - 1e-12 &&
          run.stress[i] < run.stress[i - 1])
        return true;
    return false;
  }
} // namespace

TEST(PathFollowing, TheBarSnapsBack)
{
  // L = 2 mm against the snap-back length 1.2688 E' G / f_t^2.
  const auto   materials  = rock(k_n * 1e-9, f_t * 1e-6);
  const auto  &properties = materials.interface_properties(1);
  const double snap_back_length =
    E_plane / (2.0402 * f_t / properties.mode_I_softening_length());
  std::cout << "snap-back length " << snap_back_length << " m, bar " << 2 * a
            << " m" << std::endl;
  EXPECT_GT(2 * a, 2 * snap_back_length);
}

TEST(PathFollowing, DisplacementControlStopsAtTheVerticalTangent)
{
  Solvers::PathFollowingParameters parameters;
  parameters.constraint = Constraint::displacement;
  const BarRun run      = pull_bar(parameters, 2e-5, 200);
  ASSERT_FALSE(run.finished);
  ASSERT_FALSE(run.stress.empty());
  const double last = run.stress.back();
  std::cout << "stopped at " << last * 1e-6 << " MPa after "
            << run.stress.size() << " steps" << std::endl;
  // It stops near the peak (the tangent is vertical just past it) and every
  // step so far is on the closed form.
  EXPECT_GT(last, 0.95 * f_t);
  const auto [stress_error, displacement_error] = compare_with_closed_form(run);
  EXPECT_LT(stress_error, 1e-6);
  EXPECT_LT(displacement_error, 1e-6);
}

TEST(PathFollowing, AutomaticSwitchTracesTheSnapBackAndDissipatesTheLawsWork)
{
  Solvers::PathFollowingParameters parameters;
  parameters.constraint          = Constraint::automatic;
  const double work              = analytic().L_I * f_t * 0.386307 * a;
  parameters.maximum_dissipation = work / 40;
  const BarRun run               = pull_bar(parameters, 2e-5, 400);
  ASSERT_TRUE(run.finished);
  EXPECT_TRUE(traced_snap_back(run));
  unsigned int n_dissipation = 0;
  double       summed = 0., released = 0.;
  for (unsigned int i = 0; i < run.stress.size(); ++i)
    {
      summed += run.step_dissipation[i];
      released += run.step_release[i];
      if (run.constraint[i] == Constraint::dissipation)
        {
          ++n_dissipation;
          // The constraint holds: each step releases what it prescribes.
          EXPECT_NEAR(run.step_release[i],
                      run.path_increment[i],
                      1e-5 * run.path_increment[i]);
        }
    }
  const auto [stress_error, displacement_error] = compare_with_closed_form(run);
  std::cout << run.stress.size() << " steps, " << n_dissipation
            << " under dissipation control; largest error in stress "
            << stress_error << " f_t, in end displacement "
            << displacement_error << "; dissipated " << run.dissipated
            << " J/m, summed over the steps " << summed << ", released "
            << released << ", law's work to separation "
            << run.work_to_separation << std::endl;
  EXPECT_GT(n_dissipation, 20u);
  EXPECT_LT(stress_error, 0.01);
  EXPECT_LT(displacement_error, 0.01);
  // Energy: the steps add up to the interfaces' dissipated energy, and that
  // is the law's work to full separation (all of it: a broken interface
  // stores nothing).
  EXPECT_NEAR(summed, run.dissipated, 0.01 * run.dissipated);
  // Broken, the interface holds nothing: all the energy the constraint
  // measured was dissipated.
  EXPECT_NEAR(released, run.dissipated, 0.01 * run.dissipated);
  EXPECT_NEAR(run.dissipated,
              run.work_to_separation,
              0.01 * run.work_to_separation);
  EXPECT_LT(std::abs(run.stress.back()), 1e-6 * f_t);
}

// IMPL-EX: displacement control with the damage held at its extrapolation
// goes through the snap-back of the bar: the stress drops to zero at a
// nearly fixed end, as a dynamic solver would see it (there is no
// equilibrium on the law in between). Before the peak it is the closed
// form; the peak overshoots f_t by the scheme's error, which shrinks with
// the damage increment per step; the interface dissipates the law's work
// to separation.
TEST(PathFollowing, ImplExCrossesTheSnapBackAndDissipatesTheLawsWork)
{
  std::vector<double> overshoots;
  for (const double target : {0.05, 0.025})
    {
      Solvers::PathFollowingParameters parameters;
      parameters.constraint = Constraint::displacement;
      parameters.damage_integration =
        Solvers::PathFollowingParameters::DamageIntegration::impl_ex;
      parameters.target_step_error = target;
      // Without relaxation: the shortest steps carry the drop.
      parameters.relaxation_factor = 0.;
      const BarRun run             = pull_bar(parameters, 2e-5, 1000);
      ASSERT_TRUE(run.finished) << "target " << target;

      // The pre-peak steps (opening below u_p) against the closed form.
      const Analytic closed = analytic();
      BarRun         pre_peak;
      unsigned int   peak = 0;
      for (unsigned int i = 0; i < run.stress.size(); ++i)
        {
          if (run.stress[i] > run.stress[peak])
            peak = i;
          if (run.opening[i] <= closed.u_p)
            {
              pre_peak.stress.push_back(run.stress[i]);
              pre_peak.opening.push_back(run.opening[i]);
              pre_peak.end_displacement.push_back(run.end_displacement[i]);
            }
        }
      ASSERT_GT(pre_peak.stress.size(), 5u);
      const auto [stress_error, displacement_error] =
        compare_with_closed_form(pre_peak);
      EXPECT_LT(stress_error, 1e-6);
      EXPECT_LT(displacement_error, 1e-6);

      // The drop: from the peak to no stress, the end moves by less than
      // 1 % of where the peak was.
      unsigned int broken = peak;
      while (broken < run.stress.size() && run.stress[broken] > 1e-6 * f_t)
        ++broken;
      ASSERT_LT(broken, run.stress.size());
      const double drop_motion =
        run.end_displacement[broken] - run.end_displacement[peak];
      const double overshoot = run.stress[peak] / f_t - 1;
      std::cout << "Target step error " << target << ": " << run.stress.size()
                << " steps; peak " << run.stress[peak] / f_t
                << " f_t; the stress falls to zero in " << broken - peak
                << " steps while the end moves by " << drop_motion
                << " m; dissipated " << run.dissipated << " J/m against the "
                << "law's " << run.work_to_separation << std::endl;
      overshoots.push_back(overshoot);
      EXPECT_GT(overshoot, -1e-3);
      EXPECT_LT(overshoot, 2 * target);
      EXPECT_LT(drop_motion, 0.01 * run.end_displacement[peak]);
      EXPECT_NEAR(run.dissipated,
                  run.work_to_separation,
                  0.01 * run.work_to_separation);
      EXPECT_LT(std::abs(run.stress.back()), 1e-6 * f_t);
    }
  // Halving the damage increment per step shrinks the error of the peak.
  EXPECT_LT(overshoots[1], 0.75 * overshoots[0]);
}

namespace
{
  /// What a bar run that relaxed over its snap-back holds at its peak
  /// sigma_p (sigma_p^2 / (2 E') in its volume 2a x a and the pre-peak's
  /// work in the crack), what of it the law does not take (released), what
  /// the platen adds while the bar relaxes (at most sigma_p a times the
  /// platen's motion then), and how far the platen work is from the
  /// interfaces' and the relaxation's.
  struct SnapBackEnergy
  {
    double       sigma_p = 0., released = 0., added = 0., balance_error = 0.;
    unsigned int peak = 0, first_relaxing = 0;
  };

  SnapBackEnergy
  snap_back_energy(const BarRun &run)
  {
    SnapBackEnergy energy;
    unsigned int   last_relaxing = 0;
    for (unsigned int i = 0; i < run.stress.size(); ++i)
      {
        if (run.stress[i] > run.stress[energy.peak])
          energy.peak = i;
        if (run.relaxing[i])
          {
            if (energy.first_relaxing == 0)
              energy.first_relaxing = i;
            last_relaxing = i;
          }
      }
    energy.sigma_p = run.stress[energy.peak];
    const double held =
      a * (energy.sigma_p * energy.sigma_p * 2 * a / (2 * E_plane) +
           euler_e2_minus_2e() * f_t * f_t / k_n);
    energy.released = held - run.work_to_separation;
    if (energy.first_relaxing > 0)
      energy.added = energy.sigma_p * a *
                     (run.end_displacement[last_relaxing] -
                      run.end_displacement[energy.first_relaxing - 1]);
    energy.balance_error =
      (run.external_work - run.dissipated - run.relaxation_dissipation) /
      run.external_work;
    return energy;
  }

  /// IMPL-EX under displacement control, with relaxation steps.
  Solvers::PathFollowingParameters
  impl_ex_relaxing()
  {
    Solvers::PathFollowingParameters parameters;
    parameters.constraint = Constraint::displacement;
    parameters.damage_integration =
      Solvers::PathFollowingParameters::DamageIntegration::impl_ex;
    return parameters;
  }
} // namespace

// Relaxation: where even the shortest IMPL-EX step errs by too much (the
// crack runs at a fixed end), dashpot steps carry the bar over its
// snap-back. The law's work is dissipated as before; the dashpots take the
// elastic energy the snap-back releases beyond the softening work (what
// the explicit solver's damping would take), and the platen work balances
// the two.
TEST(PathFollowing, RelaxationCarriesTheBarOverItsSnapBackInEnergyBalance)
{
  Solvers::PathFollowingParameters parameters = impl_ex_relaxing();
  std::vector<double>              balance_errors;
  for (const double target : {0.05, 0.0125})
    {
      parameters.target_step_error = target;
      const BarRun run             = pull_bar(parameters, 2e-5, 3000);
      ASSERT_TRUE(run.finished) << "target " << target;
      // Of what the bar holds at its peak, and of what the platen adds
      // while it relaxes, the law takes its work to separation and the
      // dashpots the rest.
      const auto [sigma_p,
                  released,
                  added,
                  balance_error,
                  peak,
                  first_relaxing] = snap_back_energy(run);
      ASSERT_GT(first_relaxing, peak);
      std::cout << "Target step error " << target << ": " << run.stress.size()
                << " steps, " << run.relaxation_steps << " relaxing; peak "
                << sigma_p / f_t << " f_t; platen work " << run.external_work
                << " J/m = interfaces " << run.dissipated << " (law's "
                << run.work_to_separation << ") + dashpots "
                << run.relaxation_dissipation << " (released at the peak "
                << released << ", platen work while relaxing " << added
                << "), error " << balance_error << std::endl;
      ASSERT_GT(released, 0.) << "the bar must be longer than its "
                                 "snap-back length";
      EXPECT_LT(sigma_p / f_t - 1, 2 * target);
      EXPECT_LT(std::abs(run.stress.back()), 1e-6 * f_t);
      EXPECT_NEAR(run.dissipated,
                  run.work_to_separation,
                  0.01 * run.work_to_separation);
      // (IMPL-EX's overshoot at the peak holds a little more, in
      // proportion to the target.)
      EXPECT_GT(run.relaxation_dissipation, (1 - 2 * target) * released);
      EXPECT_LT(run.relaxation_dissipation,
                (1 + 2 * target) * (released + added));
      // The platen work is what the grains' equilibrium with the held
      // tractions took; the interfaces book the law's work: IMPL-EX's
      // error, of the order of the target.
      EXPECT_LT(std::abs(balance_error), 1.5 * target);
      balance_errors.push_back(std::abs(balance_error));
      // The platen moves in a relaxation's first step only (the shortest
      // step that erred) and then waits for the crack: a creeping platen
      // would make the dashpots' pseudo-time a loading rate.
      unsigned int waiting = 0;
      for (unsigned int i = 1; i < run.relaxing.size(); ++i)
        if (run.relaxing[i] && run.relaxing[i - 1])
          {
            EXPECT_EQ(run.end_displacement[i], run.end_displacement[i - 1])
              << "relaxation step " << i;
            ++waiting;
          }
      EXPECT_GT(waiting, 0u);
    }
  // The balance's error is IMPL-EX's: it falls with the target (measured:
  // 2.9 % and 1.35 % at 0.05 and 0.0125).
  EXPECT_LT(balance_errors[1], 0.75 * balance_errors[0]);
}

TEST(PathFollowing, CrisfieldArcLengthFollowsTheSameCurve)
{
  Solvers::PathFollowingParameters parameters;
  parameters.constraint = Constraint::crisfield;
  const BarRun run      = pull_bar(parameters, 2e-5, 300);
  ASSERT_GT(run.stress.size(), 5u);
  const auto [stress_error, displacement_error] = compare_with_closed_form(run);
  double lowest                                 = f_t;
  for (const double s : run.stress)
    lowest = std::min(lowest, s);
  std::cout << "Crisfield: " << run.stress.size() << " steps, "
            << (run.finished ? "to the end" : "stopped")
            << (traced_snap_back(run) ? ", through the snap-back" : "")
            << ", lowest stress " << lowest * 1e-6 << " MPa; errors "
            << stress_error << " f_t, " << displacement_error << std::endl;
  // The bar is small enough for the global norm to see the crack: it
  // follows the snap-back, on the closed form, until the bar is broken.
  EXPECT_TRUE(traced_snap_back(run));
  EXPECT_LT(lowest, 0.01 * f_t);
  EXPECT_LT(stress_error, 0.01);
  EXPECT_LT(displacement_error, 0.01);
}

TEST(PathFollowing, PlatenLoadIsTheDerivativeOfTheResidual)
{
  for (const auto platens : {Model::ModelParameters::PlatenCondition::bonded,
                             Model::ModelParameters::PlatenCondition::contact})
    {
      Specimen specimen(2, 3, 1e-3, rock(2.3e5, 30), platens, 0.3);
      specimen.step_to(2e-6);
      auto &model = *specimen.model;
      // A state off equilibrium, with the platen pressed in further.
      Model::VectorType u = specimen.u;
      model.set_platen_shortening(3e-6);
      model.apply_boundary_values(u);
      model.assemble(u, true);
      const Model::VectorType rhs = model.right_hand_side(),
                              q   = model.platen_load();
      const double h              = 1e-11;
      model.set_platen_shortening(3e-6 + h);
      model.apply_boundary_values(u);
      model.assemble(u, false);
      Model::VectorType difference = model.right_hand_side();
      difference -= rhs;
      difference /= h;
      Model::VectorType error = difference;
      error -= q;
      std::cout << "|q| " << q.l2_norm() << ", |q - finite difference| "
                << error.l2_norm() << std::endl;
      EXPECT_GT(q.l2_norm(), 0.);
      EXPECT_LT(error.l2_norm(), 1e-4 * q.l2_norm());
    }
}

TEST(PathFollowing, LateralStrainStepsEndWhereTheElasticPatchHasThatStrain)
{
  // Frictionless platens and stiff interfaces: the specimen is a plane
  // strain patch, epsilon_l = nu' epsilon_a with nu' = nu / (1 - nu). Under
  // lateral control with a pace of 1, each step prescribes a nominal platen
  // step's axial strain as lateral strain, so after three steps the platen
  // must have shortened the specimen by three times that over nu', at E'
  // times that strain (the interfaces' compliance within 1 %).
  Specimen                         specimen(3, 4, 1e-3, rock(2.3e5 * 100));
  Solvers::PathFollowingParameters parameters;
  parameters.damage_integration =
    Solvers::PathFollowingParameters::DamageIntegration::impl_ex;
  parameters.step_control =
    Solvers::PathFollowingParameters::StepControl::lateral_strain;
  const double              increment = 4e-7;
  Solvers::PathFollowing<2> solver(
    *specimen.model, newton_parameters(1e-10, 25), parameters, increment, 4);
  solver.hold_lateral_strain(1.);
  ASSERT_TRUE(solver.holds_lateral_strain());
  for (unsigned int step = 0; step < 3; ++step)
    {
      const auto result = solver.advance(specimen.u);
      ASSERT_TRUE(result.converged) << result.notes;
      EXPECT_EQ(result.constraint, Constraint::lateral_strain);
    }
  const double height   = specimen.model->height();
  const double lateral  = specimen.model->lateral_strain(specimen.u),
               expected = 3 * increment / height, nu_plane = nu / (1 - nu);
  const double axial = solver.load_factor() / height;
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  std::cout << "lateral steps: lateral strain " << lateral << " (prescribed "
            << expected << "), axial strain " << axial
            << " (nu' = 1/3: " << expected / nu_plane
            << "), stress / (E' axial) - 1 = " << stress / (E_plane * axial) - 1
            << std::endl;
  EXPECT_NEAR(lateral, expected, 1e-6 * expected);
  EXPECT_NEAR(axial, expected / nu_plane, 0.01 * expected / nu_plane);
  EXPECT_NEAR(stress, E_plane * axial, 0.01 * E_plane * axial);
}

TEST(PathFollowing, BadParametersAreNamed)
{
  const auto parse = [](const std::string &text) {
    dealii::ParameterHandler prm;
    Solvers::PathFollowingParameters::declare_parameters(prm);
    prm.parse_input_from_string(text);
    Solvers::PathFollowingParameters parameters;
    parameters.parse_parameters(prm);
  };
  const auto message = [&](const std::string &text) -> std::string {
    try
      {
        parse(text);
      }
    catch (const InputError &error)
      {
        return error.what();
      }
    return "";
  };
  EXPECT_NE(message("subsection Path following\n set Constraint = "
                    "dissipation\nend\n")
              .find("Dissipation increment (J/m)"),
            std::string::npos);
  EXPECT_NE(message("subsection Path following\n set Constraint tolerance = "
                    "2\nend\n")
              .find("Constraint tolerance"),
            std::string::npos);
  EXPECT_NE(message("subsection Path following\n set Minimum dissipation "
                    "increment (J/m) = 2\n set Maximum dissipation increment "
                    "(J/m) = 1\nend\n")
              .find("Minimum dissipation"),
            std::string::npos);
  // IMPL-EX prescribes the damage of a step, so only displacement control.
  EXPECT_NE(message("subsection Path following\n set Constraint = "
                    "automatic\n set Damage integration = impl-ex\nend\n")
              .find("Damage integration = impl-ex needs Constraint"),
            std::string::npos);
  // Lateral steps are IMPL-EX's.
  EXPECT_NE(message("subsection Path following\n set Step control = "
                    "lateral strain\nend\n")
              .find("Step control = lateral strain needs Damage integration"),
            std::string::npos);
  // IMPL-EX entries, each refused with its name in the message.
  const auto impl_ex_message_names = [&](const std::string &entries,
                                         const std::string &name) {
    return message("subsection Path following\n set Damage integration = "
                   "impl-ex\n" +
                   entries + "end\n")
             .find(name) != std::string::npos;
  };
  EXPECT_TRUE(
    impl_ex_message_names(" set Target step error = 0\n", "Target step error"));
  EXPECT_TRUE(impl_ex_message_names(" set Relaxation tolerance = 0\n",
                                    "Relaxation tolerance"));
  EXPECT_TRUE(impl_ex_message_names(" set Relaxation steps with loading = "
                                    "20\n set Viscous loading imbalance = 1\n",
                                    "Viscous loading imbalance"));
  EXPECT_EQ(message("subsection Path following\n set Damage integration = "
                    "impl-ex\n set Relaxation factor = 0\n set Relaxation "
                    "tolerance = 0\nend\n"),
            "");
  // A misspelt constraint is refused by the pattern, with the choices.
  EXPECT_THROW(parse("subsection Path following\n set Constraint = arc\nend\n"),
               std::exception);
  // So is an entry that is no longer one.
  EXPECT_THROW(parse("subsection Path following\n set Relaxation damage = "
                     "lagged\nend\n"),
               std::exception);
}

namespace
{
  // An unsymmetric tridiagonal matrix (diagonal 4 + shift, -1 below, -2
  // above) over the processes of the run.
  dealii::TrilinosWrappers::SparseMatrix
  tridiagonal(const unsigned int n, const double shift, const bool with_far)
  {
    const MPI_Comm     comm = MPI_COMM_WORLD;
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm),
                       size = dealii::Utilities::MPI::n_mpi_processes(comm);
    dealii::IndexSet owned(n);
    owned.add_range(rank * n / size, (rank + 1) * n / size);
    dealii::TrilinosWrappers::SparsityPattern pattern(owned, comm);
    for (const auto i : owned)
      for (int j = int(i) - 1; j <= int(i) + 1; ++j)
        if (j >= 0 && j < int(n))
          pattern.add(i, j);
    if (with_far && owned.is_element(0))
      pattern.add(0, n - 1);
    pattern.compress();
    dealii::TrilinosWrappers::SparseMatrix matrix(pattern);
    for (const auto i : owned)
      {
        matrix.set(i, i, 4. + shift);
        if (i > 0)
          matrix.set(i, i - 1, -1.);
        if (i + 1 < n)
          matrix.set(i, i + 1, -2.);
      }
    if (with_far && owned.is_element(0))
      matrix.set(0, n - 1, 0.5);
    matrix.compress(dealii::VectorOperation::insert);
    return matrix;
  }

  // |x - x_exact|_inf after solving K x = K x_exact.
  double
  solve_error(Solvers::DirectSolver                        &solver,
              const dealii::TrilinosWrappers::SparseMatrix &matrix)
  {
    dealii::TrilinosWrappers::MPI::Vector exact(
      matrix.locally_owned_range_indices(), MPI_COMM_WORLD),
      b(exact), x(exact);
    for (const auto i : matrix.locally_owned_range_indices())
      exact(i) = std::sin(1. + i);
    exact.compress(dealii::VectorOperation::insert);
    matrix.vmult(b, exact);
    solver.factorize(matrix);
    solver.solve(x, b);
    x -= exact;
    return x.linfty_norm();
  }
} // namespace

// The bookkeeping of viscous loading: a spell of 20 platen-moving
// relaxation steps, 40 if it recurs before a platen step succeeds, 80 next,
// and 20 again after an accepted platen step; none with 0. (The physics it
// serves, blocks that slide under dead-load confinement, needs a grain
// specimen of minutes: prm/studies/implicit_biaxial_10MPa_0.4mm.prm.)
TEST(ViscousLoading, SpellsDoubleUntilAPlatenStepSucceeds)
{
  using grainczm::Solvers::ViscousLoading;
  const auto steps_of_spell = [](ViscousLoading &spells) {
    unsigned int n = 0;
    while (spells.loading(0.))
      {
        spells.relaxation_step_accepted(true);
        ++n;
      }
    // After the spell a relaxation step is an ordinary one.
    EXPECT_FALSE(spells.in_spell());
    return n;
  };

  ViscousLoading spells(20, 1e-3);
  EXPECT_FALSE(spells.loading(0.));
  EXPECT_EQ(spells.start_spell(), 20u);
  EXPECT_EQ(steps_of_spell(spells), 20u);
  EXPECT_EQ(spells.start_spell(), 40u);
  EXPECT_EQ(steps_of_spell(spells), 40u);
  EXPECT_EQ(spells.start_spell(), 80u);
  EXPECT_EQ(steps_of_spell(spells), 80u);
  spells.platen_step_accepted();
  EXPECT_EQ(spells.start_spell(), 20u);
  EXPECT_EQ(steps_of_spell(spells), 20u);

  ViscousLoading never(0, 1e-3);
  EXPECT_EQ(never.start_spell(), 0u);
  EXPECT_FALSE(never.loading(0.));
  EXPECT_FALSE(never.in_spell());
  EXPECT_EQ(never.start_spell(), 0u);
}

// The bound that keeps viscous loading from overstressing: the platen
// waits while the dashpots carry more than the bound (those steps do not
// shorten the spell), and a platen step after which they carry more than
// twice it is redone shorter by bound / imbalance within [0.1, 0.5], never
// below the shortest step. With no bound (0) every spell step loads.
TEST(ViscousLoading, ThePlatenWaitsWhileTheDashpotsCarryMoreThanTheBound)
{
  using grainczm::Solvers::ViscousLoading;
  ViscousLoading spells(3, 1e-3);
  spells.start_spell();
  EXPECT_TRUE(spells.loading(1e-3));
  EXPECT_FALSE(spells.loading(1.1e-3));
  // Ten waiting steps leave the spell as long as it was.
  for (unsigned int i = 0; i < 10; ++i)
    spells.relaxation_step_accepted(false);
  EXPECT_TRUE(spells.in_spell());
  for (unsigned int i = 0; i < 3; ++i)
    {
      EXPECT_TRUE(spells.loading(5e-4));
      spells.relaxation_step_accepted(true);
    }
  EXPECT_FALSE(spells.in_spell());
  EXPECT_FALSE(spells.loading(0.));

  // Redo rule: within twice the bound the step stands.
  EXPECT_EQ(spells.shorter_step(1e-6, 2e-3, 4e-9), 0.);
  EXPECT_DOUBLE_EQ(spells.shorter_step(1e-6, 4e-3, 4e-9), 0.25e-6);
  EXPECT_DOUBLE_EQ(spells.shorter_step(1e-6, 2.5e-3, 4e-9), 0.4e-6);
  EXPECT_DOUBLE_EQ(spells.shorter_step(1e-6, 1., 4e-9), 1e-7);
  EXPECT_DOUBLE_EQ(spells.shorter_step(1e-8, 1., 4e-9), 4e-9);
  // The shortest step is never redone.
  EXPECT_EQ(spells.shorter_step(4e-9, 1., 4e-9), 0.);

  ViscousLoading unbounded(3, 0.);
  unbounded.start_spell();
  EXPECT_TRUE(unbounded.loading(0.5));
  EXPECT_EQ(unbounded.shorter_step(1e-6, 0.5, 4e-9), 0.);
}

// The direct solver analyses the pattern once and factorizes the values of
// each call: new values give the new solution, a new pattern a new analysis.
TEST(DirectSolver, KeepsItsAnalysisWhileThePatternStays)
{
  for (const std::string package : {"Amesos_Mumps", "Amesos_Klu"})
    {
      // The matrices outlive the solver, which keeps a pointer to the
      // last one it analysed (as the model's tangent outlives its solvers).
      auto                  matrix = tridiagonal(60, 0., false);
      const auto            other  = tridiagonal(60, 3., false);
      const auto            wider  = tridiagonal(60, 0., true);
      Solvers::DirectSolver solver(package);
      EXPECT_LT(solve_error(solver, matrix), 1e-12) << package;
      // The same matrix with other values (as the tangent of each Newton
      // iteration): the old factors would give a wrong answer here.
      matrix.copy_from(other);
      EXPECT_LT(solve_error(solver, matrix), 1e-12) << package;
      EXPECT_EQ(solver.n_symbolic_factorizations(), 1u) << package;
      // Another pattern: analysed anew.
      EXPECT_LT(solve_error(solver, wider), 1e-12) << package;
      EXPECT_EQ(solver.n_symbolic_factorizations(), 2u) << package;
    }
  EXPECT_THROW(Solvers::DirectSolver("Amesos_Nonexistent"), std::exception);
}
