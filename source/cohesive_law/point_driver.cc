#include <grainczm/cohesive_law/point_driver.h>

#include <iomanip>

namespace grainczm
{
  namespace CohesiveLaw
  {
    template <int dim>
    PointDriver<dim>::PointDriver(const Law<dim> &law)
        : law(law)
    {
      PointRecord<dim> origin;
      origin.damage = 0.;
      origin.state  = CrackState::intact;
      origin.work   = 0.;
      path.push_back(origin);
    }

    template <int dim>
    void
    PointDriver<dim>::move_to(const dealii::Tensor<1, dim> &target,
                              const unsigned int            n_steps)
    {
      const PointRecord<dim> start = path.back();
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double fraction = static_cast<double>(step) / n_steps;
          const dealii::Tensor<1, dim> jump =
            start.jump + fraction * (target - start.jump);
          History<dim>                 updated;
          const dealii::Tensor<1, dim> traction =
            law.traction(jump, committed, updated);
          committed = updated;

          const PointRecord<dim> &previous = path.back();
          PointRecord<dim>        record;
          record.jump     = jump;
          record.traction = traction;
          record.damage   = committed.max_damage;
          record.state    = committed.crack_state();
          // Trapezoidal rule: second order, exact for the secant branches.
          record.work = previous.work + 0.5 * (previous.traction + traction) *
                                          (jump - previous.jump);
          path.push_back(record);
        }
    }

    template <int dim>
    const std::vector<PointRecord<dim>> &
    PointDriver<dim>::records() const
    {
      return path;
    }

    template <int dim>
    const History<dim> &
    PointDriver<dim>::history() const
    {
      return committed;
    }

    template <int dim>
    void
    PointDriver<dim>::write_csv(std::ostream &out) const
    {
      out << "opening_m,slip_m,normal_traction_Pa,shear_traction_Pa,damage,"
             "crack_state,work_J_per_m2\n";
      out << std::setprecision(9);
      for (const auto &r : path)
        out << r.jump[0] << ',' << r.jump[1] << ',' << r.traction[0] << ','
            << r.traction[1] << ',' << r.damage << ',' << to_string(r.state)
            << ',' << r.work << '\n';
    }

    template class PointDriver<2>;
    template class PointDriver<3>;
  } // namespace CohesiveLaw
} // namespace grainczm
