#ifndef grainczm_model_vector_entries_h
#define grainczm_model_vector_entries_h

#include <grainczm/model/grain_model.h>

#include <string>
#include <vector>

namespace grainczm
{
  namespace Model
  {
    /// This process's entries of @p vector, for a checkpoint.
    std::vector<double>
    owned_entries(const VectorType &vector);

    /// Puts @p entries back into @p vector; an InputError naming @p source
    /// and @p what if their number is not this process's.
    void
    restore_owned_entries(const std::vector<double> &entries,
                          VectorType                &vector,
                          const std::string         &source,
                          const std::string         &what);
  } // namespace Model
} // namespace grainczm

#endif
