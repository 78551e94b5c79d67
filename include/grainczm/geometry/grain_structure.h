#ifndef grainczm_geometry_grain_structure_h
#define grainczm_geometry_grain_structure_h

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Materials
  {
    class MaterialLibrary;
  }

  /**
   * Grain structures of the lab specimens: the specimen shape, a Voronoi or
   * Laguerre (power) tessellation clipped exactly to it, minerals assigned to
   * match Table 1, and the clean-up of short edges. Parameter subsection
   * "Specimen" and "Grain structure".
   */
  namespace Geometry
  {
    using Point = std::array<double, 2>;

    /// Which part of the outer boundary an edge lies on (physical curves).
    enum class BoundaryPart : int
    {
      none   = 0, ///< a grain-boundary (interface) edge
      bottom = 1,
      right  = 2,
      top    = 3,
      left   = 4,
      rim    = 5 ///< the disc's circumference
    };

    const char *
    to_string(const BoundaryPart part);

    struct Specimen
    {
      enum class Shape
      {
        rectangle,
        disc
      } shape;
      double width;    ///< rectangle [m]
      double height;   ///< rectangle [m]
      double diameter; ///< disc [m], centred at (R, R)

      double
      area() const;

      /// The disc's centre, or the rectangle's.
      Point
      centre() const;

      /// Geometric tolerance: 1e-9 of the specimen's size [m].
      double
      tolerance() const;

      /// Whether @p p lies on the outer boundary (within tolerance()).
      bool
      on_boundary(const Point &p) const;

      /// Whether @p p is a corner of the rectangle.
      bool
      is_corner(const Point &p) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// One edge of the planar graph of grain boundaries.
    struct Edge
    {
      unsigned int vertex[2];
      /// Grains on either side; grain[1] = invalid for an outer edge.
      unsigned int grain[2];
      bool         is_arc; ///< an arc of the disc's rim (centre = disc centre)
      BoundaryPart boundary;
    };

    struct Grain
    {
      unsigned int mineral;
      /// Vertex indices counter-clockwise; edge i joins vertex i and i+1.
      std::vector<unsigned int> vertices;
      /// Edge index of each side, in the same order.
      std::vector<unsigned int> edges;
      double                    area; ///< exact (arcs included) [m^2]
    };

    struct TessellationParameters
    {
      enum class Kind
      {
        voronoi,
        laguerre
      } kind;
      unsigned int seed;
      /// Multiplies the number of grains that Table 1's sizes give [-].
      double grain_size_factor;
      /// Edges shorter than this fraction of the local grain size are
      /// merged away [-].
      double minimum_edge_fraction;
      /// Grains less round than this (4 pi A / P^2) are slivers and are
      /// joined to a neighbour [-].
      double minimum_roundness;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    class GrainStructure
    {
    public:
      /// Generates the structure; InputError if the geometry is impossible
      /// (e.g. a grain larger than the specimen).
      GrainStructure(const Specimen                   &specimen,
                     const TessellationParameters     &parameters,
                     const Materials::MaterialLibrary &materials);

      const Specimen &
      specimen() const;
      const std::vector<Point> &
      vertices() const;
      const std::vector<Edge> &
      edges() const;
      const std::vector<Grain> &
      grains() const;

      /// Mean grain diameter of mineral @p m (Table 1) scaled by the
      /// grain size factor, used for mesh sizes [m].
      double
      nominal_grain_size(const unsigned int mineral) const;

      /// Length of the edge (arc length for rim arcs) [m].
      double
      edge_length(const unsigned int edge) const;

      /// Summed length of the grain-boundary (interior) edges [m].
      double
      interface_length() const;

      double
      minimum_edge_length() const;

      /// Smallest isoperimetric ratio 4 pi A / P^2 over the grains (1 for a
      /// disc, 0.785 for a square, small for a sliver).
      double
      minimum_roundness() const;

      /// Per mineral: area fraction, number of grains and mean equivalent
      /// diameter sqrt(4 A / pi), beside Table 1 (the analogue of Fig. 2).
      void
      print_statistics(std::ostream &out) const;

      /// Area fraction of each mineral [-].
      std::vector<double>
      area_fractions() const;

      /// Mean equivalent diameter of each mineral's grains [m].
      std::vector<double>
      mean_equivalent_diameters() const;

      /// Grain polygons (rim arcs sampled) as CSV, for the pictures.
      void
      write_csv(std::ostream &out) const;

    private:
      void
      tessellate(const std::vector<Point>  &seeds,
                 const std::vector<double> &weights);
      void
      assign_minerals(const std::vector<unsigned int> &seed_minerals);
      void
      merge_short_edges();
      /// Collapses grain @p g to a point if it is a tiny triangle; false if
      /// it is not, or if a neighbour would degenerate.
      bool
      collapse_tiny_grain(const unsigned int g, const double local_size);
      /// Joins sliver grains to their neighbour across the longest edge.
      void
      absorb_slivers();
      /// Reassigns single grains so that the area fractions match Table 1.
      void
      balance_mineral_areas();
      void
      build_edges();

      Specimen                          specimen_;
      TessellationParameters            parameters_;
      const Materials::MaterialLibrary &materials_;
      std::vector<double>               target_fraction;
      std::vector<double>               target_diameter;
      std::vector<Point>                vertices_;
      std::vector<Edge>                 edges_;
      std::vector<Grain>                grains_;
      /// Whether the edge from vertex i of a grain to i+1 is a rim arc, kept
      /// until build_edges() makes the edge list.
      std::vector<std::vector<bool>> arc_after;
    };
  } // namespace Geometry
} // namespace grainczm

#endif
