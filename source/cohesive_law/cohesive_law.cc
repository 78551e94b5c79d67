#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/cohesive_law/softening_function.h>

#include <Sacado.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace grainczm
{
  namespace CohesiveLaw
  {
    const char *
    to_string(const CrackState state)
    {
      switch (state)
        {
          case CrackState::intact:
            return "intact";
          case CrackState::softening_tensile:
            return "softening tensile";
          case CrackState::softening_shear:
            return "softening shear";
          case CrackState::softening_mixed:
            return "softening mixed";
          case CrackState::broken_tensile:
            return "broken tensile";
          case CrackState::broken_shear:
            return "broken shear";
          case CrackState::broken_mixed:
            return "broken mixed";
        }
      return "unknown";
    }

    template <int dim>
    CrackState
    History<dim>::crack_state() const
    {
      if (max_damage <= 0.)
        return CrackState::intact;
      // Tagged by the mode(s) that passed their peak (seed Fig. 11 counts).
      const unsigned int mode = (mode_I_peaked && mode_II_peaked) ? 2 :
                                mode_II_peaked                    ? 1 :
                                                                    0;
      const unsigned int first =
        (max_damage >= 1.) ?
          static_cast<unsigned int>(CrackState::broken_tensile) :
          static_cast<unsigned int>(CrackState::softening_tensile);
      return static_cast<CrackState>(first + mode);
    }

    namespace
    {
      // The law is written once, templated on the number type; the tangent
      // comes from forward-mode automatic differentiation (Sacado), so it is
      // consistent with the traction on every branch by construction.
      template <int n>
      using ADNumber = Sacado::Fad::SFad<double, n>;

      inline double
      value(const double x)
      {
        return x;
      }

      template <int n>
      inline double
      value(const ADNumber<n> &x)
      {
        return x.val();
      }

      constexpr double euler = 2.718281828459045;

      /**
       * Radial factor beta > 1 such that the point beta*(u, s) lies on the
       * damage surface D_trial = D (eqs. 6-8, strengths held at the current
       * normal stress). Unloading inside the surface is then secant along the
       * ray from the origin: t(jump) = t_envelope(beta jump) / beta.
       * Closed form: each mode switches on at its own threshold.
       */
      template <typename Number>
      Number
      radial_factor(const Number &u,
                    const Number &slip,
                    const double  u_p,
                    const double  length_I,
                    const Number &s_p,
                    const Number &length_II,
                    const double  damage)
      {
        const double infinity = std::numeric_limits<double>::infinity();
        const bool   opening  = value(u) > 0;
        const bool   sliding  = value(slip) > 0;
        const double start_I  = opening ? u_p / value(u) : infinity;
        const double start_II = sliding ? value(s_p) / value(slip) : infinity;

        if (start_I <= start_II)
          {
            const Number beta = (u_p + damage * length_I) / u;
            if (value(beta) <= start_II)
              return beta;
          }
        else
          {
            const Number beta = (s_p + damage * length_II) / slip;
            if (value(beta) <= start_I)
              return beta;
          }
        // Both modes active at the surface: solve
        // ((beta u - u_p)/L_I)^2 + ((beta s - s_p)/L_II)^2 = D^2.
        using std::sqrt;
        const Number a =
          u * u / (length_I * length_I) + slip * slip / (length_II * length_II);
        const Number b = u * u_p / (length_I * length_I) +
                         slip * s_p / (length_II * length_II);
        const Number c = u_p * u_p / (length_I * length_I) +
                         s_p * s_p / (length_II * length_II) - damage * damage;
        return (b + sqrt(b * b - a * c)) / a;
      }
    } // namespace

    template <int dim>
    Law<dim>::Law(const InterfaceProperties &properties)
        : props(properties)
        , peak_opening(properties.peak_opening())
        , inverse_peak_opening(1. / peak_opening)
        , mode_I_softening_length(properties.mode_I_softening_length())
        , tan_friction(std::tan(properties.friction_angle))
        , tan_residual_friction(std::tan(properties.residual_friction_angle))
    {}

    template <int dim>
    const InterfaceProperties &
    Law<dim>::properties() const
    {
      return props;
    }

    template <int dim>
    template <typename Number>
    Number
    Law<dim>::compressive_normal_stress(const Number &u) const
    {
      using std::exp;
      if (value(u) < 0)
        {
          // Bandis hyperbolic closure, eq. (16), continued linearly past
          // closure_linearization_ratio * u_max so that a solver overshoot
          // beyond u_max never meets a singularity.
          const double k = props.normal_stiffness;
          const double w_limit =
            props.closure_linearization_ratio * props.maximum_closure;
          const Number closure = -u;
          if (value(closure) <= w_limit)
            return k * closure / (1. - closure / props.maximum_closure);
          const double r = props.closure_linearization_ratio;
          return k * w_limit / (1. - r) +
                 k / ((1. - r) * (1. - r)) * (closure - w_limit);
        }
      // Tension: the undamaged normal envelope, capped at the tension
      // cut-off f_t once the peak is passed (Fig. 5).
      if (value(u) <= peak_opening)
        return -props.normal_stiffness * u * exp(-u * inverse_peak_opening);
      return Number(-props.tensile_strength);
    }

    template <int dim>
    template <typename Number>
    Number
    Law<dim>::closure_energy(const Number &closure) const
    {
      using std::log;
      // int_0^w k x / (1 - x/u_max) dx = k u_max (-u_max ln(1 - w/u_max) - w),
      // continued past the linearization point like the stress.
      const double k       = props.normal_stiffness;
      const double u_max   = props.maximum_closure;
      const double r       = props.closure_linearization_ratio;
      const double w_limit = r * u_max;
      // (Number, not auto: Sacado's expression templates must not outlive
      // their operands.)
      const auto integral = [&](const Number &w) -> Number {
        return k * u_max * (-u_max * log(1. - w / u_max) - w);
      };
      if (value(closure) <= w_limit)
        return integral(closure);
      const Number excess = closure - w_limit;
      return integral(Number(w_limit)) + k * w_limit / (1. - r) * excess +
             0.5 * k / ((1. - r) * (1. - r)) * excess * excess;
    }

    template <int dim>
    template <typename Number>
    void
    Law<dim>::compute(const std::array<Number, dim> &jump,
                      const History<dim>            &committed,
                      std::array<Number, dim>       &traction,
                      History<dim>                  &updated,
                      double                        &damage,
                      Number                        &stored_energy,
                      Number                        &frictional_dissipation,
                      const double                   held_damage) const
    {
      using std::exp;
      using std::sqrt;
      const Number &u    = jump[0];
      const double  u_p  = peak_opening;
      const double  L_I  = mode_I_softening_length;
      const double  k_n  = props.normal_stiffness;
      const double  k_s  = props.shear_stiffness;
      const double  f_t  = props.tensile_strength;
      const double  G_II = props.mode_II_energy;

      Number slip_squared = 0.;
      for (unsigned int i = 1; i < dim; ++i)
        slip_squared += jump[i] * jump[i];
      // sqrt has no derivative at 0; there the slip direction is irrelevant.
      Number slip = 0.;
      if constexpr (dim == 2)
        slip = value(jump[1]) >= 0 ? jump[1] : Number(-jump[1]);
      else if (value(slip_squared) > 0)
        slip = sqrt(slip_squared);

      // Strength follows the current normal stress, eq. (1).
      const Number sigma_c = compressive_normal_stress(u);
      const Number f_sh    = props.cohesion + sigma_c * tan_friction;
      Number f_res = props.residual_cohesion + sigma_c * tan_residual_friction;
      if (value(f_res) < 0)
        f_res = 0.;
      const Number s_p = f_sh * (euler / k_s); // eq. (10)
      // IMPL-EX (see evaluate()): the damage the traction is computed with
      // is held, not integrated.
      const bool   held = held_damage >= 0.;
      const double D_held =
        held ? std::min(1., std::max(held_damage, committed.max_damage)) :
               committed.max_damage;

      // Needed only past the shear peak or inside a damage surface.
      Number L_II = 1.;
      if (value(slip) > value(s_p) || D_held > 0)
        L_II = props.softening_length_rule == SofteningLengthRule::paper ?
                 Number(3. * G_II / f_sh) :
                 Number(G_II / (SofteningFunction::integral * (f_sh - f_res)));

      // Trial damage, eqs. (6)-(8); a mode counts only past its own peak.
      Number D_I = 0., D_II = 0., D_trial = 0.;
      if (value(u) > u_p)
        D_I = (u - u_p) * (1. / L_I);
      if (value(slip) > value(s_p))
        D_II = (slip - s_p) / L_II;
      if (value(D_I) > 0 || value(D_II) > 0)
        D_trial = sqrt(D_I * D_I + D_II * D_II);
      if (value(D_trial) >= 1.)
        D_trial = 1.;

      // Undamaged envelopes: exponential pre-peak (eqs. 4-5) capped at the
      // strength once the peak is passed. For shear: tau_0(s) = g(|s|) s.
      const auto normal_envelope = [&](const Number &opening) -> Number {
        if (value(opening) <= u_p)
          return k_n * opening * exp(-opening * inverse_peak_opening);
        return Number(f_t);
      };
      const auto shear_envelope_factor =
        [&](const Number &slip_norm) -> Number {
        if (value(slip_norm) <= value(s_p))
          return k_s * exp(-slip_norm / s_p);
        return f_sh / slip_norm;
      };

      Number                      D, chi;
      Number                      sigma_cohesive = 0.;
      std::array<Number, dim - 1> tau_cohesive;
      for (auto &t : tau_cohesive)
        t = 0.;

      // On the damage surface or inside it. A held damage puts every point
      // on its secant, except an intact one below its peak.
      const bool on_surface = held ? D_held == 0. && value(D_trial) == 0. :
                                     value(D_trial) >= committed.max_damage;
      if (on_surface)
        {
          // On the damage surface (or intact): eqs. (2)-(5).
          D = D_trial;
          // chi'(0) = 0, so chi = 1 is exact, derivative included, when
          // intact; it saves the exponential on the most common branch.
          chi = value(D) > 0 ? SofteningFunction::chi(D) : Number(1.);
          // In tension the undamaged envelope is -sigma_c, already computed.
          if (value(u) > 0)
            sigma_cohesive = -chi * sigma_c;
          const Number g = chi * shear_envelope_factor(slip);
          for (unsigned int i = 1; i < dim; ++i)
            tau_cohesive[i - 1] = g * jump[i];
        }
      else
        {
          // Inside the surface: damage frozen, secant towards the origin.
          // (A held damage may put the jump beyond its surface, beta < 1:
          // the same secant, continued.)
          D                    = D_held;
          chi                  = SofteningFunction::chi(D_held);
          const bool reachable = value(u) > 0 || value(slip) > 0;
          if (D_held < 1. && reachable)
            {
              const Number beta =
                radial_factor(u, slip, u_p, L_I, s_p, L_II, D_held);
              if (value(u) > 0)
                sigma_cohesive = chi * normal_envelope(beta * u) / beta;
              const Number g = chi * shear_envelope_factor(beta * slip);
              for (unsigned int i = 1; i < dim; ++i)
                tau_cohesive[i - 1] = g * jump[i];
            }
        }

      // Normal traction: cohesive in opening; in closure the Bandis contact
      // carries the whole section, cracked or not.
      traction[0] = value(u) > 0 ? sigma_cohesive : Number(-sigma_c);

      // Secant energy (Response::stored_energy): the cohesive part along
      // its secant, the closure's integral (elastic).
      stored_energy = value(u) > 0 ? Number(0.5 * sigma_cohesive * u) :
                                     closure_energy(Number(-u));
      for (unsigned int i = 1; i < dim; ++i)
        stored_energy += 0.5 * tau_cohesive[i - 1] * jump[i];
      frictional_dissipation = 0.;

      // Residual Coulomb friction on the damaged fraction 1 - chi(D):
      // elastic predictor with the shear stiffness, return to f_res. Its
      // plastic slip is tracked from the start; while the point is intact it
      // has zero weight (and zero derivative of weight), so only the history
      // needs it.
      const auto friction = [&](const auto &slip_component,
                                const auto &residual_strength,
                                auto       &tau_friction) {
        std::decay_t<decltype(tau_friction[0])> norm_squared = 0.;
        for (unsigned int i = 1; i < dim; ++i)
          {
            tau_friction[i - 1] =
              k_s * (slip_component(i) - committed.frictional_slip[i - 1]);
            norm_squared += tau_friction[i - 1] * tau_friction[i - 1];
          }
        if (value(norm_squared) >
            value(residual_strength) * value(residual_strength))
          {
            const std::decay_t<decltype(tau_friction[0])> scale =
              residual_strength / sqrt(norm_squared);
            for (auto &t : tau_friction)
              t *= scale;
          }
        for (unsigned int i = 1; i < dim; ++i)
          updated.frictional_slip[i - 1] =
            value(slip_component(i)) - value(tau_friction[i - 1]) / k_s;
      };
      if (value(chi) < 1.)
        {
          std::array<Number, dim - 1> tau_friction;
          friction(
            [&](const unsigned int i) -> const Number & { return jump[i]; },
            f_res,
            tau_friction);
          const Number weight_damaged = 1. - chi;
          for (unsigned int i = 1; i < dim; ++i)
            {
              traction[i] =
                tau_cohesive[i - 1] + weight_damaged * tau_friction[i - 1];
              // The friction spring's elastic part is recoverable; its
              // plastic slip is not.
              stored_energy += weight_damaged * 0.5 * tau_friction[i - 1] *
                               tau_friction[i - 1] / k_s;
              const Number plastic_slip = jump[i] - tau_friction[i - 1] / k_s;
              frictional_dissipation +=
                weight_damaged * tau_friction[i - 1] *
                (plastic_slip - committed.frictional_slip[i - 1]);
            }
        }
      else
        {
          std::array<double, dim - 1> tau_friction;
          friction([&](const unsigned int i) { return value(jump[i]); },
                   value(f_res),
                   tau_friction);
          for (unsigned int i = 1; i < dim; ++i)
            traction[i] = tau_cohesive[i - 1];
        }

      damage = value(D);
      if (held) // the damage is updated by the implicit evaluation at commit
        {
          updated.on_damage_surface = false;
          return;
        }
      updated.on_damage_surface =
        value(D_trial) > 0 && value(D_trial) >= committed.max_damage;
      updated.max_damage     = std::max(committed.max_damage, value(D));
      updated.mode_I_peaked  = committed.mode_I_peaked || value(D_I) > 0;
      updated.mode_II_peaked = committed.mode_II_peaked || value(D_II) > 0;
    }

    template <int dim>
    Response<dim>
    Law<dim>::evaluate(const dealii::Tensor<1, dim> &jump,
                       const History<dim>           &committed) const
    {
      return evaluate_held(jump, committed, -1.);
    }

    template <int dim>
    Response<dim>
    Law<dim>::evaluate_with_held_damage(const dealii::Tensor<1, dim> &jump,
                                        const History<dim>           &committed,
                                        const double held_damage) const
    {
      return evaluate_held(jump, committed, std::max(0., held_damage));
    }

    template <int dim>
    dealii::Tensor<1, dim>
    Law<dim>::traction(const dealii::Tensor<1, dim> &jump,
                       const History<dim>           &committed,
                       History<dim>                 &updated,
                       double                       *stored_energy,
                       double *frictional_dissipation) const
    {
      return traction_held(
        jump, committed, updated, stored_energy, frictional_dissipation, -1.);
    }

    template <int dim>
    dealii::Tensor<1, dim>
    Law<dim>::traction_with_held_damage(const dealii::Tensor<1, dim> &jump,
                                        const History<dim>           &committed,
                                        History<dim>                 &updated,
                                        double      *stored_energy,
                                        double      *frictional_dissipation,
                                        const double held_damage) const
    {
      return traction_held(jump,
                           committed,
                           updated,
                           stored_energy,
                           frictional_dissipation,
                           std::max(0., held_damage));
    }

    template <int dim>
    Response<dim>
    Law<dim>::evaluate_held(const dealii::Tensor<1, dim> &jump,
                            const History<dim>           &committed,
                            const double                  held_damage) const
    {
      std::array<ADNumber<dim>, dim> jump_ad, traction_ad;
      for (unsigned int d = 0; d < dim; ++d)
        jump_ad[d] = ADNumber<dim>(dim, d, jump[d]);
      Response<dim> response;
      response.history = committed;
      ADNumber<dim> stored, friction;
      compute(jump_ad,
              committed,
              traction_ad,
              response.history,
              response.damage,
              stored,
              friction,
              held_damage);
      response.stored_energy          = stored.val();
      response.frictional_dissipation = friction.val();
      for (unsigned int i = 0; i < dim; ++i)
        {
          response.stored_energy_gradient[i]          = stored.dx(i);
          response.frictional_dissipation_gradient[i] = friction.dx(i);
          response.traction[i]                        = traction_ad[i].val();
          for (unsigned int j = 0; j < dim; ++j)
            response.tangent[i][j] = traction_ad[i].dx(j);
        }
      return response;
    }

    template <int dim>
    dealii::Tensor<1, dim>
    Law<dim>::traction_held(const dealii::Tensor<1, dim> &jump,
                            const History<dim>           &committed,
                            History<dim>                 &updated,
                            double                       *stored_energy,
                            double      *frictional_dissipation,
                            const double held_damage) const
    {
      std::array<double, dim> jump_array, traction_array;
      for (unsigned int d = 0; d < dim; ++d)
        jump_array[d] = jump[d];
      updated = committed;
      double damage, stored, friction;
      compute(jump_array,
              committed,
              traction_array,
              updated,
              damage,
              stored,
              friction,
              held_damage);
      if (stored_energy)
        *stored_energy = stored;
      if (frictional_dissipation)
        *frictional_dissipation = friction;
      dealii::Tensor<1, dim> result;
      for (unsigned int d = 0; d < dim; ++d)
        result[d] = traction_array[d];
      return result;
    }

    template struct History<2>;
    template struct History<3>;
    template class Law<2>;
    template class Law<3>;
  } // namespace CohesiveLaw
} // namespace grainczm
