#ifndef grainczm_lab_text_h
#define grainczm_lab_text_h

#include <iomanip>
#include <sstream>
#include <string>

namespace grainczm
{
  namespace Lab
  {
    /// How the lab writes numbers into its test files and reports (private
    /// to source/lab/).
    namespace Text
    {
      constexpr double MPa = 1e6;

      /// @p v with @p digits significant digits.
      inline std::string
      number(const double v, const int digits = 4)
      {
        std::ostringstream s;
        s << std::setprecision(digits) << v;
        return s.str();
      }

      /// A stress in Pa written in MPa.
      inline std::string
      mpa(const double value, const int digits = 4)
      {
        return number(value / MPa, digits);
      }
    } // namespace Text
  }   // namespace Lab
} // namespace grainczm

#endif
