#include <deal.II/base/array_view.h>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/model/grain_model.h>
#include <grainczm/model/interface_kinematics.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <type_traits>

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
      prm.declare_entry("Interface quadrature",
                        "nodal",
                        Patterns::Selection("nodal|gauss"),
                        "Integration of the interface elements: nodal "
                        "(Gauss-Lobatto, one spring per node pair; no "
                        "spurious traction oscillations, the default) or "
                        "gauss (two Gauss points per segment).");
      prm.declare_entry("Thickness (mm)",
                        "1000",
                        Patterns::Double(0),
                        "Out-of-plane thickness in mm; the load column "
                        "load_N is the force per metre times it (the "
                        "default, 1 m, gives forces per metre).");
      prm.leave_subsection();
      BoundaryConditions::Parameters::declare_parameters(prm);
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
      confining_stress     = prm.get_double("Confining stress (MPa)") * 1e6;
      interface_quadrature = prm.get("Interface quadrature") == "gauss" ?
                               InterfaceQuadrature::gauss :
                               InterfaceQuadrature::nodal;
      thickness            = prm.get_double("Thickness (mm)") * 1e-3;
      if (!(thickness > 0))
        throw InputError("Model/Thickness (mm) must be > 0.");
      prm.leave_subsection();
      boundary_conditions.parse_parameters(prm);
      if (boundary_conditions.given() && confining_stress > 0)
        throw InputError(
          "Model/Confining stress (MPa) acts on the lab's 'left' and "
          "'right' sides; with Boundary conditions given, set it to 0.");
    }

    namespace
    {
      /// sum_j |K_ij| of one locally stored row: a DoF's Gershgorin row.
      template <int dim>
      MPI_Comm
      communicator_of(const Triangulation<dim> &triangulation)
      {
        if (const auto *parallel =
              dynamic_cast<const parallel::TriangulationBase<dim> *>(
                &triangulation))
          return parallel->get_communicator();
        return MPI_COMM_SELF;
      }
    } // namespace

    template <int dim>
    GrainModel<dim>::GrainModel(const Triangulation<dim>         &triangulation,
                                const Mesh::GrainMeshData        &mesh_data,
                                const Materials::MaterialLibrary &materials,
                                const ModelParameters            &parameters)
        : triangulation(triangulation)
        , mesh_data(mesh_data)
        , materials(materials)
        , parameters(parameters)
        , communicator(communicator_of(triangulation))
        , simplex(!triangulation.all_reference_cells_are_hyper_cube())
        , dof_handler(triangulation)
        , committed_interface_work(0.)
        , boundary_work(0.)
        , trial_confinement_work(0.)
        , committed_confinement_work(0.)
    {
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->material_id() >= materials.n_minerals())
          throw InputError(
            "Cell " + std::to_string(cell->active_cell_index()) +
            " has material id " + std::to_string(cell->material_id()) +
            ", but the material file defines minerals 0.." +
            std::to_string(materials.n_minerals() - 1) + " only.");
      // Linear elements either way: bilinear quadrilaterals or linear
      // triangles (P1), with their mapping and a quadrature exact for the
      // stiffness and the consistent mass.
      if (simplex && !triangulation.all_reference_cells_are_simplex())
        throw InputError("The mesh mixes quadrilaterals and triangles; the "
                         "model takes one kind (Mesh/Element type).");
      if (simplex)
        {
          fe      = std::make_unique<FESystem<dim>>(FE_SimplexP<dim>(1), dim);
          mapping = std::make_unique<MappingFE<dim>>(FE_SimplexP<dim>(1));
          cell_quadrature = std::make_unique<QGaussSimplex<dim>>(2);
        }
      else
        {
          fe              = std::make_unique<FESystem<dim>>(FE_Q<dim>(1), dim);
          mapping         = std::make_unique<MappingQ1<dim>>();
          cell_quadrature = std::make_unique<QGauss<dim>>(2);
        }
      for (unsigned int id = 1; id <= materials.n_interface_types(); ++id)
        laws.emplace_back(materials.interface_properties(id));
      setup_dofs();
      setup_interface_points();
      setup_sparsity();
      assemble_grain_stiffness();
    }

    template <int dim>
    double
    GrainModel<dim>::sum(const double local) const
    {
      return Utilities::MPI::sum(local, communicator);
    }

    template <int dim>
    void
    GrainModel<dim>::setup_interface_points()
    {
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells;
      for (const auto &cell : dof_handler.active_cell_iterators())
        cells.push_back(cell);
      const bool gauss = parameters.interface_quadrature ==
                         ModelParameters::InterfaceQuadrature::gauss;
      for (const auto &pair : mesh_data.interfaces)
        {
          const auto cell_a = cells[pair.cell_a], cell_b = cells[pair.cell_b];
          const auto face_a           = cell_a->face(pair.face_a),
                     face_b           = cell_b->face(pair.face_b);
          const Tensor<1, dim> normal = interface_normal(face_a, cell_a);
          Tensor<2, dim>       rotation;
          for (unsigned int c = 0; c < dim; ++c)
            rotation[0][c] = normal[c];
          rotation[1][0] = -normal[1];
          rotation[1][1] = normal[0];
          std::array<std::array<types::global_dof_index, dim>, 2> dofs_a,
            dofs_b;
          for (unsigned int v = 0; v < 2; ++v)
            for (unsigned int c = 0; c < dim; ++c)
              {
                dofs_a[v][c] = face_a->vertex_dof_index(v, c);
                dofs_b[v][c] =
                  face_b->vertex_dof_index(pair.matching_vertex[v], c);
              }
          // Nodal (Gauss-Lobatto) integration: each node pair is a spring
          // carrying half of the segment (numerics notes section 2). Gauss:
          // the points at xi = (1 -+ 1/sqrt 3)/2 interpolate both pairs.
          for (unsigned int q = 0; q < 2; ++q)
            {
              InterfacePoint<dim> point;
              point.rotation = rotation;
              point.weight   = 0.5 * pair.length;
              point.law      = pair.interface_type - 1;
              if (gauss)
                {
                  const double xi =
                    0.5 * (1. + (q == 0 ? -1. : 1.) / std::sqrt(3.));
                  point.n_pairs  = 2;
                  point.dofs_a   = dofs_a;
                  point.dofs_b   = dofs_b;
                  point.shape    = {{1. - xi, xi}};
                  point.position = face_a->vertex(0) +
                                   xi * (face_a->vertex(1) - face_a->vertex(0));
                }
              else
                {
                  point.n_pairs   = 1;
                  point.dofs_a[0] = dofs_a[q];
                  point.dofs_b[0] = dofs_b[q];
                  point.shape     = {{1., 0.}};
                  point.position  = face_a->vertex(q);
                }
              point.owned = owned_dofs.is_element(point.dofs_a[0][0]);
              points.push_back(point);
            }
        }
    }

    template <int dim>
    void
    GrainModel<dim>::setup_sparsity()
    {
      // Read: the DoFs of this process's cells, and every DoF of the
      // interface points it evaluates (the partner grain may be far away in
      // the partition).
      DoFTools::extract_locally_relevant_dofs(dof_handler, ghost_dofs);
      std::vector<types::global_dof_index> extra;
      for (const auto &point : points)
        if (point.owned)
          for (unsigned int k = 0; k < point.n_pairs; ++k)
            for (unsigned int c = 0; c < dim; ++c)
              {
                extra.push_back(point.dofs_a[k][c]);
                extra.push_back(point.dofs_b[k][c]);
              }
      std::sort(extra.begin(), extra.end());
      extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
      ghost_dofs.add_indices(extra.begin(), extra.end());
      ghost_dofs.compress();

      DynamicSparsityPattern dsp(ghost_dofs);
      // The full pattern: K_grains u must see the prescribed DoFs too (the
      // prescribed rows are replaced by identities after assembly).
      DoFTools::make_sparsity_pattern(dof_handler, dsp);
      std::vector<types::global_dof_index> local;
      for (const auto &point : points)
        if (point.owned)
          {
            local.clear();
            for (unsigned int k = 0; k < point.n_pairs; ++k)
              for (unsigned int c = 0; c < dim; ++c)
                {
                  local.push_back(point.dofs_a[k][c]);
                  local.push_back(point.dofs_b[k][c]);
                }
            for (const auto i : local)
              for (const auto j : local)
                dsp.add(i, j);
          }
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 owned_dofs,
                                                 communicator,
                                                 ghost_dofs);
      grain_stiffness.reinit(owned_dofs, owned_dofs, dsp, communicator);
      system_matrix.reinit(owned_dofs, owned_dofs, dsp, communicator);
      // One Epetra map for every owned vector: assignments between vectors
      // then see the same map at once instead of comparing it entry by
      // entry (and communicating) every time.
      rhs.reinit(external_force);
      internal_force.reinit(external_force);
      force_ghost.reinit(owned_dofs, ghost_dofs, communicator);
      energy_release_ghost.reinit(force_ghost);
      energy_release_gradient_vector.reinit(external_force);
      platen_load_vector.reinit(external_force);
      dirichlet_platen_load.reinit(external_force);
      u_ghost.reinit(owned_dofs, ghost_dofs, communicator);
      ghost_importer =
        std::make_unique<Epetra_Import>(u_ghost.trilinos_vector().Map(),
                                        rhs.trilinos_vector().Map());
      // Local indices into the ghosted layout, looked up once: the
      // assembly then reads u and writes forces by plain array access.
      const Epetra_BlockMap &map = u_ghost.trilinos_vector().Map();
      const auto             lid = [&map](const types::global_dof_index dof) {
        const int index = map.LID(static_cast<int>(dof));
        AssertThrow(index >= 0, ExcInternalError());
        return index;
      };
      for (auto &point : points)
        if (point.owned)
          for (unsigned int k = 0; k < point.n_pairs; ++k)
            for (unsigned int c = 0; c < dim; ++c)
              {
                point.ghost_a[k][c] = lid(point.dofs_a[k][c]);
                point.ghost_b[k][c] = lid(point.dofs_b[k][c]);
              }
      for (auto &node : contact_nodes)
        if (node.owned)
          {
            node.ghost_x = lid(node.dof_x);
            node.ghost_y = lid(node.dof_y);
          }
      list_owned_points();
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
      const Quadrature<dim>               &quadrature = *cell_quadrature;
      FEValues<dim>                        fe_values(*mapping,
                              *fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      const unsigned int                   n = fe->n_dofs_per_cell();
      FullMatrix<double>                   cell_matrix(n, n);
      std::vector<types::global_dof_index> dofs(n);
      const FEValuesExtractors::Vector     displacement(0);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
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
      grain_stiffness.compress(VectorOperation::add);

      // The prescribed rows get this diagonal: of the size of the others,
      // so that an iterative solver sees no artificial scale.
      double trace_sum = 0;
      for (const auto i : owned_dofs)
        trace_sum += grain_stiffness.diag_element(i);
      prescribed_diagonal = sum(trace_sum) / dof_handler.n_dofs();

      // The grains are linear and both sides of an interface on a platen
      // move with it, so with prescribed platens d(rhs)/d(shortening) is
      // the constant -K_grains g on the free rows, g = d u / d shortening
      // (-1 on the top platen's DoFs).
      VectorType platen_motion(dirichlet_platen_load);
      for (const auto &entry : driven)
        if (owned_dofs.is_element(prescribed[entry.index].first))
          platen_motion(prescribed[entry.index].first) = entry.rate;
      platen_motion.compress(VectorOperation::insert);
      prescribed_motion = platen_motion;
      grain_stiffness.vmult(dirichlet_platen_load, platen_motion);
      dirichlet_platen_load *= -1.;
      distribute_correction(dirichlet_platen_load);

      grain_blocks.reinit(grain_stiffness,
                          rhs.trilinos_vector().Map(),
                          u_ghost.trilinos_vector().Map());
    }

    template <int dim>
    unsigned int
    GrainModel<dim>::n_dofs() const
    {
      return dof_handler.n_dofs();
    }

    template <int dim>
    const Mapping<dim> &
    GrainModel<dim>::get_mapping() const
    {
      return *mapping;
    }

    template <int dim>
    MPI_Comm
    GrainModel<dim>::get_communicator() const
    {
      return communicator;
    }

    template <int dim>
    VectorType
    GrainModel<dim>::create_vector() const
    {
      VectorType vector(external_force); // shares the map, see setup_sparsity
      vector = 0.;
      return vector;
    }

    template <int dim>
    const VectorType &
    GrainModel<dim>::ghosted(const VectorType &u) const
    {
      // Imports the ghost entries with the importer built once.
      const int error = u_ghost.trilinos_vector().Import(u.trilinos_vector(),
                                                         *ghost_importer,
                                                         Insert);
      AssertThrow(error == 0, ExcTrilinosError(error));
      return u_ghost;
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
    GrainModel<dim>::assemble(const VectorType &u, const bool with_tangent)
    {
      ghosted(u); // imports into u_ghost, read below by local index
      // Grains: linear, K_grains u (by node blocks from u_ghost for the
      // explicit solver, see NodeBlockStiffness and
      // order_for_explicit_steps()).
      if (use_node_blocks)
        grain_blocks.vmult(u_ghost.trilinos_vector()[0],
                           internal_force.trilinos_vector()[0]);
      else
        grain_stiffness.vmult(internal_force, u);
      if (with_tangent)
        system_matrix.copy_from(grain_stiffness);
      // Interface and contact forces go into the ghosted layout (rows owned
      // elsewhere included) and are added to the owners below.
      force_ghost.trilinos_vector().PutScalar(0.);
      const double *v_local = u_ghost.trilinos_vector()[0];
      double       *f_local = force_ghost.trilinos_vector()[0];
      if (with_tangent)
        energy_release_ghost.trilinos_vector().PutScalar(0.);
      double *g_local         = energy_release_ghost.trilinos_vector()[0];
      trial_dissipation_local = 0.;
      trial_release_local     = 0.;
      trial_relaxation_local  = 0.;
      const bool relaxing =
        point_integration && point_integration->dashpot_factor() > 0;
      double *v_force = nullptr;
      if (relaxing)
        {
          if (relaxation_force.size() == 0)
            {
              relaxation_force.reinit(external_force);
              relaxation_ghost.reinit(force_ghost);
            }
          relaxation_ghost.trilinos_vector().PutScalar(0.);
          v_force = relaxation_ghost.trilinos_vector()[0];
        }

      assemble_interfaces(v_local, f_local, g_local, v_force, with_tangent);

      if (with_tangent)
        {
          platen_load_vector = dirichlet_platen_load;
          if (has_force_loads)
            platen_load_vector += free_load_rate;
        }
      assemble_platen_contact(v_local, f_local, with_tangent);
      // The reverse of the ghost import, adding the owned entries too.
      {
        const int error =
          internal_force.trilinos_vector().Export(force_ghost.trilinos_vector(),
                                                  *ghost_importer,
                                                  Epetra_AddLocalAlso);
        AssertThrow(error == 0, ExcTrilinosError(error));
        if (relaxing)
          {
            relaxation_force.trilinos_vector().PutScalar(0.);
            const int error = relaxation_force.trilinos_vector().Export(
              relaxation_ghost.trilinos_vector(),
              *ghost_importer,
              Epetra_AddLocalAlso);
            AssertThrow(error == 0, ExcTrilinosError(error));
            distribute_correction(relaxation_force);
          }
        if (with_tangent)
          {
            platen_load_vector.compress(VectorOperation::add);
            energy_release_gradient_vector.trilinos_vector().PutScalar(0.);
            const int error =
              energy_release_gradient_vector.trilinos_vector().Export(
                energy_release_ghost.trilinos_vector(),
                *ghost_importer,
                Epetra_AddLocalAlso);
            AssertThrow(error == 0, ExcTrilinosError(error));
            distribute_correction(energy_release_gradient_vector);
          }
      }

      // What the supports and platens do on the specimen, for its external
      // work: the reactions on the prescribed DoFs (f_int - f_ext there)
      // and the contact forces on the nodes, with the displacements.
      const double *internal = internal_force.trilinos_vector()[0];
      const double *external = external_force.trilinos_vector()[0];
      const double *u_owned  = u.trilinos_vector()[0];
      for (auto &entry : prescribed_work)
        {
          entry.trial_force = internal[entry.local] - external[entry.local];
          entry.trial_displacement = u_owned[entry.local];
        }
      for (auto &node : contact_nodes)
        if (node.owned)
          {
            node.trial_u     = {{v_local[node.ghost_x], v_local[node.ghost_y]}};
            node.trial_force = {{0., 0.}};
            if (node.normal_force > 0)
              {
                node.trial_force[1] = (node.top ? -1. : 1.) * node.normal_force;
                const double k      = contact_stiffness * node.weight;
                node.trial_force[0] =
                  -k * (node.trial_u[0] - node.trial_anchor);
              }
          }
      if (parameters.confining_stress > 0)
        trial_confinement_work = external_force * u;
      if (has_force_loads)
        {
          trial_load_dot  = load_rate * u;
          trial_load_work = committed_load_work +
                            0.5 * (committed_load_lambda + current_shortening) *
                              (trial_load_dot - committed_load_dot);
        }

      // Residual on the free DoFs; prescribed rows become identities. By
      // plain arrays in one pass: every entry is owned, so there is nothing
      // to communicate.
      {
        double           *r = rhs.trilinos_vector()[0];
        const std::size_t n = owned_dofs.n_elements();
        for (std::size_t i = 0; i < n; ++i)
          r[i] = external[i] - internal[i];
        for (const auto &entry : prescribed_work)
          r[entry.local] = 0.;
      }
      if (with_tangent)
        {
          system_matrix.compress(VectorOperation::add);
          eliminate_prescribed_rows_and_columns();
        }
    }

    // Inlined into assemble(): the explicit step's hot loop.
    template <int dim>
    [[gnu::always_inline]] inline void
    GrainModel<dim>::assemble_interfaces(const double *v_local,
                                         double       *f_local,
                                         double       *g_local,
                                         double       *v_force,
                                         const bool    with_tangent)
    {
      const bool relaxing = v_force != nullptr;
      // Interfaces: the law at every point this process evaluates, the jump
      // in the local frame.
      constexpr unsigned int max_dofs =
        2 * dim * InterfacePoint<dim>::max_pairs;
      FullMatrix<double>                   point_matrix;
      std::vector<types::global_dof_index> local;
      // The far side's entries of u and of the forces: fetched a few points
      // ahead, since the two grains of a pair are numbered apart and these
      // reads otherwise wait on memory (doc/performance.md).
      // Only the points this process evaluates are visited: every process
      // holds all of them, and touching the others costs memory traffic.
      constexpr std::size_t prefetch_distance = 8;
      const std::size_t     n_owned           = owned_points.size();
      for (std::size_t index = 0; index < n_owned; ++index)
        {
          auto &point = points[owned_points[index]];
          if (index + prefetch_distance < n_owned)
            {
              const auto &ahead =
                points[owned_points[index + prefetch_distance]];
              __builtin_prefetch(v_local + ahead.ghost_a[0][0]);
              __builtin_prefetch(f_local + ahead.ghost_a[0][0], 1);
              __builtin_prefetch(v_local + ahead.ghost_b[0][0]);
              __builtin_prefetch(f_local + ahead.ghost_b[0][0], 1);
            }
          const Tensor<1, dim> jump = local_jump(point, v_local);
          const double held_damage  = held_damage_of(owned_points[index]);
          // The tangent only when it is assembled: traction() is several
          // times cheaper than evaluate() (line-search residuals).
          CohesiveLaw::Response<dim> response;
          const auto                &law = laws[point.law];
          if (with_tangent)
            response = held_damage < 0 ?
                         law.evaluate(jump, point.committed) :
                         law.evaluate_with_held_damage(jump,
                                                       point.committed,
                                                       held_damage);
          else
            response.traction =
              held_damage < 0 ?
                law.traction(jump,
                             point.committed,
                             response.history,
                             &response.stored_energy,
                             &response.frictional_dissipation) :
                law.traction_with_held_damage(jump,
                                              point.committed,
                                              response.history,
                                              &response.stored_energy,
                                              &response.frictional_dissipation,
                                              held_damage);
          const Tensor<1, dim> release_gradient =
            book_trial_state(point, jump, response, with_tangent);
          const Tensor<1, dim> release_force =
            global_force(point, release_gradient);
          Tensor<1, dim> force = global_force(point, response.traction);
          // Relaxation: the dashpot beside the law (not part of the point's
          // traction, work or energies, which stay the law's).
          Tensor<1, dim> dashpot_stiffness, dashpot_force;
          if (relaxing)
            {
              Tensor<1, dim> traction;
              const double   work_sum =
                point_integration->trial_dashpot(owned_points[index],
                                                 law.properties(),
                                                 jump - point.committed_jump,
                                                 dashpot_stiffness,
                                                 traction);
              trial_relaxation_local += point.weight * 0.5 * work_sum;
              dashpot_force = global_force(point, traction);
              force += dashpot_force;
            }
          // Local DoF order: for each pair k, dim DoFs of a then dim of b;
          // sign -1 on a, +1 on b (the jump is b - a).
          const unsigned int n = 2 * dim * point.n_pairs;
          local.resize(n);
          std::array<double, max_dofs> factor{};
          for (unsigned int k = 0; k < point.n_pairs; ++k)
            for (unsigned int side = 0; side < 2; ++side)
              for (unsigned int c = 0; c < dim; ++c)
                {
                  const unsigned int i = (2 * k + side) * dim + c;
                  local[i] =
                    side == 0 ? point.dofs_a[k][c] : point.dofs_b[k][c];
                  factor[i] = (side == 0 ? -1. : 1.) * point.shape[k];
                  f_local[side == 0 ? point.ghost_a[k][c] :
                                      point.ghost_b[k][c]] +=
                    factor[i] * force[c];
                  if (with_tangent)
                    g_local[side == 0 ? point.ghost_a[k][c] :
                                        point.ghost_b[k][c]] +=
                      factor[i] * release_force[c];
                  if (relaxing)
                    v_force[side == 0 ? point.ghost_a[k][c] :
                                        point.ghost_b[k][c]] +=
                      factor[i] * dashpot_force[c];
                }
          if (with_tangent)
            {
              Tensor<2, dim> local_tangent = response.tangent;
              for (unsigned int c = 0; c < dim; ++c)
                local_tangent[c][c] += dashpot_stiffness[c];
              const Tensor<2, dim> k = point.weight *
                                       transpose(point.rotation) *
                                       local_tangent * point.rotation;
              point_matrix.reinit(n, n);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  point_matrix(i, j) =
                    factor[i] * factor[j] * k[i % dim][j % dim];
              system_matrix.add(local, point_matrix);
            }
          if (commit_while_assembling) // as commit() does, point by point
            commit_point(point);
        }
    }

    template <int dim>
    void
    GrainModel<dim>::assemble_platen_contact(const double *v_local,
                                             double       *f_local,
                                             const bool    with_tangent)
    {
      // Platens: node-to-plane penalty contact with Coulomb friction; the
      // contact force F on a node enters as internal force -F.
      active_platen_springs.clear();
      const Epetra_BlockMap &owned_map  = rhs.trilinos_vector().Map();
      const auto             add_spring = [&](const types::global_dof_index dof,
                                  const double                  k,
                                  const double                  platen) {
        if (!is_prescribed[dof])
          active_platen_springs.push_back(
            {static_cast<unsigned int>(owned_map.LID(static_cast<int>(dof))),
             k,
             platen});
      };
      for (auto &node : contact_nodes)
        {
          if (!node.owned)
            continue;
          // Penetration from the displacement and the reference gap, not from
          // absolute positions: y0 + u_y would lose u_y's last digits.
          const double gap = node.top ? (top_y - node.y0) - current_shortening :
                                        node.y0 - bottom_y;
          const double u_x = v_local[node.ghost_x], u_y = v_local[node.ghost_y];
          const double penetration = (node.top ? u_y : -u_y) - gap;
          const double k           = contact_stiffness * node.weight;
          node.normal_force        = 0.;
          node.trial_anchor        = u_x;
          node.touching            = false;
          node.sticking            = false;
          node.friction_coupling   = 0.;
          if (penetration < 0)
            continue; // open: no force, the friction spring follows the node
          node.touching = true;
          // The top platen's shortening deepens the penetration one for one.
          add_spring(node.dof_y, k, node.top ? k : 0.);
          node.normal_force        = k * penetration;
          const double normal_sign = node.top ? -1. : 1.; // F_y direction
          f_local[node.ghost_y] -= normal_sign * node.normal_force;
          const double slip_trial = u_x - node.committed_anchor;
          double       tangential = -k * slip_trial;
          const double limit   = parameters.platen_friction * node.normal_force;
          const bool   sliding = std::abs(tangential) > limit;
          if (sliding)
            tangential = (tangential > 0 ? limit : -limit);
          node.trial_anchor =
            sliding ? u_x + tangential / k : node.committed_anchor;
          node.sticking = !sliding;
          if (!sliding)
            add_spring(node.dof_x, k, 0.);
          f_local[node.ghost_x] -= tangential;
          if (with_tangent && node.top)
            {
              // The top platen's shortening deepens the penetration one for
              // one: d(rhs_y)/ds = -k, and a sliding node's friction grows
              // with the normal force.
              platen_load_vector(node.dof_y) += -k;
              if (sliding)
                platen_load_vector(node.dof_x) +=
                  (tangential > 0 ? 1. : -1.) * parameters.platen_friction * k;
            }
          if (with_tangent)
            {
              // d(penetration)/d(u_y) = +1 on top, -1 at the bottom.
              const double dp = node.top ? 1. : -1.;
              system_matrix.add(node.dof_y, node.dof_y, k);
              if (!sliding)
                system_matrix.add(node.dof_x, node.dof_x, k);
              else
                {
                  node.friction_coupling = -(tangential > 0 ? 1. : -1.) *
                                           parameters.platen_friction * k * dp;
                  system_matrix.add(node.dof_x,
                                    node.dof_y,
                                    node.friction_coupling);
                }
            }
        }
    }

    template <int dim>
    void
    GrainModel<dim>::eliminate_prescribed_rows_and_columns()
    {
      // Directly on the Epetra rows (one pass, no searches): a prescribed
      // row becomes d e_i, a prescribed column is zeroed elsewhere, which
      // keeps the tangent symmetric where it is and is exact because the
      // correction is zero there.
      auto &matrix =
        const_cast<Epetra_CrsMatrix &>(system_matrix.trilinos_matrix());
      const Epetra_Map &columns = matrix.ColMap(), &rows = matrix.RowMap();
      std::vector<bool> prescribed_column(columns.NumMyElements());
      for (int c = 0; c < columns.NumMyElements(); ++c)
        prescribed_column[c] = is_prescribed[columns.GID(c)];
      for (int r = 0; r < rows.NumMyElements(); ++r)
        {
          int     n;
          double *values;
          int    *indices;
          matrix.ExtractMyRowView(r, n, values, indices);
          const bool prescribed_row = is_prescribed[rows.GID(r)];
          for (int j = 0; j < n; ++j)
            if (prescribed_row)
              values[j] = columns.GID(indices[j]) == rows.GID(r) ?
                            prescribed_diagonal :
                            0.;
            else if (prescribed_column[indices[j]])
              values[j] = 0.;
        }
    }

    template <int dim>
    const MatrixType &
    GrainModel<dim>::tangent() const
    {
      return system_matrix;
    }

    template <int dim>
    const VectorType &
    GrainModel<dim>::right_hand_side() const
    {
      return rhs;
    }

    template <int dim>
    void
    GrainModel<dim>::commit_point(InterfacePoint<dim> &point)
    {
      committed_interface_work += point.trial_work;
      point.work += point.trial_work;
      point.committed               = point.trial;
      point.committed_jump          = point.trial_jump;
      point.committed_traction      = point.trial_traction;
      point.committed_stored_energy = point.trial_stored_energy;
      point.dissipated += point.trial_dissipation;
    }

    template <int dim>
    Tensor<1, dim>
    GrainModel<dim>::book_trial_state(
      InterfacePoint<dim>              &point,
      const Tensor<1, dim>             &jump,
      const CohesiveLaw::Response<dim> &response,
      const bool                        with_tangent,
      const double                     *path_work)
    {
      point.trial               = response.history;
      point.trial_jump          = jump;
      point.trial_traction      = response.traction;
      point.trial_stored_energy = response.stored_energy;
      const Tensor<1, dim> step = jump - point.committed_jump;
      point.trial_work =
        path_work ? *path_work :
                    point.weight * 0.5 *
                      ((point.committed_traction + response.traction) * step);
      const double work = point.trial_work;
      // Dissipation since the committed state (see
      // trial_dissipation_increment()) and the energy release of path
      // following with its gradient in the local frame (see
      // trial_energy_release()).
      const bool trial_damaged = response.history.max_damage > 0;
      // (On the damage surface: at the committed state itself too, so
      // that the constraint's gradient is there at a step's start.)
      const bool     growing = response.history.on_damage_surface;
      Tensor<1, dim> release_gradient;
      point.trial_dissipation = 0.;
      double release          = 0.;
      if (trial_damaged && !growing)
        {
          // Damage stays: the cohesive part unloads or reloads along its
          // secant and the closure is elastic; only friction slips.
          point.trial_dissipation =
            point.weight * response.frictional_dissipation;
          release = point.trial_dissipation;
          if (with_tangent)
            release_gradient = response.frictional_dissipation_gradient;
        }
      else
        {
          // Work minus the change of secant energy.
          release = work + point.weight * (point.committed_stored_energy -
                                           response.stored_energy);
          // Dissipated: as released, except that a point softening for
          // the first time had all its work recoverable until now.
          if (growing)
            point.trial_dissipation =
              point.committed.max_damage > 0 ?
                release :
                work + point.work - point.weight * response.stored_energy;
          if (with_tangent)
            release_gradient =
              0.5 * (point.committed_traction + response.traction) +
              0.5 * transpose(response.tangent) * step -
              response.stored_energy_gradient;
        }
      trial_release_local += release;
      trial_dissipation_local += point.trial_dissipation;
      return release_gradient;
    }

    template <int dim>
    double
    GrainModel<dim>::held_damage_of(const unsigned int index) const
    {
      if (hold_committed_damage)
        return points[index].committed.max_damage;
      return point_integration ?
               point_integration->held_damage(index, points[index]) :
               -1.;
    }

    template <int dim>
    void
    GrainModel<dim>::commit()
    {
      if (point_integration)
        for (const unsigned int index : owned_points)
          point_integration->commit_point(index, points[index]);
      for (auto &point : points)
        if (point.owned)
          commit_point(point);
      commit_boundaries();
    }

    template <int dim>
    void
    GrainModel<dim>::assemble_and_commit(const VectorType &u)
    {
      commit_while_assembling = true;
      assemble(u, false);
      commit_while_assembling = false;
      commit_boundaries();
    }

    template <int dim>
    void
    GrainModel<dim>::commit_boundaries()
    {
      for (auto &node : contact_nodes)
        if (node.owned)
          {
            node.committed_anchor = node.trial_anchor;
            for (unsigned int c = 0; c < 2; ++c)
              boundary_work += 0.5 *
                               (node.committed_force[c] + node.trial_force[c]) *
                               (node.trial_u[c] - node.committed_u[c]);
            node.committed_force = node.trial_force;
            node.committed_u     = node.trial_u;
          }
      for (auto &entry : prescribed_work)
        {
          boundary_work +=
            0.5 * (entry.committed_force + entry.trial_force) *
            (entry.trial_displacement - entry.committed_displacement);
          entry.committed_force        = entry.trial_force;
          entry.committed_displacement = entry.trial_displacement;
        }
      committed_confinement_work = trial_confinement_work;
      if (has_force_loads)
        {
          committed_load_work   = trial_load_work;
          committed_load_dot    = trial_load_dot;
          committed_load_lambda = current_shortening;
        }
    }

    template <int dim>
    double
    GrainModel<dim>::trial_dissipation_increment() const
    {
      return sum(trial_dissipation_local);
    }

    template <int dim>
    bool
    GrainModel<dim>::trial_unloads_a_softening_point() const
    {
      // A relative shortening of the jump below round-off is not unloading.
      constexpr double tolerance = 1e-6;
      bool             unloads   = false;
      for (const unsigned int index : owned_points)
        {
          const auto  &point  = points[index];
          const double damage = point.committed.max_damage;
          if (damage > 0 && damage < 1 &&
              point.trial_jump.norm() <
                (1 - tolerance) * point.committed_jump.norm())
            {
              unloads = true;
              break;
            }
        }
      return Utilities::MPI::logical_or(unloads, communicator);
    }

    template <int dim>
    double
    GrainModel<dim>::trial_energy_release() const
    {
      return sum(trial_release_local);
    }

    template <int dim>
    const VectorType &
    GrainModel<dim>::energy_release_gradient() const
    {
      return energy_release_gradient_vector;
    }

    template <int dim>
    const VectorType &
    GrainModel<dim>::load_direction() const
    {
      return prescribed_motion;
    }

    template <int dim>
    const VectorType &
    GrainModel<dim>::platen_load() const
    {
      return platen_load_vector;
    }

    template <int dim>
    double
    GrainModel<dim>::platen_shortening() const
    {
      return current_shortening;
    }

    template <int dim>
    const std::vector<std::pair<types::global_dof_index, double>> &
    GrainModel<dim>::prescribed_dofs() const
    {
      return prescribed;
    }

    template <int dim>
    void
    GrainModel<dim>::synchronize_interface_points()
    {
      if (Utilities::MPI::n_mpi_processes(communicator) == 1)
        return;
      // Every process sends the committed state of the points it evaluates.
      struct State
      {
        unsigned int              index;
        CohesiveLaw::History<dim> history;
        std::array<double, dim>   jump, traction;
      };
      static_assert(std::is_trivially_copyable<State>::value,
                    "State is sent as bytes");
      std::vector<State> mine;
      for (unsigned int i = 0; i < points.size(); ++i)
        if (points[i].owned)
          {
            State state{i, points[i].committed, {}, {}};
            for (unsigned int c = 0; c < dim; ++c)
              {
                state.jump[c]     = points[i].committed_jump[c];
                state.traction[c] = points[i].committed_traction[c];
              }
            mine.push_back(state);
          }
      const int        n_bytes = mine.size() * sizeof(State);
      const int        n_ranks = Utilities::MPI::n_mpi_processes(communicator);
      std::vector<int> counts(n_ranks), offsets(n_ranks, 0);
      MPI_Allgather(
        &n_bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, communicator);
      for (int r = 1; r < n_ranks; ++r)
        offsets[r] = offsets[r - 1] + counts[r - 1];
      std::vector<State> all((offsets.back() + counts.back()) / sizeof(State));
      MPI_Allgatherv(mine.data(),
                     n_bytes,
                     MPI_BYTE,
                     all.data(),
                     counts.data(),
                     offsets.data(),
                     MPI_BYTE,
                     communicator);
      for (const State &state : all)
        {
          auto &point     = points[state.index];
          point.committed = state.history;
          for (unsigned int c = 0; c < dim; ++c)
            {
              point.committed_jump[c]     = state.jump[c];
              point.committed_traction[c] = state.traction[c];
            }
        }
    }

    template <int dim>
    double
    GrainModel<dim>::force_scale() const
    {
      double local = 0, stiffest = 0;
      for (const auto &entry : prescribed)
        if (owned_dofs.is_element(entry.first))
          local += internal_force[entry.first] * internal_force[entry.first];
      for (const auto &node : contact_nodes)
        if (node.owned)
          local += node.normal_force * node.normal_force;
      const double reactions = sum(local);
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
    const std::vector<InterfacePoint<dim>> &
    GrainModel<dim>::interface_points() const
    {
      return points;
    }

    template class GrainModel<2>;
  } // namespace Model
} // namespace grainczm
