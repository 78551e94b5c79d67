// GrainModel's support of an explicit solver: the lumped mass, the
// Gershgorin bound of M^-1 K and its rows, the platens' springs that the
// solver takes implicitly, the unbalanced-force scale, and the point and
// DoF order that the steps walk (doc/explicit.md).
#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/model/grain_model.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace grainczm
{
  namespace Model
  {
    using namespace dealii;

    namespace
    {
      double
      absolute_row_sum(const Epetra_CrsMatrix &matrix, const int local_row)
      {
        int     n;
        double *values;
        int    *indices;
        matrix.ExtractMyRowView(local_row, n, values, indices);
        double sum = 0;
        for (int j = 0; j < n; ++j)
          sum += std::abs(values[j]);
        return sum;
      }
    } // namespace

    template <int dim>
    void
    GrainModel<dim>::order_for_explicit_steps()
    {
      // Segments in the order of their first DoF, so that the gather and
      // scatter of every step walk the displacement and force vectors
      // forwards rather than jumping across them (doc/performance.md). The
      // two points of a segment stay adjacent: snapshots draw one line cell
      // per pair. Points carry their state and local indices along.
      const unsigned int        n_segments = points.size() / 2;
      std::vector<unsigned int> order(n_segments);
      std::iota(order.begin(), order.end(), 0u);
      std::stable_sort(order.begin(),
                       order.end(),
                       [this](const unsigned int i, const unsigned int j) {
                         return points[2 * i].dofs_a[0][0] <
                                points[2 * j].dofs_a[0][0];
                       });
      std::vector<InterfacePoint<dim>> sorted;
      sorted.reserve(points.size());
      for (const unsigned int segment : order)
        {
          sorted.push_back(points[2 * segment]);
          sorted.push_back(points[2 * segment + 1]);
        }
      points.swap(sorted);
      list_owned_points();
      use_node_blocks = grain_blocks.applicable();
    }

    template <int dim>
    void
    GrainModel<dim>::list_owned_points()
    {
      owned_points.clear();
      for (unsigned int i = 0; i < points.size(); ++i)
        if (points[i].owned)
          owned_points.push_back(i);
    }

    template <int dim>
    std::string
    GrainModel<dim>::grain_product() const
    {
      if (!use_node_blocks)
        return "CSR (Epetra)";
      const auto n = Utilities::MPI::sum(grain_blocks.n_blocks(), communicator);
      return std::to_string(dim) + "x" + std::to_string(dim) +
             " node blocks (" + std::to_string(n) + ")";
    }

    template <int dim>
    VectorType
    GrainModel<dim>::lumped_mass(const double mass_scaling) const
    {
      // Row sums of the consistent mass matrix: for bilinear quadrilaterals
      // and linear triangles each node gets a positive share.
      VectorType mass; // writable into the rows owned elsewhere
      mass.reinit(owned_dofs, ghost_dofs, communicator, true);
      const Quadrature<dim>               &quadrature = *cell_quadrature;
      FEValues<dim>                        fe_values(*mapping,
                              *fe,
                              quadrature,
                              update_values | update_JxW_values);
      const unsigned int                   n = fe->n_dofs_per_cell();
      std::vector<types::global_dof_index> dofs(n);
      std::vector<double>                  cell_mass(n);
      mass = 0.;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const double density =
              mass_scaling * materials.mineral(cell->material_id()).density;
            fe_values.reinit(cell);
            for (unsigned int i = 0; i < n; ++i)
              {
                cell_mass[i] = 0;
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  cell_mass[i] +=
                    density * fe_values.shape_value(i, q) * fe_values.JxW(q);
              }
            cell->get_dof_indices(dofs);
            mass.add(dofs, cell_mass);
          }
      mass.compress(VectorOperation::add);
      VectorType owned(rhs);
      owned.trilinos_vector().Update(1., mass.trilinos_vector(), 0.);
      return owned;
    }

    template <int dim>
    std::pair<double, double>
    GrainModel<dim>::max_frequency_squared(const VectorType &mass) const
    {
      // Gershgorin: every eigenvalue of M^-1 K lies below the largest
      // sum_j |K_ij| / m_i. Of the tangent (grains, interface springs with
      // their current Bandis stiffness; the platens' springs, which the
      // explicit solver takes implicitly, left out) and of the grains
      // alone, to tell what limits the time step.
      const VectorType rows  = stiffness_row_sums();
      const double    *r     = rows.trilinos_vector()[0];
      const double    *m     = mass.trilinos_vector()[0];
      double           bound = 0;
      for (unsigned int i = 0; i < rows.locally_owned_size(); ++i)
        if (r[i] > 0)
          bound = std::max(bound, r[i] / m[i]);
      const Epetra_CrsMatrix &grains       = grain_stiffness.trilinos_matrix();
      double                  grains_bound = 0;
      for (int row = 0; row < grains.NumMyRows(); ++row)
        {
          const auto gid = grains.RowMap().GID(row);
          if (!is_prescribed[gid])
            grains_bound =
              std::max(grains_bound, absolute_row_sum(grains, row) / mass[gid]);
        }
      return {Utilities::MPI::max(bound, communicator),
              Utilities::MPI::max(grains_bound, communicator)};
    }

    template <int dim>
    VectorType
    GrainModel<dim>::stiffness_row_sums() const
    {
      VectorType              sums(rhs);
      const Epetra_CrsMatrix &epetra = system_matrix.trilinos_matrix();
      double                 *out    = sums.trilinos_vector()[0];
      const Epetra_BlockMap  &map    = sums.trilinos_vector().Map();
      for (int r = 0; r < epetra.NumMyRows(); ++r)
        {
          const auto gid = epetra.RowMap().GID(r);
          out[map.LID(static_cast<int>(gid))] =
            is_prescribed[gid] ? 0. : absolute_row_sum(epetra, r);
        }
      // The platens' penalty springs are left out: an explicit solver
      // takes them implicitly (platen_springs()), and a node made heavy for
      // them would be a slow oscillator once it lifts off the platen. A
      // spring sits on its DoF's diagonal, which holds a positive grain
      // stiffness too, so taking it off the magnitude is exact. (A sliding
      // node's friction couples its x to its y: one way, which adds no
      // frequency; that entry is left out too.)
      for (const auto &spring : active_platen_springs)
        out[spring.index] = std::max(0., out[spring.index] - spring.stiffness);
      for (const auto &node : contact_nodes)
        if (node.owned && node.friction_coupling != 0. &&
            !is_prescribed[node.dof_x])
          {
            const int row = epetra.RowMap().LID(static_cast<int>(node.dof_x));
            const int col = epetra.ColMap().LID(static_cast<int>(node.dof_y));
            int       n;
            double   *values;
            int      *indices;
            epetra.ExtractMyRowView(row, n, values, indices);
            for (int j = 0; j < n; ++j)
              if (indices[j] == col)
                out[map.LID(static_cast<int>(node.dof_x))] +=
                  std::abs(values[j] - node.friction_coupling) -
                  std::abs(values[j]);
          }
      return sums;
    }

    template <int dim>
    const std::vector<PlatenSpring> &
    GrainModel<dim>::platen_springs() const
    {
      return active_platen_springs;
    }

    template <int dim>
    double
    GrainModel<dim>::mean_boundary_force() const
    {
      const auto   sums     = local_boundary_force_sums();
      const double local[2] = {sums.first, sums.second};
      double       global[2];
      Utilities::MPI::sum(ArrayView<const double>(local, 2),
                          communicator,
                          ArrayView<double>(global, 2));
      return global[1] > 0 ? global[0] / global[1] : 0.;
    }

    template <int dim>
    std::pair<double, double>
    GrainModel<dim>::local_boundary_force_sums() const
    {
      double local[2] = {0, 0}; // sum of magnitudes, number of loaded DoFs
      for (const auto &entry : prescribed_work)
        if (entry.trial_force != 0)
          {
            local[0] += std::abs(entry.trial_force);
            local[1] += 1;
          }
      for (const auto &node : contact_nodes)
        if (node.owned && node.normal_force > 0)
          {
            local[0] += std::hypot(node.trial_force[0], node.trial_force[1]);
            local[1] += 1;
          }
      return {local[0], local[1]};
    }

    // The members defined here only (the class is instantiated in
    // grain_model.cc).
    template void
    GrainModel<2>::order_for_explicit_steps();
    template void
    GrainModel<2>::list_owned_points();
    template std::string
    GrainModel<2>::grain_product() const;
    template VectorType
    GrainModel<2>::lumped_mass(const double mass_scaling) const;
    template std::pair<double, double>
    GrainModel<2>::max_frequency_squared(const VectorType &mass) const;
    template VectorType
    GrainModel<2>::stiffness_row_sums() const;
    template const std::vector<PlatenSpring> &
    GrainModel<2>::platen_springs() const;
    template double
    GrainModel<2>::mean_boundary_force() const;
    template std::pair<double, double>
    GrainModel<2>::local_boundary_force_sums() const;
  } // namespace Model
} // namespace grainczm
