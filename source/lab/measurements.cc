#include <grainczm/base/exceptions.h>
#include <grainczm/lab/measurements.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace grainczm
{
  namespace Lab
  {
    double
    LoadingCurve::volumetric_strain(const unsigned int i) const
    {
      return axial_strain[i] - lateral_strain[i];
    }

    unsigned int
    LoadingCurve::size() const
    {
      return axial_stress.size();
    }

    void
    LoadingCurve::check(const char *what) const
    {
      const auto n = axial_stress.size();
      if (axial_strain.size() != n || lateral_strain.size() != n ||
          tensile_cracks.size() != n || shear_cracks.size() != n)
        throw InputError(std::string(what) +
                         ": the curve's columns differ in length.");
      if (n < 3)
        throw InputError(std::string(what) + ": a curve of " +
                         std::to_string(n) +
                         " rows; the measurements need at least 3.");
    }

    Line
    fit_line(const std::vector<double> &x,
             const std::vector<double> &y,
             const std::vector<double> &weights)
    {
      const unsigned int n = x.size();
      if (!weights.empty() && weights.size() != n)
        throw InputError("A weighted line fit needs one weight per point.");
      if (n < 2 || y.size() != n)
        throw InputError("A line fit needs at least two points (got " +
                         std::to_string(n) + ").");
      if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x[0]; }))
        throw InputError("A line fit needs two different abscissae.");
      // Centred and scaled columns keep the normal problem well
      // conditioned for strains of 1e-3 against stresses of 1e8.
      Eigen::MatrixXd a(n, 2);
      Eigen::VectorXd b(n);
      double          x_mean = 0;
      for (unsigned int i = 0; i < n; ++i)
        x_mean += x[i] / n;
      double x_scale = 0;
      for (unsigned int i = 0; i < n; ++i)
        x_scale = std::max(x_scale, std::abs(x[i] - x_mean));
      // Weighted least squares: rows scaled by the square roots of the
      // weights.
      Eigen::VectorXd root_weight = Eigen::VectorXd::Ones(n);
      for (unsigned int i = 0; i < weights.size(); ++i)
        root_weight(i) = std::sqrt(weights[i]);
      for (unsigned int i = 0; i < n; ++i)
        {
          a(i, 0) = root_weight(i) * (x[i] - x_mean) / x_scale;
          a(i, 1) = root_weight(i);
          b(i)    = root_weight(i) * y[i];
        }
      const Eigen::Vector2d c = a.colPivHouseholderQr().solve(b);
      Line                  line;
      line.slope     = c(0) / x_scale;
      line.intercept = c(1) - line.slope * x_mean;
      line.n_points  = n;
      line.rms_residual =
        std::sqrt((a * c - b).squaredNorm() / root_weight.squaredNorm());
      return line;
    }

    Peak
    find_peak(const std::vector<double> &stress,
              const double               drop_fraction,
              const double               recovery_fraction)
    {
      Peak peak{false, 0., 0};
      for (unsigned int i = 0; i < stress.size(); ++i)
        if (stress[i] > peak.stress)
          {
            peak.stress = stress[i];
            peak.index  = i;
          }
      for (unsigned int i = peak.index + 1; i < stress.size(); ++i)
        if (stress[i] < (1 - drop_fraction) * peak.stress)
          peak.found = true;
      const std::size_t n = stress.size();
      peak.recovering     = peak.found && n >= 2 &&
                        stress[n - 1] >= recovery_fraction * peak.stress &&
                        stress[n - 1] > stress[n - 2];
      return peak;
    }

    ElasticConstants
    tangent_constants(const LoadingCurve &curve,
                      const double        reference,
                      const double        fraction,
                      const double        half_window)
    {
      curve.check("Tangent modulus");
      const double target = fraction * reference;
      // The pre-peak branch: up to the first row at the reference stress.
      unsigned int end = 0;
      while (end < curve.size() && curve.axial_stress[end] < reference)
        ++end;
      // Each row weighs the axial strain interval it stands for, half way
      // to its neighbours, as if the curve were sampled evenly in strain
      // (a lab's servo at a constant strain rate): rows the solver took
      // while cracks ran at a nearly fixed platen (IMPL-EX, staged loading)
      // would otherwise outweigh the rest of the window.
      std::vector<double> strain, stress, lateral, weight;
      for (unsigned int i = 0; i < end; ++i)
        {
          // A crack run above the target (the stress falls) ends the window:
          // the rows after it lie on a cracked branch, not the elastic one
          // whose tangent is wanted.
          if (i > 0 && curve.axial_stress[i - 1] >= target &&
              curve.axial_stress[i] < curve.axial_stress[i - 1])
            break;
          if (std::abs(curve.axial_stress[i] - target) >
              half_window * reference)
            continue;
          strain.push_back(curve.axial_strain[i]);
          stress.push_back(curve.axial_stress[i]);
          lateral.push_back(curve.lateral_strain[i]);
          const double before = curve.axial_strain[i > 0 ? i - 1 : i];
          const double after =
            curve.axial_strain[i + 1 < curve.size() ? i + 1 : i];
          weight.push_back(std::max(0., 0.5 * (after - before)));
        }
      if (std::all_of(weight.begin(), weight.end(), [](const double w) {
            return w == 0.;
          }))
        weight.assign(weight.size(), 1.);
      if (strain.size() < 2)
        {
          // Coarse curve: the two rows around the target.
          unsigned int i = 1;
          while (i + 1 < end && curve.axial_stress[i] < target)
            ++i;
          strain  = {curve.axial_strain[i - 1], curve.axial_strain[i]};
          stress  = {curve.axial_stress[i - 1], curve.axial_stress[i]};
          lateral = {curve.lateral_strain[i - 1], curve.lateral_strain[i]};
          weight  = {1., 1.};
        }
      return {fit_line(strain, stress, weight).slope,
              fit_line(strain, lateral, weight).slope};
    }

    ElasticConstants
    three_dimensional(const ElasticConstants &plane_strain)
    {
      const double nu = plane_strain.poisson / (1 + plane_strain.poisson);
      return {plane_strain.modulus * (1 - nu * nu), nu};
    }

    std::optional<double>
    crack_damage_stress(const LoadingCurve &curve, const unsigned int end)
    {
      unsigned int top = 0;
      for (unsigned int i = 0; i <= end && i < curve.size(); ++i)
        if (curve.volumetric_strain(i) > curve.volumetric_strain(top))
          top = i;
      if (top + 1 >= std::min<unsigned int>(end + 1, curve.size()))
        return std::nullopt;
      return curve.axial_stress[top];
    }

    std::optional<double>
    crack_initiation_from_cracks(const LoadingCurve &curve,
                                 const double        threshold)
    {
      for (unsigned int i = 0; i < curve.size(); ++i)
        if (curve.tensile_cracks[i] >= threshold)
          return curve.axial_stress[i];
      return std::nullopt;
    }

    std::optional<double>
    crack_initiation_from_volumetric_strain(const LoadingCurve     &curve,
                                            const ElasticConstants &apparent,
                                            const unsigned int      end,
                                            const double            threshold)
    {
      for (unsigned int i = 0; i <= end && i < curve.size(); ++i)
        {
          const double elastic =
            curve.axial_stress[i] * (1 - apparent.poisson) / apparent.modulus;
          const double crack = curve.volumetric_strain(i) - elastic;
          if (elastic > 0 && crack < -threshold * elastic)
            return curve.axial_stress[i];
        }
      return std::nullopt;
    }

    MohrCoulomb
    fit_mohr_coulomb(const std::vector<double> &sigma_3,
                     const std::vector<double> &sigma_1)
    {
      std::vector<double> distinct = sigma_3;
      std::sort(distinct.begin(), distinct.end());
      distinct.erase(std::unique(distinct.begin(), distinct.end()),
                     distinct.end());
      if (distinct.size() < 2)
        throw InputError("The Mohr-Coulomb fit needs peaks at two or more "
                         "different confining stresses (got " +
                         std::to_string(distinct.size()) +
                         "): list at least two in Suite/Confining stresses "
                         "(MPa), or keep the UCS test beside one.");
      const Line line = fit_line(sigma_3, sigma_1);
      if (!(line.slope > 1))
        throw InputError("The Mohr-Coulomb fit gives d sigma_1 / d sigma_3 = " +
                         std::to_string(line.slope) +
                         " <= 1: no positive friction angle.");
      const double sin_phi = (line.slope - 1) / (line.slope + 1);
      const double phi     = std::asin(sin_phi);
      return {line.intercept * (1 - sin_phi) / (2 * std::cos(phi)),
              phi,
              line.rms_residual};
    }

    double
    brazilian_strength(const double load_per_thickness, const double diameter)
    {
      return 2 * load_per_thickness / (M_PI * diameter);
    }
  } // namespace Lab
} // namespace grainczm
