#include <grainczm/base/exceptions.h>
#include <grainczm/base/named_list.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>

namespace grainczm
{
  namespace Mesh
  {
    using Geometry::BoundaryPart;
    using Geometry::Point;

    void
    MeshParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Mesh");
      prm.declare_entry(
        "Element type",
        "auto",
        Patterns::Selection("auto|quadrilateral|triangle"),
        "Quadrilaterals (gmsh recombination, every element a quad) or "
        "triangles. auto: quadrilaterals, except in the tests of a suite at "
        "Suite/Resolution = full, which are meshed with triangles "
        "(doc/lab.md says why).");
      prm.declare_entry("Elements across a grain",
                        "3",
                        Patterns::Double(0.5),
                        "Element size = grain size of the mineral / this "
                        "number, set per grain [-].");
      prm.declare_entry("Element size (mm)",
                        "0",
                        Patterns::Double(0),
                        "Absolute element size in mm; 0 uses 'Elements "
                        "across a grain'.");
      prm.declare_entry(
        "Cohesive curves",
        "",
        Patterns::Anything(),
        "For a user's mesh (Run/Mesh file): the physical curves that are "
        "cohesive interfaces, each with its interface type, e.g. "
        "'ligament: 1; joint: 2'. Coincident faces on other named curves "
        "are then free surfaces (a pre-crack). Empty: every grain boundary "
        "is cohesive, with the type of Table 2.");
      prm.leave_subsection();
    }

    std::map<std::string, unsigned int>
    MeshParameters::cohesive_curves_of(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      const std::string text = prm.get("Cohesive curves");
      prm.leave_subsection();
      std::map<std::string, unsigned int> curves;
      for (const auto &[curve, type] :
           parse_named_list(text, "Mesh/Cohesive curves"))
        {
          std::size_t used  = 0;
          long        value = -1;
          try
            {
              value = std::stol(type, &used);
            }
          catch (const std::exception &)
            {}
          if (value < 1 || used != type.size())
            throw InputError("Mesh/Cohesive curves: curve '" + curve +
                             "' has interface type '" + type +
                             "'; give a type number 1, 2, ... (items "
                             "separated by ';').");
          curves[curve] = static_cast<unsigned int>(value);
        }
      return curves;
    }

    void
    MeshParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      element_type          = prm.get("Element type") == "triangle" ?
                                ElementType::triangle :
                                ElementType::quadrilateral;
      elements_across_grain = prm.get_double("Elements across a grain");
      element_size          = prm.get_double("Element size (mm)") * 1e-3;
      prm.leave_subsection();
    }

    double
    GrainMesh::worst_quality() const
    {
      double worst = 1.;
      for (const auto &cell : cells)
        for (unsigned int i = 0; i < nodes_per_cell; ++i)
          {
            const Point &p = nodes[cell[i]];
            const Point &n = nodes[cell[(i + 1) % nodes_per_cell]];
            const Point &m =
              nodes[cell[(i + nodes_per_cell - 1) % nodes_per_cell]];
            const double ax = n[0] - p[0], ay = n[1] - p[1];
            const double bx = m[0] - p[0], by = m[1] - p[1];
            double       q =
              (ax * by - ay * bx) / (std::hypot(ax, ay) * std::hypot(bx, by));
            if (nodes_per_cell == 3)
              q /= std::sin(M_PI / 3);
            worst = std::min(worst, q);
          }
      return worst;
    }

    void
    GrainMesh::write_msh(std::ostream                     &out,
                         const Materials::MaterialLibrary &materials) const
    {
      const unsigned int                     n_grains = grain_mineral.size();
      std::vector<std::vector<unsigned int>> grain_cells(n_grains);
      for (unsigned int c = 0; c < cells.size(); ++c)
        grain_cells[cell_grain[c]].push_back(c);
      // Nodes are numbered grain by grain by the mesher: find each block.
      std::vector<unsigned int> first_node(n_grains + 1, nodes.size());
      {
        std::vector<unsigned int> node_grain(nodes.size(), n_grains);
        for (unsigned int c = 0; c < cells.size(); ++c)
          for (unsigned int i = 0; i < nodes_per_cell; ++i)
            node_grain[cells[c][i]] = cell_grain[c];
        for (unsigned int n = nodes.size(); n-- > 0;)
          first_node[node_grain[n]] = n;
        for (unsigned int g = n_grains; g-- > 0;)
          first_node[g] = std::min(first_node[g], first_node[g + 1]);
      }
      std::map<int, std::vector<unsigned int>> lines_of_part;
      for (unsigned int l = 0; l < boundary_lines.size(); ++l)
        lines_of_part[static_cast<int>(boundary_lines[l].part)].push_back(l);

      out << std::setprecision(17);
      out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
      out << "$PhysicalNames\n"
          << materials.n_minerals() + lines_of_part.size() << '\n';
      for (const auto &[part, lines] : lines_of_part)
        out << "1 " << part << " \""
            << Geometry::to_string(static_cast<BoundaryPart>(part)) << "\"\n";
      for (unsigned int m = 0; m < materials.n_minerals(); ++m)
        out << "2 " << m + 1 << " \"" << materials.mineral(m).name << "\"\n";
      out << "$EndPhysicalNames\n";

      const auto bounding_box =
        [&](const std::vector<unsigned int> &node_list) {
          std::array<double, 4> box = {1e300, 1e300, -1e300, -1e300};
          for (const unsigned int n : node_list)
            {
              box[0] = std::min(box[0], nodes[n][0]);
              box[1] = std::min(box[1], nodes[n][1]);
              box[2] = std::max(box[2], nodes[n][0]);
              box[3] = std::max(box[3], nodes[n][1]);
            }
          return box;
        };
      out << "$Entities\n0 " << lines_of_part.size() << ' ' << n_grains
          << " 0\n";
      for (const auto &[part, lines] : lines_of_part)
        {
          std::vector<unsigned int> line_nodes;
          for (const unsigned int l : lines)
            line_nodes.insert(line_nodes.end(),
                              boundary_lines[l].node,
                              boundary_lines[l].node + 2);
          const auto box = bounding_box(line_nodes);
          out << part << ' ' << box[0] << ' ' << box[1] << " 0 " << box[2]
              << ' ' << box[3] << " 0 1 " << part << " 0\n";
        }
      for (unsigned int g = 0; g < n_grains; ++g)
        {
          std::vector<unsigned int> grain_nodes;
          for (unsigned int n = first_node[g]; n < first_node[g + 1]; ++n)
            grain_nodes.push_back(n);
          const auto box = bounding_box(grain_nodes);
          out << g + 1 << ' ' << box[0] << ' ' << box[1] << " 0 " << box[2]
              << ' ' << box[3] << " 0 1 " << grain_mineral[g] + 1 << " 0\n";
        }
      out << "$EndEntities\n";

      out << "$Nodes\n"
          << n_grains << ' ' << nodes.size() << " 1 " << nodes.size() << '\n';
      for (unsigned int g = 0; g < n_grains; ++g)
        {
          out << "2 " << g + 1 << " 0 " << first_node[g + 1] - first_node[g]
              << '\n';
          for (unsigned int n = first_node[g]; n < first_node[g + 1]; ++n)
            out << n + 1 << '\n';
          for (unsigned int n = first_node[g]; n < first_node[g + 1]; ++n)
            out << nodes[n][0] << ' ' << nodes[n][1] << " 0\n";
        }
      out << "$EndNodes\n";

      const std::size_t n_elements = cells.size() + boundary_lines.size();
      out << "$Elements\n"
          << n_grains + lines_of_part.size() << ' ' << n_elements << " 1 "
          << n_elements << '\n';
      std::size_t element = 1;
      for (const auto &[part, lines] : lines_of_part)
        {
          out << "1 " << part << " 1 " << lines.size() << '\n';
          for (const unsigned int l : lines)
            out << element++ << ' ' << boundary_lines[l].node[0] + 1 << ' '
                << boundary_lines[l].node[1] + 1 << '\n';
        }
      const int type = nodes_per_cell == 4 ? 3 : 2;
      for (unsigned int g = 0; g < n_grains; ++g)
        {
          out << "2 " << g + 1 << ' ' << type << ' ' << grain_cells[g].size()
              << '\n';
          for (const unsigned int c : grain_cells[g])
            {
              out << element++;
              for (unsigned int i = 0; i < nodes_per_cell; ++i)
                out << ' ' << cells[c][i] + 1;
              out << '\n';
            }
        }
      out << "$EndElements\n";
    }

    namespace
    {
      // gmsh keeps global state: one session per meshing, always closed.
      struct GmshSession
      {
        GmshSession()
        {
          gmsh::initialize();
          gmsh::option::setNumber("General.Terminal", 0);
          gmsh::option::setNumber("General.NumThreads", 1);
          gmsh::model::add("grains");
        }
        ~GmshSession()
        {
          gmsh::finalize();
        }
      };
    } // namespace

    GrainMesh
    mesh_grain_structure(const Geometry::GrainStructure &structure,
                         const MeshParameters           &parameters)
    {
      const auto &vertices = structure.vertices();
      const auto &edges    = structure.edges();
      const auto &grains   = structure.grains();
      const auto &specimen = structure.specimen();

      GmshSession session;
      // Element size at each vertex: the finest of the grains that meet there.
      std::vector<double> size(vertices.size(), 1e300);
      for (const auto &grain : grains)
        {
          const double h = parameters.element_size > 0 ?
                             parameters.element_size :
                             structure.nominal_grain_size(grain.mineral) /
                               parameters.elements_across_grain;
          for (const unsigned int v : grain.vertices)
            size[v] = std::min(size[v], h);
        }
      for (unsigned int v = 0; v < vertices.size(); ++v)
        if (size[v] < 1e300) // vertices of collapsed grains are unused
          gmsh::model::geo::addPoint(
            vertices[v][0], vertices[v][1], 0, size[v], v + 1);
      const int centre = vertices.size() + 1;
      if (specimen.shape == Geometry::Specimen::Shape::disc)
        gmsh::model::geo::addPoint(
          specimen.diameter / 2, specimen.diameter / 2, 0, 0, centre);
      for (unsigned int e = 0; e < edges.size(); ++e)
        {
          const int a = edges[e].vertex[0] + 1, b = edges[e].vertex[1] + 1;
          if (edges[e].is_arc)
            gmsh::model::geo::addCircleArc(a, centre, b, e + 1);
          else
            gmsh::model::geo::addLine(a, b, e + 1);
        }
      for (unsigned int g = 0; g < grains.size(); ++g)
        {
          std::vector<int> loop;
          for (unsigned int k = 0; k < grains[g].edges.size(); ++k)
            {
              const unsigned int e = grains[g].edges[k];
              loop.push_back(edges[e].vertex[0] == grains[g].vertices[k] ?
                               static_cast<int>(e + 1) :
                               -static_cast<int>(e + 1));
            }
          gmsh::model::geo::addCurveLoop(loop, g + 1);
          gmsh::model::geo::addPlaneSurface({static_cast<int>(g + 1)}, g + 1);
        }
      gmsh::model::geo::synchronize();

      const bool quads =
        parameters.element_type == MeshParameters::ElementType::quadrilateral;
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
      if (quads)
        {
          // Algorithm 8 (frontal-Delaunay for quads) crashes in gmsh 4.8 on
          // these geometries; frontal-Delaunay + blossom recombination works.
          gmsh::option::setNumber("Mesh.Algorithm", 6);
          gmsh::option::setNumber("Mesh.RecombineAll", 1);
          // Blossom full-quad recombination: every element a quadrilateral
          // without the 4x subdivision (3-4x fewer cells, better quality).
          gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 3);
          gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 0);
          // The topology optimisation after recombination costs 10x the
          // meshing time on ~2000 small surfaces for little gain.
          gmsh::option::setNumber("Mesh.RecombineOptimizeTopology", 0);
        }
      else
        gmsh::option::setNumber("Mesh.Algorithm", 6);
      try
        {
          gmsh::model::mesh::generate(2);
        }
      catch (const std::exception &error)
        {
          throw InputError(
            std::string("gmsh could not mesh the grain structure: ") +
            error.what());
        }

      std::vector<std::size_t> node_tags;
      std::vector<double>      coordinates, parametric;
      gmsh::model::mesh::getNodes(node_tags, coordinates, parametric);
      std::map<std::size_t, Point> position;
      for (std::size_t i = 0; i < node_tags.size(); ++i)
        position[node_tags[i]] = {coordinates[3 * i], coordinates[3 * i + 1]};

      GrainMesh mesh;
      mesh.nodes_per_cell = quads ? 4 : 3;
      // Duplicate: each grain gets its own copy of every node it uses.
      std::vector<std::map<std::size_t, unsigned int>> copy(grains.size());
      const auto copy_of = [&](const unsigned int g, const std::size_t tag) {
        const auto it = copy[g].find(tag);
        if (it != copy[g].end())
          return it->second;
        const unsigned int id = mesh.nodes.size();
        mesh.nodes.push_back(position.at(tag));
        copy[g][tag] = id;
        return id;
      };
      const int wanted_type = quads ? 3 : 2;
      for (unsigned int g = 0; g < grains.size(); ++g)
        {
          mesh.grain_mineral.push_back(grains[g].mineral);
          std::vector<int>                      types;
          std::vector<std::vector<std::size_t>> element_tags, element_nodes;
          gmsh::model::mesh::getElements(
            types, element_tags, element_nodes, 2, g + 1);
          for (unsigned int t = 0; t < types.size(); ++t)
            {
              if (types[t] != wanted_type)
                throw InputError("gmsh produced elements of type " +
                                 std::to_string(types[t]) + " in grain " +
                                 std::to_string(g) +
                                 "; try Mesh/Element type = triangle.");
              for (std::size_t k = 0; k < element_tags[t].size(); ++k)
                {
                  std::array<unsigned int, 4> cell = {0, 0, 0, 0};
                  for (unsigned int i = 0; i < mesh.nodes_per_cell; ++i)
                    cell[i] =
                      copy_of(g, element_nodes[t][k * mesh.nodes_per_cell + i]);
                  mesh.cells.push_back(cell);
                  mesh.cell_grain.push_back(g);
                }
            }
          if (types.empty())
            throw InputError("gmsh produced no element in grain " +
                             std::to_string(g) +
                             "; refine Mesh/Elements across a grain.");
        }
      for (unsigned int e = 0; e < edges.size(); ++e)
        {
          std::vector<int>                      types;
          std::vector<std::vector<std::size_t>> element_tags, element_nodes;
          gmsh::model::mesh::getElements(
            types, element_tags, element_nodes, 1, e + 1);
          for (unsigned int t = 0; t < types.size(); ++t)
            for (std::size_t k = 0; k < element_tags[t].size(); ++k)
              {
                const std::size_t n0 = element_nodes[t][2 * k],
                                  n1 = element_nodes[t][2 * k + 1];
                if (edges[e].boundary != BoundaryPart::none)
                  mesh.boundary_lines.push_back(
                    {{copy_of(edges[e].grain[0], n0),
                      copy_of(edges[e].grain[0], n1)},
                     edges[e].boundary});
                else
                  {
                    const unsigned int ga = edges[e].grain[0],
                                       gb = edges[e].grain[1];
                    mesh.interface_segments.push_back(
                      {{copy_of(ga, n0), copy_of(ga, n1)},
                       {copy_of(gb, n0), copy_of(gb, n1)},
                       ga,
                       gb});
                  }
              }
        }
      return mesh;
    }
  } // namespace Mesh
} // namespace grainczm
