#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/numerics/vector_tools.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/model/grain_model.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace grainczm
{
  namespace Model
  {
    using namespace dealii;

    void
    ModelParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Model");
      prm.declare_entry("Plane stress",
                        "false",
                        Patterns::Bool(),
                        "false: plane strain (default, as the 2D DEM model); "
                        "true: plane stress.");
      prm.declare_entry("Platen condition",
                        "contact",
                        Patterns::Selection("contact|frictionless|bonded"),
                        "How the platens load the specimen: contact (rigid "
                        "platens, node-to-plane penalty contact with Coulomb "
                        "friction; the Brazilian contact width grows by "
                        "itself), frictionless (u_y prescribed on the ends, "
                        "free to expand) or bonded (u_x = 0 as well).");
      prm.declare_entry("Platen friction coefficient",
                        "0.1",
                        Patterns::Double(0),
                        "Coulomb friction coefficient mu between the steel "
                        "platens and the rock [-] (see doc/model.md).");
      prm.declare_entry("Contact stiffness factor",
                        "10",
                        Patterns::Double(0),
                        "Penalty stiffness of the platen contact as a "
                        "multiple of the stiffest interface k_n [-].");
      prm.declare_entry("Confining stress (MPa)",
                        "0",
                        Patterns::Double(0),
                        "sigma_3 of the biaxial test, in MPa: a pressure on "
                        "the left and right sides, applied from the first "
                        "step on.");
      prm.leave_subsection();
    }

    void
    ModelParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Model");
      plane_stress                = prm.get_bool("Plane stress");
      const std::string condition = prm.get("Platen condition");
      platen_condition = condition == "bonded" ? PlatenCondition::bonded :
                         condition == "frictionless" ?
                                                 PlatenCondition::frictionless :
                                                 PlatenCondition::contact;
      platen_friction  = prm.get_double("Platen friction coefficient");
      contact_stiffness_factor = prm.get_double("Contact stiffness factor");
      if (platen_condition == PlatenCondition::contact &&
          !(contact_stiffness_factor > 0))
        throw InputError("Model/Contact stiffness factor must be > 0.");
      confining_stress = prm.get_double("Confining stress (MPa)") * 1e6;
      prm.leave_subsection();
    }

    template <int dim>
    GrainModel<dim>::GrainModel(const Triangulation<dim>         &triangulation,
                                const Mesh::GrainMeshData        &mesh_data,
                                const Materials::MaterialLibrary &materials,
                                const ModelParameters            &parameters)
        : triangulation(triangulation)
        , mesh_data(mesh_data)
        , materials(materials)
        , parameters(parameters)
        , fe(FE_Q<dim>(1), dim)
        , dof_handler(triangulation)
        , committed_interface_work(0.)
    {
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->material_id() >= materials.n_minerals())
          throw InputError(
            "Cell " + std::to_string(cell->active_cell_index()) +
            " has material id " + std::to_string(cell->material_id()) +
            ", but the material file defines minerals 0.." +
            std::to_string(materials.n_minerals() - 1) + " only.");
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->n_vertices() != GeometryInfo<dim>::vertices_per_cell)
          throw InputError(
            "The model needs quadrilateral cells (Mesh/Element type = "
            "quadrilateral): grainczm meshes and reads triangles, but "
            "the model has no simplex element yet.");
      for (unsigned int id = 1; id <= materials.n_interface_types(); ++id)
        laws.emplace_back(materials.interface_properties(id));
      setup_dofs();
      setup_interface_points();
      assemble_grain_stiffness();
    }

    template <int dim>
    void
    GrainModel<dim>::setup_dofs()
    {
      dof_handler.distribute_dofs(fe);

      // The specimen's extent and the DoFs on its outer sides.
      bottom_y = left_x = 1e300;
      top_y = right_x = -1e300;
      for (const auto &v : triangulation.get_vertices())
        {
          bottom_y = std::min(bottom_y, v[1]);
          top_y    = std::max(top_y, v[1]);
          left_x   = std::min(left_x, v[0]);
          right_x  = std::max(right_x, v[0]);
        }
      specimen_width  = right_x - left_x;
      specimen_height = top_y - bottom_y;

      std::vector<bool> seen(dof_handler.n_dofs(), false);
      unsigned int      n_bottom_faces = 0, n_top_faces = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto id = static_cast<Geometry::BoundaryPart>(
                cell->face(f)->boundary_id());
              for (const unsigned int v : cell->face(f)->vertex_indices())
                {
                  const auto x = cell->face(f)->vertex_dof_index(v, 0);
                  const auto y = cell->face(f)->vertex_dof_index(v, 1);
                  if (id == Geometry::BoundaryPart::bottom && !seen[y])
                    bottom_y_dofs.push_back(y);
                  if (id == Geometry::BoundaryPart::top && !seen[y])
                    top_y_dofs.push_back(y);
                  if (id == Geometry::BoundaryPart::left && !seen[x])
                    left_x_dofs.push_back(x);
                  if (id == Geometry::BoundaryPart::right && !seen[x])
                    right_x_dofs.push_back(x);
                  if (id == Geometry::BoundaryPart::bottom ||
                      id == Geometry::BoundaryPart::top)
                    seen[y] = true;
                  if (id == Geometry::BoundaryPart::left ||
                      id == Geometry::BoundaryPart::right)
                    seen[x] = true;
                }
              n_bottom_faces += (id == Geometry::BoundaryPart::bottom);
              n_top_faces += (id == Geometry::BoundaryPart::top);
            }
      const bool contact = parameters.platen_condition ==
                           ModelParameters::PlatenCondition::contact;
      if (contact)
        {
          // Candidate nodes: the ends of a rectangle, the whole rim of a
          // disc (the upper half meets the top platen).
          std::map<types::global_dof_index, ContactNode> nodes;
          const double middle = 0.5 * (bottom_y + top_y);
          for (const auto &cell : dof_handler.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  const auto id = static_cast<Geometry::BoundaryPart>(
                    cell->face(f)->boundary_id());
                  if (id != Geometry::BoundaryPart::top &&
                      id != Geometry::BoundaryPart::bottom &&
                      id != Geometry::BoundaryPart::rim)
                    continue;
                  for (const unsigned int v : cell->face(f)->vertex_indices())
                    {
                      const auto y_dof  = cell->face(f)->vertex_dof_index(v, 1);
                      ContactNode &node = nodes[y_dof];
                      node.dof_x        = cell->face(f)->vertex_dof_index(v, 0);
                      node.dof_y        = y_dof;
                      node.x0           = cell->face(f)->vertex(v)[0];
                      node.y0           = cell->face(f)->vertex(v)[1];
                      node.weight += 0.5 * cell->face(f)->measure();
                      node.top =
                        id == Geometry::BoundaryPart::top ||
                        (id == Geometry::BoundaryPart::rim && node.y0 > middle);
                    }
                }
          for (const auto &entry : nodes)
            contact_nodes.push_back(entry.second);
          double stiffest = 0;
          for (unsigned int id = 1; id <= materials.n_interface_types(); ++id)
            stiffest =
              std::max(stiffest, materials.interface_type(id).normal_stiffness);
          contact_stiffness = parameters.contact_stiffness_factor * stiffest;
          bool touches_top = false, touches_bottom = false;
          for (const auto &node : contact_nodes)
            {
              touches_top =
                touches_top ||
                (node.top && node.y0 >= top_y - 1e-9 * specimen_height);
              touches_bottom =
                touches_bottom ||
                (!node.top && node.y0 <= bottom_y + 1e-9 * specimen_height);
            }
          if (!touches_top || !touches_bottom)
            throw InputError(
              "No node of the 'top'/'bottom' (or 'rim') boundary curves lies "
              "on the platens' starting planes: the platens do not touch the "
              "specimen (boundary ids 1, 3, 5; meshes/README.md).");
        }
      else if (n_bottom_faces == 0 || n_top_faces == 0)
        throw InputError(
          "The mesh has no faces on the 'bottom' or 'top' boundary "
          "curve: the platens do not touch the specimen (boundary "
          "ids 1 and 3, meshes/README.md).");

      set_platen_shortening(0.);
      homogeneous.clear();
      homogeneous.copy_from(boundary_values);
      for (const auto &line : homogeneous.get_lines())
        homogeneous.set_inhomogeneity(line.index, 0.);
      homogeneous.close();

      DynamicSparsityPattern dsp(dof_handler.n_dofs());
      // The full pattern: K_grains u must see the constrained DoFs too (the
      // constrained rows are replaced by identities after assembly).
      DoFTools::make_sparsity_pattern(dof_handler, dsp);
      // Interface points couple the node copies of the two grains.
      std::vector<types::global_dof_index> local(2 * dim);
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
      for (const auto &cell : dof_handler.active_cell_iterators())
        cells.push_back(cell);
      for (const auto &pair : mesh_data.interfaces)
        for (unsigned int v = 0; v < 2; ++v)
          {
            for (unsigned int c = 0; c < dim; ++c)
              {
                local[c] =
                  cells[pair.cell_a]->face(pair.face_a)->vertex_dof_index(v, c);
                local[dim + c] =
                  cells[pair.cell_b]
                    ->face(pair.face_b)
                    ->vertex_dof_index(pair.matching_vertex[v], c);
              }
            for (const auto i : local)
              for (const auto j : local)
                dsp.add(i, j);
          }
      sparsity.copy_from(dsp);
      grain_stiffness.reinit(sparsity);
      system_matrix.reinit(sparsity);
      rhs.reinit(dof_handler.n_dofs());
      internal_force.reinit(dof_handler.n_dofs());

      // Confinement: sigma_3 on the left and right sides, lumped to the
      // nodes of each face (half its length each), against the outer normal.
      external_force.reinit(dof_handler.n_dofs());
      if (parameters.confining_stress > 0)
        {
          unsigned int n_sides = 0;
          for (const auto &cell : dof_handler.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  const auto id = static_cast<Geometry::BoundaryPart>(
                    cell->face(f)->boundary_id());
                  if (id != Geometry::BoundaryPart::left &&
                      id != Geometry::BoundaryPart::right)
                    continue;
                  ++n_sides;
                  const double sign =
                    id == Geometry::BoundaryPart::left ? 1. : -1.;
                  for (const unsigned int v : cell->face(f)->vertex_indices())
                    external_force[cell->face(f)->vertex_dof_index(v, 0)] +=
                      sign * parameters.confining_stress * 0.5 *
                      cell->face(f)->measure();
                }
          if (n_sides == 0)
            throw InputError(
              "Model/Confining stress (MPa) > 0, but the mesh has no "
              "'left' or 'right' boundary curve to apply it to.");
        }
    }

    template <int dim>
    void
    GrainModel<dim>::setup_interface_points()
    {
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
      for (const auto &cell : dof_handler.active_cell_iterators())
        cells.push_back(cell);
      for (const auto &pair : mesh_data.interfaces)
        {
          const auto cell_a = cells[pair.cell_a], cell_b = cells[pair.cell_b];
          const auto face_a    = cell_a->face(pair.face_a),
                     face_b    = cell_b->face(pair.face_b);
          Tensor<1, dim> along = face_a->vertex(1) - face_a->vertex(0);
          along /= along.norm();
          Tensor<1, dim> normal;
          normal[0] = along[1];
          normal[1] = -along[0];
          if (normal * (face_a->center() - cell_a->center()) < 0)
            normal *= -1.;
          Tensor<2, dim> rotation;
          for (unsigned int c = 0; c < dim; ++c)
            rotation[0][c] = normal[c];
          rotation[1][0] = -normal[1];
          rotation[1][1] = normal[0];
          // Nodal (Gauss-Lobatto) integration: each node pair is a spring
          // carrying half of the segment (numerics notes section 2).
          for (unsigned int v = 0; v < 2; ++v)
            {
              InterfacePoint<dim> point;
              for (unsigned int c = 0; c < dim; ++c)
                {
                  point.dofs_a[c] = face_a->vertex_dof_index(v, c);
                  point.dofs_b[c] =
                    face_b->vertex_dof_index(pair.matching_vertex[v], c);
                }
              point.rotation = rotation;
              point.weight   = 0.5 * pair.length;
              point.position = face_a->vertex(v);
              point.law      = pair.interface_type - 1;
              points.push_back(point);
            }
        }
    }

    template <int dim>
    std::pair<double, double>
    GrainModel<dim>::lame_parameters(const unsigned int mineral_index) const
    {
      const auto  &mineral = materials.mineral(mineral_index);
      const double E = mineral.youngs_modulus, nu = mineral.poisson_ratio;
      const double mu     = E / (2 * (1 + nu));
      double       lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
      if (parameters.plane_stress) // sigma_zz = 0 instead of eps_zz = 0
        lambda = 2 * lambda * mu / (lambda + 2 * mu);
      return {lambda, mu};
    }

    template <int dim>
    void
    GrainModel<dim>::assemble_grain_stiffness()
    {
      const QGauss<dim>                    quadrature(2);
      FEValues<dim>                        fe_values(fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      const unsigned int                   n = fe.n_dofs_per_cell();
      FullMatrix<double>                   cell_matrix(n, n);
      std::vector<types::global_dof_index> dofs(n);
      const FEValuesExtractors::Vector     displacement(0);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          const auto [lambda, mu] = lame_parameters(cell->material_id());
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              {
                const auto eps_i =
                  fe_values[displacement].symmetric_gradient(i, q);
                const auto div_i = trace(eps_i);
                for (unsigned int j = 0; j < n; ++j)
                  {
                    const auto eps_j =
                      fe_values[displacement].symmetric_gradient(j, q);
                    cell_matrix(i, j) +=
                      (lambda * div_i * trace(eps_j) +
                       2 * mu * scalar_product(eps_i, eps_j)) *
                      fe_values.JxW(q);
                  }
              }
          cell->get_dof_indices(dofs);
          grain_stiffness.add(dofs, cell_matrix);
        }
    }

    template <int dim>
    unsigned int
    GrainModel<dim>::n_dofs() const
    {
      return dof_handler.n_dofs();
    }

    template <int dim>
    const DoFHandler<dim> &
    GrainModel<dim>::get_dof_handler() const
    {
      return dof_handler;
    }

    template <int dim>
    unsigned int
    GrainModel<dim>::n_interface_points() const
    {
      return points.size();
    }

    template <int dim>
    void
    GrainModel<dim>::set_platen_shortening(const double shortening)
    {
      boundary_values.clear();
      current_shortening = shortening;
      if (parameters.platen_condition ==
          ModelParameters::PlatenCondition::contact)
        {
          // The platens act through contact forces; without friction one
          // node is held in x so that the specimen cannot slide away.
          if (parameters.platen_friction == 0.)
            {
              const auto lowest = std::min_element(contact_nodes.begin(),
                                                   contact_nodes.end(),
                                                   [](const ContactNode &a,
                                                      const ContactNode &b) {
                                                     return a.y0 < b.y0;
                                                   });
              boundary_values.add_line(lowest->dof_x);
            }
          boundary_values.close();
          return;
        }
      const bool bonded =
        parameters.platen_condition == ModelParameters::PlatenCondition::bonded;
      for (const auto dof : bottom_y_dofs)
        {
          boundary_values.add_line(dof);
        }
      for (const auto dof : top_y_dofs)
        {
          boundary_values.add_line(dof);
          boundary_values.set_inhomogeneity(dof, -shortening);
        }
      // x: bonded ends, or a single node so that the specimen cannot slide.
      std::vector<types::global_dof_index> x_dofs;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto id = static_cast<Geometry::BoundaryPart>(
                cell->face(f)->boundary_id());
              if (id == Geometry::BoundaryPart::bottom ||
                  (bonded && id == Geometry::BoundaryPart::top))
                for (const unsigned int v : cell->face(f)->vertex_indices())
                  x_dofs.push_back(cell->face(f)->vertex_dof_index(v, 0));
            }
      std::sort(x_dofs.begin(), x_dofs.end());
      x_dofs.erase(std::unique(x_dofs.begin(), x_dofs.end()), x_dofs.end());
      if (!bonded)
        x_dofs.resize(1);
      for (const auto dof : x_dofs)
        if (!boundary_values.is_constrained(dof))
          boundary_values.add_line(dof);
      boundary_values.close();
    }

    template <int dim>
    void
    GrainModel<dim>::apply_boundary_values(Vector<double> &u) const
    {
      boundary_values.distribute(u);
    }

    template <int dim>
    void
    GrainModel<dim>::distribute_correction(Vector<double> &du) const
    {
      homogeneous.distribute(du);
    }

    template <int dim>
    void
    GrainModel<dim>::assemble(const Vector<double> &u, const bool with_tangent)
    {
      // Grains: linear, K_grains u.
      grain_stiffness.vmult(internal_force, u);
      if (with_tangent)
        system_matrix.copy_from(grain_stiffness);

      // Interfaces: the law at every nodal point, jump in the local frame.
      FullMatrix<double>                   point_matrix(2 * dim, 2 * dim);
      std::vector<types::global_dof_index> local(2 * dim);
      for (auto &point : points)
        {
          Tensor<1, dim> global_jump;
          for (unsigned int c = 0; c < dim; ++c)
            global_jump[c] = u[point.dofs_b[c]] - u[point.dofs_a[c]];
          const Tensor<1, dim> jump = point.rotation * global_jump;
          // The tangent only when it is assembled: traction() is several
          // times cheaper than evaluate() (line-search residuals).
          CohesiveLaw::Response<dim> response;
          if (with_tangent)
            response = laws[point.law].evaluate(jump, point.committed);
          else
            response.traction =
              laws[point.law].traction(jump, point.committed, response.history);
          point.trial          = response.history;
          point.trial_jump     = jump;
          point.trial_traction = response.traction;
          const Tensor<1, dim> force =
            point.weight * transpose(point.rotation) * response.traction;
          for (unsigned int c = 0; c < dim; ++c)
            {
              internal_force[point.dofs_a[c]] -= force[c];
              internal_force[point.dofs_b[c]] += force[c];
            }
          if (with_tangent)
            {
              const Tensor<2, dim> k = point.weight *
                                       transpose(point.rotation) *
                                       response.tangent * point.rotation;
              for (unsigned int i = 0; i < dim; ++i)
                {
                  local[i]       = point.dofs_a[i];
                  local[dim + i] = point.dofs_b[i];
                  for (unsigned int j = 0; j < dim; ++j)
                    {
                      point_matrix(i, j)             = k[i][j];
                      point_matrix(dim + i, dim + j) = k[i][j];
                      point_matrix(i, dim + j)       = -k[i][j];
                      point_matrix(dim + i, j)       = -k[i][j];
                    }
                }
              for (unsigned int i = 0; i < 2 * dim; ++i)
                for (unsigned int j = 0; j < 2 * dim; ++j)
                  system_matrix.add(local[i], local[j], point_matrix(i, j));
            }
        }

      // Platens: node-to-plane penalty contact with Coulomb friction; the
      // contact force F on a node enters as internal force -F.
      for (auto &node : contact_nodes)
        {
          // Penetration from the displacement and the reference gap, not from
          // absolute positions: y0 + u_y would lose u_y's last digits.
          const double gap = node.top ? (top_y - node.y0) - current_shortening :
                                        node.y0 - bottom_y;
          const double penetration =
            (node.top ? u[node.dof_y] : -u[node.dof_y]) - gap;
          const double k    = contact_stiffness * node.weight;
          node.normal_force = 0.;
          node.trial_anchor = u[node.dof_x];
          if (penetration < 0)
            continue; // open: no force, the friction spring follows the node
          node.normal_force        = k * penetration;
          const double normal_sign = node.top ? -1. : 1.; // F_y direction
          internal_force[node.dof_y] -= normal_sign * node.normal_force;
          const double slip_trial = u[node.dof_x] - node.committed_anchor;
          double       tangential = -k * slip_trial;
          const double limit   = parameters.platen_friction * node.normal_force;
          const bool   sliding = std::abs(tangential) > limit;
          if (sliding)
            tangential = (tangential > 0 ? limit : -limit);
          node.trial_anchor =
            sliding ? u[node.dof_x] + tangential / k : node.committed_anchor;
          internal_force[node.dof_x] -= tangential;
          if (with_tangent)
            {
              // d(penetration)/d(u_y) = +1 on top, -1 at the bottom.
              const double dp = node.top ? 1. : -1.;
              system_matrix.add(node.dof_y, node.dof_y, k);
              if (!sliding)
                system_matrix.add(node.dof_x, node.dof_x, k);
              else
                system_matrix.add(node.dof_x,
                                  node.dof_y,
                                  -(tangential > 0 ? 1. : -1.) *
                                    parameters.platen_friction * k * dp);
            }
        }

      // Residual on the free DoFs; constrained rows become identities.
      for (unsigned int i = 0; i < rhs.size(); ++i)
        rhs[i] = homogeneous.is_constrained(i) ?
                   0. :
                   external_force[i] - internal_force[i];
      if (with_tangent)
        for (const auto &line : homogeneous.get_lines())
          {
            const auto i = line.index;
            for (auto entry = system_matrix.begin(i);
                 entry != system_matrix.end(i);
                 ++entry)
              entry->value() = (entry->column() == i) ? 1. : 0.;
            for (auto entry = system_matrix.begin(i);
                 entry != system_matrix.end(i);
                 ++entry)
              if (entry->column() != i)
                system_matrix.set(entry->column(), i, 0.);
          }
    }

    template <int dim>
    const SparseMatrix<double> &
    GrainModel<dim>::tangent() const
    {
      return system_matrix;
    }

    template <int dim>
    const Vector<double> &
    GrainModel<dim>::right_hand_side() const
    {
      return rhs;
    }

    template <int dim>
    void
    GrainModel<dim>::commit()
    {
      for (auto &point : points)
        {
          committed_interface_work +=
            point.weight * 0.5 *
            ((point.committed_traction + point.trial_traction) *
             (point.trial_jump - point.committed_jump));
          point.committed          = point.trial;
          point.committed_jump     = point.trial_jump;
          point.committed_traction = point.trial_traction;
        }
      for (auto &node : contact_nodes)
        node.committed_anchor = node.trial_anchor;
    }

    template <int dim>
    double
    GrainModel<dim>::top_reaction() const
    {
      double sum = 0;
      if (parameters.platen_condition ==
          ModelParameters::PlatenCondition::contact)
        {
          for (const auto &node : contact_nodes)
            if (node.top)
              sum += node.normal_force;
          return sum;
        }
      // Compressing, the internal force on the top nodes points down.
      for (const auto dof : top_y_dofs)
        sum -= internal_force[dof];
      return sum;
    }

    template <int dim>
    double
    GrainModel<dim>::bottom_reaction() const
    {
      double sum = 0;
      if (parameters.platen_condition ==
          ModelParameters::PlatenCondition::contact)
        {
          for (const auto &node : contact_nodes)
            if (!node.top)
              sum += node.normal_force;
          return sum;
        }
      for (const auto dof : bottom_y_dofs)
        sum += internal_force[dof];
      return sum;
    }

    template <int dim>
    double
    GrainModel<dim>::force_scale() const
    {
      double reactions = 0, stiffest = 0;
      for (const auto &line : homogeneous.get_lines())
        reactions += internal_force[line.index] * internal_force[line.index];
      for (const auto &node : contact_nodes)
        reactions += node.normal_force * node.normal_force;
      for (unsigned int m = 0; m < materials.n_minerals(); ++m)
        stiffest = std::max(stiffest, materials.mineral(m).youngs_modulus);
      // A floor when the reactions vanish (an unloaded or a fully broken
      // specimen): the force that would strain the intact specimen by the
      // current platen displacement, and at least stress 1e-12 E.
      const double strain =
        std::max(std::abs(current_shortening) / specimen_height, 1e-12);
      return std::max(std::sqrt(reactions), strain * stiffest * specimen_width);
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
    GrainModel<dim>::lateral_strain(const Vector<double> &u) const
    {
      if (left_x_dofs.empty() || right_x_dofs.empty())
        return 0.;
      double left = 0, right = 0;
      for (const auto dof : left_x_dofs)
        left += u[dof];
      for (const auto dof : right_x_dofs)
        right += u[dof];
      return (right / right_x_dofs.size() - left / left_x_dofs.size()) /
             specimen_width;
    }

    template <int dim>
    double
    GrainModel<dim>::grain_energy(const Vector<double> &u) const
    {
      return 0.5 * grain_stiffness.matrix_norm_square(u);
    }

    template <int dim>
    double
    GrainModel<dim>::interface_work() const
    {
      return committed_interface_work;
    }

    template <int dim>
    SymmetricTensor<2, dim>
    GrainModel<dim>::stress_at(const Vector<double> &u,
                               const Point<dim>     &p) const
    {
      const MappingQ1<dim> mapping;
      const auto           found =
        GridTools::find_active_cell_around_point(mapping, dof_handler, p);
      const Quadrature<dim> quadrature(found.second);
      FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients);
      fe_values.reinit(found.first);
      std::vector<SymmetricTensor<2, dim>> strain(1);
      fe_values[FEValuesExtractors::Vector(0)].get_function_symmetric_gradients(
        u, strain);
      const auto [lambda, mu] = lame_parameters(found.first->material_id());
      return lambda * trace(strain[0]) * unit_symmetric_tensor<dim>() +
             2 * mu * strain[0];
    }

    template <int dim>
    const std::vector<InterfacePoint<dim>> &
    GrainModel<dim>::interface_points() const
    {
      return points;
    }

    template <int dim>
    void
    GrainModel<dim>::cell_stresses(const Vector<double> &u,
                                   Vector<double>       &xx,
                                   Vector<double>       &yy,
                                   Vector<double>       &xy) const
    {
      xx.reinit(triangulation.n_active_cells());
      yy.reinit(triangulation.n_active_cells());
      xy.reinit(triangulation.n_active_cells());
      const QGauss<dim>                    quadrature(2);
      FEValues<dim>                        fe_values(fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      std::vector<SymmetricTensor<2, dim>> strain(quadrature.size());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          fe_values[FEValuesExtractors::Vector(0)]
            .get_function_symmetric_gradients(u, strain);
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
        if (node.top && node.normal_force > 0)
          width += node.weight;
      return width;
    }

    template <int dim>
    std::array<unsigned int, CohesiveLaw::n_crack_states>
    GrainModel<dim>::crack_state_counts() const
    {
      std::array<unsigned int, CohesiveLaw::n_crack_states> counts{};
      for (const auto &point : points)
        ++counts[static_cast<unsigned int>(point.committed.crack_state())];
      return counts;
    }

    template class GrainModel<2>;
  } // namespace Model
} // namespace grainczm
