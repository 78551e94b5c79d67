#ifndef grainczm_cohesive_law_cohesive_law_h
#define grainczm_cohesive_law_cohesive_law_h

#include <deal.II/base/tensor.h>

#include <grainczm/cohesive_law/interface_properties.h>

#include <array>

namespace grainczm
{
  /**
   * The traction-separation law of the grain interfaces, seed eqs. (1)-(16).
   * A pure point-wise piece: (jump, committed history, properties) ->
   * (traction, consistent tangent, updated history, crack state). It knows
   * nothing of meshes or solvers. doc/theory.md states every equation and
   * every choice the seed leaves open.
   *
   * Local frame: component 0 is the normal opening u (positive = opening,
   * negative = closure), components 1..dim-1 the tangential slip s. The
   * traction has the same layout; its normal component is positive in tension.
   */
  namespace CohesiveLaw
  {
    /// Crack state of one interface point, as counted in the seed's Fig. 11.
    enum class CrackState : unsigned char
    {
      intact = 0,
      softening_tensile,
      softening_shear,
      softening_mixed,
      broken_tensile,
      broken_shear,
      broken_mixed
    };

    constexpr unsigned int n_crack_states = 7;

    const char *
    to_string(const CrackState state);

    /**
     * What a point remembers between load steps. Solvers keep one committed
     * copy per interface quadrature point and overwrite it with the updated
     * copy only when a step is accepted.
     */
    template <int dim>
    struct History
    {
      /// Largest damage D ever reached: enforces irreversibility.
      double max_damage = 0.;
      /// Plastic slip of the residual-friction part (doc/theory.md).
      std::array<double, dim - 1> frictional_slip{};
      /// Whether the tensile (D_I > 0) / shear (D_II > 0) peak was passed.
      bool mode_I_peaked  = false;
      bool mode_II_peaked = false;
      /// Whether the state lies on the damage surface (damaged, and the
      /// damage grows as the jump moves on outward) rather than inside it.
      bool on_damage_surface = false;

      CrackState
      crack_state() const;
    };

    template <int dim>
    struct Response
    {
      dealii::Tensor<1, dim> traction;
      /// d traction / d jump, the consistent tangent.
      dealii::Tensor<2, dim> tangent;
      History<dim>           history;
      /// Damage D in force for this jump (>= history's previous value).
      double damage;
      /**
       * Secant energy per unit area: what the point would give back if it
       * unloaded along its secant now. The cohesive part 1/2 t_c . jump;
       * the Bandis closure's integral when closed; the elastic part of the
       * residual friction spring, (1 - chi) |tau_f|^2 / (2 k_s) [J/m^2].
       * For a damaged point this is its recoverable energy (the law unloads
       * along the secant); an intact point's pre-peak is reversible and
       * recovers all its work, so for it this only feeds the energy
       * release of path following (doc/path_following.md).
       */
      double stored_energy = 0.;
      /// d stored_energy / d jump [Pa].
      dealii::Tensor<1, dim> stored_energy_gradient;
      /// Energy per area the residual friction dissipates from the committed
      /// state to this jump: (1 - chi) tau_f . (plastic slip - committed
      /// plastic slip) [J/m^2], and its derivative [Pa].
      double                 frictional_dissipation = 0.;
      dealii::Tensor<1, dim> frictional_dissipation_gradient;
    };

    template <int dim>
    class Law
    {
    public:
      explicit Law(const InterfaceProperties &properties);

      /// Traction, tangent and updated history (implicit solvers): the
      /// law itself, eqs. (1)-(17).
      Response<dim>
      evaluate(const dealii::Tensor<1, dim> &jump,
               const History<dim>           &committed) const;

      /// Traction and updated history only (explicit solver, cheaper);
      /// the stored energy and the frictional dissipation (see Response)
      /// where pointers are given.
      dealii::Tensor<1, dim>
      traction(const dealii::Tensor<1, dim> &jump,
               const History<dim>           &committed,
               History<dim>                 &updated,
               double                       *stored_energy = nullptr,
               double *frictional_dissipation              = nullptr) const;

      /**
       * evaluate() with the damage not integrated but held at
       * max(@p held_damage, committed damage): the explicit half of
       * IMPL-EX (Oliver, Huespe & Cante 2008; doc/path_following.md). The
       * traction is the secant of that damage along the ray through the
       * jump (the law's unloading branch, continued beyond the damage
       * surface), except on an intact point below its peak, which keeps
       * the pre-peak envelope. It no longer softens with the jump, so
       * Newton meets no loading/unloading switch. The history returned
       * keeps the committed damage (only the frictional slip moves): the
       * solver re-evaluates the converged jump with evaluate() or
       * traction() to update it.
       */
      Response<dim>
      evaluate_with_held_damage(const dealii::Tensor<1, dim> &jump,
                                const History<dim>           &committed,
                                const double held_damage) const;

      /// traction() with the damage held, as evaluate_with_held_damage().
      dealii::Tensor<1, dim>
      traction_with_held_damage(const dealii::Tensor<1, dim> &jump,
                                const History<dim>           &committed,
                                History<dim>                 &updated,
                                double                       *stored_energy,
                                double      *frictional_dissipation,
                                const double held_damage) const;

      const InterfaceProperties &
      properties() const;

    private:
      /// The public evaluations; a negative @p held_damage integrates it.
      Response<dim>
      evaluate_held(const dealii::Tensor<1, dim> &jump,
                    const History<dim>           &committed,
                    const double                  held_damage) const;
      dealii::Tensor<1, dim>
      traction_held(const dealii::Tensor<1, dim> &jump,
                    const History<dim>           &committed,
                    History<dim>                 &updated,
                    double                       *stored_energy,
                    double                       *frictional_dissipation,
                    const double                  held_damage) const;

      template <typename Number>
      void
      compute(const std::array<Number, dim> &jump,
              const History<dim>            &committed,
              std::array<Number, dim>       &traction,
              History<dim>                  &updated,
              double                        &damage,
              Number                        &stored_energy,
              Number                        &frictional_dissipation,
              const double                   held_damage) const;

      template <typename Number>
      Number
      compressive_normal_stress(const Number &opening) const;

      /// Integral of the Bandis closure stress up to @p closure [J/m^2].
      template <typename Number>
      Number
      closure_energy(const Number &closure) const;

      InterfaceProperties props;
      // Quantities that do not depend on the state, computed once.
      double peak_opening;
      double inverse_peak_opening;
      double mode_I_softening_length;
      double tan_friction;
      double tan_residual_friction;
    };
  } // namespace CohesiveLaw
} // namespace grainczm

#endif
