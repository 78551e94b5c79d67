// The explicit solver against the same closed forms as the implicit one: the
// patch moduli after staged loading to equilibrium, the work to pull two
// blocks apart, the energy balance, and bad parameters.
#include <deal.II/base/parameter_handler.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/cohesive_law/softening_function.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/solvers/explicit_dynamics.h>

#include "model_fixtures.h"
#include <gtest/gtest.h>

#include <iostream>

using namespace grainczm;
using namespace grainczm::test_fixtures;

namespace
{
  // Energy bookkeeping of an explicit run: external work against what went
  // into the grains, the interfaces, the motion and the damping.
  double
  energy_balance_error(const Model::GrainModel<2>         &model,
                       const Solvers::ExplicitDynamics<2> &solver)
  {
    const double external = model.external_work();
    const double stored   = model.grain_energy(solver.displacement()) +
                          model.interface_work() + solver.kinetic_energy() +
                          solver.damping_work();
    std::cout << "energy: external " << external << ", grains "
              << model.grain_energy(solver.displacement()) << ", interfaces "
              << model.interface_work() << ", kinetic "
              << solver.kinetic_energy() << ", damping "
              << solver.damping_work() << " J/m" << std::endl;
    return std::abs(external - stored) / external;
  }
  // Newton's static solution of the same model after a platen shortening
  // of @p strain times the height: the axial stress an explicit stage must
  // end at.
  double
  static_stress(const dealii::Triangulation<2>   &triangulation,
                const Mesh::GrainMeshData        &data,
                const Materials::MaterialLibrary &materials,
                const Model::ModelParameters     &parameters,
                const double                      strain)
  {
    Model::GrainModel<2> model(triangulation, data, materials, parameters);
    Model::VectorType    u = model.create_vector();
    model.set_platen_shortening(strain * model.height());
    EXPECT_TRUE(
      Solvers::newton_step(model, u, newton_parameters(1e-10, 30)).converged);
    return model.top_reaction() / model.width();
  }
  // A 6 x 12 mm gmsh mesh of Voronoi grains (quadrilaterals, 3 across a
  // grain), written to @p name in the test directory; returns its path.
  std::string
  voronoi_mesh(const Materials::MaterialLibrary &materials,
               const std::string                &name)
  {
    Geometry::Specimen rectangle;
    rectangle.shape  = Geometry::Specimen::Shape::rectangle;
    rectangle.width  = 6e-3;
    rectangle.height = 12e-3;
    Geometry::TessellationParameters grains{
      Geometry::TessellationParameters::Kind::voronoi, 1, 1., 0.1, 0.2};
    const Geometry::GrainStructure structure(rectangle, grains, materials);
    const std::string              path = ::testing::TempDir() + name;
    std::ofstream                  out(path);
    Mesh::mesh_grain_structure(
      structure,
      Mesh::MeshParameters{Mesh::MeshParameters::ElementType::quadrilateral,
                           3.,
                           0.})
      .write_msh(out, materials);
    return path;
  }
} // namespace

TEST(Explicit, StiffInterfacesGivePlaneStrainModulus)
{
  // k_n a / E = 380 (100 times Table 3's stiffness): the interfaces add
  // 0.2 % of the compliance. Stiffer ones would make omega_max / omega_min,
  // and so the cycles to equilibrium, grow without changing the physics.
  Specimen                    specimen(3, 4, 1e-3, rock(2.3e5 * 100));
  Solvers::ExplicitParameters parameters;
  parameters.unbalanced_tolerance = 1e-7;
  parameters.max_cycling_time     = 1.;
  Solvers::ExplicitDynamics<2> solver(*specimen.model, parameters);
  const double                 strain = 1e-5;
  const auto result = solver.run_stage(strain * specimen.model->height());
  ASSERT_TRUE(result.equilibrated)
    << "ratio " << result.unbalanced_ratio << "; " << solver.time_step_report();
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  std::cout << "explicit: E_eff / E' - 1 = " << stress / strain / E_plane - 1
            << " after " << result.moving_steps << " + " << result.cycling_steps
            << " steps; " << solver.time_step_report() << std::endl;
  EXPECT_NEAR(stress / strain, E_plane, 0.005 * E_plane);

  // The implicit solver on the same specimen: the same modulus.
  Specimen implicit(3, 4, 1e-3, rock(2.3e5 * 100));
  implicit.step_to(strain * implicit.model->height());
  const double implicit_stress =
    implicit.model->top_reaction() / implicit.model->width();
  std::cout << "explicit / implicit modulus - 1 = "
            << stress / implicit_stress - 1 << std::endl;
  EXPECT_NEAR(stress, implicit_stress, 0.005 * implicit_stress);
}

TEST(Explicit, SquareGrainsAddInterfaceComplianceInSeries)
{
  const double                k_n = 2.3e14, a = 1e-3;
  Specimen                    specimen(3, 5, a, rock(k_n * 1e-9));
  Solvers::ExplicitParameters parameters;
  parameters.unbalanced_tolerance = 1e-7;
  Solvers::ExplicitDynamics<2> solver(*specimen.model, parameters);
  const double                 strain = 1e-5;
  ASSERT_TRUE(solver.run_stage(strain * specimen.model->height()).equilibrated);
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  const double expected = 1. / (1. / E_plane + 4. / 5. / (k_n * a));
  std::cout << "explicit: E_eff = " << stress / strain << ", series formula "
            << expected << std::endl;
  EXPECT_NEAR(stress / strain, expected, 0.005 * expected);
  EXPECT_LT(energy_balance_error(*specimen.model, solver), 0.01);
}

TEST(Explicit, PullingTwoBlocksApartCostsTheLawsWork)
{
  const double f_t = 10e6, k_n = 2.3e14;
  Specimen     specimen(1,
                    2,
                    1e-3,
                    rock(k_n * 1e-9, f_t * 1e-6),
                    Model::ModelParameters::PlatenCondition::bonded);
  const auto   properties = specimen.materials.interface_properties(1);
  const double u_res =
    properties.peak_opening() + properties.mode_I_softening_length();
  const double end = 1.2 * u_res + 2 * f_t / E * specimen.model->height();
  // Slow enough that the release of the blocks' elastic energy after the
  // peak is quasi-static: the damping takes little. (The static corrections
  // keep to the softening branch: a step that unloaded the interface would
  // book its elastic energy as damping, stage after stage.)
  Solvers::ExplicitParameters parameters;
  parameters.platen_velocity = 0.002;
  Solvers::ExplicitDynamics<2> solver(*specimen.model, parameters);
  const unsigned int           n_stages = 50;
  for (unsigned int stage = 0; stage < n_stages; ++stage)
    solver.run_stage(-end / n_stages);
  const double law_work = (std::exp(2.) - 2 * std::exp(1.)) * f_t * f_t / k_n +
                          CohesiveLaw::SofteningFunction::integral * f_t *
                            properties.mode_I_softening_length();
  const double expected = law_work * specimen.model->width();
  const double platen   = specimen.model->external_work();
  std::cout << "explicit: platen work " << platen << " J/m, interface work "
            << specimen.model->interface_work() << " J/m, damping "
            << solver.damping_work() << " J/m, law's work x length " << expected
            << " J/m, " << solver.n_steps() << " steps" << std::endl;
  EXPECT_NEAR(platen, expected, 0.02 * expected);
  EXPECT_NEAR(specimen.model->interface_work(), expected, 0.02 * expected);
  EXPECT_LT(energy_balance_error(*specimen.model, solver), 0.01);
}

TEST(Explicit, NodalMassScalingLiftsTheStepOfThePoorElements)
{
  // A gmsh mesh of Voronoi grains has a few small or badly shaped elements
  // that alone set the stable step. The scaling makes their nodes heavier so
  // that Delta t follows the rest of the mesh, at a small fraction of the
  // mass, and the stress after a stage to equilibrium stays the same.
  const auto        materials = rock(2.3e5);
  const std::string path      = voronoi_mesh(materials, "nodal.msh");
  const auto        run       = [&](const double nodal_mass_scaling) {
    dealii::Triangulation<2> triangulation;
    const auto data = Mesh::read_grain_mesh(path, materials, triangulation);
    Model::ModelParameters parameters{
      false, Model::ModelParameters::PlatenCondition::frictionless};
    Model::GrainModel<2> model(triangulation, data, materials, parameters);
    Solvers::ExplicitParameters explicit_parameters;
    explicit_parameters.nodal_mass_scaling   = nodal_mass_scaling;
    explicit_parameters.unbalanced_tolerance = 1e-7;
    explicit_parameters.max_cycling_time     = 1.;
    Solvers::ExplicitDynamics<2> solver(model, explicit_parameters);
    const double                 strain = 1e-5;
    const auto result = solver.run_stage(strain * model.height());
    EXPECT_TRUE(result.equilibrated) << "ratio " << result.unbalanced_ratio;
    std::cout << "nodal mass scaling " << nodal_mass_scaling << ": "
              << solver.time_step_report() << "; "
              << result.moving_steps + result.cycling_steps << " steps"
              << std::endl;
    return std::make_tuple(solver.time_step(),
                           solver.mass_added_by_nodal_scaling(),
                           model.top_reaction() / model.width());
  };
  const auto [dt_off, added_off, stress_off] = run(0.);
  const auto [dt_on, added_on, stress_on]    = run(0.5);
  EXPECT_EQ(added_off, 0.);
  EXPECT_GT(dt_on, 1.5 * dt_off);
  EXPECT_GT(added_on, 0.);
  EXPECT_LT(added_on, 0.01);
  EXPECT_NEAR(stress_on, stress_off, 1e-3 * stress_off);
}

TEST(Explicit, PlatenSpringsTakenImplicitlyLeaveTheStepAndTheEquilibrium)
{
  // The platens' penalty springs are integrated implicitly, so a three
  // times stiffer contact leaves the stable step as it is (taken
  // explicitly, it would shorten it), and the stage still ends in the
  // static equilibrium of the same penalty model, Newton's, with the energy
  // balanced: the implicit springs' loss is booked as damping.
  const auto        materials = rock(2.3e5);
  const std::string path      = voronoi_mesh(materials, "springs.msh");
  const double      strain    = 1e-5;
  const auto        run       = [&](const double contact_factor) {
    Model::ModelParameters contact{
      false, Model::ModelParameters::PlatenCondition::contact};
    contact.contact_stiffness_factor = contact_factor;
    dealii::Triangulation<2> triangulation;
    const auto   data = Mesh::read_grain_mesh(path, materials, triangulation);
    const double newton =
      static_stress(triangulation, data, materials, contact, strain);

    Model::GrainModel<2>        model(triangulation, data, materials, contact);
    Solvers::ExplicitParameters parameters;
    parameters.unbalanced_tolerance = 1e-8;
    parameters.max_cycling_time     = 1.;
    Solvers::ExplicitDynamics<2> solver(model, parameters);
    const auto result = solver.run_stage(strain * model.height());
    EXPECT_TRUE(result.equilibrated) << "ratio " << result.unbalanced_ratio;
    const double stress = model.top_reaction() / model.width();
    std::cout << "contact factor " << contact_factor << ": "
              << solver.time_step_report() << "; "
              << result.moving_steps + result.cycling_steps << " steps; stress "
              << stress << " Pa against Newton's " << newton << " Pa"
              << std::endl;
    EXPECT_NEAR(stress, newton, 1e-3 * std::abs(newton));
    EXPECT_LT(energy_balance_error(model, solver), 0.01);
    return solver.time_step();
  };
  const double dt_10 = run(10.);
  const double dt_30 = run(30.);
  // (Delta t follows the interfaces' Bandis stiffness through the stage.)
  EXPECT_NEAR(dt_30, dt_10, 1e-3 * dt_10);
}

TEST(Explicit, CycleLimitIsASimulatedTime)
{
  // A stage that cannot settle (a tolerance below round-off) cycles for
  // Maximum cycling time, whatever Delta t: four times the mass doubles
  // Delta t and halves the cycles, and the cycles cover the time to
  // within one step.
  const auto run = [](const double mass_scaling) {
    Specimen                    specimen(3, 4, 1e-3, rock(2.3e5));
    Solvers::ExplicitParameters parameters;
    parameters.mass_scaling              = mass_scaling;
    parameters.unbalanced_tolerance      = 1e-300;
    parameters.platen_force_tolerance    = 0.;
    parameters.static_corrections        = false;
    parameters.time_step_update_interval = 1000000;
    parameters.max_cycling_time          = 2e-5;
    Solvers::ExplicitDynamics<2> solver(*specimen.model, parameters);
    const auto result = solver.run_stage(1e-6 * specimen.model->height());
    EXPECT_FALSE(result.equilibrated);
    const double dt = solver.time_step();
    EXPECT_GE(result.cycling_steps * dt, 2e-5 * (1 - 1e-9));
    EXPECT_LT((result.cycling_steps - 1) * dt, 2e-5);
    return result.cycling_steps;
  };
  const unsigned int light = run(1.), heavy = run(4.);
  std::cout << "cycles in 20 us: " << light << " (mass x 1), " << heavy
            << " (mass x 4)" << std::endl;
  EXPECT_NEAR(static_cast<double>(light) / heavy, 2., 0.02);
}

TEST(Explicit, LateralStrainControlEndsAtThePlatenStageWithThatLateralStrain)
{
  // Frictionless platens and stiff interfaces: the specimen is a plane
  // strain patch, epsilon_l = nu' epsilon_a with nu' = nu / (1 - nu). A
  // stage that holds the lateral strain at Delta / height must end where
  // the platen has shortened the specimen by Delta / nu', at E' times that
  // strain, the servo having moved the platen three times as far as the
  // target's own increment.
  Specimen                    specimen(3, 4, 1e-3, rock(2.3e5 * 100));
  Solvers::ExplicitParameters parameters;
  parameters.unbalanced_tolerance = 1e-7;
  parameters.max_cycling_time     = 1.;
  Solvers::ExplicitDynamics<2> solver(*specimen.model, parameters);
  solver.hold_lateral_strain(1.);
  const double height  = specimen.model->height();
  const double lateral = 1e-5, nu_plane = nu / (1 - nu);
  const auto   result = solver.run_stage(lateral * height);
  ASSERT_TRUE(result.equilibrated)
    << "ratio " << result.unbalanced_ratio << ", lateral strain "
    << solver.lateral_strain();
  const double axial = solver.platen_displacement() / height;
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  std::cout << "lateral control: lateral strain "
            << specimen.model->lateral_strain(solver.displacement())
            << ", axial strain " << axial
            << " (nu' = 1/3: " << lateral / nu_plane
            << "), stress / (E' axial) - 1 = " << stress / (E_plane * axial) - 1
            << " after " << result.moving_steps << " + " << result.cycling_steps
            << " steps" << std::endl;
  EXPECT_NEAR(specimen.model->lateral_strain(solver.displacement()),
              lateral,
              0.01 * lateral);
  EXPECT_NEAR(axial, lateral / nu_plane, 0.01 * lateral / nu_plane);
  EXPECT_NEAR(stress, E_plane * lateral / nu_plane, 0.01 * E_plane * lateral);
  EXPECT_LT(energy_balance_error(*specimen.model, solver), 0.01);
}

TEST(Explicit, BadParametersAreNamed)
{
  const auto message = [](const std::string &entry, const std::string &value) {
    dealii::ParameterHandler prm;
    Solvers::ExplicitParameters::declare_parameters(prm);
    prm.enter_subsection("Explicit");
    prm.set(entry, value);
    prm.leave_subsection();
    Solvers::ExplicitParameters parameters;
    try
      {
        parameters.parse_parameters(prm);
      }
    catch (const InputError &error)
      {
        return std::string(error.what());
      }
    return std::string("no error");
  };
  EXPECT_NE(message("Platen velocity (m/s)", "0").find("Platen velocity"),
            std::string::npos);
  EXPECT_NE(message("Unbalanced force tolerance", "0")
              .find("Unbalanced force tolerance must be > 0"),
            std::string::npos);
  EXPECT_NE(message("Lateral servo time (s)", "0")
              .find("Lateral servo time (s) must be > 0"),
            std::string::npos);
  EXPECT_NE(message("Maximum cycling time per stage (s)", "0")
              .find("Maximum cycling time per stage (s) must be > 0"),
            std::string::npos);

  // A prescribed time step above the stable limit.
  Specimen                    specimen(2, 2, 1e-3, rock(2.3e5));
  Solvers::ExplicitParameters parameters;
  parameters.prescribed_time_step = 1e-3;
  try
    {
      Solvers::ExplicitDynamics<2> solver(*specimen.model, parameters);
      FAIL() << "a time step of 1 ms was accepted";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("above the stable limit"),
                std::string::npos)
        << error.what();
    }
}

// The stable step with Cundall's local damping: a DoF that decelerates
// feels its force plus alpha |f|, i.e. 1 + alpha times its stiffness, so
// central differences on m a = -k x - alpha |k x| sign(v) are stable below
// 2 / (omega sqrt(1 + alpha)), not 2 / omega. The oscillator, stepped as
// ExplicitDynamics steps a DoF, decays just below that step and blows up
// just above it (and at 0.8 of the undamped limit, the old rule).
TEST(Explicit, LocalDampingShortensTheStableStep)
{
  const double alpha = 0.8, k = 3.0e9, m = 2.0e-3;
  const double limit =
    Solvers::ExplicitDynamics<2>::stable_step(k / m, true, alpha);
  EXPECT_NEAR(limit, 2 / std::sqrt(k / m) / std::sqrt(1.8), 1e-15);
  EXPECT_EQ(Solvers::ExplicitDynamics<2>::stable_step(k / m, false, alpha),
            2 / std::sqrt(k / m));
  const auto amplitude_after = [&](const double dt) {
    double x = 1e-6, v = 0;
    for (unsigned int n = 0; n < 4000; ++n)
      {
        const double f = -k * x;
        const double d = v > 0 ? -alpha * std::abs(f) :
                         v < 0 ? alpha * std::abs(f) :
                                 0.;
        v += dt * (f + d) / m;
        x += dt * v;
      }
    return std::abs(x);
  };
  EXPECT_LT(amplitude_after(0.98 * limit), 1e-12);
  // Grown from 1e-6 m beyond 1 m, or overflowed (inf, nan).
  EXPECT_FALSE(amplitude_after(1.02 * limit) < 1.);
  EXPECT_FALSE(amplitude_after(0.8 * 2 / std::sqrt(k / m)) < 1.);
}

namespace
{
  // One stage of a Voronoi specimen between contact platens, a platen
  // shortening of @p strain times its height, cycled to @p tolerance.
  struct CycledStage
  {
    Solvers::StageResult result;
    double               stress, dissipated, balance_error;
  };
  CycledStage
  cycle_one_stage(const dealii::Triangulation<2>   &triangulation,
                  const Mesh::GrainMeshData        &data,
                  const Materials::MaterialLibrary &materials,
                  const double                      strain,
                  const double                      tolerance,
                  const bool                        corrections)
  {
    Model::GrainModel<2> model(
      triangulation,
      data,
      materials,
      {false, Model::ModelParameters::PlatenCondition::contact});
    Solvers::ExplicitParameters parameters;
    parameters.static_corrections   = corrections;
    parameters.unbalanced_tolerance = tolerance;
    parameters.max_cycling_time     = 1.;
    Solvers::ExplicitDynamics<2> solver(model, parameters);
    CycledStage                  stage;
    stage.result = solver.run_stage(strain * model.height());
    EXPECT_TRUE(stage.result.equilibrated)
      << "ratio " << stage.result.unbalanced_ratio;
    stage.stress        = model.top_reaction() / model.width();
    stage.dissipated    = model.dissipated_energy();
    stage.balance_error = energy_balance_error(model, solver);
    std::cout << "static corrections " << corrections << ": "
              << stage.result.cycling_steps << " cycles, "
              << stage.result.corrections_kept << " of "
              << stage.result.corrections_tried << " kept ("
              << stage.result.arrested_corrections_kept
              << " after the cracks stopped); stress " << stage.stress
              << " Pa, dissipated " << stage.dissipated << " J/m" << std::endl;
    return stage;
  }
} // namespace

// A stage of a Voronoi specimen between contact platens, cycled to a tight
// tolerance: with static corrections it ends in the static equilibrium of
// Newton's solution of the same model (closer than local damping alone
// gets), in fewer cycles, and with the energy balance closed (the
// corrections' released energy booked as damping).
TEST(Explicit, StaticCorrectionsReachNewtonsEquilibriumInFewerCycles)
{
  const auto             materials = rock(2.3e5);
  const std::string      path      = voronoi_mesh(materials, "corrections.msh");
  const double           strain    = 1e-5;
  Model::ModelParameters contact{
    false, Model::ModelParameters::PlatenCondition::contact};
  dealii::Triangulation<2> triangulation;
  const auto   data = Mesh::read_grain_mesh(path, materials, triangulation);
  const double newton =
    static_stress(triangulation, data, materials, contact, strain);
  std::cout << "Newton's stress " << newton << " Pa" << std::endl;
  const auto damped =
    cycle_one_stage(triangulation, data, materials, strain, 1e-8, false);
  const auto corrected =
    cycle_one_stage(triangulation, data, materials, strain, 1e-8, true);
  EXPECT_NEAR(damped.stress, newton, 1e-3 * std::abs(newton));
  EXPECT_NEAR(corrected.stress, newton, 1e-4 * std::abs(newton));
  EXPECT_LT(std::abs(damped.balance_error), 0.01);
  EXPECT_LT(std::abs(corrected.balance_error), 0.01);
  EXPECT_EQ(damped.result.corrections_tried, 0u);
  EXPECT_GE(corrected.result.corrections_kept, 1u);
  EXPECT_LT(corrected.result.cycling_steps, 0.7 * damped.result.cycling_steps);
}

// A stage whose interfaces soften and then stop: once the cracks have
// stopped, the static corrections may unload softening points (as the
// settling does behind a crack that has stopped), and the stage ends in
// fewer cycles at the damped stage's stress and dissipation, with the
// energy balance closed (the corrections' released energy booked as
// damping; the damped stage rings for 12,000 cycles, over which the
// leapfrog's mid-step booking of the sign-switching local damping drifts
// by 2 %, and is not checked).
TEST(Explicit, StaticCorrectionsSettleAStageOnceItsCracksHaveStopped)
{
  const auto               materials = rock(2.3e5, 1.);
  const std::string        path      = voronoi_mesh(materials, "arrest.msh");
  const double             strain    = 6e-4;
  dealii::Triangulation<2> triangulation;
  const auto data = Mesh::read_grain_mesh(path, materials, triangulation);
  const auto damped =
    cycle_one_stage(triangulation, data, materials, strain, 1e-7, false);
  const auto corrected =
    cycle_one_stage(triangulation, data, materials, strain, 1e-7, true);
  EXPECT_GT(damped.dissipated, 0.);
  EXPECT_LT(std::abs(corrected.balance_error), 0.01);
  EXPECT_GE(corrected.result.arrested_corrections_kept, 1u);
  EXPECT_LT(corrected.result.cycling_steps, 0.7 * damped.result.cycling_steps);
  EXPECT_NEAR(corrected.stress, damped.stress, 1e-3 * std::abs(damped.stress));
  EXPECT_NEAR(corrected.dissipated,
              damped.dissipated,
              0.02 * damped.dissipated);
}
