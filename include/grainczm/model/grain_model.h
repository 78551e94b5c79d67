#ifndef grainczm_model_grain_model_h
#define grainczm_model_grain_model_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <grainczm/boundary_conditions/boundary_conditions.h>
#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/model/node_block_stiffness.h>
#include <grainczm/model/point_integration.h>

#include <Epetra_Import.h>

#include <array>
#include <iosfwd>
#include <memory>
#include <utility>
#include <vector>

namespace grainczm
{
  namespace Materials
  {
    class MaterialLibrary;
  }

  /**
   * The finite-element model: linear elastic grains (plane strain by
   * default) joined by zero-thickness cohesive interface elements on every
   * interface pair of the grain mesh, loaded by platens at the top and the
   * bottom. It assembles the residual and the consistent tangent for a given
   * displacement; the solvers drive it. Parameter subsection "Model".
   *
   * Parallel layout (doc/architecture.md): the triangulation may be a
   * parallel::shared::Triangulation, so that every process knows the whole
   * mesh; each process owns the DoFs deal.II gives it, evaluates the
   * interface points whose first node it owns and the contact nodes it
   * owns, and writes into Trilinos matrices and vectors that sum the
   * contributions to rows owned elsewhere (compress(add)).
   */
  namespace Model
  {
    using VectorType = dealii::TrilinosWrappers::MPI::Vector;
    using MatrixType = dealii::TrilinosWrappers::SparseMatrix;

    struct ModelParameters
    {
      bool plane_stress;
      /// How the platens hold the specimen's ends (see doc/model.md).
      enum class PlatenCondition
      {
        frictionless, ///< u_y prescribed, u_x free (one node fixed)
        bonded,       ///< u_x = 0 and u_y prescribed
        contact       ///< rigid platens, penalty contact, Coulomb friction
      } platen_condition;
      /// Coulomb friction coefficient between platen and specimen [-].
      double platen_friction = 0.1;
      /// Contact penalty stiffness / the largest interface k_n [-].
      double contact_stiffness_factor = 10.;
      /// sigma_3 on the lateral sides [Pa] (biaxial test).
      double confining_stress = 0.;
      /// Interface integration: nodal (Gauss-Lobatto, default) or Gauss.
      enum class InterfaceQuadrature
      {
        nodal, ///< one point per node pair: a spring per pair
        gauss  ///< two Gauss points per segment, each coupling both pairs
      } interface_quadrature = InterfaceQuadrature::nodal;
      /// Out-of-plane thickness, for forces in N (the model is per metre).
      double thickness = 1.;
      /// Supports and loads on named curves; when given, no platens.
      BoundaryConditions::Parameters boundary_conditions;
      /// The load parameter at which the force loads of the Boundary
      /// conditions reach their given values (Run/Final platen
      /// displacement) [m].
      double final_load_parameter = 0.;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * One interface quadrature point. With nodal quadrature it sits on a
     * node pair (n_pairs = 1, shape 1): a spring between two coincident
     * nodes. With Gauss quadrature it lies inside a segment and the jump
     * interpolates both node pairs of the segment with the shape values.
     */
    template <int dim>
    struct InterfacePoint
    {
      static constexpr unsigned int max_pairs = 2;
      unsigned int                  n_pairs;
      std::array<std::array<dealii::types::global_dof_index, dim>, max_pairs>
                                    dofs_a, dofs_b;
      std::array<double, max_pairs> shape;
      /// Whether this process evaluates the point (it owns dofs_a[0][0]).
      bool owned;
      /// Local indices of dofs_a/b in the ghosted vectors (owned points).
      std::array<std::array<int, dim>, max_pairs> ghost_a{}, ghost_b{};
      /// Rows: normal (from grain a to grain b), tangent(s).
      dealii::Tensor<2, dim>    rotation;
      double                    weight;   ///< tributary length [m]
      dealii::Point<dim>        position; ///< of the node pair [m]
      unsigned int              law;      ///< index into laws
      CohesiveLaw::History<dim> committed, trial;
      dealii::Tensor<1, dim>    committed_jump, trial_jump;
      dealii::Tensor<1, dim>    committed_traction, trial_traction;
      double work = 0.; ///< done on it so far (committed) [J/m]
      /// Done on it from the committed to the trial state [J/m].
      double trial_work = 0.;
      /// Recoverable energy per area of a damaged point (Response) [J/m^2].
      double committed_stored_energy = 0., trial_stored_energy = 0.;
      /// Energy dissipated on it so far (committed) and in the trial step
      /// (see GrainModel::trial_dissipation_increment()) [J/m].
      double dissipated = 0., trial_dissipation = 0.;
    };

    /**
     * The unit normal of an interface pair's face @p face_a of @p cell_a,
     * pointing out of cell_a (from grain a into grain b): the first row of
     * the interface points' frame.
     */
    template <class FaceIterator, class CellIterator>
    dealii::Tensor<1, 2>
    interface_normal(const FaceIterator &face_a, const CellIterator &cell_a)
    {
      dealii::Tensor<1, 2> along = face_a->vertex(1) - face_a->vertex(0);
      along /= along.norm();
      dealii::Tensor<1, 2> normal;
      normal[0] = along[1];
      normal[1] = -along[0];
      if (normal * (face_a->center() - cell_a->center()) < 0)
        normal *= -1.;
      return normal;
    }

    /// A specimen node that a rigid platen can touch (node-to-plane).
    struct ContactNode
    {
      dealii::types::global_dof_index dof_x, dof_y;
      double                          x0, y0; ///< reference position [m]
      double                          weight; ///< tributary length [m]
      bool                            top;    ///< which platen it meets
      /// Stick anchor of the friction spring (u_x where it sticks) [m].
      double committed_anchor = 0., trial_anchor = 0.;
      double normal_force = 0.; ///< trial, compression positive [N/m]
      /// Trial state: the node touches its platen; and it sticks there (its
      /// friction spring holds, rather than sliding at mu N).
      bool touching = false, sticking = false;
      /// What a sliding node's friction put into the tangent at (x, y) in
      /// the last assembly with tangent (0 if none) [N/m^2].
      double friction_coupling = 0.;
      bool   owned;                      ///< this process owns its DoFs
      int    ghost_x = -1, ghost_y = -1; ///< local indices, ghosted layout
      /// Displacement and contact force on the specimen (x, y), for the
      /// external work.
      std::array<double, 2> committed_u{}, trial_u{}, committed_force{},
        trial_force{};
    };

    /**
     * A platen's penalty spring on one DoF: its force on the DoF at the
     * next state is the force now less stiffness x (the DoF's increment)
     * less platen_stiffness x (the top platen's further shortening).
     */
    struct PlatenSpring
    {
      unsigned int index;            ///< into this process's owned entries
      double       stiffness;        ///< [N/m^2]
      double       platen_stiffness; ///< [N/m^2]; 0 off the top platen
    };

    template <int dim>
    class GrainModel
    {
    public:
      GrainModel(const dealii::Triangulation<dim> &triangulation,
                 const Mesh::GrainMeshData        &mesh_data,
                 const Materials::MaterialLibrary &materials,
                 const ModelParameters            &parameters);

      unsigned int
      n_dofs() const;

      MPI_Comm
      get_communicator() const;

      /// The mapping of the element (Q1 or P1), for output and point search.
      const dealii::Mapping<dim> &
      get_mapping() const;

      /// A zero vector with this process's DoFs (the layout of u).
      VectorType
      create_vector() const;

      /// u with the entries this process reads (its ghosts) imported.
      const VectorType &
      ghosted(const VectorType &u) const;

      const dealii::DoFHandler<dim> &
      get_dof_handler() const;

      unsigned int
      n_interface_points() const;

      /// How the residual forms K_grains u, for the log: "2x2 node blocks
      /// (n)" after order_for_explicit_steps(), else "CSR (Epetra)".
      std::string
      grain_product() const;

      /**
       * Lays the model out for many cheap residuals (the explicit solver):
       * interface points in the order of their DoFs, K_grains u by node
       * blocks. The results change only by rounding. The implicit solver
       * keeps the mesh order and Epetra's product: its path through the
       * snap-backs of a brittle specimen is sensitive to rounding
       * (doc/path_following.md, known limits), and its cost is the linear
       * solve anyway.
       */
      void
      order_for_explicit_steps();

      /// Dirichlet values for a platen displacement: the top platen moves
      /// down by @p shortening (negative pulls), the bottom one stays.
      void
      set_platen_shortening(const double shortening);

      /**
       * A first guess for the first step: the platens' @p shortening as a
       * uniform axial strain (no lateral part, which would set every platen
       * node sliding), so that Newton starts with the contact nodes close
       * to their final penetrations instead of all of them switching at
       * once.
       */
      void
      homogeneous_compression(const double shortening, VectorType &u) const;

      /// Puts the prescribed platen values into @p u.
      void
      apply_boundary_values(VectorType &u) const;

      /**
       * Assembles, at displacement @p u with the committed histories: the
       * tangent (if @p with_tangent), the residual on the free DoFs
       * (returned as the right-hand side -r, zero on constrained DoFs), and
       * the reactions. Trial histories are stored in the interface points.
       */
      void
      assemble(const VectorType &u, const bool with_tangent);

      /**
       * The tangent at @p u with every interface point's damage held at its
       * committed value (the secant of the softening, positive where the
       * law's own tangent is not), then assemble(u, false): the residual and
       * the trial states are the law's.
       */
      void
      assemble_secant_tangent(const VectorType &u);

      const MatrixType &
      tangent() const;
      const VectorType &
      right_hand_side() const;

      /// Sets the constrained entries of a Newton correction to zero.
      void
      distribute_correction(VectorType &du) const;

      /// Accepts the step: trial histories become committed, energies add up.
      void
      commit();

      /**
       * From now on assemble() asks @p integration at every interface point
       * for a held damage and a dashpot, and commit() tells it; nullptr
       * goes back to the law alone. The caller keeps it alive. Only for the
       * mesh order (not after order_for_explicit_steps()).
       */
      void
      set_point_integration(PointIntegration<dim> *integration);

      /**
       * The implicit half of IMPL-EX, after a converged assembly and
       * before commit(): re-evaluates every point at its converged jump
       * with the law itself, so that the trial damage, traction, energies
       * and dissipation are the law's. A point whose damage grows has its
       * work integrated along the straight path from its committed jump in
       * sub-steps, since a step may cross much of the softening at once.
       * Returns the step's IMPL-EX error (collective): over the points,
       * the largest of the difference of held and implicit damage (the
       * damage increment where nothing was extrapolated) and of the
       * difference of held and implicit traction (normal part over f_t, shear
       * part over the shear strength at the current normal stress) (an intact
       * point held past its peak overshoots its strength without much damage
       * when its softening is long).
       * commit() then records each point's increment for the next
       * extrapolation.
       */
      double
      update_damage_implicitly();

      /// After assemble() with dashpots (PointIntegration): the norm of the
      /// dashpots' force on the free DoFs over force_scale(), i.e. how far
      /// the state is from static equilibrium without them (collective).
      double
      relaxation_imbalance() const;

      /// After assemble(): the energy the dashpots dissipate in the trial
      /// step, the trapezoid of their committed and trial traction over
      /// the jump's increment, as for the law (the committed state is in
      /// equilibrium with the dashpots of the step before) (collective)
      /// [J/m].
      double
      trial_relaxation_dissipation() const;

      /**
       * assemble(u, false) followed by commit(), with each interface point
       * committed as soon as it is evaluated: one pass over the points
       * instead of two (the explicit step reads every point once per step,
       * and the points are most of its memory traffic).
       */
      void
      assemble_and_commit(const VectorType &u);

      /// Makes every process's copy of every interface point's committed
      /// state current (collective; before output of the interfaces).
      void
      synchronize_interface_points();

      /**
       * The mean opening (or, with @p opening false, sliding) across the
       * named curve @p curve as a linear functional of u: c.u is the mean
       * over the curve's coincident face pairs (cohesive or free, e.g. a
       * notch's mouth) of the jump's normal (tangential) component, weighted
       * by length [m]. The control of Path following/Constraint = jump.
       * InputError if the mesh has no such curve or the curve has no
       * coincident faces.
       */
      VectorType
      jump_functional(const std::string &curve, const bool opening) const;

      /// d u / d lambda on the prescribed DoFs (0 on the free ones): how
      /// the platens or the Boundary conditions move with the load.
      const VectorType &
      load_direction() const;

      /// Whether the lab's platens load the specimen (else the Boundary
      /// conditions on its named curves do).
      bool
      has_platens() const;

      /// Force the specimen exerts on the top / bottom platen (y component,
      /// per unit thickness, compression positive) [N/m]. Without platens,
      /// the top reaction is the load, the force conjugate to the load
      /// parameter (sum of the reactions times d u / d lambda), and the
      /// bottom one is 0.
      double
      top_reaction() const;
      double
      bottom_reaction() const;

      /// Norm of the reactions on the constrained DoFs (floored), the scale
      /// against which a residual is small [N/m].
      double
      force_scale() const;

      double
      width() const;
      double
      height() const;

      /// Mean lateral strain: (mean u_x on the right - on the left) / width.
      double
      lateral_strain(const VectorType &u) const;
      /// lateral_strain() as a linear form: (DoF, weight) pairs with
      /// lateral_strain(u) = sum of weight x u[DoF]; empty if the specimen
      /// has no left and right sides (a disc).
      std::vector<std::pair<dealii::types::global_dof_index, double>>
      lateral_strain_form() const;

      /// Elastic energy in the grains, 1/2 u.K_grains.u [J/m].
      double
      grain_energy(const VectorType &u) const;

      /// Work done on the interfaces so far (committed) [J/m].
      double
      interface_work() const;

      /// Energy the interfaces have dissipated so far (committed): the sum
      /// of the accepted steps' trial_dissipation_increment() [J/m].
      double
      dissipated_energy() const;

      /// The rest of the interfaces' work, interface_work() -
      /// dissipated_energy(): what they hold elastically (committed) [J/m].
      double
      interface_elastic_energy() const;

      /// Work done on the specimen so far (committed) by the platens and
      /// supports (reactions or contact forces times the displacements of
      /// the nodes they act on) and by the confinement [J/m]. Contact
      /// penalty springs are outside the specimen.
      double
      external_work() const;

      /// Row-summed (lumped) mass of the grains, densities times
      /// @p mass_scaling [kg/m per DoF].
      VectorType
      lumped_mass(const double mass_scaling) const;

      /// Gershgorin bounds of the largest eigenvalue of M^-1 K [1/s^2]: of
      /// the last assembled tangent without the platens' penalty springs
      /// (first; see platen_springs()) and of the grains alone (second),
      /// for the explicit time step.
      std::pair<double, double>
      max_frequency_squared(const VectorType &mass) const;

      /// sum_j |K_ij| of each owned row of the last assembled tangent
      /// without the platens' penalty springs, 0 on prescribed DoFs: each
      /// DoF's share of the Gershgorin bound of the grains and interfaces.
      VectorType
      stiffness_row_sums() const;

      /**
       * The platens' penalty springs that act at the last assembled state:
       * the normal spring of each free DoF whose node touches its platen,
       * and the friction spring of each that sticks. Their force at the
       * next state is known from this one (PlatenSpring), which lets an
       * explicit solver take them implicitly.
       */
      const std::vector<PlatenSpring> &
      platen_springs() const;

      /// Mean magnitude of the forces the platens and supports apply, per
      /// loaded DoF (reactions on the prescribed DoFs, contact forces on the
      /// nodes in contact) [N/m]; 0 when nothing is loaded.
      double
      mean_boundary_force() const;

      /// This process's part of mean_boundary_force(): the sum of the
      /// magnitudes and the number of loaded DoFs, to be summed over the
      /// processes by the caller (one reduction for several figures).
      std::pair<double, double>
      local_boundary_force_sums() const;

      /**
       * Energy the interfaces dissipate between the committed state and
       * the last assembled one [J/m], summed over the points: on a point
       * whose damage grows, the work done on it less the change of its
       * recoverable energy (CohesiveLaw::Response::stored_energy; an intact
       * point's work is all recoverable); on a damaged point whose damage
       * stays, the residual friction's plastic work; nothing on an intact
       * point (the pre-peak is reversible). The quantity of the
       * dissipation-based arc-length constraint; it accumulates into
       * dissipated_energy(). Collective.
       */
      double
      trial_dissipation_increment() const;

      /// Whether the last assembled state unloads an interface point that
      /// is softening (0 < D < 1): its jump shorter than the committed one
      /// (collective).
      bool
      trial_unloads_a_softening_point() const;

      /**
       * Energy released from the committed state to the last assembled
       * one, the quantity the dissipation-based arc-length constraint
       * prescribes [J/m]: over the points, the work done less the change of
       * secant energy (CohesiveLaw::Response::stored_energy), except on a
       * damaged point whose damage stays, where it is the residual
       * friction's plastic work. It differs from the dissipation only on
       * intact points, by the pre-peak's secant loss, which the dissipation
       * counts when they start to soften; unlike the dissipation it is
       * continuous there, which the constraint needs. Collective.
       */
      double
      trial_energy_release() const;

      /// d trial_energy_release() / du at the last assembly with tangent
      /// (zero on the prescribed DoFs) [N/m].
      const VectorType &
      energy_release_gradient() const;

      /// d(right_hand_side()) / d(platen shortening) at the last assembly
      /// with tangent: the load vector f-hat of path following [N/m^2].
      const VectorType &
      platen_load() const;

      /// The top platen's current shortening [m].
      double
      platen_shortening() const;

      /// Every prescribed DoF and its value (the same on all processes).
      const std::vector<std::pair<dealii::types::global_dof_index, double>> &
      prescribed_dofs() const;

      /// The centre of the specimen's bounding box [m].
      dealii::Point<dim>
      specimen_centre() const;

      /// Stress in the grain at point @p p for displacement @p u [Pa].
      dealii::SymmetricTensor<2, dim>
      stress_at(const VectorType &u, const dealii::Point<dim> &p) const;

      /// Width of the contact zone of the top platen: the summed tributary
      /// lengths of the nodes it presses on [m] (0 without contact platens).
      double
      top_contact_width() const;

      /// The interface points, two per interface pair, in pair order (all of
      /// them on every process; current after synchronize_interface_points).
      const std::vector<InterfacePoint<dim>> &
      interface_points() const;

      /// Cell-averaged stress (xx, yy, xy) of every locally owned active
      /// cell (zero elsewhere) [Pa].
      void
      cell_stresses(const VectorType       &u,
                    dealii::Vector<double> &xx,
                    dealii::Vector<double> &yy,
                    dealii::Vector<double> &xy) const;

      /**
       * The model's whole evolving state, for a checkpoint: every interface
       * point's committed and trial history, jumps, tractions, work and
       * dissipation, the platen contact nodes' anchors and forces, the
       * boundary work and the platen position. The rest (mesh, DoFs,
       * stiffness, point order) is rebuilt from the parameters, and
       * read_state() checks that it was rebuilt the same. This process's
       * part only; grain_model_state.cc.
       */
      void
      write_state(std::ostream &out) const;
      /// Restores what write_state() wrote; throws InputError naming
      /// @p source if the state does not belong to this model.
      void
      read_state(std::istream &in, const std::string &source);

    private:
      /// Writes or reads the state through a boost archive (one code path
      /// for both directions, so that they cannot drift apart).
      template <class Archive>
      void
      transfer_state(Archive &archive);

      void
      setup_dofs();
      void
      setup_interface_points();
      void
      setup_sparsity();
      /// The prescribed DoFs of the platen condition (built once).
      void
      setup_prescribed_dofs();
      void
      finish_prescribed_dofs();
      /// Replaces the prescribed rows and columns by those of an identity.
      void
      eliminate_prescribed_rows_and_columns();
      /**
       * assemble()'s kernel over the interface points this process
       * evaluates: for each, the jump (interface_kinematics.h), the law's
       * response (with the point integration's held damage and dashpot),
       * its trial state booked, and its forces scattered into @p f_local,
       * its energy release gradient into @p g_local (with the tangent) and
       * its dashpot's force into @p v_force (if not nullptr), all in the
       * ghosted layout of @p v_local; its tangent into system_matrix.
       */
      void
      assemble_interfaces(const double *v_local,
                          double       *f_local,
                          double       *g_local,
                          double       *v_force,
                          const bool    with_tangent);
      /// assemble()'s platen contact: the penalty springs with Coulomb
      /// friction at the contact nodes, into @p f_local and system_matrix.
      void
      assemble_platen_contact(const double *v_local,
                              double       *f_local,
                              const bool    with_tangent);
      /// Sum over all processes.
      double
      sum(const double local) const;
      void
      assemble_grain_stiffness();
      /// Lame's lambda and mu of a mineral, plane strain or plane stress.
      std::pair<double, double>
      lame_parameters(const unsigned int mineral) const;

      const dealii::Triangulation<dim> &triangulation;
      const Mesh::GrainMeshData        &mesh_data;
      const Materials::MaterialLibrary &materials;
      ModelParameters                   parameters;
      MPI_Comm                          communicator;

      bool                                     simplex; ///< triangles
      std::unique_ptr<dealii::FESystem<dim>>   fe;
      std::unique_ptr<dealii::Mapping<dim>>    mapping;
      std::unique_ptr<dealii::Quadrature<dim>> cell_quadrature;
      dealii::DoFHandler<dim>                  dof_handler;
      /// The DoFs this process owns, and those it reads (owned, those of
      /// its cells, and the partner nodes of its interface points).
      dealii::IndexSet owned_dofs, ghost_dofs;
      /// Prescribed DoFs (all of them, on every process) and their values.
      std::vector<std::pair<dealii::types::global_dof_index, double>>
                        prescribed;
      std::vector<bool> is_prescribed;
      /// The prescribed DoFs that the load parameter moves: index into
      /// prescribed, value = base + rate x lambda (the top platen's: 0, -1).
      struct DrivenDof
      {
        unsigned int index;
        double       base, rate;
      };
      std::vector<DrivenDof> driven;
      /// Reaction and displacement of each owned prescribed DoF.
      struct PrescribedWork
      {
        dealii::types::global_dof_index dof;
        double committed_force, trial_force, committed_displacement,
          trial_displacement;
        /// Index of dof in this process's owned entries.
        unsigned int local;
      };
      std::vector<PrescribedWork> prescribed_work;
      MatrixType                  grain_stiffness, system_matrix;
      /// Indices of the points this process evaluates, in order.
      std::vector<unsigned int> owned_points;
      /// Set by assemble_and_commit(): the interface loop commits each point.
      bool commit_while_assembling = false;

      void
      list_owned_points();
      /// Accepts one interface point's trial state and adds up its work.
      void
      commit_point(InterfacePoint<dim> &point);
      /// The part of commit() that is not the interface points.
      void
      commit_boundaries();
      /**
       * Books a point's trial state from the law's @p response at @p jump:
       * its trial fields, its trial work (the trapezoid between the
       * committed and the trial traction, or @p path_work if given), its
       * trial dissipation and energy release (added to the local sums);
       * returns the energy release's gradient in the local frame (with the
       * tangent only).
       */
      dealii::Tensor<1, dim>
      book_trial_state(InterfacePoint<dim>              &point,
                       const dealii::Tensor<1, dim>     &jump,
                       const CohesiveLaw::Response<dim> &response,
                       const bool                        with_tangent,
                       const double                     *path_work = nullptr);
      /// What the solver adds to the law at each point (nullptr: nothing).
      PointIntegration<dim> *point_integration = nullptr;
      /// The damage point @p index is held at in a step, or -1: the law
      /// integrates it.
      double
      held_damage_of(const unsigned int index) const;
      /// assemble_secant_tangent() is assembling.
      bool hold_committed_damage = false;

      /// grain_stiffness by node blocks, for the residual's K_grains u.
      NodeBlockStiffness<dim> grain_blocks;
      bool                    use_node_blocks = false;
      VectorType              rhs, internal_force, external_force;
      mutable VectorType      u_ghost;
      /// Interface and contact forces in the ghosted layout.
      VectorType force_ghost;
      /// Path following: the dissipation gradient (and its ghosted
      /// assembly), the platen load vector and its constant Dirichlet part.
      VectorType energy_release_gradient_vector, energy_release_ghost,
        platen_load_vector, dirichlet_platen_load, prescribed_motion;
      /// The Boundary conditions' force loads per unit load parameter
      /// (external_force is lambda times it), with the prescribed entries
      /// zeroed for the platen load, and their work by the trapezoid rule
      /// over the steps: committed, trial, and the committed load
      /// parameter and load_rate.u.
      VectorType load_rate, free_load_rate;
      bool       has_force_loads     = false;
      double     committed_load_work = 0., trial_load_work = 0.,
             committed_load_lambda = 0., committed_load_dot = 0.,
             trial_load_dot          = 0.;
      double trial_dissipation_local = 0., trial_release_local = 0.;
      /// Relaxation: the dashpots' force (owned and ghosted layout) and
      /// their dissipation in the trial step (local).
      VectorType relaxation_force, relaxation_ghost;
      double     trial_relaxation_local = 0.;
      /// Built once: deal.II's vector assignment would build one per import.
      std::unique_ptr<Epetra_Import>     ghost_importer;
      std::vector<CohesiveLaw::Law<dim>> laws;
      std::vector<InterfacePoint<dim>>   points;
      std::vector<ContactNode>           contact_nodes;
      double                             contact_stiffness; ///< [Pa/m]
      /// platen_springs(), filled by assemble().
      std::vector<PlatenSpring> active_platen_springs;
      bool disc = false; ///< the specimen has a rim (Brazilian disc)
      std::vector<dealii::types::global_dof_index> top_y_dofs, bottom_y_dofs,
        left_x_dofs, right_x_dofs;
      double specimen_width, specimen_height, bottom_y, top_y, left_x, right_x;
      /// Diagonal of the prescribed rows: the mean diagonal of K_grains.
      double prescribed_diagonal;
      double committed_interface_work;
      double boundary_work; ///< this process's share [J/m]
      double trial_confinement_work, committed_confinement_work;
      double current_shortening;
    };
  } // namespace Model
} // namespace grainczm

#endif
