// Helpers shared by the files of Geometry::GrainStructure (internal).
#ifndef grainczm_geometry_polygon_tools_h
#define grainczm_geometry_polygon_tools_h

#include <grainczm/geometry/grain_structure.h>

#include <cmath>
#include <vector>

namespace grainczm
{
  namespace Geometry
  {
    namespace polygon_tools
    {
      inline constexpr unsigned int dummy = static_cast<unsigned int>(-1);

      // A grain's vertex list with vertices renamed by @p rename: sides that
      // collapse to a point disappear, the side that remains keeping its own
      // arc flag.
      template <typename Rename>
      void
      relabel(const std::vector<unsigned int> &old,
              const std::vector<bool>         &old_arcs,
              const Rename                    &rename,
              std::vector<unsigned int>       &v,
              std::vector<bool>               &arcs)
      {
        v.clear();
        arcs.clear();
        for (unsigned int k = 0; k < old.size(); ++k)
          {
            const unsigned int id = rename(old[k]);
            if (!v.empty() && v.back() == id)
              {
                arcs.back() = old_arcs[k];
                continue;
              }
            v.push_back(id);
            arcs.push_back(old_arcs[k]);
          }
        while (v.size() > 1 && v.front() == v.back())
          {
            v.pop_back();
            arcs.pop_back();
          }
      }

      inline double
      distance(const Point &a, const Point &b)
      {
        return std::hypot(a[0] - b[0], a[1] - b[1]);
      }

    } // namespace polygon_tools
  }   // namespace Geometry
} // namespace grainczm

#endif
