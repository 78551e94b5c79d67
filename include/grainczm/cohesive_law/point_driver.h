#ifndef grainczm_cohesive_law_point_driver_h
#define grainczm_cohesive_law_point_driver_h

#include <grainczm/cohesive_law/cohesive_law.h>

#include <ostream>
#include <vector>

namespace grainczm
{
  namespace CohesiveLaw
  {
    /// One accepted state of a driven interface point.
    template <int dim>
    struct PointRecord
    {
      dealii::Tensor<1, dim> jump;
      dealii::Tensor<1, dim> traction;
      double                 damage;
      CrackState             state;
      /// Work done on the point so far, int t . d(jump) [J/m^2].
      double work;
    };

    /**
     * Drives one interface point along a prescribed path of jumps, committing
     * the history after every step as an accepted load step would. Used by
     * `grainczm law` (the analogue of the seed's Fig. 6) and by the tests.
     */
    template <int dim>
    class PointDriver
    {
    public:
      explicit PointDriver(const Law<dim> &law);

      /// Moves along the straight line from the current jump to @p target in
      /// @p n_steps equal steps, recording each.
      void
      move_to(const dealii::Tensor<1, dim> &target, const unsigned int n_steps);

      const std::vector<PointRecord<dim>> &
      records() const;

      const History<dim> &
      history() const;

      /// Columns: opening, slip (first tangential component), tractions,
      /// damage, crack state, work; SI units.
      void
      write_csv(std::ostream &out) const;

    private:
      const Law<dim>               &law;
      History<dim>                  committed;
      std::vector<PointRecord<dim>> path;
    };
  } // namespace CohesiveLaw
} // namespace grainczm

#endif
