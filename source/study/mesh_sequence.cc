#include <grainczm/base/exceptions.h>
#include <grainczm/study/mesh_sequence.h>

#include <cmath>

namespace grainczm
{
  namespace Study
  {
    SequenceAnalysis
    analyse_sequence(const std::vector<double> &h, const std::vector<double> &f)
    {
      if (h.size() != f.size())
        throw std::logic_error("analyse_sequence: one result per level");
      for (unsigned int k = 1; k < h.size(); ++k)
        if (!(h[k] < h[k - 1]) || !(h[k] > 0))
          throw std::logic_error("analyse_sequence: sizes must be positive "
                                 "and decrease");
      SequenceAnalysis result;
      for (unsigned int k = 1; k < f.size(); ++k)
        result.relative_changes.push_back(f[k - 1] != 0 ? (f[k] - f[k - 1]) /
                                                            std::abs(f[k - 1]) :
                                                          (f[k] - f[k - 1]));
      if (f.size() < 3)
        return result;
      result.monotone = true;
      for (unsigned int k = 2; k < f.size(); ++k)
        if ((f[k] - f[k - 1]) * (f[k - 1] - f[k - 2]) <= 0)
          result.monotone = false;
      const unsigned int n  = f.size();
      const double       h1 = h[n - 3], h2 = h[n - 2], h3 = h[n - 1];
      const double       d12 = f[n - 3] - f[n - 2], d23 = f[n - 2] - f[n - 1];
      if (d12 * d23 <= 0)
        return result;
      const double ratio = d12 / d23;
      // g(p) = (h1^p - h2^p) / (h2^p - h3^p) rises from
      // ln(h1/h2) / ln(h2/h3) at p -> 0 without bound.
      const auto g = [&](const double p) {
        return (std::pow(h1, p) - std::pow(h2, p)) /
               (std::pow(h2, p) - std::pow(h3, p));
      };
      double low = 1e-6, high = 1.;
      if (!(ratio > g(low)))
        return result; // the changes do not shrink: no positive order
      while (g(high) < ratio && high < 64)
        high *= 2;
      if (g(high) < ratio)
        return result;
      for (unsigned int i = 0; i < 200 && high - low > 1e-12 * high; ++i)
        {
          const double mid              = 0.5 * (low + high);
          (g(mid) < ratio ? low : high) = mid;
        }
      const double p      = 0.5 * (low + high);
      result.order        = p;
      result.extrapolated = f[n - 1] - d23 / (std::pow(h2 / h3, p) - 1);
      return result;
    }
  } // namespace Study
} // namespace grainczm
