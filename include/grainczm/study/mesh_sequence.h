#ifndef grainczm_study_mesh_sequence_h
#define grainczm_study_mesh_sequence_h

#include <optional>
#include <vector>

namespace grainczm
{
  namespace Study
  {
    /// What a sequence of results on finer and finer meshes says.
    struct SequenceAnalysis
    {
      /// (f_{k+1} - f_k) / |f_k| between successive levels, coarse to fine.
      std::vector<double> relative_changes;
      /// Every change has the same sign (and there are at least two).
      bool monotone = false;
      /// From the three finest levels, if they converge (f = f* + C h^p,
      /// p > 0): the observed order p and the Richardson estimate f*.
      std::optional<double> order, extrapolated;
    };

    /**
     * @p h: the element sizes (any unit, or 1 / the elements across a
     * grain), strictly decreasing; @p f: the result on each. The order is
     * the p > 0 with (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p),
     * which needs no constant refinement ratio.
     */
    SequenceAnalysis
    analyse_sequence(const std::vector<double> &h,
                     const std::vector<double> &f);
  } // namespace Study
} // namespace grainczm

#endif
