// GrainModel's boundaries: the platens (prescribed ends or penalty contact
// nodes), the confinement, and a user's Boundary conditions (prescribed
// DoFs driven by the load parameter, force loads), with the Dirichlet
// values they put into a displacement.
#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_tools.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/boundary_conditions/boundary_conditions.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/model/grain_model.h>

#include <algorithm>
#include <map>

namespace grainczm
{
  namespace Model
  {
    using namespace dealii;

    template <int dim>
    void
    GrainModel<dim>::setup_dofs()
    {
      // On a parallel::shared::Triangulation deal.II numbers the DoFs so
      // that each process owns a contiguous range.
      dof_handler.distribute_dofs(*fe);
      owned_dofs = dof_handler.locally_owned_dofs();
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

      external_force.reinit(owned_dofs, communicator);
      if (!has_platens())
        {
          // A user's specimen: its named curves hold and load it.
          setup_prescribed_dofs();
          external_force.compress(VectorOperation::add);
          load_rate.reinit(external_force);
          const auto loads =
            BoundaryConditions::nodal_loads(parameters.boundary_conditions,
                                            dof_handler,
                                            mesh_data.curves,
                                            mesh_data.points,
                                            parameters.thickness);
          has_force_loads = !loads.empty();
          if (has_force_loads && parameters.final_load_parameter == 0.)
            throw InputError("Boundary conditions: tractions and point forces "
                             "reach their values at Run/Final platen "
                             "displacement, which must not be 0.");
          for (const auto &[dof, force] : loads)
            if (owned_dofs.is_element(dof))
              load_rate(dof) += force / parameters.final_load_parameter;
          load_rate.compress(VectorOperation::add);
          free_load_rate = load_rate;
          for (const auto &entry : prescribed)
            if (owned_dofs.is_element(entry.first))
              free_load_rate(entry.first) = 0.;
          free_load_rate.compress(VectorOperation::insert);
          return;
        }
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
                      disc = disc || id == Geometry::BoundaryPart::rim;
                    }
                }
          for (auto &entry : nodes)
            {
              entry.second.owned = owned_dofs.is_element(entry.second.dof_y);
              contact_nodes.push_back(entry.second);
            }
          double stiffest = 0;
          for (unsigned int id = 1; id <= materials.n_interface_types(); ++id)
            stiffest =
              std::max(stiffest,
                       materials.interface_type(id).law.normal_stiffness);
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

      setup_prescribed_dofs();

      // Confinement: sigma_3 on the left and right sides, lumped to the
      // nodes of each face (half its length each), against the outer normal.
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
                    {
                      const auto dof = cell->face(f)->vertex_dof_index(v, 0);
                      if (owned_dofs.is_element(dof))
                        external_force(dof) += sign *
                                               parameters.confining_stress *
                                               0.5 * cell->face(f)->measure();
                    }
                }
          if (n_sides == 0)
            throw InputError(
              "Model/Confining stress (MPa) > 0, but the mesh has no "
              "'left' or 'right' boundary curve to apply it to.");
        }
      external_force.compress(VectorOperation::add);
    }

    template <int dim>
    void
    GrainModel<dim>::set_platen_shortening(const double shortening)
    {
      // The prescribed DoFs never change, only the top platen's value: an
      // explicit run calls this every time step.
      current_shortening = shortening;
      for (const auto &entry : driven)
        prescribed[entry.index].second = entry.base + entry.rate * shortening;
      if (has_force_loads)
        external_force.equ(shortening, load_rate);
    }

    template <int dim>
    void
    GrainModel<dim>::setup_prescribed_dofs()
    {
      const double shortening = 0.;
      current_shortening      = 0.;
      prescribed.clear();
      is_prescribed.assign(dof_handler.n_dofs(), false);
      driven.clear();
      const auto prescribe = [&](const types::global_dof_index dof,
                                 const double                  value) {
        if (!is_prescribed[dof])
          prescribed.emplace_back(dof, value);
        is_prescribed[dof] = true;
      };
      if (!has_platens())
        {
          for (const auto &entry : BoundaryConditions::prescribed_dofs(
                 parameters.boundary_conditions,
                 dof_handler,
                 mesh_data.curves,
                 mesh_data.points))
            {
              if (entry.rate != 0)
                driven.push_back({static_cast<unsigned int>(prescribed.size()),
                                  entry.value,
                                  entry.rate});
              prescribe(entry.dof, entry.value);
            }
          finish_prescribed_dofs();
          return;
        }
      // Which node holds the specimen in x is chosen by position, never by
      // DoF number: the choice is then the same on any number of processes.
      const auto lowest_then_leftmost = [](const Point<dim> &a,
                                           const Point<dim> &b) {
        return a[1] < b[1] || (a[1] == b[1] && a[0] < b[0]);
      };
      if (parameters.platen_condition ==
          ModelParameters::PlatenCondition::contact)
        {
          // The platens act through contact forces; without friction one
          // node is held in x so that the specimen cannot slide away. A
          // disc touches each platen at one node: both are held in x (they
          // lie on the loading axis, where the symmetric solution has
          // u_x = 0), or the disc could spin about them.
          const auto [lowest, highest] = std::minmax_element(
            contact_nodes.begin(),
            contact_nodes.end(),
            [&](const ContactNode &a, const ContactNode &b) {
              return lowest_then_leftmost(Point<dim>(a.x0, a.y0),
                                          Point<dim>(b.x0, b.y0));
            });
          if (disc || parameters.platen_friction == 0.)
            prescribe(lowest->dof_x, 0.);
          if (disc)
            prescribe(highest->dof_x, 0.);
          finish_prescribed_dofs();
          return;
        }
      const bool bonded =
        parameters.platen_condition == ModelParameters::PlatenCondition::bonded;
      for (const auto dof : bottom_y_dofs)
        prescribe(dof, 0.);
      for (const auto dof : top_y_dofs)
        {
          if (!is_prescribed[dof])
            driven.push_back(
              {static_cast<unsigned int>(prescribed.size()), 0., -1.});
          prescribe(dof, -shortening);
        }
      // x: bonded ends, or a single node so that the specimen cannot slide.
      std::vector<std::pair<Point<dim>, types::global_dof_index>> x_dofs;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto id = static_cast<Geometry::BoundaryPart>(
                cell->face(f)->boundary_id());
              if (id == Geometry::BoundaryPart::bottom ||
                  (bonded && id == Geometry::BoundaryPart::top))
                for (const unsigned int v : cell->face(f)->vertex_indices())
                  x_dofs.emplace_back(cell->face(f)->vertex(v),
                                      cell->face(f)->vertex_dof_index(v, 0));
            }
      if (!bonded && !x_dofs.empty())
        x_dofs = {*std::min_element(
          x_dofs.begin(), x_dofs.end(), [&](const auto &a, const auto &b) {
            return lowest_then_leftmost(a.first, b.first);
          })};
      for (const auto &entry : x_dofs)
        prescribe(entry.second, 0.);
      finish_prescribed_dofs();
    }

    template <int dim>
    void
    GrainModel<dim>::finish_prescribed_dofs()
    {
      prescribed_work.clear();
      for (const auto &entry : prescribed)
        if (owned_dofs.is_element(entry.first))
          prescribed_work.push_back(
            {entry.first,
             0.,
             0.,
             0.,
             0.,
             static_cast<unsigned int>(
               owned_dofs.index_within_set(entry.first))});
    }

    template <int dim>
    void
    GrainModel<dim>::homogeneous_compression(const double shortening,
                                             VectorType  &u) const
    {
      // Axial only: a lateral expansion would start every platen node
      // sliding against its committed friction anchor. A disc gets nine
      // tenths of it, so that both of its single contact nodes start
      // pressed (the full strain would leave the top one just touching,
      // and the disc free to float off it).
      if (!has_platens())
        return; // the prescribed values are the guess
      const double strain = (disc ? 0.9 : 1.) * shortening / specimen_height;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            // (only the DoFs this process owns are set)
            {
              const auto y = cell->vertex_dof_index(v, 1);
              if (owned_dofs.is_element(y))
                u(y) = -strain * (cell->vertex(v)[1] - bottom_y);
            }
      u.compress(VectorOperation::insert);
    }

    template <int dim>
    void
    GrainModel<dim>::apply_boundary_values(VectorType &u) const
    {
      for (const auto &[dof, value] : prescribed)
        if (owned_dofs.is_element(dof))
          u(dof) = value;
      u.compress(VectorOperation::insert);
    }

    template <int dim>
    void
    GrainModel<dim>::distribute_correction(VectorType &du) const
    {
      for (const auto &entry : prescribed)
        if (owned_dofs.is_element(entry.first))
          du(entry.first) = 0.;
      du.compress(VectorOperation::insert);
    }

    template void
    GrainModel<2>::setup_dofs();
    template void
    GrainModel<2>::set_platen_shortening(const double);
    template void
    GrainModel<2>::setup_prescribed_dofs();
    template void
    GrainModel<2>::finish_prescribed_dofs();
    template void
    GrainModel<2>::homogeneous_compression(const double, VectorType &) const;
    template void
    GrainModel<2>::apply_boundary_values(VectorType &) const;
    template void
    GrainModel<2>::distribute_correction(VectorType &) const;
  } // namespace Model
} // namespace grainczm
