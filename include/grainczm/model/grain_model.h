#ifndef grainczm_model_grain_model_h
#define grainczm_model_grain_model_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/mesh/grain_mesh_reader.h>

#include <array>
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
   */
  namespace Model
  {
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

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// One nodal interface point: a spring between two coincident nodes.
    template <int dim>
    struct InterfacePoint
    {
      std::array<dealii::types::global_dof_index, dim> dofs_a, dofs_b;
      /// Rows: normal (from grain a to grain b), tangent(s).
      dealii::Tensor<2, dim>    rotation;
      double                    weight;   ///< tributary length [m]
      dealii::Point<dim>        position; ///< of the node pair [m]
      unsigned int              law;      ///< index into laws
      CohesiveLaw::History<dim> committed, trial;
      dealii::Tensor<1, dim>    committed_jump, trial_jump;
      dealii::Tensor<1, dim>    committed_traction, trial_traction;
    };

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

      const dealii::DoFHandler<dim> &
      get_dof_handler() const;

      unsigned int
      n_interface_points() const;

      /// Dirichlet values for a platen displacement: the top platen moves
      /// down by @p shortening (negative pulls), the bottom one stays.
      void
      set_platen_shortening(const double shortening);

      /// Puts the prescribed platen values into @p u.
      void
      apply_boundary_values(dealii::Vector<double> &u) const;

      /**
       * Assembles, at displacement @p u with the committed histories: the
       * tangent (if @p with_tangent), the residual on the free DoFs
       * (returned as the right-hand side -r, zero on constrained DoFs), and
       * the reactions. Trial histories are stored in the interface points.
       */
      void
      assemble(const dealii::Vector<double> &u, const bool with_tangent);

      const dealii::SparseMatrix<double> &
      tangent() const;
      const dealii::Vector<double> &
      right_hand_side() const;

      /// Distributes the homogeneous constraints into a Newton correction.
      void
      distribute_correction(dealii::Vector<double> &du) const;

      /// Accepts the step: trial histories become committed, energies add up.
      void
      commit();

      /// Force the specimen exerts on the top / bottom platen (y component,
      /// per unit thickness, compression positive) [N/m].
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
      lateral_strain(const dealii::Vector<double> &u) const;

      /// Elastic energy in the grains, 1/2 u.K_grains.u [J/m].
      double
      grain_energy(const dealii::Vector<double> &u) const;

      /// Work done on the interfaces so far (committed) [J/m].
      double
      interface_work() const;

      /// Stress in the grain at point @p p for displacement @p u [Pa].
      dealii::SymmetricTensor<2, dim>
      stress_at(const dealii::Vector<double> &u,
                const dealii::Point<dim>     &p) const;

      /// Width of the contact zone of the top platen: the summed tributary
      /// lengths of the nodes it presses on [m] (0 without contact platens).
      double
      top_contact_width() const;

      /// The interface points, two per interface pair, in pair order.
      const std::vector<InterfacePoint<dim>> &
      interface_points() const;

      /// Cell-averaged stress (xx, yy, xy) of every active cell [Pa].
      void
      cell_stresses(const dealii::Vector<double> &u,
                    dealii::Vector<double>       &xx,
                    dealii::Vector<double>       &yy,
                    dealii::Vector<double>       &xy) const;

      /// Number of interface points in each CohesiveLaw::CrackState.
      std::array<unsigned int, CohesiveLaw::n_crack_states>
      crack_state_counts() const;

    private:
      void
      setup_dofs();
      void
      setup_interface_points();
      void
      assemble_grain_stiffness();
      /// Lame's lambda and mu of a mineral, plane strain or plane stress.
      std::pair<double, double>
      lame_parameters(const unsigned int mineral) const;

      const dealii::Triangulation<dim> &triangulation;
      const Mesh::GrainMeshData        &mesh_data;
      const Materials::MaterialLibrary &materials;
      ModelParameters                   parameters;

      dealii::FESystem<dim>              fe;
      dealii::DoFHandler<dim>            dof_handler;
      dealii::AffineConstraints<double>  boundary_values, homogeneous;
      dealii::SparsityPattern            sparsity;
      dealii::SparseMatrix<double>       grain_stiffness, system_matrix;
      dealii::Vector<double>             rhs, internal_force, external_force;
      std::vector<CohesiveLaw::Law<dim>> laws;
      std::vector<InterfacePoint<dim>>   points;
      std::vector<ContactNode>           contact_nodes;
      double                             contact_stiffness; ///< [Pa/m]
      std::vector<dealii::types::global_dof_index> top_y_dofs, bottom_y_dofs,
        left_x_dofs, right_x_dofs;
      double specimen_width, specimen_height, bottom_y, top_y, left_x, right_x;
      double committed_interface_work;
      double current_shortening;
    };
  } // namespace Model
} // namespace grainczm

#endif
