#include <grainczm/base/exceptions.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>

#include "polygon_tools.h"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <numeric>
#include <random>
#include <set>

namespace grainczm
{
  namespace Geometry
  {
    using namespace polygon_tools;

    namespace
    {
      constexpr double mm = 1e-3;

      using Kernel  = CGAL::Exact_predicates_inexact_constructions_kernel;
      using VertexB = CGAL::Regular_triangulation_vertex_base_2<Kernel>;
      using VertexI = CGAL::
        Triangulation_vertex_base_with_info_2<unsigned int, Kernel, VertexB>;
      using FaceB   = CGAL::Regular_triangulation_face_base_2<Kernel>;
      using TDS     = CGAL::Triangulation_data_structure_2<VertexI, FaceB>;
      using Regular = CGAL::Regular_triangulation_2<Kernel, TDS>;
      using WPoint  = Kernel::Weighted_point_2;
      using CPoint  = Kernel::Point_2;
      // Sutherland-Hodgman clipping of a convex polygon by the half-plane
      // n . x <= c.
      std::vector<Point>
      clip(const std::vector<Point> &polygon,
           const double              nx,
           const double              ny,
           const double              c)
      {
        std::vector<Point> result;
        const std::size_t  n = polygon.size();
        for (std::size_t i = 0; i < n; ++i)
          {
            const Point &p  = polygon[i];
            const Point &q  = polygon[(i + 1) % n];
            const double dp = nx * p[0] + ny * p[1] - c;
            const double dq = nx * q[0] + ny * q[1] - c;
            if (dp <= 0)
              result.push_back(p);
            if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0))
              {
                const double t = dp / (dp - dq);
                Point        x;
                x[0] = p[0] + t * (q[0] - p[0]);
                x[1] = p[1] + t * (q[1] - p[1]);
                // Points on the clipping line are put exactly on it so that
                // boundary vertices lie on the specimen's sides.
                if (nx != 0 && ny == 0)
                  x[0] = c / nx;
                if (ny != 0 && nx == 0)
                  x[1] = c / ny;
                result.push_back(x);
              }
          }
        return result;
      }

      // Angle of the counter-clockwise arc from a to b about centre.
      double
      arc_angle(const Point &a, const Point &b, const Point &centre)
      {
        const double ta = std::atan2(a[1] - centre[1], a[0] - centre[0]);
        double       tb = std::atan2(b[1] - centre[1], b[0] - centre[0]);
        while (tb < ta)
          tb += 2 * M_PI;
        return tb - ta;
      }

      // Convex polygon intersected with the disc: straight sides inside, rim
      // arcs where the polygon leaves the disc. arc[i]: side i -> i+1 is an
      // arc.
      void
      clip_to_disc(const std::vector<Point> &polygon,
                   const Point              &centre,
                   const double              radius,
                   std::vector<Point>       &result,
                   std::vector<bool>        &arc)
      {
        result.clear();
        arc.clear();
        const auto inside = [&](const Point &p) {
          return distance(p, centre) <= radius;
        };
        const auto on_circle = [&](const Point &p) {
          const double r = distance(p, centre);
          Point        q;
          q[0] = centre[0] + (p[0] - centre[0]) * radius / r;
          q[1] = centre[1] + (p[1] - centre[1]) * radius / r;
          return q;
        };
        const std::size_t n = polygon.size();
        for (std::size_t i = 0; i < n; ++i)
          {
            const Point &p = polygon[i];
            const Point &q = polygon[(i + 1) % n];
            if (inside(p))
              {
                result.push_back(p);
                arc.push_back(false);
              }
            // Intersections of p + t (q - p) with the circle, t in (0, 1).
            const double dx = q[0] - p[0], dy = q[1] - p[1];
            const double fx = p[0] - centre[0], fy = p[1] - centre[1];
            const double a            = dx * dx + dy * dy;
            const double b            = 2 * (fx * dx + fy * dy);
            const double c            = fx * fx + fy * fy - radius * radius;
            const double discriminant = b * b - 4 * a * c;
            if (discriminant <= 0)
              continue;
            const double root = std::sqrt(discriminant);
            for (const double t :
                 {(-b - root) / (2 * a), (-b + root) / (2 * a)})
              if (t > 0 && t < 1)
                {
                  Point x;
                  x[0]                = p[0] + t * dx;
                  x[1]                = p[1] + t * dy;
                  const bool entering = (2 * a * t + b) < 0;
                  result.push_back(on_circle(x));
                  // Leaving the disc: the boundary follows the rim from here
                  // to the next entry point.
                  arc.push_back(!entering);
                }
          }
        if (result.size() < 3 && !(result.size() == 2 && (arc[0] || arc[1])))
          {
            result.clear();
            arc.clear();
          }
      }
    } // namespace

    const char *
    to_string(const BoundaryPart part)
    {
      switch (part)
        {
          case BoundaryPart::none:
            return "interface";
          case BoundaryPart::bottom:
            return "bottom";
          case BoundaryPart::right:
            return "right";
          case BoundaryPart::top:
            return "top";
          case BoundaryPart::left:
            return "left";
          case BoundaryPart::rim:
            return "rim";
        }
      return "unknown";
    }

    double
    Specimen::area() const
    {
      return shape == Shape::rectangle ? width * height :
                                         M_PI * diameter * diameter / 4;
    }

    Point
    Specimen::centre() const
    {
      return shape == Shape::disc ? Point{diameter / 2, diameter / 2} :
                                    Point{width / 2, height / 2};
    }

    double
    Specimen::tolerance() const
    {
      return 1e-9 * (shape == Shape::disc ? diameter : std::max(width, height));
    }

    bool
    Specimen::on_boundary(const Point &p) const
    {
      const double tol = tolerance();
      if (shape == Shape::disc)
        return std::abs(distance(p, centre()) - diameter / 2) < tol;
      return std::abs(p[0]) < tol || std::abs(p[1]) < tol ||
             std::abs(p[0] - width) < tol || std::abs(p[1] - height) < tol;
    }

    bool
    Specimen::is_corner(const Point &p) const
    {
      const double tol = tolerance();
      return shape == Shape::rectangle &&
             (std::abs(p[0]) < tol || std::abs(p[0] - width) < tol) &&
             (std::abs(p[1]) < tol || std::abs(p[1] - height) < tol);
    }

    void
    Specimen::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Specimen");
      prm.declare_entry("Shape",
                        "rectangle",
                        Patterns::Selection("rectangle|disc"),
                        "rectangle: UCS and biaxial specimen; disc: Brazilian "
                        "specimen.");
      prm.declare_entry("Width (mm)",
                        "50",
                        Patterns::Double(0),
                        "Width of the rectangle, in mm.");
      prm.declare_entry("Height (mm)",
                        "100",
                        Patterns::Double(0),
                        "Height of the rectangle (loading direction), in mm.");
      prm.declare_entry("Diameter (mm)",
                        "50",
                        Patterns::Double(0),
                        "Diameter of the disc, in mm.");
      prm.leave_subsection();
    }

    void
    Specimen::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Specimen");
      shape    = prm.get("Shape") == "disc" ? Shape::disc : Shape::rectangle;
      width    = prm.get_double("Width (mm)") * mm;
      height   = prm.get_double("Height (mm)") * mm;
      diameter = prm.get_double("Diameter (mm)") * mm;
      prm.leave_subsection();
      const bool ok =
        shape == Shape::disc ? diameter > 0 : (width > 0 && height > 0);
      if (!ok)
        throw InputError(shape == Shape::disc ?
                           "Specimen/Diameter (mm) must be > 0." :
                           "Specimen/Width (mm) and Height (mm) must be > 0.");
    }

    void
    TessellationParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Grain structure");
      prm.declare_entry("Tessellation",
                        "laguerre",
                        Patterns::Selection("voronoi|laguerre"),
                        "voronoi: equal-weight cells, minerals assigned to "
                        "match the area fractions; laguerre: power diagram "
                        "whose weights give each mineral its own grain size "
                        "(Table 1).");
      prm.declare_entry("Random seed",
                        "1",
                        Patterns::Integer(0),
                        "Seed of the random generator: the same seed gives "
                        "the same structure and mesh.");
      prm.declare_entry("Grain size factor",
                        "1",
                        Patterns::Double(0),
                        "Multiplies Table 1's grain sizes [-]: values > 1 "
                        "give fewer, larger grains (fast test specimens).");
      prm.declare_entry("Minimum roundness",
                        "0.2",
                        Patterns::Double(0, 0.7),
                        "Grains whose roundness 4 pi A / P^2 (1 for a disc, "
                        "0.6 for an equilateral triangle) is below this are "
                        "slivers and join their neighbour across their "
                        "longest edge [-].");
      prm.declare_entry("Minimum edge fraction",
                        "0.1",
                        Patterns::Double(0, 0.5),
                        "Grain-boundary edges shorter than this fraction of "
                        "the local grain size are merged away [-].");
      prm.leave_subsection();
    }

    void
    TessellationParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Grain structure");
      kind =
        prm.get("Tessellation") == "voronoi" ? Kind::voronoi : Kind::laguerre;
      seed                  = prm.get_integer("Random seed");
      grain_size_factor     = prm.get_double("Grain size factor");
      minimum_edge_fraction = prm.get_double("Minimum edge fraction");
      minimum_roundness     = prm.get_double("Minimum roundness");
      prm.leave_subsection();
      if (!(grain_size_factor > 0))
        throw InputError("Grain structure/Grain size factor must be > 0.");
    }

    GrainStructure::GrainStructure(const Specimen                   &specimen,
                                   const TessellationParameters     &parameters,
                                   const Materials::MaterialLibrary &materials)
        : specimen_(specimen)
        , parameters_(parameters)
        , materials_(materials)
    {
      const unsigned int n_minerals = materials.n_minerals();
      double             total      = 0;
      for (unsigned int m = 0; m < n_minerals; ++m)
        total += materials.mineral(m).abundance;
      const double smallest_side = specimen.shape == Specimen::Shape::disc ?
                                     specimen.diameter :
                                     std::min(specimen.width, specimen.height);
      std::vector<unsigned int> n_grains(n_minerals);
      unsigned int              n_total = 0;
      for (unsigned int m = 0; m < n_minerals; ++m)
        {
          target_fraction.push_back(materials.mineral(m).abundance / total);
          target_diameter.push_back(nominal_grain_size(m));
          if (target_diameter[m] > 0.5 * smallest_side)
            throw InputError(
              "Materials/Mineral " + materials.mineral(m).name +
              "/Grain size (mm) times Grain structure/Grain size factor gives "
              "grains of " +
              std::to_string(target_diameter[m] / mm) +
              " mm, larger than half the specimen's smallest dimension (" +
              std::to_string(smallest_side / mm) +
              " mm): the specimen cannot hold a grain structure.");
          const double grain_area = M_PI * std::pow(target_diameter[m], 2) / 4;
          n_grains[m]             = static_cast<unsigned int>(
            std::lround(target_fraction[m] * specimen.area() / grain_area));
          n_total += n_grains[m];
        }
      if (n_total < 4)
        throw InputError("The specimen holds fewer than 4 grains with these "
                         "grain sizes; reduce Grain structure/Grain size "
                         "factor.");

      // Seeds: random sequential addition of discs of radius gamma d/2,
      // largest first, so that neighbouring seeds keep a distance fitting
      // their sizes. Reproducible for a given seed.
      std::mt19937_64                        random(parameters.seed);
      std::uniform_real_distribution<double> uniform(0., 1.);
      std::vector<unsigned int>              order;
      for (unsigned int m = 0; m < n_minerals; ++m)
        order.push_back(m);
      std::sort(order.begin(),
                order.end(),
                [&](unsigned int a, unsigned int b) {
                  return target_diameter[a] > target_diameter[b];
                });
      const bool laguerre =
        parameters.kind == TessellationParameters::Kind::laguerre;
      const double box_w = specimen.shape == Specimen::Shape::disc ?
                             specimen.diameter :
                             specimen.width;
      const double box_h = specimen.shape == Specimen::Shape::disc ?
                             specimen.diameter :
                             specimen.height;
      const double d_mean =
        std::sqrt(specimen.area() / n_total * 4 / M_PI); // Voronoi
      const double cell =
        *std::max_element(target_diameter.begin(), target_diameter.end());
      const unsigned int nx =
        std::max(1u, static_cast<unsigned int>(box_w / cell));
      const unsigned int ny =
        std::max(1u, static_cast<unsigned int>(box_h / cell));
      std::vector<std::vector<unsigned int>> bins(nx * ny);
      std::vector<Point>                     seeds;
      std::vector<double>                    radii;
      std::vector<unsigned int>              seed_minerals;
      const auto                             bin_of = [&](const Point &p) {
        const unsigned int i =
          std::min(nx - 1, static_cast<unsigned int>(p[0] / box_w * nx));
        const unsigned int j =
          std::min(ny - 1, static_cast<unsigned int>(p[1] / box_h * ny));
        return j * nx + i;
      };
      const Point centre = {specimen.diameter / 2, specimen.diameter / 2};
      for (const unsigned int m : order)
        for (unsigned int g = 0; g < n_grains[m]; ++g)
          {
            double       gamma = 0.7;
            const double d     = laguerre ? target_diameter[m] : d_mean;
            Point        p;
            for (unsigned int attempt = 0;; ++attempt)
              {
                if (attempt > 0 && attempt % 200 == 0)
                  gamma *= 0.9;
                p[0] = uniform(random) * box_w;
                p[1] = uniform(random) * box_h;
                if (specimen.shape == Specimen::Shape::disc &&
                    distance(p, centre) > specimen.diameter / 2)
                  continue;
                const double r  = gamma * d / 2;
                bool         ok = true;
                const int    bi = bin_of(p) % nx, bj = bin_of(p) / nx;
                for (int j = std::max(0, bj - 1);
                     ok && j <= std::min<int>(ny - 1, bj + 1);
                     ++j)
                  for (int i = std::max(0, bi - 1);
                       ok && i <= std::min<int>(nx - 1, bi + 1);
                       ++i)
                    for (const unsigned int other : bins[j * nx + i])
                      if (distance(p, seeds[other]) < r + gamma * radii[other])
                        {
                          ok = false;
                          break;
                        }
                if (ok)
                  break;
              }
            bins[bin_of(p)].push_back(seeds.size());
            seeds.push_back(p);
            radii.push_back(d / 2);
            seed_minerals.push_back(m);
          }

      std::vector<double> weights(seeds.size(), 0.);
      std::vector<double> scale(n_minerals, 1.);
      // Laguerre: weights r^2, rescaled per mineral until the area fractions
      // match Table 1 (a few passes).
      const unsigned int n_passes = laguerre ? 8 : 1;
      for (unsigned int pass = 0; pass < n_passes; ++pass)
        {
          if (laguerre)
            for (unsigned int i = 0; i < seeds.size(); ++i)
              weights[i] =
                std::pow(0.7 * radii[i] * scale[seed_minerals[i]], 2);
          tessellate(seeds, weights);
          assign_minerals(seed_minerals);
          if (!laguerre)
            break;
          const std::vector<double> fractions = area_fractions();
          double                    worst     = 0;
          for (unsigned int m = 0; m < n_minerals; ++m)
            worst =
              std::max(worst, std::abs(fractions[m] - target_fraction[m]));
          if (worst < 0.003)
            break;
          for (unsigned int m = 0; m < n_minerals; ++m)
            if (fractions[m] > 0)
              scale[m] *= std::pow(target_fraction[m] / fractions[m], 0.5);
        }
      merge_short_edges();
      absorb_slivers();
      balance_mineral_areas();
    }

    double
    GrainStructure::nominal_grain_size(const unsigned int mineral) const
    {
      return materials_.mineral(mineral).grain_size *
             parameters_.grain_size_factor;
    }

    void
    GrainStructure::tessellate(const std::vector<Point>  &seeds,
                               const std::vector<double> &weights)
    {
      Regular      regular;
      const double size = specimen_.shape == Specimen::Shape::disc ?
                            specimen_.diameter :
                            std::max(specimen_.width, specimen_.height);
      // Far-away dummy points bound every real cell.
      for (const auto &corner : {Point{-10 * size, -10 * size},
                                 Point{11 * size, -10 * size},
                                 Point{11 * size, 11 * size},
                                 Point{-10 * size, 11 * size}})
        regular.insert(WPoint(CPoint(corner[0], corner[1]), 0.))->info() =
          dummy;
      for (unsigned int i = 0; i < seeds.size(); ++i)
        {
          const auto v = regular.insert(
            WPoint(CPoint(seeds[i][0], seeds[i][1]), weights[i]));
          if (v != Regular::Vertex_handle())
            v->info() = i;
        }

      vertices_.clear();
      grains_.clear();
      arc_after.clear();
      std::map<std::pair<long long, long long>, unsigned int> vertex_index;
      const double tolerance   = 1e-9 * size;
      const auto   find_or_add = [&](const Point &p) {
        const long long kx = std::llround(p[0] / tolerance);
        const long long ky = std::llround(p[1] / tolerance);
        for (long long dx = -1; dx <= 1; ++dx)
          for (long long dy = -1; dy <= 1; ++dy)
            {
              const auto it = vertex_index.find({kx + dx, ky + dy});
              if (it != vertex_index.end())
                return it->second;
            }
        vertex_index[{kx, ky}] = vertices_.size();
        vertices_.push_back(p);
        return static_cast<unsigned int>(vertices_.size() - 1);
      };

      const Point  centre = {specimen_.diameter / 2, specimen_.diameter / 2};
      const double radius = specimen_.diameter / 2;
      // Visit the seeds in their own order so that grain numbering does not
      // depend on CGAL's internal storage.
      std::vector<Regular::Vertex_handle> by_seed(seeds.size());
      for (auto v = regular.finite_vertices_begin();
           v != regular.finite_vertices_end();
           ++v)
        if (v->info() != dummy)
          by_seed[v->info()] = v;
      for (unsigned int i = 0; i < seeds.size(); ++i)
        {
          if (by_seed[i] == Regular::Vertex_handle())
            continue; // hidden by its neighbours' weights: no cell
          std::vector<Point> polygon;
          auto face = regular.incident_faces(by_seed[i]), done = face;
          do
            {
              const CPoint c = regular.weighted_circumcenter(face);
              polygon.push_back({c.x(), c.y()});
          } while (++face != done);
          std::vector<bool> arcs;
          if (specimen_.shape == Specimen::Shape::rectangle)
            {
              polygon = clip(polygon, -1, 0, 0);
              polygon = clip(polygon, 1, 0, specimen_.width);
              polygon = clip(polygon, 0, -1, 0);
              polygon = clip(polygon, 0, 1, specimen_.height);
              arcs.assign(polygon.size(), false);
            }
          else
            {
              std::vector<Point> clipped;
              clip_to_disc(polygon, centre, radius, clipped, arcs);
              polygon = clipped;
            }
          if (polygon.size() < 2)
            continue;
          Grain grain;
          grain.mineral = i; // seed index until assign_minerals()
          std::vector<bool> grain_arcs;
          for (unsigned int k = 0; k < polygon.size(); ++k)
            {
              const unsigned int v = find_or_add(polygon[k]);
              if (!grain.vertices.empty() && grain.vertices.back() == v)
                {
                  grain_arcs.back() = grain_arcs.back() || arcs[k];
                  continue;
                }
              grain.vertices.push_back(v);
              grain_arcs.push_back(arcs[k]);
            }
          while (grain.vertices.size() > 1 &&
                 grain.vertices.front() == grain.vertices.back())
            {
              grain.vertices.pop_back();
              grain_arcs.pop_back();
            }
          if (grain.vertices.size() < 3)
            continue;
          grains_.push_back(grain);
          arc_after.push_back(grain_arcs);
        }
      build_edges();
    }

    void
    GrainStructure::assign_minerals(
      const std::vector<unsigned int> &seed_minerals)
    {
      if (parameters_.kind == TessellationParameters::Kind::laguerre)
        {
          for (auto &grain : grains_)
            grain.mineral = seed_minerals[grain.mineral];
          return;
        }
      // Voronoi: visit the grains in a random order and give each to the
      // mineral furthest below its target area, so that the fractions match
      // Table 1 to within about one grain's area.
      std::mt19937_64           random(parameters_.seed + 7919);
      std::vector<unsigned int> order(grains_.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), random);
      std::vector<double> assigned(target_fraction.size(), 0.);
      double              total = 0;
      for (const auto &g : grains_)
        total += g.area;
      for (const unsigned int g : order)
        {
          unsigned int best         = 0;
          double       best_deficit = -1e300;
          for (unsigned int m = 0; m < target_fraction.size(); ++m)
            {
              const double deficit = target_fraction[m] * total - assigned[m];
              if (deficit > best_deficit)
                {
                  best_deficit = deficit;
                  best         = m;
                }
            }
          grains_[g].mineral = best;
          assigned[best] += grains_[g].area;
        }
    }

    void
    GrainStructure::build_edges()
    {
      const Point  centre    = {specimen_.diameter / 2, specimen_.diameter / 2};
      const double radius    = specimen_.diameter / 2;
      const double size      = specimen_.shape == Specimen::Shape::disc ?
                                 specimen_.diameter :
                                 std::max(specimen_.width, specimen_.height);
      const double tolerance = 1e-9 * size;
      edges_.clear();
      std::map<std::tuple<unsigned int, unsigned int, bool>, unsigned int>
        index;
      for (unsigned int g = 0; g < grains_.size(); ++g)
        {
          Grain &grain = grains_[g];
          grain.edges.clear();
          grain.area   = 0;
          const auto n = grain.vertices.size();
          for (unsigned int k = 0; k < n; ++k)
            {
              const unsigned int a = grain.vertices[k],
                                 b = grain.vertices[(k + 1) % n];
              const bool   is_arc  = arc_after[g][k];
              const Point &pa = vertices_[a], &pb = vertices_[b];
              grain.area += 0.5 * (pa[0] * pb[1] - pb[0] * pa[1]);
              if (is_arc)
                {
                  const double theta = arc_angle(pa, pb, centre);
                  grain.area +=
                    0.5 * radius * radius * (theta - std::sin(theta));
                }
              const auto key =
                std::make_tuple(std::min(a, b), std::max(a, b), is_arc);
              const auto it = index.find(key);
              if (it == index.end())
                {
                  Edge edge;
                  edge.vertex[0] = a;
                  edge.vertex[1] = b;
                  edge.grain[0]  = g;
                  edge.grain[1]  = dummy;
                  edge.is_arc    = is_arc;
                  edge.boundary  = BoundaryPart::none;
                  if (is_arc)
                    edge.boundary = BoundaryPart::rim;
                  else if (specimen_.shape == Specimen::Shape::rectangle)
                    {
                      const auto on = [&](const unsigned int c,
                                          const double       value) {
                        return std::abs(pa[c] - value) < tolerance &&
                               std::abs(pb[c] - value) < tolerance;
                      };
                      if (on(1, 0.))
                        edge.boundary = BoundaryPart::bottom;
                      else if (on(0, specimen_.width))
                        edge.boundary = BoundaryPart::right;
                      else if (on(1, specimen_.height))
                        edge.boundary = BoundaryPart::top;
                      else if (on(0, 0.))
                        edge.boundary = BoundaryPart::left;
                    }
                  index[key] = edges_.size();
                  grain.edges.push_back(edges_.size());
                  edges_.push_back(edge);
                }
              else
                {
                  Edge &edge = edges_[it->second];
                  if (edge.grain[1] != dummy ||
                      edge.boundary != BoundaryPart::none)
                    throw InputError(
                      "Internal geometry error: edge shared by "
                      "more than two grains or on the boundary.");
                  edge.grain[1] = g;
                  grain.edges.push_back(it->second);
                }
            }
        }
      for (const auto &edge : edges_)
        if (edge.boundary == BoundaryPart::none && edge.grain[1] == dummy)
          throw InputError("Internal geometry error: an interior grain edge "
                           "has a grain on one side only.");
    }

    void
    GrainStructure::balance_mineral_areas()
    {
      // Move single grains from the mineral most above its target area to
      // the one most below it, each time the grain whose area best fits the
      // imbalance, while the largest deviation shrinks.
      double total = 0;
      for (const auto &g : grains_)
        total += g.area;
      for (unsigned int iteration = 0; iteration < grains_.size(); ++iteration)
        {
          const std::vector<double> fractions = area_fractions();
          unsigned int              over = 0, under = 0;
          double                    worst = 0;
          for (unsigned int m = 0; m < fractions.size(); ++m)
            {
              if (fractions[m] - target_fraction[m] >
                  fractions[over] - target_fraction[over])
                over = m;
              if (target_fraction[m] - fractions[m] >
                  target_fraction[under] - fractions[under])
                under = m;
              worst =
                std::max(worst, std::abs(fractions[m] - target_fraction[m]));
            }
          if (worst < 0.002 || over == under)
            break;
          const double wanted =
            total * std::min(fractions[over] - target_fraction[over],
                             target_fraction[under] - fractions[under]);
          unsigned int best = grains_.size();
          for (unsigned int g = 0; g < grains_.size(); ++g)
            if (grains_[g].mineral == over &&
                (best == grains_.size() ||
                 std::abs(grains_[g].area - wanted) <
                   std::abs(grains_[best].area - wanted)))
              best = g;
          if (best == grains_.size() || grains_[best].area > 2 * wanted)
            break;
          grains_[best].mineral = under;
        }
    }

    const Specimen &
    GrainStructure::specimen() const
    {
      return specimen_;
    }

    const std::vector<Point> &
    GrainStructure::vertices() const
    {
      return vertices_;
    }

    const std::vector<Edge> &
    GrainStructure::edges() const
    {
      return edges_;
    }

    const std::vector<Grain> &
    GrainStructure::grains() const
    {
      return grains_;
    }

    double
    GrainStructure::edge_length(const unsigned int e) const
    {
      const Edge  &edge = edges_[e];
      const Point &a    = vertices_[edge.vertex[0]],
                  &b    = vertices_[edge.vertex[1]];
      if (!edge.is_arc)
        return distance(a, b);
      const Point centre = {specimen_.diameter / 2, specimen_.diameter / 2};
      return specimen_.diameter / 2 * arc_angle(a, b, centre);
    }

    double
    GrainStructure::interface_length() const
    {
      double length = 0;
      for (unsigned int e = 0; e < edges_.size(); ++e)
        if (edges_[e].boundary == BoundaryPart::none)
          length += edge_length(e);
      return length;
    }

    double
    GrainStructure::minimum_edge_length() const
    {
      double result = 1e300;
      for (unsigned int e = 0; e < edges_.size(); ++e)
        result = std::min(result, edge_length(e));
      return result;
    }

    double
    GrainStructure::minimum_roundness() const
    {
      double result = 1.;
      for (const auto &grain : grains_)
        {
          double perimeter = 0;
          for (const unsigned int e : grain.edges)
            perimeter += edge_length(e);
          result =
            std::min(result, 4 * M_PI * grain.area / (perimeter * perimeter));
        }
      return result;
    }

    std::vector<double>
    GrainStructure::area_fractions() const
    {
      std::vector<double> area(target_fraction.size(), 0.);
      double              total = 0;
      for (const auto &g : grains_)
        {
          area[g.mineral] += g.area;
          total += g.area;
        }
      for (auto &a : area)
        a /= total;
      return area;
    }

    std::vector<double>
    GrainStructure::mean_equivalent_diameters() const
    {
      std::vector<double>       sum(target_fraction.size(), 0.);
      std::vector<unsigned int> count(target_fraction.size(), 0);
      for (const auto &g : grains_)
        {
          sum[g.mineral] += std::sqrt(4 * g.area / M_PI);
          ++count[g.mineral];
        }
      for (unsigned int m = 0; m < sum.size(); ++m)
        sum[m] = count[m] ? sum[m] / count[m] : 0.;
      return sum;
    }

    void
    GrainStructure::print_statistics(std::ostream &out) const
    {
      const auto                fractions = area_fractions();
      const auto                diameters = mean_equivalent_diameters();
      std::vector<unsigned int> count(target_fraction.size(), 0);
      for (const auto &g : grains_)
        ++count[g.mineral];
      out << "Grain structure: " << grains_.size() << " grains ("
          << (parameters_.kind == TessellationParameters::Kind::laguerre ?
                "Laguerre" :
                "Voronoi")
          << ", seed " << parameters_.seed << "), min edge "
          << minimum_edge_length() / mm << " mm, min roundness 4 pi A/P^2 "
          << minimum_roundness() << "\n";
      out << std::left << std::setw(14) << "mineral" << std::right
          << std::setw(9) << "grains" << std::setw(12) << "target %"
          << std::setw(10) << "model %" << std::setw(14) << "target d[mm]"
          << std::setw(13) << "model d[mm]" << '\n';
      out << std::fixed << std::setprecision(2);
      for (unsigned int m = 0; m < fractions.size(); ++m)
        out << std::left << std::setw(14) << materials_.mineral(m).name
            << std::right << std::setw(9) << count[m] << std::setw(12)
            << 100 * target_fraction[m] << std::setw(10) << 100 * fractions[m]
            << std::setw(14) << target_diameter[m] / mm << std::setw(13)
            << diameters[m] / mm << '\n';
      out << std::defaultfloat << std::setprecision(6);
    }

    void
    GrainStructure::write_csv(std::ostream &out) const
    {
      const Point  centre = {specimen_.diameter / 2, specimen_.diameter / 2};
      const double radius = specimen_.diameter / 2;
      out << "grain,mineral,x_m,y_m\n" << std::setprecision(10);
      for (unsigned int g = 0; g < grains_.size(); ++g)
        {
          const Grain &grain = grains_[g];
          const auto   n     = grain.vertices.size();
          for (unsigned int k = 0; k < n; ++k)
            {
              const Point &a = vertices_[grain.vertices[k]];
              out << g << ',' << materials_.mineral(grain.mineral).name << ','
                  << a[0] << ',' << a[1] << '\n';
              if (arc_after[g][k])
                {
                  const Point &b = vertices_[grain.vertices[(k + 1) % n]];
                  const double t0 =
                    std::atan2(a[1] - centre[1], a[0] - centre[0]);
                  const double theta = arc_angle(a, b, centre);
                  for (unsigned int s = 1; s < 8; ++s)
                    out << g << ',' << materials_.mineral(grain.mineral).name
                        << ','
                        << centre[0] + radius * std::cos(t0 + theta * s / 8)
                        << ','
                        << centre[1] + radius * std::sin(t0 + theta * s / 8)
                        << '\n';
                }
            }
        }
    }
  } // namespace Geometry
} // namespace grainczm
