#ifndef grainczm_lab_measurements_h
#define grainczm_lab_measurements_h

#include <grainczm/run/parameters.h>

#include <optional>
#include <vector>

namespace grainczm
{
  /**
   * The virtual laboratory: what a rock-mechanics laboratory measures on a
   * loading curve, defined the way doc/lab.md states (ISRM tangent modulus,
   * crack initiation and damage thresholds, Mohr-Coulomb fit, Brazilian
   * strength). Pure functions of recorded curves; no model, no solver. The
   * fits use Eigen's least squares.
   */
  namespace Lab
  {
    /// A compression test as recorded, row by row; compression and
    /// shortening positive, lateral strain positive in expansion (as the
    /// statistics table of grainczm run).
    struct LoadingCurve
    {
      std::vector<double> axial_strain;
      std::vector<double> lateral_strain;
      std::vector<double> axial_stress; ///< [Pa]
      /// Cumulative counts of interface points cracked in tension and in
      /// shear (softening or broken; mixed counted in both).
      std::vector<double> tensile_cracks, shear_cracks;
      /// The same strains from gauge points inside the specimen (free of the
      /// platen contact); empty if not recorded.
      std::vector<double> gauge_axial_strain, gauge_lateral_strain;
      /// At the last row: cracked length in tension, shear, mixed mode [m]
      /// and cracked points per interface type (empty if not recorded).
      std::vector<double> final_crack_length, final_cracked_by_type;
      /// Per row, the explicit stepper's unbalanced force ratio and the
      /// top and bottom platen forces' difference over their mean (empty
      /// for the implicit solver).
      std::vector<double> unbalanced_ratio, platen_force_difference;
      /// Interface points of the specimen (for thresholds in % of points).
      double n_points = 0;

      /// Volumetric strain of the plane-strain specimen, compaction
      /// positive: axial - lateral (the out-of-plane strain is zero).
      double
      volumetric_strain(const unsigned int i) const;
      unsigned int
      size() const;
      /// Throws InputError naming @p what if the columns differ in length or
      /// there are fewer than three rows.
      void
      check(const char *what) const;
    };

    /// y = slope x + intercept by least squares.
    struct Line
    {
      double       slope, intercept;
      double       rms_residual; ///< root mean square of y - fit
      unsigned int n_points;
    };

    /// Least-squares line (Eigen), weighted by @p weights if given (else
    /// all 1); InputError with fewer than two points or all x equal.
    Line
    fit_line(const std::vector<double> &x,
             const std::vector<double> &y,
             const std::vector<double> &weights = {});

    struct Peak
    {
      bool         found; ///< the stress falls after it
      double       stress;
      unsigned int index;
      /// The curve falls after the peak but climbs back to at least
      /// recovery_fraction of it, still rising at its end: the test may
      /// end before its strength (the quick 15 MPa test: 381.4 MPa, then
      /// 310, then 363.7 and rising at 1 %; 505.2 MPa at 1.4 %).
      bool recovering = false;
    };

    /// The largest stress, found = true if the curve then falls by more
    /// than @p drop_fraction of it (else the curve was still rising or
    /// flat when the test ended, and the largest value is no peak).
    Peak
    find_peak(const std::vector<double> &stress,
              const double drop_fraction     = Run::peak_confirmation_drop,
              const double recovery_fraction = 0.9);

    /// Apparent elastic constants of the specimen as measured.
    struct ElasticConstants
    {
      double modulus; ///< [Pa]
      double poisson;
    };

    /**
     * ISRM tangent values at @p fraction of the @p reference stress (the
     * peak, or the largest stress when there is none): least-squares lines
     * of stress and of lateral strain against axial strain through the
     * pre-peak points whose stress lies within fraction +- half_window of
     * it (at least two points; else the two points around it).
     */
    ElasticConstants
    tangent_constants(const LoadingCurve &curve,
                      const double        reference,
                      const double        fraction    = 0.5,
                      const double        half_window = 0.1);

    /// Plane strain measures E' = E / (1 - nu^2), nu' = nu / (1 - nu): the
    /// 3D-equivalent values nu = nu' / (1 + nu'), E = E' (1 - nu^2).
    ElasticConstants
    three_dimensional(const ElasticConstants &plane_strain);

    /// Crack damage stress: the stress where the volumetric strain turns
    /// from compaction to dilatancy (its maximum before the peak); none if
    /// it is still growing at the peak (or at the end).
    std::optional<double>
    crack_damage_stress(const LoadingCurve &curve, const unsigned int end);

    /// Crack initiation as the seed defines it: the stress at which the
    /// tensile crack count first reaches @p threshold points.
    std::optional<double>
    crack_initiation_from_cracks(const LoadingCurve &curve,
                                 const double        threshold);

    /**
     * Crack initiation by the laboratory's crack-volumetric-strain method:
     * eps_cv = eps_v - sigma (1 - nu') / E' (the elastic volumetric strain of
     * plane strain with the apparent constants); initiation where eps_cv
     * first falls below -@p threshold times the elastic volumetric strain.
     */
    std::optional<double>
    crack_initiation_from_volumetric_strain(const LoadingCurve     &curve,
                                            const ElasticConstants &apparent,
                                            const unsigned int      end,
                                            const double threshold = 0.01);

    struct MohrCoulomb
    {
      double cohesion;       ///< [Pa]
      double friction_angle; ///< [rad]
      double rms_residual;   ///< of sigma_1 [Pa]
    };

    /// sigma_1 = a + b sigma_3 by least squares: sin phi = (b - 1)/(b + 1),
    /// c = a (1 - sin phi) / (2 cos phi). InputError with fewer than two
    /// distinct sigma_3, or when b <= 1 (no positive friction angle).
    MohrCoulomb
    fit_mohr_coulomb(const std::vector<double> &sigma_3,
                     const std::vector<double> &sigma_1);

    /// Brazilian tensile strength 2 P / (pi D t) from the load per unit
    /// thickness P/t [N/m] and the diameter D [m].
    double
    brazilian_strength(const double load_per_thickness, const double diameter);
  } // namespace Lab
} // namespace grainczm

#endif
