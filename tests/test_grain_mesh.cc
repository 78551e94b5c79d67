// Grain structures, their gmsh meshes with duplicated nodes and the reading
// into deal.II, on small specimens (tens to hundreds of grains).
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/mesh/grain_mesh_reader.h>

#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace grainczm;

namespace
{
  const std::string source_dir = GRAINCZM_SOURCE_DIR;

  const Materials::MaterialLibrary &
  lac_du_bonnet()
  {
    static Materials::MaterialLibrary materials = [] {
      const ParameterFile file(source_dir + "/prm/materials/lac_du_bonnet.prm");
      dealii::ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      file.parse(prm);
      Materials::MaterialLibrary m;
      m.parse_parameters(prm);
      return m;
    }();
    return materials;
  }

  Geometry::Specimen
  rectangle(const double width_mm, const double height_mm)
  {
    Geometry::Specimen s;
    s.shape    = Geometry::Specimen::Shape::rectangle;
    s.width    = width_mm * 1e-3;
    s.height   = height_mm * 1e-3;
    s.diameter = 0;
    return s;
  }

  Geometry::Specimen
  disc(const double diameter_mm)
  {
    Geometry::Specimen s;
    s.shape    = Geometry::Specimen::Shape::disc;
    s.width    = 0;
    s.height   = 0;
    s.diameter = diameter_mm * 1e-3;
    return s;
  }

  Geometry::TessellationParameters
  tessellation(const unsigned int                           seed   = 1,
               const double                                 factor = 1.,
               const Geometry::TessellationParameters::Kind kind =
                 Geometry::TessellationParameters::Kind::laguerre)
  {
    Geometry::TessellationParameters p;
    p.kind                  = kind;
    p.seed                  = seed;
    p.grain_size_factor     = factor;
    p.minimum_edge_fraction = 0.1;
    p.minimum_roundness     = 0.2;
    return p;
  }

  Mesh::MeshParameters
  mesh_parameters(const double across = 2)
  {
    Mesh::MeshParameters p;
    p.element_type          = Mesh::MeshParameters::ElementType::quadrilateral;
    p.elements_across_grain = across;
    p.element_size          = 0;
    return p;
  }

  std::string
  write_mesh(const Geometry::GrainStructure &structure, const std::string &name)
  {
    const Mesh::GrainMesh mesh =
      Mesh::mesh_grain_structure(structure, mesh_parameters());
    const std::string path = ::testing::TempDir() + name;
    std::ofstream     out(path);
    mesh.write_msh(out, lac_du_bonnet());
    return path;
  }

  std::string
  read_text(const std::string &path)
  {
    std::ifstream      in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::string
  error_reading(const std::string &path)
  {
    dealii::Triangulation<2> triangulation;
    try
      {
        Mesh::read_grain_mesh(path, lac_du_bonnet(), triangulation);
      }
    catch (const InputError &error)
      {
        return error.what();
      }
    ADD_FAILURE() << "no InputError reading " << path;
    return "";
  }

  std::string
  replaced(std::string text, const std::string &from, const std::string &to)
  {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
      text.replace(at, from.size(), to);
    return text;
  }

  // Meshes a .geo text with the gmsh API into an MSH 4.1 file.
  std::string
  mesh_geo(const std::string &geo_text, const std::string &name)
  {
    const std::string geo = ::testing::TempDir() + name + ".geo";
    const std::string msh = ::testing::TempDir() + name + ".msh";
    std::ofstream(geo) << geo_text;
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::open(geo);
    gmsh::model::mesh::generate(2);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::write(msh);
    gmsh::finalize();
    return msh;
  }
} // namespace

TEST(GrainStructure, AreaFractionsAndGrainSizesMatchTable1)
{
  // The Brazilian disc: about 740 grains (>= 500, as the requirement asks).
  const Geometry::GrainStructure structure(disc(50),
                                           tessellation(),
                                           lac_du_bonnet());
  ASSERT_GE(structure.grains().size(), 500u);
  const auto  fractions = structure.area_fractions();
  const auto  diameters = structure.mean_equivalent_diameters();
  const auto &materials = lac_du_bonnet();
  for (unsigned int m = 0; m < materials.n_minerals(); ++m)
    {
      const double target = materials.mineral(m).abundance / 0.99; // normalised
      EXPECT_NEAR(fractions[m], target, 0.01) << materials.mineral(m).name;
      EXPECT_NEAR(diameters[m],
                  materials.mineral(m).grain_size,
                  0.15 * materials.mineral(m).grain_size)
        << materials.mineral(m).name;
    }
}

TEST(GrainStructure, VoronoiFractionsOnASmallSpecimen)
{
  const Geometry::GrainStructure structure(
    rectangle(20, 20),
    tessellation(3, 1., Geometry::TessellationParameters::Kind::voronoi),
    lac_du_bonnet());
  EXPECT_GT(structure.grains().size(), 50u);
  const auto fractions = structure.area_fractions();
  for (unsigned int m = 0; m < lac_du_bonnet().n_minerals(); ++m)
    EXPECT_NEAR(fractions[m],
                lac_du_bonnet().mineral(m).abundance / 0.99,
                0.01);
}

TEST(GrainStructure, ClippedExactlyToRectangleAndDisc)
{
  const Geometry::GrainStructure box(rectangle(12, 20),
                                     tessellation(),
                                     lac_du_bonnet());
  double                         area = 0;
  for (const auto &g : box.grains())
    area += g.area;
  EXPECT_NEAR(area, 12e-3 * 20e-3, 1e-12 * 12e-3 * 20e-3);
  for (const auto &p : box.vertices())
    {
      EXPECT_GE(p[0], -1e-15);
      EXPECT_LE(p[0], 12e-3 + 1e-15);
    }

  const Geometry::GrainStructure round(disc(16),
                                       tessellation(2),
                                       lac_du_bonnet());
  area = 0;
  for (const auto &g : round.grains())
    area += g.area;
  // Rim arcs are exact: the grains tile the disc.
  EXPECT_NEAR(area, M_PI * 8e-3 * 8e-3, 1e-12 * M_PI * 8e-3 * 8e-3);
  double rim = 0;
  for (unsigned int e = 0; e < round.edges().size(); ++e)
    if (round.edges()[e].boundary == Geometry::BoundaryPart::rim)
      {
        rim += round.edge_length(e);
        for (const unsigned int v : round.edges()[e].vertex)
          EXPECT_NEAR(std::hypot(round.vertices()[v][0] - 8e-3,
                                 round.vertices()[v][1] - 8e-3),
                      8e-3,
                      1e-12);
      }
  EXPECT_NEAR(rim, M_PI * 16e-3, 1e-12);
}

TEST(GrainStructure, ShortEdgesAreMergedAway)
{
  const Geometry::GrainStructure structure(rectangle(20, 30),
                                           tessellation(5),
                                           lac_du_bonnet());
  // 0.1 of the smallest grain size (biotite, 0.75 mm).
  EXPECT_GE(structure.minimum_edge_length(), 0.1 * 0.75e-3 * (1 - 1e-12));
}

TEST(GrainMesh, EveryGrainBoundarySegmentPairedOnce)
{
  const Geometry::GrainStructure structure(rectangle(10, 14),
                                           tessellation(),
                                           lac_du_bonnet());
  const Mesh::GrainMesh          mesh =
    Mesh::mesh_grain_structure(structure, mesh_parameters());
  const std::string path = ::testing::TempDir() + "paired.msh";
  {
    std::ofstream out(path);
    mesh.write_msh(out, lac_du_bonnet());
  }
  dealii::Triangulation<2>  triangulation;
  const Mesh::GrainMeshData data =
    Mesh::read_grain_mesh(path, lac_du_bonnet(), triangulation);
  EXPECT_EQ(data.n_grains, structure.grains().size());
  EXPECT_EQ(data.interfaces.size(), mesh.interface_segments.size());
  EXPECT_NEAR(data.interface_length,
              structure.interface_length(),
              1e-9 * structure.interface_length());
  EXPECT_NEAR(data.area, 10e-3 * 14e-3, 1e-9 * 10e-3 * 14e-3);
  // Each pair joins two different grains whose minerals give its type.
  std::vector<dealii::Triangulation<2>::active_cell_iterator> cells;
  for (const auto &cell : triangulation.active_cell_iterators())
    cells.push_back(cell);
  for (const auto &pair : data.interfaces)
    {
      EXPECT_NE(data.cell_grain[pair.cell_a], data.cell_grain[pair.cell_b]);
      EXPECT_EQ(pair.interface_type,
                lac_du_bonnet().interface_type_between(
                  cells[pair.cell_a]->material_id(),
                  cells[pair.cell_b]->material_id()));
      const auto fa = cells[pair.cell_a]->face(pair.face_a);
      const auto fb = cells[pair.cell_b]->face(pair.face_b);
      for (unsigned int v = 0; v < 2; ++v)
        EXPECT_LT(fa->vertex(v).distance(fb->vertex(pair.matching_vertex[v])),
                  1e-15);
    }
  // The duplication survives reading: one vertex per node of the file.
  EXPECT_EQ(triangulation.n_vertices(), mesh.nodes.size());
  // The trap: the file-name reader goes through the gmsh API, which merges
  // coincident nodes (Debian's deal.II 9.4.1: 1,455 vertices of 1,851 here).
  // grainczm never takes that path; this documents why.
  dealii::Triangulation<2> merged;
  dealii::GridIn<2>        grid_in;
  grid_in.attach_triangulation(merged);
  grid_in.read_msh(path);
  EXPECT_LT(merged.n_vertices(), mesh.nodes.size())
    << "GridIn::read_msh(filename) no longer merges nodes: the trap is gone";
}

TEST(GrainMesh, TrianglesAsAnOption)
{
  const Geometry::GrainStructure structure(rectangle(8, 12),
                                           tessellation(6),
                                           lac_du_bonnet());
  auto                           parameters = mesh_parameters();
  parameters.element_type = Mesh::MeshParameters::ElementType::triangle;
  const Mesh::GrainMesh mesh =
    Mesh::mesh_grain_structure(structure, parameters);
  EXPECT_EQ(mesh.nodes_per_cell, 3u);
  const std::string path = ::testing::TempDir() + "triangles.msh";
  {
    std::ofstream out(path);
    mesh.write_msh(out, lac_du_bonnet());
  }
  dealii::Triangulation<2> triangulation;
  const auto data = Mesh::read_grain_mesh(path, lac_du_bonnet(), triangulation);
  EXPECT_EQ(data.interfaces.size(), mesh.interface_segments.size());
  EXPECT_NEAR(data.interface_length,
              structure.interface_length(),
              1e-9 * structure.interface_length());
  for (const auto &cell : triangulation.active_cell_iterators())
    EXPECT_EQ(cell->n_vertices(), 3u);
}

TEST(GrainMesh, SameSeedSameBytesOtherSeedOtherMesh)
{
  const auto make = [](const unsigned int seed, const std::string &name) {
    const Geometry::GrainStructure structure(rectangle(8, 10),
                                             tessellation(seed),
                                             lac_du_bonnet());
    return read_text(write_mesh(structure, name));
  };
  const std::string first = make(11, "seed11a.msh");
  EXPECT_EQ(first, make(11, "seed11b.msh"));
  EXPECT_NE(first, make(12, "seed12.msh"));
}

TEST(GrainMesh, DiscMeshReadsWithRimBoundary)
{
  const Geometry::GrainStructure structure(disc(12),
                                           tessellation(4),
                                           lac_du_bonnet());
  const std::string              path = write_mesh(structure, "disc.msh");
  dealii::Triangulation<2>       triangulation;
  const auto data = Mesh::read_grain_mesh(path, lac_du_bonnet(), triangulation);
  EXPECT_EQ(data.n_grains, structure.grains().size());
  // Straight boundary faces approximate the rim from inside.
  EXPECT_NEAR(data.boundary_length, M_PI * 12e-3, 2e-3 * M_PI * 12e-3);
  EXPECT_LT(data.boundary_length, M_PI * 12e-3);
  for (const auto &cell : triangulation.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() != 0)
        EXPECT_EQ(cell->face(f)->boundary_id(),
                  static_cast<int>(Geometry::BoundaryPart::rim));
}

TEST(GrainMesh, UserMeshWithOneInterface)
{
  const std::string geo =
    read_text(source_dir + "/meshes/examples/two_blocks.geo");
  const std::string        path = mesh_geo(geo, "two_blocks");
  dealii::Triangulation<2> triangulation;
  const auto data = Mesh::read_grain_mesh(path, lac_du_bonnet(), triangulation);
  EXPECT_EQ(data.n_grains, 2u);
  EXPECT_EQ(data.interfaces.size(), 10u); // 11 transfinite nodes per side
  EXPECT_NEAR(data.interface_length, 10e-3, 1e-15);
  const unsigned int quartz  = lac_du_bonnet().mineral_index("Quartz");
  const unsigned int biotite = lac_du_bonnet().mineral_index("Biotite");
  for (const auto &pair : data.interfaces)
    EXPECT_EQ(pair.interface_type,
              lac_du_bonnet().interface_type_between(quartz, biotite));
}

TEST(GrainMesh, BadMeshesAreRejectedWithReasons)
{
  // Unreadable.
  EXPECT_NE(error_reading("/nonexistent/mesh.msh").find("does not exist"),
            std::string::npos);
  // Truncated.
  const Geometry::GrainStructure structure(rectangle(8, 8),
                                           tessellation(),
                                           lac_du_bonnet());
  const std::string full = read_text(write_mesh(structure, "full.msh"));
  const std::string truncated_path = ::testing::TempDir() + "truncated.msh";
  std::ofstream(truncated_path) << full.substr(0, full.size() / 2);
  EXPECT_NE(error_reading(truncated_path).find("truncated"), std::string::npos);
  // Not a grain mesh: the two blocks share their interface nodes.
  const std::string example =
    read_text(source_dir + "/meshes/examples/two_blocks.geo");
  std::string shared = replaced(example,
                                "Curve Loop(2) = {5, 6, 7, 8};",
                                "Curve Loop(2) = {-3, 6, 7, 8};");
  shared = replaced(shared, "Line(6) = {6, 7};", "Line(6) = {3, 7};");
  shared = replaced(shared, "Line(8) = {8, 5};", "Line(8) = {8, 4};");
  EXPECT_NE(error_reading(mesh_geo(shared, "shared")).find("not duplicated"),
            std::string::npos);
  // Unmatched interface faces: the two sides meshed with different nodes.
  const std::string unmatched = replaced(
    example,
    "Transfinite Curve {1, 2, 3, 4, 5, 6, 7, 8} = 11;",
    "Transfinite Curve {1, 2, 3, 4} = 11; Transfinite Curve {5, 6, 7, 8} = 8;");
  EXPECT_NE(error_reading(mesh_geo(unmatched, "unmatched"))
              .find("unmatched interface faces"),
            std::string::npos);
  // A body named after no mineral.
  const std::string unknown = replaced(example, "\"Biotite\"", "\"Granite\"");
  EXPECT_NE(error_reading(mesh_geo(unknown, "unknown"))
              .find("No mineral is called 'Granite'"),
            std::string::npos);
}

TEST(GrainStructure, GrainLargerThanSpecimenIsRejected)
{
  try
    {
      Geometry::GrainStructure structure(rectangle(4, 4),
                                         tessellation(1, 1.),
                                         lac_du_bonnet());
      FAIL() << "no error for 3.5 mm grains in a 4 mm specimen";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("Grain size (mm)"),
                std::string::npos)
        << error.what();
    }
}
