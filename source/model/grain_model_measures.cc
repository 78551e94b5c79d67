// GrainModel's measured quantities, for the lab tests and the output:
// platen reactions, specimen size and strains, energies, stresses, crack
// counts and lengths.
#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/model/grain_model.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace grainczm
{
  namespace Model
  {
    using namespace dealii;

    template <int dim>
    VectorType
    GrainModel<dim>::jump_functional(const std::string &curve,
                                     const bool         opening) const
    {
      const auto found = mesh_data.curves.find(curve);
      if (found == mesh_data.curves.end())
        throw InputError("Path following/Controlled curve is '" + curve +
                         "', but the mesh has no physical curve of that "
                         "name.");
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
      for (const auto &cell : dof_handler.active_cell_iterators())
        cells.push_back(cell);
      std::map<types::global_dof_index, double> entries;
      double                                    length = 0;
      for (const auto *pairs : {&mesh_data.interfaces, &mesh_data.free_pairs})
        for (const auto &pair : *pairs)
          {
            if (pair.curve != found->second)
              continue;
            const auto cell_a = cells[pair.cell_a], cell_b = cells[pair.cell_b];
            const auto face_a = cell_a->face(pair.face_a),
                       face_b = cell_b->face(pair.face_b);
            // The frame of the interface points: the normal from a to b.
            const Tensor<1, dim> normal    = interface_normal(face_a, cell_a);
            Tensor<1, dim>       direction = normal;
            if (!opening)
              {
                direction[0] = -normal[1];
                direction[1] = normal[0];
              }
            for (unsigned int v = 0; v < 2; ++v)
              for (unsigned int c = 0; c < dim; ++c)
                {
                  const double w = 0.5 * pair.length * direction[c];
                  entries[face_b->vertex_dof_index(pair.matching_vertex[v],
                                                   c)] += w;
                  entries[face_a->vertex_dof_index(v, c)] -= w;
                }
            length += pair.length;
          }
      if (length == 0)
        throw InputError("Path following/Controlled curve '" + curve +
                         "' has no coincident faces (an interface or two "
                         "free faces of a pre-crack or notch) to measure a "
                         "jump across.");
      VectorType functional = create_vector();
      for (const auto &[dof, value] : entries)
        if (owned_dofs.is_element(dof))
          functional(dof) = value / length;
      functional.compress(VectorOperation::insert);
      return functional;
    }

    template <int dim>
    bool
    GrainModel<dim>::has_platens() const
    {
      return !parameters.boundary_conditions.given();
    }

    template <int dim>
    double
    GrainModel<dim>::top_reaction() const
    {
      double local = 0;
      if (!has_platens())
        {
          for (const auto &entry : driven)
            {
              const auto dof = prescribed[entry.index].first;
              if (owned_dofs.is_element(dof))
                local +=
                  (internal_force[dof] - external_force[dof]) * entry.rate;
            }
          return sum(local);
        }
      if (parameters.platen_condition ==
          ModelParameters::PlatenCondition::contact)
        {
          for (const auto &node : contact_nodes)
            if (node.owned && node.top)
              local += node.normal_force;
          return sum(local);
        }
      // Compressing, the internal force on the top nodes points down.
      for (const auto dof : top_y_dofs)
        if (owned_dofs.is_element(dof))
          local -= internal_force[dof];
      return sum(local);
    }

    template <int dim>
    double
    GrainModel<dim>::bottom_reaction() const
    {
      double local = 0;
      if (!has_platens())
        return 0.;
      if (parameters.platen_condition ==
          ModelParameters::PlatenCondition::contact)
        {
          for (const auto &node : contact_nodes)
            if (node.owned && !node.top)
              local += node.normal_force;
          return sum(local);
        }
      for (const auto dof : bottom_y_dofs)
        if (owned_dofs.is_element(dof))
          local += internal_force[dof];
      return sum(local);
    }

    template <int dim>
    double
    GrainModel<dim>::width() const
    {
      return specimen_width;
    }

    template <int dim>
    double
    GrainModel<dim>::height() const
    {
      return specimen_height;
    }

    template <int dim>
    double
    GrainModel<dim>::lateral_strain(const VectorType &u) const
    {
      if (left_x_dofs.empty() || right_x_dofs.empty())
        return 0.;
      double left = 0, right = 0;
      for (const auto dof : left_x_dofs)
        if (owned_dofs.is_element(dof))
          left += u[dof];
      for (const auto dof : right_x_dofs)
        if (owned_dofs.is_element(dof))
          right += u[dof];
      return (sum(right) / right_x_dofs.size() -
              sum(left) / left_x_dofs.size()) /
             specimen_width;
    }

    template <int dim>
    std::vector<std::pair<dealii::types::global_dof_index, double>>
    GrainModel<dim>::lateral_strain_form() const
    {
      std::vector<std::pair<dealii::types::global_dof_index, double>> form;
      if (left_x_dofs.empty() || right_x_dofs.empty())
        return form;
      for (const auto dof : right_x_dofs)
        form.emplace_back(dof, 1. / (right_x_dofs.size() * specimen_width));
      for (const auto dof : left_x_dofs)
        form.emplace_back(dof, -1. / (left_x_dofs.size() * specimen_width));
      return form;
    }

    template <int dim>
    double
    GrainModel<dim>::grain_energy(const VectorType &u) const
    {
      return 0.5 * grain_stiffness.matrix_norm_square(u);
    }

    template <int dim>
    double
    GrainModel<dim>::interface_work() const
    {
      return sum(committed_interface_work);
    }

    template <int dim>
    double
    GrainModel<dim>::interface_elastic_energy() const
    {
      return interface_work() - dissipated_energy();
    }

    template <int dim>
    double
    GrainModel<dim>::dissipated_energy() const
    {
      double local = 0;
      for (const auto &point : points)
        if (point.owned)
          local += point.dissipated;
      return sum(local);
    }

    template <int dim>
    double
    GrainModel<dim>::external_work() const
    {
      return sum(boundary_work) + committed_confinement_work +
             committed_load_work;
    }

    template <int dim>
    SymmetricTensor<2, dim>
    GrainModel<dim>::stress_at(const VectorType &u, const Point<dim> &p) const
    {
      const VectorType &v = ghosted(u);
      const auto        found =
        GridTools::find_active_cell_around_point(*mapping, dof_handler, p);
      // The cell's owner evaluates, the others add zero.
      SymmetricTensor<2, dim> stress;
      if (found.first->is_locally_owned())
        {
          const Quadrature<dim> quadrature(found.second);
          FEValues<dim> fe_values(*mapping, *fe, quadrature, update_gradients);
          fe_values.reinit(found.first);
          std::vector<SymmetricTensor<2, dim>> strain(1);
          fe_values[FEValuesExtractors::Vector(0)]
            .get_function_symmetric_gradients(v, strain);
          const auto [lambda, mu] = lame_parameters(found.first->material_id());
          stress = lambda * trace(strain[0]) * unit_symmetric_tensor<dim>() +
                   2 * mu * strain[0];
        }
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          stress[i][j] = sum(stress[i][j]);
      return stress;
    }

    template <int dim>
    Point<dim>
    GrainModel<dim>::specimen_centre() const
    {
      return Point<dim>(0.5 * (left_x + right_x), 0.5 * (bottom_y + top_y));
    }

    template <int dim>
    void
    GrainModel<dim>::cell_stresses(const VectorType &u,
                                   Vector<double>   &xx,
                                   Vector<double>   &yy,
                                   Vector<double>   &xy) const
    {
      const VectorType &v = ghosted(u);
      xx.reinit(triangulation.n_active_cells());
      yy.reinit(triangulation.n_active_cells());
      xy.reinit(triangulation.n_active_cells());
      const Quadrature<dim>               &quadrature = *cell_quadrature;
      FEValues<dim>                        fe_values(*mapping,
                              *fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      std::vector<SymmetricTensor<2, dim>> strain(quadrature.size());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[FEValuesExtractors::Vector(0)]
              .get_function_symmetric_gradients(v, strain);
            const auto [lambda, mu] = lame_parameters(cell->material_id());
            SymmetricTensor<2, dim> mean;
            double                  area = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                mean +=
                  (lambda * trace(strain[q]) * unit_symmetric_tensor<dim>() +
                   2 * mu * strain[q]) *
                  fe_values.JxW(q);
                area += fe_values.JxW(q);
              }
            mean /= area;
            const auto c = cell->active_cell_index();
            xx[c]        = mean[0][0];
            yy[c]        = mean[1][1];
            xy[c]        = mean[0][1];
          }
    }

    template <int dim>
    double
    GrainModel<dim>::top_contact_width() const
    {
      // The tributary lengths of the nodes the platen presses on: for a
      // contact narrower than an element, the one node's share.
      double width = 0;
      for (const auto &node : contact_nodes)
        if (node.owned && node.top && node.normal_force > 0)
          width += node.weight;
      return sum(width);
    }

    // The members defined here only (the class is instantiated in
    // grain_model.cc).
    template VectorType
    GrainModel<2>::jump_functional(const std::string &, const bool) const;
    template bool
    GrainModel<2>::has_platens() const;
    template double
    GrainModel<2>::top_reaction() const;
    template double
    GrainModel<2>::bottom_reaction() const;
    template double
    GrainModel<2>::width() const;
    template double
    GrainModel<2>::height() const;
    template double
    GrainModel<2>::lateral_strain(const VectorType &u) const;
    template std::vector<std::pair<dealii::types::global_dof_index, double>>
    GrainModel<2>::lateral_strain_form() const;
    template double
    GrainModel<2>::grain_energy(const VectorType &u) const;
    template double
    GrainModel<2>::interface_work() const;
    template double
    GrainModel<2>::interface_elastic_energy() const;
    template double
    GrainModel<2>::dissipated_energy() const;
    template double
    GrainModel<2>::external_work() const;
    template SymmetricTensor<2, 2>
    GrainModel<2>::stress_at(const VectorType &u, const Point<2> &p) const;
    template Point<2>
    GrainModel<2>::specimen_centre() const;
    template void
    GrainModel<2>::cell_stresses(const VectorType &u,
                                 Vector<double>   &xx,
                                 Vector<double>   &yy,
                                 Vector<double>   &xy) const;
    template double
    GrainModel<2>::top_contact_width() const;
  } // namespace Model
} // namespace grainczm
