// GrainStructure's clean-up of a fresh tessellation: short edges merged,
// tiny triangular grains collapsed, slivers absorbed into a neighbour
// (doc/grain_structures.md).
#include <grainczm/base/exceptions.h>
#include <grainczm/geometry/grain_structure.h>

#include "polygon_tools.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace grainczm
{
  namespace Geometry
  {
    using namespace polygon_tools;

    void
    GrainStructure::absorb_slivers()
    {
      // A sliver (roundness 4 pi A / P^2 below the limit) joins the
      // neighbour across its longest grain-boundary edge: the shared edge
      // is removed and the two polygons become one.
      bool changed = true;
      while (changed)
        {
          changed = false;
          for (unsigned int g = 0; g < grains_.size() && !changed; ++g)
            {
              const Grain &grain     = grains_[g];
              double       perimeter = 0;
              for (const unsigned int e : grain.edges)
                perimeter += edge_length(e);
              if (4 * M_PI * grain.area / (perimeter * perimeter) >=
                  parameters_.minimum_roundness)
                continue;
              unsigned int longest = dummy;
              for (const unsigned int e : grain.edges)
                if (edges_[e].grain[1] != dummy &&
                    (longest == dummy || edge_length(e) > edge_length(longest)))
                  longest = e;
              if (longest == dummy)
                continue;
              const unsigned int other = edges_[longest].grain[0] == g ?
                                           edges_[longest].grain[1] :
                                           edges_[longest].grain[0];
              // Only a single shared edge gives a simple union.
              unsigned int n_shared = 0;
              for (const unsigned int e : grain.edges)
                if (edges_[e].grain[0] == other || edges_[e].grain[1] == other)
                  ++n_shared;
              if (n_shared != 1)
                continue;
              // Rotate both vertex lists so that the shared edge comes last.
              const auto rotated = [&](const unsigned int         h,
                                       std::vector<unsigned int> &v,
                                       std::vector<bool>         &arcs) {
                const auto &edges = grains_[h].edges;
                const auto  k = std::find(edges.begin(), edges.end(), longest) -
                               edges.begin();
                const auto n = edges.size();
                for (unsigned int i = 1; i <= n; ++i)
                  {
                    v.push_back(grains_[h].vertices[(k + i) % n]);
                    arcs.push_back(arc_after[h][(k + i) % n]);
                  }
                // v: from the shared edge's end round to its start.
              };
              std::vector<unsigned int> va, vb;
              std::vector<bool>         aa, ab;
              rotated(g, va, aa);
              rotated(other, vb, ab);
              std::vector<unsigned int> merged(va.begin(), va.end() - 1);
              std::vector<bool>         merged_arcs(aa.begin(), aa.end() - 1);
              merged.insert(merged.end(), vb.begin(), vb.end() - 1);
              merged_arcs.insert(merged_arcs.end(), ab.begin(), ab.end() - 1);
              grains_[other].vertices = merged;
              arc_after[other]        = merged_arcs;
              grains_.erase(grains_.begin() + g);
              arc_after.erase(arc_after.begin() + g);
              build_edges();
              changed = true;
            }
        }
    }

    void
    GrainStructure::merge_short_edges()
    {
      const Point  centre      = specimen_.centre();
      const double radius      = specimen_.diameter / 2;
      const auto   on_boundary = [&](const Point &p) {
        return specimen_.on_boundary(p);
      };
      const auto is_corner = [&](const Point &p) {
        return specimen_.is_corner(p);
      };

      // Each merge removes one vertex, so the loop ends.
      bool changed = true;
      while (changed)
        {
          changed = false;
          for (unsigned int e = 0; e < edges_.size(); ++e)
            {
              const Edge  &edge = edges_[e];
              const double local =
                std::min(nominal_grain_size(grains_[edge.grain[0]].mineral),
                         edge.grain[1] == dummy ?
                           1e300 :
                           nominal_grain_size(grains_[edge.grain[1]].mineral));
              if (edge_length(e) >= parameters_.minimum_edge_fraction * local)
                continue;
              unsigned int a = edge.vertex[0], b = edge.vertex[1];
              const Point  pa = vertices_[a], pb = vertices_[b];
              const bool   ca = is_corner(pa), cb = is_corner(pb);
              const bool   ba = on_boundary(pa), bb = on_boundary(pb);
              if (ca && cb)
                continue;
              Point target;
              if (ca || cb)
                target = ca ? pa : pb;
              else if (ba && bb)
                {
                  if (edge.boundary == BoundaryPart::none)
                    continue; // a chord between two boundary points
                  target = {0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])};
                  if (specimen_.shape == Specimen::Shape::disc)
                    {
                      const double r = distance(target, centre);
                      target         = {centre[0] +
                                          (target[0] - centre[0]) * radius / r,
                                        centre[1] +
                                          (target[1] - centre[1]) * radius / r};
                    }
                }
              else if (ba || bb)
                target = ba ? pa : pb;
              else
                target = {0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])};

              // A tiny triangular grain is collapsed to a point.
              bool collapsed = false;
              for (const unsigned int g : edge.grain)
                if (!collapsed && g != dummy && grains_[g].vertices.size() <= 3)
                  collapsed = collapse_tiny_grain(g, local);
              if (collapsed)
                {
                  changed = true;
                  build_edges();
                  break;
                }

              // Merge b into a everywhere. A triangular grain on the edge
              // degenerates to a segment and disappears (the neighbours'
              // sides now meet and take its area), unless it lies on the
              // disc's rim; every other grain must keep three vertices.
              std::vector<std::vector<unsigned int>> new_vertices(
                grains_.size());
              std::vector<std::vector<bool>> new_arcs(grains_.size());
              std::vector<bool>              removed(grains_.size(), false);
              bool                           allowed = true;
              for (unsigned int g = 0; g < grains_.size() && allowed; ++g)
                {
                  std::vector<unsigned int> &v = new_vertices[g];
                  relabel(
                    grains_[g].vertices,
                    arc_after[g],
                    [&](const unsigned int id) { return id == b ? a : id; },
                    v,
                    new_arcs[g]);
                  if (v.size() < 3)
                    {
                      // A grain on the rim would leave the area between
                      // its chord and the arc to no grain.
                      const bool on_rim = std::find(arc_after[g].begin(),
                                                    arc_after[g].end(),
                                                    true) != arc_after[g].end();
                      if ((g == edge.grain[0] || g == edge.grain[1]) && !on_rim)
                        removed[g] = true;
                      else
                        allowed = false;
                    }
                }
              if (!allowed)
                continue;
              vertices_[a] = target;
              for (unsigned int g = grains_.size(); g-- > 0;)
                if (removed[g])
                  {
                    grains_.erase(grains_.begin() + g);
                    arc_after.erase(arc_after.begin() + g);
                    new_vertices.erase(new_vertices.begin() + g);
                    new_arcs.erase(new_arcs.begin() + g);
                  }
              for (unsigned int g = 0; g < grains_.size(); ++g)
                {
                  grains_[g].vertices = new_vertices[g];
                  arc_after[g]        = new_arcs[g];
                }
              changed = true;
              build_edges();
              break; // edges were rebuilt: restart the scan
            }
        }
    }

    bool
    GrainStructure::collapse_tiny_grain(const unsigned int g,
                                        const double       local_size)
    {
      const Grain &grain = grains_[g];
      if (grain.vertices.size() != 3)
        return false;
      const Point  centre    = specimen_.centre();
      const double tolerance = specimen_.tolerance();
      // Tiny: no side longer than three times the merge threshold.
      for (unsigned int k = 0; k < 3; ++k)
        if (distance(vertices_[grain.vertices[k]],
                     vertices_[grain.vertices[(k + 1) % 3]]) >
            3 * parameters_.minimum_edge_fraction * local_size)
          return false;
      const auto on_boundary = [&](const Point &p) {
        return specimen_.on_boundary(p);
      };
      std::vector<Point> boundary_points;
      for (const unsigned int v : grain.vertices)
        if (on_boundary(vertices_[v]))
          boundary_points.push_back(vertices_[v]);
      const unsigned int n_boundary = boundary_points.size();
      Point              target     = {0., 0.};
      if (n_boundary == 1)
        target = boundary_points[0];
      else if (n_boundary == 2)
        {
          // Two points on the outer boundary: keep the grain's trace on it
          // as a single point, a corner if one of them is.
          const Point &a = boundary_points[0], &b = boundary_points[1];
          const auto   is_corner = [&](const Point &p) {
            return specimen_.is_corner(p);
          };
          if (is_corner(a) && is_corner(b))
            return false;
          if (is_corner(a) || is_corner(b))
            target = is_corner(a) ? a : b;
          else
            {
              target = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
              if (specimen_.shape == Specimen::Shape::disc)
                {
                  const double r = distance(target, centre);
                  target         = {centre[0] + (target[0] - centre[0]) *
                                                  specimen_.diameter / 2 / r,
                                    centre[1] + (target[1] - centre[1]) *
                                                  specimen_.diameter / 2 / r};
                }
              else if (std::abs(a[0] - b[0]) > tolerance &&
                       std::abs(a[1] - b[1]) > tolerance)
                return false; // on two different sides
            }
        }
      else if (n_boundary > 2)
        return false;
      if (n_boundary == 0)
        for (const unsigned int v : grain.vertices)
          {
            target[0] += vertices_[v][0] / 3;
            target[1] += vertices_[v][1] / 3;
          }
      const unsigned int keep   = grain.vertices[0];
      const auto         mapped = [&](const unsigned int v) {
        return std::find(grain.vertices.begin(), grain.vertices.end(), v) !=
                   grain.vertices.end() ?
                         keep :
                         v;
      };
      // The neighbours must keep three distinct vertices each.
      for (unsigned int other = 0; other < grains_.size(); ++other)
        if (other != g)
          {
            std::set<unsigned int> distinct;
            for (const unsigned int v : grains_[other].vertices)
              distinct.insert(mapped(v));
            if (distinct.size() < 3)
              return false;
          }
      for (unsigned int other = 0; other < grains_.size(); ++other)
        {
          if (other == g)
            continue;
          std::vector<unsigned int> v;
          std::vector<bool>         arcs;
          relabel(grains_[other].vertices, arc_after[other], mapped, v, arcs);
          grains_[other].vertices = v;
          arc_after[other]        = arcs;
        }
      vertices_[keep] = target;
      grains_.erase(grains_.begin() + g);
      arc_after.erase(arc_after.begin() + g);
      return true;
    }
  } // namespace Geometry
} // namespace grainczm
