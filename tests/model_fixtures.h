// Shared by the model tests: a one-mineral material file, square grain
// meshes with their own nodes, and a specimen with a model on it.
#ifndef grainczm_tests_model_fixtures_h
#define grainczm_tests_model_fixtures_h

#include <deal.II/grid/tria.h>

#include <grainczm/base/parameter_file.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/model/grain_model.h>
#include <grainczm/solvers/newton.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>

namespace grainczm
{
  namespace test_fixtures
  {

    // One mineral "Rock" and one interface type, in the file format.
    inline Materials::MaterialLibrary
    rock(const double normal_stiffness_GPa_per_m,
         const double tensile_strength_MPa = 1000,
         const double maximum_closure_um   = 5)
    {
      const std::string path = ::testing::TempDir() + "rock_" +
                               std::to_string(normal_stiffness_GPa_per_m) +
                               "_" + std::to_string(tensile_strength_MPa) +
                               "_" + std::to_string(maximum_closure_um) +
                               ".prm";
      std::ofstream(path)
        << "subsection Materials\n"
           "  set Minerals = Rock\n"
           "  set Number of interface types = 1\n"
           "  subsection Mineral Rock\n"
           "    set Abundance (%) = 100\n"
           "    set Grain size (mm) = 1\n"
           "    set Density (kg/m^3) = 2600\n"
           "    set Young's modulus (GPa) = 60\n"
           "    set Poisson's ratio = 0.25\n"
           "    set Mode I fracture toughness (MPa m^1/2) = 1\n"
           "  end\n"
           "  subsection Interface type 1\n"
           "    set Minerals = Rock, Rock\n"
           "    set Tensile strength (MPa) = "
        << tensile_strength_MPa
        << "\n"
           "    set Residual tensile strength (MPa) = 0\n"
           "    set Cohesion (MPa) = "
        << 4 * tensile_strength_MPa
        << "\n"
           "    set Residual cohesion (MPa) = 0\n"
           "    set Friction angle (degrees) = 50\n"
           "    set Residual friction angle (degrees) = 5\n"
           "    set Normal stiffness (GPa/m) = "
        << normal_stiffness_GPa_per_m
        << "\n"
           "    set Shear to normal stiffness ratio = 0.65\n"
           "  end\n"
           "end\n"
           "subsection Interface law\n"
           "  set Maximum closure (um) = "
        << maximum_closure_um << "\nend\n";
      const ParameterFile      file(path);
      dealii::ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      file.parse(prm);
      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);
      return materials;
    }

    // nx x ny square grains of size a, each meshed with m x m cells and with
    // its own nodes; boundary ids as written by grainczm mesh.
    inline void
    square_grains(const unsigned int        nx,
                  const unsigned int        ny,
                  const double              a,
                  const unsigned int        m,
                  dealii::Triangulation<2> &triangulation)
    {
      std::vector<dealii::Point<2>>    vertices;
      std::vector<dealii::CellData<2>> cells;
      for (unsigned int gy = 0; gy < ny; ++gy)
        for (unsigned int gx = 0; gx < nx; ++gx)
          {
            const unsigned int first = vertices.size();
            for (unsigned int j = 0; j <= m; ++j)
              for (unsigned int i = 0; i <= m; ++i)
                vertices.emplace_back(a * (gx + static_cast<double>(i) / m),
                                      a * (gy + static_cast<double>(j) / m));
            for (unsigned int j = 0; j < m; ++j)
              for (unsigned int i = 0; i < m; ++i)
                {
                  dealii::CellData<2> cell;
                  cell.vertices    = {first + j * (m + 1) + i,
                                      first + j * (m + 1) + i + 1,
                                      first + (j + 1) * (m + 1) + i,
                                      first + (j + 1) * (m + 1) + i + 1};
                  cell.material_id = 0;
                  cells.push_back(cell);
                }
          }
      triangulation.create_triangulation(vertices,
                                         cells,
                                         dealii::SubCellData());
      const double tolerance = 1e-9 * a;
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto c = cell->face(f)->center();
              using Geometry::BoundaryPart;
              BoundaryPart part = BoundaryPart::none;
              if (std::abs(c[1]) < tolerance)
                part = BoundaryPart::bottom;
              else if (std::abs(c[1] - ny * a) < tolerance)
                part = BoundaryPart::top;
              else if (std::abs(c[0]) < tolerance)
                part = BoundaryPart::left;
              else if (std::abs(c[0] - nx * a) < tolerance)
                part = BoundaryPart::right;
              cell->face(f)->set_boundary_id(static_cast<int>(part));
            }
    }

    inline Solvers::NewtonParameters
    newton_parameters(const double tolerance, const unsigned int iterations)
    {
      Solvers::NewtonParameters parameters;
      parameters.tolerance      = tolerance;
      parameters.max_iterations = iterations;
      return parameters;
    }

    struct Specimen
    {
      dealii::Triangulation<2>              triangulation;
      Materials::MaterialLibrary            materials;
      Mesh::GrainMeshData                   data;
      std::unique_ptr<Model::GrainModel<2>> model;
      Model::VectorType                     u;

      Specimen(const unsigned int                            nx,
               const unsigned int                            ny,
               const double                                  a,
               const Materials::MaterialLibrary             &library,
               const Model::ModelParameters::PlatenCondition platens =
                 Model::ModelParameters::PlatenCondition::frictionless,
               const double                                      friction = 0.1,
               const Model::ModelParameters::InterfaceQuadrature quadrature =
                 Model::ModelParameters::InterfaceQuadrature::nodal)
          : materials(library)
      {
        square_grains(nx, ny, a, 2, triangulation);
        data = Mesh::analyse_grain_mesh(triangulation, materials, "test mesh");
        Model::ModelParameters parameters;
        parameters.plane_stress         = false;
        parameters.platen_condition     = platens;
        parameters.platen_friction      = friction;
        parameters.interface_quadrature = quadrature;
        model = std::make_unique<Model::GrainModel<2>>(triangulation,
                                                       data,
                                                       materials,
                                                       parameters);
        u     = model->create_vector();
      }

      Solvers::NewtonResult
      step_to(const double shortening)
      {
        model->set_platen_shortening(shortening);
        const auto result =
          Solvers::newton_step(*model, u, newton_parameters(1e-10, 30));
        EXPECT_TRUE(result.converged)
          << "at shortening " << shortening << ", residuals "
          << ::testing::PrintToString(result.residuals);
        model->commit();
        return result;
      }
    };

    constexpr double E       = 60e9;
    constexpr double nu      = 0.25;
    constexpr double E_plane = E / (1 - nu * nu);
  } // namespace test_fixtures
} // namespace grainczm

#endif
