#include <grainczm/base/exceptions.h>
#include <grainczm/model/vector_entries.h>

#include <algorithm>

namespace grainczm
{
  namespace Model
  {
    std::vector<double>
    owned_entries(const VectorType &vector)
    {
      const double      *values = vector.trilinos_vector()[0];
      const unsigned int n      = vector.trilinos_vector().MyLength();
      return std::vector<double>(values, values + n);
    }

    void
    restore_owned_entries(const std::vector<double> &entries,
                          VectorType                &vector,
                          const std::string         &source,
                          const std::string         &what)
    {
      const std::size_t n = vector.trilinos_vector().MyLength();
      if (entries.size() != n)
        throw InputError("'" + source + "' holds " +
                         std::to_string(entries.size()) + " " + what +
                         " for this process, the model " + std::to_string(n) +
                         ": it belongs to another run.");
      std::copy(entries.begin(), entries.end(), vector.trilinos_vector()[0]);
    }
  } // namespace Model
} // namespace grainczm
