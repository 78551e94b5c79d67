#ifndef grainczm_model_interface_kinematics_h
#define grainczm_model_interface_kinematics_h

#include <deal.II/base/tensor.h>

#include <grainczm/model/grain_model.h>

namespace grainczm
{
  namespace Model
  {
    /**
     * The kinematics of a zero-thickness interface point: the displacement
     * jump b - a interpolated over its node pairs, in the point's frame
     * (normal, tangent), from @p u, the displacement in the ghosted layout
     * indexed by the point's ghost_a/ghost_b.
     */
    template <int dim>
    inline dealii::Tensor<1, dim>
    local_jump(const InterfacePoint<dim> &point, const double *u)
    {
      dealii::Tensor<1, dim> global_jump;
      for (unsigned int k = 0; k < point.n_pairs; ++k)
        for (unsigned int c = 0; c < dim; ++c)
          global_jump[c] +=
            point.shape[k] * (u[point.ghost_b[k][c]] - u[point.ghost_a[k][c]]);
      return point.rotation * global_jump;
    }

    /// A traction @p t in the point's frame as the force on grain b over
    /// the point's tributary length, in global axes (grain a gets -it).
    template <int dim>
    inline dealii::Tensor<1, dim>
    global_force(const InterfacePoint<dim>    &point,
                 const dealii::Tensor<1, dim> &t)
    {
      // (w R^T) t entry by entry, in the order deal.II's product takes:
      // without the transpose's temporary, which the explicit step's
      // memory-bound kernel feels.
      dealii::Tensor<1, dim> force;
      for (unsigned int c = 0; c < dim; ++c)
        {
          double sum = (point.rotation[0][c] * point.weight) * t[0];
          for (unsigned int r = 1; r < dim; ++r)
            sum += (point.rotation[r][c] * point.weight) * t[r];
          force[c] = sum;
        }
      return force;
    }
  } // namespace Model
} // namespace grainczm

#endif
