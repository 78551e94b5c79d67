#ifndef grainczm_cohesive_law_softening_function_h
#define grainczm_cohesive_law_softening_function_h

#include <cmath>

namespace grainczm
{
  namespace CohesiveLaw
  {
    /**
     * The softening function of the seed paper, eq. (3) (Evans and Marathe
     * 1968, in the form used by the Y-code family):
     * @f[
     *   \chi(D) = \left[1 - \frac{A+B-1}{A+B}
     *             \exp\left(D\frac{A+CB}{(A+B)(1-A-B)}\right)\right]
     *             \left[A(1-D) + B(1-D)^C\right],
     * @f]
     * with A = 0.63, B = 1.8, C = 6. It satisfies chi(0) = 1, chi(1) = 0,
     * chi'(0) = 0 and has the integral over [0,1] given below.
     *
     * Templated on the number type so that the law can be differentiated
     * automatically (Sacado) without a second hand-written copy.
     */
    namespace SofteningFunction
    {
      constexpr double A = 0.63;
      constexpr double B = 1.8;
      constexpr double C = 6.0;

      /// Integral of chi over [0,1] (numerics notes section 1; tested).
      constexpr double integral = 0.386307;

      template <typename Number>
      Number
      chi(const Number &damage)
      {
        using std::exp;
        constexpr double prefactor = (A + B - 1.) / (A + B);
        constexpr double rate      = (A + C * B) / ((A + B) * (1. - A - B));
        const Number     remaining = 1. - damage;
        const Number     r2        = remaining * remaining;
        const Number     r6        = r2 * r2 * r2; // C = 6 exactly
        return (1. - prefactor * exp(damage * rate)) * (A * remaining + B * r6);
      }
    } // namespace SofteningFunction
  }   // namespace CohesiveLaw
} // namespace grainczm

#endif
