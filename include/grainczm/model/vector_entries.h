#ifndef grainczm_model_vector_entries_h
#define grainczm_model_vector_entries_h

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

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

    /// The entry of a vector largest in magnitude (a non-finite one before
    /// any finite one), and where it sits in the specimen.
    struct LargestEntry
    {
      double                          value     = 0.;
      dealii::types::global_dof_index dof       = 0;
      unsigned int                    component = 0; ///< 0: x, 1: y
      dealii::Point<2>                position;      ///< its node [m]
    };

    /// The largest entry of @p vector, a vector on @p model's DoFs.
    /// Collective.
    LargestEntry
    largest_entry(const GrainModel<2> &model, const VectorType &vector);

    /// "DoF 12 (y at (2.5, 50) mm)".
    std::string
    describe_location(const LargestEntry &entry);
  } // namespace Model
} // namespace grainczm

#endif
