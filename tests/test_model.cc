// The finite-element model against closed forms: patch tests of the
// effective modulus, Newton's quadratic convergence, and the work to pull two
// blocks apart across one cohesive interface.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/cohesive_law/softening_function.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/model/grain_model.h>
#include <grainczm/model/node_block_stiffness.h>
#include <grainczm/model/vector_entries.h>
#include <grainczm/postprocess/postprocessor.h>
#include <grainczm/solvers/newton.h>

#include "model_fixtures.h"
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

using namespace grainczm;
using namespace grainczm::test_fixtures;


TEST(Model, OneMineralWithStiffInterfacesGivesPlaneStrainModulus)
{
  // k_n a / E = 4e4: the interfaces add 2.5e-5 of the compliance.
  Specimen     specimen(3, 4, 1e-3, rock(2.3e5 * 1e4));
  const double strain = 1e-5;
  specimen.step_to(strain * specimen.model->height());
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  std::cout << "E_eff / E' - 1 = " << stress / strain / E_plane - 1
            << std::endl;
  EXPECT_NEAR(stress / strain, E_plane, 0.005 * E_plane);
  // Top and bottom platens carry the same force.
  EXPECT_NEAR(specimen.model->bottom_reaction(),
              specimen.model->top_reaction(),
              1e-8 * std::abs(specimen.model->top_reaction()));
  // Plane-strain Poisson ratio nu' = nu / (1 - nu) from the lateral strain.
  EXPECT_NEAR(specimen.model->lateral_strain(specimen.u) / strain,
              nu / (1 - nu),
              0.005 * nu / (1 - nu));
  // Gauges inside the specimen see the same homogeneous strains.
  Postprocess::GaugeStrains gauges;
  const auto [gauge_axial, gauge_lateral] =
    gauges.measure(*specimen.model, specimen.u);
  EXPECT_NEAR(gauge_axial, strain, 0.005 * strain);
  EXPECT_NEAR(gauge_lateral,
              nu / (1 - nu) * strain,
              0.005 * nu / (1 - nu) * strain);
}

TEST(Model, SquareGrainsAddInterfaceComplianceInSeries)
{
  const double k_n = 2.3e14, a = 1e-3; // Table 3's stiffness, 1 mm grains
  Specimen     specimen(3, 5, a, rock(k_n * 1e-9));
  const double strain = 1e-5;
  specimen.step_to(strain * specimen.model->height());
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  // Five grains in series, four interfaces between them: 1/E' + 1/(k_n a)
  // per grain, less the fifth interface that the platen replaces.
  const double ny       = 5;
  const double expected = 1. / (1. / E_plane + (ny - 1) / ny / (k_n * a));
  std::cout << "E_eff = " << stress / strain << ", series formula " << expected
            << std::endl;
  EXPECT_NEAR(stress / strain, expected, 0.005 * expected);
  // ... and this is a real part of the compliance (numerics notes section 2).
  EXPECT_LT(expected, 0.85 * E_plane);
}

TEST(Model, NewtonConvergesQuadratically)
{
  // A small u_max makes the Bandis closure strongly non-linear.
  Specimen     specimen(2, 3, 1e-3, rock(2.3e5, 1000, 0.01));
  const double strain = 3e-5;
  const auto   result = specimen.step_to(strain * specimen.model->height());
  const auto  &r      = result.residuals;
  ASSERT_GE(r.size(), 4u) << "too few iterations to measure a rate";
  // Order of convergence from the last three residuals above round-off.
  unsigned int last = r.size() - 1;
  while (last > 2 && r[last] < 1e-13)
    --last;
  const double order =
    std::log(r[last] / r[last - 1]) / std::log(r[last - 1] / r[last - 2]);
  std::cout << "Newton residuals:";
  for (const double x : r)
    std::cout << ' ' << x;
  std::cout << "; order " << order << std::endl;
  EXPECT_GT(order, 1.8) << "residuals " << r[last - 2] << ", " << r[last - 1]
                        << ", " << r[last];
}

TEST(Model, GaussInterfaceQuadratureGivesTheSameSeriesCompliance)
{
  // A uniform jump is integrated exactly by both rules.
  const double k_n = 2.3e14, a = 1e-3;
  Specimen     specimen(3,
                    5,
                    a,
                    rock(k_n * 1e-9),
                    Model::ModelParameters::PlatenCondition::frictionless,
                    0.,
                    Model::ModelParameters::InterfaceQuadrature::gauss);
  const double strain = 1e-5;
  specimen.step_to(strain * specimen.model->height());
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  const double expected = 1. / (1. / E_plane + 4. / 5. / (k_n * a));
  std::cout << "Gauss: E_eff = " << stress / strain << ", series formula "
            << expected << std::endl;
  EXPECT_NEAR(stress / strain, expected, 0.005 * expected);
  // Two Gauss points per segment, inside it.
  EXPECT_EQ(specimen.model->n_interface_points(),
            2 * specimen.data.interfaces.size());
}

class PullingTwoBlocksApart : public ::testing::TestWithParam<
                                Model::ModelParameters::InterfaceQuadrature>
{};

INSTANTIATE_TEST_SUITE_P(
  Quadrature,
  PullingTwoBlocksApart,
  ::testing::Values(Model::ModelParameters::InterfaceQuadrature::nodal,
                    Model::ModelParameters::InterfaceQuadrature::gauss));

TEST_P(PullingTwoBlocksApart, CostsTheLawsWork)
{
  // Two 1 mm blocks, one interface, f_t = 10 MPa; far from snap-back
  // (characteristic length E G / f_t^2 = 10 mm > 2 mm).
  const double f_t = 10e6, k_n = 2.3e14;
  Specimen     specimen(1,
                    2,
                    1e-3,
                    rock(k_n * 1e-9, f_t * 1e-6),
                    Model::ModelParameters::PlatenCondition::bonded,
                    0.1,
                    GetParam());
  const auto   properties = specimen.materials.interface_properties(1);
  const double u_res =
    properties.peak_opening() + properties.mode_I_softening_length();
  // Opening plus the blocks' own stretch at the peak.
  const double       end = 1.2 * u_res + 2 * f_t / E * specimen.model->height();
  const unsigned int n   = 400;
  double             work = 0, previous_force = 0, previous = 0;
  for (unsigned int step = 1; step <= n; ++step)
    {
      const double pull = end * step / n;
      specimen.step_to(-pull);
      const double force = -specimen.model->top_reaction(); // tension
      work += 0.5 * (force + previous_force) * (pull - previous);
      previous_force = force;
      previous       = pull;
    }
  const double law_work = (std::exp(2.) - 2 * std::exp(1.)) * f_t * f_t / k_n +
                          CohesiveLaw::SofteningFunction::integral * f_t *
                            properties.mode_I_softening_length();
  const double expected = law_work * specimen.model->width();
  std::cout << "platen work " << work << " J/m, interface work "
            << specimen.model->interface_work() << " J/m, law's work x length "
            << expected << " J/m" << std::endl;
  EXPECT_NEAR(work, expected, 0.01 * expected);
  // The same energy went into the interfaces; nothing is left in the blocks.
  EXPECT_NEAR(specimen.model->interface_work(), expected, 0.01 * expected);
  EXPECT_LT(specimen.model->grain_energy(specimen.u), 1e-6 * expected);
  const auto counts = Postprocess::crack_state_counts(*specimen.model);
  EXPECT_EQ(
    counts[static_cast<unsigned int>(CohesiveLaw::CrackState::broken_tensile)],
    specimen.model->n_interface_points());
}

TEST(Model, ConfinementGivesTheBiaxialStressState)
{
  // Stiff interfaces, frictionless platens held still, sigma_3 on the sides.
  // Plane strain with eps_yy = 0: eps_xx = -sigma_3 / (lambda + 2 mu) and the
  // platens carry sigma_yy = nu / (1 - nu) sigma_3.
  dealii::Triangulation<2> triangulation;
  square_grains(3, 4, 1e-3, 2, triangulation);
  const auto materials = rock(2.3e5 * 1e4);
  const auto data = Mesh::analyse_grain_mesh(triangulation, materials, "test");
  Model::ModelParameters parameters{
    false, Model::ModelParameters::PlatenCondition::frictionless};
  parameters.confining_stress = 10e6;
  Model::GrainModel<2> model(triangulation, data, materials, parameters);
  Model::VectorType    u = model.create_vector();
  model.set_platen_shortening(0.);
  ASSERT_TRUE(
    Solvers::newton_step(model, u, newton_parameters(1e-10, 30)).converged);
  const double sigma_3 = 10e6;
  const double p_modulus =
    E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)); // lambda + 2 mu
  EXPECT_NEAR(model.lateral_strain(u),
              -sigma_3 / p_modulus,
              1e-3 * sigma_3 / p_modulus);
  EXPECT_NEAR(model.top_reaction() / model.width(),
              nu / (1 - nu) * sigma_3,
              1e-3 * sigma_3);
}

TEST(Model, ContactPlatensCarryTheLoadAndFrictionRestrainsTheEnds)
{
  Specimen     specimen(3,
                    4,
                    1e-3,
                    rock(2.3e5 * 1e4),
                    Model::ModelParameters::PlatenCondition::contact);
  const double strain = 1e-5;
  // The specimen carries the load through contact, mu = 0.1.
  specimen.step_to(strain * specimen.model->height());
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  // Compare with ends that expand freely (frictionless prescribed ends).
  Specimen reference(3, 4, 1e-3, rock(2.3e5 * 1e4));
  reference.step_to(strain * reference.model->height());
  const double free_stress =
    reference.model->top_reaction() / reference.model->width();
  std::cout << "contact (mu = 0.1): " << stress / strain
            << " Pa, frictionless ends: " << free_stress / strain << " Pa"
            << std::endl;
  // Friction restrains the ends: stiffer, but by a few per cent at most here.
  EXPECT_GE(stress, free_stress * (1 - 1e-4));
  EXPECT_LT(stress, free_stress * 1.05);
  EXPECT_NEAR(specimen.model->bottom_reaction(),
              specimen.model->top_reaction(),
              1e-8 * specimen.model->top_reaction());
}

TEST(Model, FrictionlessContactPlatensGivePlaneStrainModulus)
{
  Specimen     specimen(3,
                    4,
                    1e-3,
                    rock(2.3e5 * 1e4),
                    Model::ModelParameters::PlatenCondition::contact,
                    0.);
  const double strain = 1e-5;
  specimen.step_to(strain * specimen.model->height());
  const double stress =
    specimen.model->top_reaction() / specimen.model->width();
  // The penalty (10 x k_n) adds a compliance of 2 / (10 k_n H): negligible.
  EXPECT_NEAR(stress / strain, E_plane, 0.005 * E_plane);
}

TEST(Model, ElasticBrazilianDiscCentreStress)
{
  // One mineral, stiff interfaces, a 20 mm disc of Voronoi grains pressed by
  // the contact platens: the centre is in tension 2P / (pi D t).
  const auto         materials = rock(2.3e5 * 1e4);
  Geometry::Specimen disc;
  disc.shape    = Geometry::Specimen::Shape::disc;
  disc.diameter = 20e-3;
  disc.width = disc.height = 0;
  Geometry::TessellationParameters grains{
    Geometry::TessellationParameters::Kind::voronoi, 3, 2., 0.1, 0.2};
  const Geometry::GrainStructure structure(disc, grains, materials);
  Mesh::MeshParameters           mesh_parameters{
    Mesh::MeshParameters::ElementType::quadrilateral, 4., 0.};
  const std::string path = ::testing::TempDir() + "brazilian.msh";
  {
    std::ofstream out(path);
    Mesh::mesh_grain_structure(structure, mesh_parameters)
      .write_msh(out, materials);
  }
  dealii::Triangulation<2> triangulation;
  const auto data = Mesh::read_grain_mesh(path, materials, triangulation);
  Model::ModelParameters parameters{
    false, Model::ModelParameters::PlatenCondition::contact};
  parameters.platen_friction = 0.1;
  Model::GrainModel<2> model(triangulation, data, materials, parameters);
  Model::VectorType    u     = model.create_vector();
  const double         total = 5e-6; // platen approach
  for (unsigned int step = 1; step <= 4; ++step)
    {
      model.set_platen_shortening(total * step / 4);
      ASSERT_TRUE(
        Solvers::newton_step(model, u, newton_parameters(1e-9, 40)).converged)
        << "step " << step;
      model.commit();
    }
  const double P        = model.top_reaction();
  const double expected = 2 * P / (M_PI * disc.diameter);
  // Mean horizontal stress over a small circle about the centre.
  double       sum = 0;
  unsigned int n   = 0;
  for (unsigned int k = 0; k < 12; ++k)
    for (const double r : {0., 0.3e-3, 0.6e-3})
      {
        const dealii::Point<2> p(10e-3 + r * std::cos(k * M_PI / 6),
                                 10e-3 + r * std::sin(k * M_PI / 6));
        sum += model.stress_at(u, p)[0][0];
        ++n;
      }
  const double centre = sum / n;
  std::cout << "Brazilian: P = " << P << " N/m, centre sigma_xx = " << centre
            << " Pa, 2P/(pi D) = " << expected << " Pa (ratio "
            << centre / expected << "), contact width "
            << model.top_contact_width() * 1e3 << " mm" << std::endl;
  EXPECT_NEAR(centre, expected, 0.03 * expected);
  EXPECT_NEAR(model.bottom_reaction(), P, 1e-6 * P);
  EXPECT_GT(model.top_contact_width(), 0.);
}

TEST(Model, PlatensMustTouchTheSpecimen)
{
  dealii::Triangulation<2> triangulation;
  square_grains(2, 2, 1e-3, 1, triangulation);
  for (const auto &cell : triangulation.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary() &&
          cell->face(f)->boundary_id() ==
            static_cast<int>(Geometry::BoundaryPart::top))
        cell->face(f)->set_boundary_id(
          static_cast<int>(Geometry::BoundaryPart::right));
  const auto materials = rock(2.3e5);
  const auto data = Mesh::analyse_grain_mesh(triangulation, materials, "test");
  Model::ModelParameters parameters{
    false, Model::ModelParameters::PlatenCondition::frictionless};
  try
    {
      Model::GrainModel<2> model(triangulation, data, materials, parameters);
      FAIL() << "no error for a specimen without a top boundary";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("platens do not touch"),
                std::string::npos);
    }
}

TEST(Model, TrianglesGivePlaneStrainModulus)
{
  // The same square grains split into triangles (linear P1 elements): a
  // homogeneous strain is exact on them too.
  dealii::Triangulation<2> quads, triangles;
  square_grains(3, 4, 1e-3, 2, quads);
  dealii::GridGenerator::convert_hypercube_to_simplex_mesh(quads, triangles);
  const auto materials = rock(2.3e5 * 1e4);
  const auto data =
    Mesh::analyse_grain_mesh(triangles, materials, "triangle test mesh");
  Model::ModelParameters parameters;
  parameters.plane_stress = false;
  parameters.platen_condition =
    Model::ModelParameters::PlatenCondition::frictionless;
  Model::GrainModel<2> model(triangles, data, materials, parameters);
  Model::VectorType    u      = model.create_vector();
  const double         strain = 1e-5;
  model.set_platen_shortening(strain * model.height());
  ASSERT_TRUE(
    Solvers::newton_step(model, u, newton_parameters(1e-10, 30)).converged);
  const double stress = model.top_reaction() / model.width();
  std::cout << "triangles: " << triangles.n_active_cells() << " cells, "
            << data.interfaces.size()
            << " interface segments, E_eff / E' - 1 = "
            << stress / strain / E_plane - 1 << std::endl;
  EXPECT_NEAR(stress / strain, E_plane, 0.005 * E_plane);
}

TEST(Model, MaterialIdWithoutMaterialIsNamed)
{
  dealii::Triangulation<2> triangulation;
  square_grains(2, 2, 1e-3, 1, triangulation);
  triangulation.begin_active()->set_material_id(3);
  const auto materials = rock(2.3e5);
  // Caught where the mesh is analysed (and again by the model, which can
  // be given a triangulation from elsewhere).
  try
    {
      Mesh::analyse_grain_mesh(triangulation, materials, "mesh");
      FAIL() << "material id 3 was accepted";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("has material id 3"),
                std::string::npos)
        << error.what();
    }
}

// The explicit solver's layout (interface points in DoF order, K_grains u by
// node blocks) must give the residual of the mesh-order layout with Epetra's
// product, to rounding, for a displacement that opens, closes and shears
// interfaces, with both interface quadratures.
TEST(Model, ExplicitLayoutGivesTheSameResidual)
{
  using Quadrature = Model::ModelParameters::InterfaceQuadrature;
  for (const auto quadrature : {Quadrature::nodal, Quadrature::gauss})
    {
      Specimen specimen(3,
                        4,
                        1e-3,
                        rock(2.3e5, 10),
                        Model::ModelParameters::PlatenCondition::contact,
                        0.1,
                        quadrature);
      auto    &model = *specimen.model;
      model.set_platen_shortening(2e-6);
      Model::VectorType u = model.create_vector();
      for (const auto i : u.locally_owned_elements())
        u(i) = 2e-7 * std::sin(0.37 * i) - 1e-6 * 0.5;
      u.compress(dealii::VectorOperation::insert);
      model.apply_boundary_values(u);
      model.assemble(u, false);
      const Model::VectorType mesh_order = model.right_hand_side();
      EXPECT_EQ(model.grain_product(), "CSR (Epetra)");

      model.order_for_explicit_steps();
      EXPECT_EQ(model.grain_product().find("2x2 node blocks"), 0u)
        << model.grain_product();
      model.assemble(u, false);
      Model::VectorType difference = model.right_hand_side();
      difference -= mesh_order;
      ASSERT_GT(mesh_order.l2_norm(), 0.);
      EXPECT_LT(difference.l2_norm(), 1e-12 * mesh_order.l2_norm())
        << "residual " << mesh_order.l2_norm() << ", difference "
        << difference.l2_norm();
    }
}

// The explicit steps' fused pass, assemble_and_commit(), must leave the
// model as assemble(u, false) then commit() do: the same committed history,
// traction and energies of every point, over steps that damage interfaces.
TEST(Model, AssembleAndCommitIsAssembleThenCommit)
{
  const auto make = [] {
    return Specimen(3,
                    4,
                    1e-3,
                    rock(2.3e5, 10),
                    Model::ModelParameters::PlatenCondition::contact,
                    0.1,
                    Model::ModelParameters::InterfaceQuadrature::nodal);
  };
  Specimen two_passes = make(), one_pass = make();
  for (unsigned int step = 1; step <= 3; ++step)
    for (Specimen *specimen : {&two_passes, &one_pass})
      {
        auto &model = *specimen->model;
        model.set_platen_shortening(1e-6 * step);
        Model::VectorType u = model.create_vector();
        for (const auto i : u.locally_owned_elements())
          u(i) = 1e-7 * step * std::sin(0.37 * i) - 5e-7 * step;
        u.compress(dealii::VectorOperation::insert);
        model.apply_boundary_values(u);
        if (specimen == &two_passes)
          {
            model.assemble(u, false);
            model.commit();
          }
        else
          model.assemble_and_commit(u);
      }
  const auto &a = two_passes.model->interface_points();
  const auto &b = one_pass.model->interface_points();
  ASSERT_EQ(a.size(), b.size());
  unsigned int damaged = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].owned)
      {
        damaged += a[i].committed.max_damage > 0;
        EXPECT_EQ(a[i].committed.max_damage, b[i].committed.max_damage) << i;
        EXPECT_EQ(a[i].committed_traction, b[i].committed_traction) << i;
        EXPECT_EQ(a[i].committed_jump, b[i].committed_jump) << i;
        EXPECT_EQ(a[i].work, b[i].work) << i;
        EXPECT_EQ(a[i].dissipated, b[i].dissipated) << i;
      }
  EXPECT_GT(dealii::Utilities::MPI::sum(damaged, MPI_COMM_WORLD), 0u)
    << "the steps must damage interfaces for the comparison to mean much";
  EXPECT_EQ(two_passes.model->interface_work(),
            one_pass.model->interface_work());
  EXPECT_EQ(two_passes.model->dissipated_energy(),
            one_pass.model->dissipated_energy());
  EXPECT_EQ(two_passes.model->external_work(), one_pass.model->external_work());
  // (The displacements are not in equilibrium: the work has any sign.)
  EXPECT_NE(one_pass.model->external_work(), 0.);
}

// NodeBlockStiffness on a matrix without symmetry or regular structure:
// the same product as Epetra's, and the layout check refuses a matrix whose
// owned rows do not come in whole nodes.
TEST(Model, NodeBlocksMultiplyLikeTheMatrix)
{
  const unsigned int n_nodes = 40, n_dofs = 2 * n_nodes;
  dealii::IndexSet   owned(n_dofs);
  owned.add_range(0, n_dofs);
  dealii::DynamicSparsityPattern pattern(n_dofs, n_dofs);
  const auto coupled = [](const unsigned int a, const unsigned int b) {
    return a == b || (a * 7 + b * 3) % 5 == 0;
  };
  for (unsigned int a = 0; a < n_nodes; ++a)
    for (unsigned int b = 0; b < n_nodes; ++b)
      if (coupled(a, b))
        for (unsigned int i = 0; i < 2; ++i)
          for (unsigned int j = 0; j < 2; ++j)
            pattern.add(2 * a + i, 2 * b + j);
  dealii::TrilinosWrappers::SparseMatrix matrix;
  matrix.reinit(owned, owned, pattern, MPI_COMM_SELF);
  for (unsigned int a = 0; a < n_nodes; ++a)
    for (unsigned int b = 0; b < n_nodes; ++b)
      if (coupled(a, b))
        for (unsigned int i = 0; i < 2; ++i)
          for (unsigned int j = 0; j < 2; ++j)
            matrix.set(2 * a + i,
                       2 * b + j,
                       std::sin(1.3 * (2 * a + i) + 0.7 * (2 * b + j)));
  matrix.compress(dealii::VectorOperation::insert);

  Model::VectorType u(owned, MPI_COMM_SELF), expected(owned, MPI_COMM_SELF);
  for (unsigned int i = 0; i < n_dofs; ++i)
    u(i) = std::cos(0.9 * i);
  matrix.vmult(expected, u);

  Model::NodeBlockStiffness<2> blocks;
  blocks.reinit(matrix, u.trilinos_vector().Map(), u.trilinos_vector().Map());
  ASSERT_TRUE(blocks.applicable());
  Model::VectorType product(owned, MPI_COMM_SELF);
  blocks.vmult(u.trilinos_vector()[0], product.trilinos_vector()[0]);
  product -= expected;
  EXPECT_LT(product.l2_norm(), 1e-13 * expected.l2_norm());

  // An odd number of owned rows cannot be whole nodes.
  dealii::IndexSet odd(n_dofs - 1);
  odd.add_range(0, n_dofs - 1);
  dealii::DynamicSparsityPattern odd_pattern(n_dofs - 1, n_dofs - 1);
  for (unsigned int i = 0; i < n_dofs - 1; ++i)
    odd_pattern.add(i, i);
  dealii::TrilinosWrappers::SparseMatrix odd_matrix;
  odd_matrix.reinit(odd, odd, odd_pattern, MPI_COMM_SELF);
  Model::VectorType odd_vector(odd, MPI_COMM_SELF);
  blocks.reinit(odd_matrix,
                odd_vector.trilinos_vector().Map(),
                odd_vector.trilinos_vector().Map());
  EXPECT_FALSE(blocks.applicable());
}

// Where a run's message says a vector is largest (a fault's displacement, a
// failed step's residual): the DoF, its component and its node, checked
// against deal.II's own support points and component masks.
TEST(Model, LargestEntryNamesTheDofAndItsNode)
{
  Specimen    specimen(3, 4, 1e-3, rock(2.3e5 * 1e4));
  const auto &dof_handler = specimen.model->get_dof_handler();
  const auto  y_dofs      = dealii::DoFTools::extract_dofs(
    dof_handler, dealii::ComponentMask(std::vector<bool>{false, true}));
  std::map<dealii::types::global_dof_index, dealii::Point<2>> support;
  dealii::DoFTools::map_dofs_to_support_points(specimen.model->get_mapping(),
                                               dof_handler,
                                               support);
  Model::VectorType v = specimen.model->create_vector();
  for (const auto [k, other] :
       {std::pair<unsigned int, unsigned int>{7, 30},
        std::pair<unsigned int, unsigned int>{
          static_cast<unsigned int>(v.size() / 2 + 1), 3}})
    {
      v                = 0.;
      v(k)             = -5.;
      v(other)         = 3.;
      const auto entry = Model::largest_entry(*specimen.model, v);
      EXPECT_EQ(entry.dof, k);
      EXPECT_EQ(entry.value, -5.);
      EXPECT_EQ(entry.component, y_dofs.is_element(k) ? 1u : 0u);
      EXPECT_LT((entry.position - support.at(k)).norm(), 1e-12);
      // A non-finite entry ranks above every finite one.
      v(other)              = std::numeric_limits<double>::quiet_NaN();
      const auto not_finite = Model::largest_entry(*specimen.model, v);
      EXPECT_EQ(not_finite.dof, other);
      EXPECT_NE(Model::describe_location(not_finite)
                  .find("DoF " + std::to_string(other) + " ("),
                std::string::npos);
    }
}

// The AMG's near-null space holds rigid motions: the translations and the
// rotation strain no element, and they are three independent fields.
TEST(Model, RigidBodyModesStrainNoElement)
{
  dealii::Triangulation<2> triangulation;
  square_grains(2, 3, 1e-3, 3, triangulation);
  const dealii::FESystem<2> fe(dealii::FE_Q<2>(1), 2);
  dealii::DoFHandler<2>     dof_handler(triangulation);
  dof_handler.distribute_dofs(fe);
  const std::vector<double> modes = Solvers::rigid_body_modes(dof_handler);
  const std::size_t         n     = dof_handler.n_dofs();
  ASSERT_EQ(modes.size(), 3 * n);

  const dealii::QGauss<2> quadrature(2);
  dealii::FEValues<2>     fe_values(fe, quadrature, dealii::update_gradients);
  dealii::Vector<double>  field(n);
  const dealii::FEValuesExtractors::Vector displacement(0);
  std::vector<dealii::Tensor<2, 2>>        gradients(quadrature.size());
  for (unsigned int mode = 0; mode < 3; ++mode)
    {
      for (std::size_t i = 0; i < n; ++i)
        field(i) = modes[mode * n + i];
      double largest_strain = 0., largest_gradient = 0.;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(field, gradients);
          for (const auto &g : gradients)
            {
              largest_strain =
                std::max(largest_strain, dealii::symmetrize(g).norm());
              largest_gradient = std::max(largest_gradient, g.norm());
            }
        }
      EXPECT_LT(largest_strain, 1e-12) << "mode " << mode;
      // The translations have no gradient; the rotation a unit skew one.
      EXPECT_NEAR(largest_gradient, mode < 2 ? 0. : std::sqrt(2.), 1e-12)
        << "mode " << mode;
    }
  // Each translation moves every node along its own axis only.
  double x_sum = 0., y_sum = 0., overlap = 0.;
  for (std::size_t i = 0; i < n; ++i)
    {
      x_sum += modes[i];
      y_sum += modes[n + i];
      overlap += modes[i] * modes[n + i];
    }
  EXPECT_EQ(x_sum + y_sum, static_cast<double>(n));
  EXPECT_EQ(x_sum, y_sum);
  EXPECT_EQ(overlap, 0.);
}
