#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/model/vector_entries.h>
#include <grainczm/solvers/explicit_dynamics.h>
#include <grainczm/solvers/static_correction.h>

#include <Epetra_Map.h>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace grainczm
{
  namespace Solvers
  {
    namespace
    {
      /// The cracks of a cycling stage count as stopped once the interfaces
      /// dissipated at most this fraction of the stage's dissipation since
      /// the last static correction was considered (doc/explicit.md).
      constexpr double arrested_dissipation_fraction = 0.01;
    } // namespace

    void
    ExplicitParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Explicit");
      prm.declare_entry("Time step safety factor",
                        "0.8",
                        Patterns::Double(0, 1),
                        "Delta t = factor x 2 / omega_max, omega_max from the "
                        "Gershgorin bound of M^-1 K (grains and interface "
                        "springs; the platens' penalty springs are taken "
                        "implicitly and do not limit it) [-].");
      prm.declare_entry("Time step (s)",
                        "0",
                        Patterns::Double(0),
                        "A prescribed Delta t in s; 0: the computed stable "
                        "one. A value above the stable limit is an error.");
      prm.declare_entry("Time step update interval",
                        "200",
                        Patterns::Integer(1),
                        "Steps between re-estimates of the stable Delta t "
                        "(the Bandis closure stiffens in compression) [-].");
      prm.declare_entry("Damping",
                        "local",
                        Patterns::Selection("local|viscous|none"),
                        "local: Cundall's non-viscous damping -alpha |F| "
                        "sign(v) per DoF (UDEC's default); viscous: -c m v; "
                        "none.");
      prm.declare_entry("Local damping coefficient",
                        "0.8",
                        Patterns::Double(0, 1),
                        "alpha of the local damping [-] (0.8 as UDEC).");
      prm.declare_entry("Viscous damping (1/s)",
                        "0",
                        Patterns::Double(0),
                        "c of the viscous damping, in 1/s.");
      prm.declare_entry("Mass scaling",
                        "1",
                        Patterns::Double(0),
                        "Densities are multiplied by this factor; Delta t "
                        "grows with its square root (quasi-static runs "
                        "only) [-].");
      prm.declare_entry("Nodal mass scaling",
                        "0.5",
                        Patterns::Double(0, 1),
                        "Each DoF whose own stable step (2 / sqrt of its "
                        "Gershgorin row of grains and interfaces over its "
                        "mass) is below this fraction of the median DoF's "
                        "is made heavier until it is not, so that the few "
                        "smallest or worst-shaped elements no longer set "
                        "Delta t (doc/explicit.md); the platens' penalty "
                        "springs are left out. 0: off [-].");
      prm.declare_entry("Platen velocity (m/s)",
                        "0.02",
                        Patterns::Double(0),
                        "Speed of the top platen during a stage, in m/s "
                        "(the seed: 0.02 for UCS and biaxial, 0.01 for the "
                        "Brazilian test).");
      prm.declare_entry("Loading",
                        "staged",
                        Patterns::Selection("staged|continuous"),
                        "staged: move for a stage (Run/Number of steps "
                        "stages), stop and cycle to equilibrium, as in the "
                        "seed; continuous: never stop.");
      prm.declare_entry(
        "Stage control",
        "platen",
        Patterns::Selection("platen|lateral strain"),
        "platen: every stage moves the top platen by its increment and holds "
        "it there while the model cycles. lateral strain: so until a stage "
        "widens the specimen 1.25 times as fast against its shortening as "
        "the first (elastic) stage did (the cracks dilate it) or falls from "
        "the peak; from then on each stage raises the lateral strain by as "
        "much as the first stage did and holds it there, the platen "
        "following a servo, as laboratories follow a brittle failure by the "
        "circumferential strain (class II: the platen may go back). No "
        "static corrections then. A specimen without sides (the disc) "
        "stays under platen control "
        "(doc/explicit.md).");
      prm.declare_entry("Lateral servo time (s)",
                        "5e-5",
                        Patterns::Double(0),
                        "Under lateral strain control the platen moves at "
                        "(target - lateral strain) x height / this time, at "
                        "most at twice the Platen velocity, in s.");
      prm.declare_entry("Unbalanced force tolerance",
                        "1e-5",
                        Patterns::Double(0),
                        "A stage ends when the mean unbalanced force over the "
                        "free DoFs, divided by the mean force the platens "
                        "apply per loaded DoF, is below this [-].");
      prm.declare_entry("Platen force tolerance",
                        "0.01",
                        Patterns::Double(0, 1),
                        "A stage ends only once, besides the unbalanced "
                        "force ratio, the top and bottom platen forces "
                        "differ by less than this fraction of their mean: "
                        "the ratio, a mean over all free DoFs, can be met "
                        "while the specimen is still far from equilibrium "
                        "at its ends (large specimens, the disc); 0: not "
                        "checked [-].");
      prm.declare_entry("Peak refinements",
                        "0",
                        Patterns::Integer(0, 10),
                        "A stage that starts at the highest stress so far "
                        "and ends more than Peak drop below it (the "
                        "specimen failed within it) is undone and taken "
                        "again as two half stages, at most this many "
                        "halvings deep, so that the peak is found to "
                        "1/2^n of a stage; 0: never. The suite sets 3 for "
                        "the Brazilian test, which splits within a stage; a "
                        "compression test's crack bursts, after which it "
                        "takes load again, would be hunted as peaks [-].");
      prm.declare_entry("Peak drop",
                        "0.05",
                        Patterns::Double(0, 1),
                        "The fall of the axial stress within a stage, as "
                        "a fraction of its starting stress, above which "
                        "Peak refinements takes it again in halves [-].");
      prm.declare_entry(
        "Static corrections",
        "true",
        Patterns::Bool(),
        "While a stage cycles, Newton steps toward its static equilibrium "
        "with the secant tangent and algebraic multigrid: the first when "
        "the platens stop, then every Static correction interval cycles; "
        "a step is kept only if it lowers the unbalanced ratio and, until "
        "the stage's cracks have stopped growing (its interfaces dissipated "
        "at most 1 % of the stage's dissipation in the last interval; a "
        "step is then tried at once), unloads no softening interface "
        "point; after one that is not kept the next waits twice as long. "
        "They settle the "
        "slow modes that local damping takes many wave transits to settle, "
        "and are tried only in a stage after one that ended in equilibrium "
        "(not in a crack run) (doc/explicit.md).");
      prm.declare_entry("Static correction interval",
                        "1000",
                        Patterns::Integer(1),
                        "Cycles between two static corrections of a stage "
                        "[-].");
      prm.declare_entry(
        "Maximum cycling time per stage (s)",
        "3.6e-3",
        Patterns::Double(0),
        "Simulated time with the platens stopped before the stage ends "
        "anyway (with a note in the log), in s. A limit in time, not in "
        "cycles, lets a stage settle as far on a fine mesh (short Delta t) "
        "as on a coarse one; the default is 20,000 cycles of the factor-2 "
        "UCS mesh and about 40,000 of the quick and full-size meshes "
        "(doc/explicit.md).");
      prm.leave_subsection();
    }

    void
    ExplicitParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Explicit");
      time_step_safety          = prm.get_double("Time step safety factor");
      prescribed_time_step      = prm.get_double("Time step (s)");
      time_step_update_interval = prm.get_integer("Time step update interval");
      const std::string name    = prm.get("Damping");
      damping                   = name == "viscous" ? Damping::viscous :
                                  name == "none"    ? Damping::none :
                                                      Damping::local;
      local_damping             = prm.get_double("Local damping coefficient");
      viscous_damping           = prm.get_double("Viscous damping (1/s)");
      mass_scaling              = prm.get_double("Mass scaling");
      nodal_mass_scaling        = prm.get_double("Nodal mass scaling");
      platen_velocity           = prm.get_double("Platen velocity (m/s)");
      staged                    = prm.get("Loading") == "staged";
      lateral_control           = prm.get("Stage control") == "lateral strain";
      lateral_servo_time        = prm.get_double("Lateral servo time (s)");
      unbalanced_tolerance      = prm.get_double("Unbalanced force tolerance");
      max_cycling_time = prm.get_double("Maximum cycling time per stage (s)");
      platen_force_tolerance = prm.get_double("Platen force tolerance");
      peak_refinements       = prm.get_integer("Peak refinements");
      peak_drop              = prm.get_double("Peak drop");
      static_corrections     = prm.get_bool("Static corrections");
      correction_interval    = prm.get_integer("Static correction interval");
      prm.leave_subsection();
      if (!(time_step_safety > 0))
        throw InputError("Explicit/Time step safety factor must be > 0 "
                         "(and at most 1).");
      if (!(platen_velocity > 0))
        throw InputError("Explicit/Platen velocity (m/s) must be > 0: with "
                         "the platens at rest nothing would load the "
                         "specimen.");
      if (!(unbalanced_tolerance > 0))
        throw InputError("Explicit/Unbalanced force tolerance must be > 0: a "
                         "stage would never end.");
      if (!(max_cycling_time > 0))
        throw InputError("Explicit/Maximum cycling time per stage (s) must "
                         "be > 0: a stage must be allowed to settle.");
      if (lateral_control && !staged)
        throw InputError("Explicit/Stage control = lateral strain needs "
                         "Explicit/Loading = staged: it holds a stage's "
                         "lateral strain while the model cycles.");
      if (!(lateral_servo_time > 0))
        throw InputError("Explicit/Lateral servo time (s) must be > 0: the "
                         "platen's response to the lateral strain.");
      if (!(mass_scaling > 0))
        throw InputError("Explicit/Mass scaling must be > 0.");
    }

    template <int dim>
    ExplicitDynamics<dim>::ExplicitDynamics(
      Model::GrainModel<dim>   &model,
      const ExplicitParameters &parameters)
        : model(model)
        , parameters(parameters)
        , u(model.create_vector())
        , velocity(model.create_vector())
        , mass(model.lumped_mass(parameters.mass_scaling))
    {
      model.order_for_explicit_steps();
      // Prescribed DoFs follow the platens; the others are integrated.
      const Epetra_BlockMap &map = u.trilinos_vector().Map();
      const unsigned int     n   = map.NumMyElements();
      free_mask.assign(n, 1.);
      for (const auto &entry : model.prescribed_dofs())
        if (map.MyGID(static_cast<int>(entry.first)))
          free_mask[map.LID(static_cast<int>(entry.first))] = 0.;
      free_inverse_mass.resize(n);
      const double *m = mass.trilinos_vector()[0];
      for (unsigned int i = 0; i < n; ++i)
        free_inverse_mass[i] = free_mask[i] / m[i];
      for (const auto &[dof, weight] : model.lateral_strain_form())
        if (map.MyGID(static_cast<int>(dof)))
          lateral_weights.emplace_back(map.LID(static_cast<int>(dof)), weight);
      n_free = dealii::Utilities::MPI::sum(std::accumulate(free_mask.begin(),
                                                           free_mask.end(),
                                                           0.),
                                           model.get_communicator());
      model.set_platen_shortening(0.);
      model.apply_boundary_values(u);
      if (parameters.nodal_mass_scaling > 0)
        scale_nodal_masses();
      update_time_step();
      if (parameters.static_corrections)
        corrector = std::make_unique<StaticCorrection<dim>>(model);
    }


    template <int dim>
    ExplicitDynamics<dim>::~ExplicitDynamics() = default;

    template <int dim>
    double
    ExplicitDynamics<dim>::ratio_of_sums(const double unbalanced,
                                         const double boundary,
                                         const double loaded) const
    {
      const double mean_boundary = loaded > 0 ? boundary / loaded : 0.;
      return mean_boundary > 0 && n_free > 0 ?
               unbalanced / n_free / mean_boundary :
               0.;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::assembled_unbalanced_ratio() const
    {
      const double *force = model.right_hand_side().trilinos_vector()[0];
      double        sum   = 0;
      for (unsigned int i = 0; i < free_mask.size(); ++i)
        sum += free_mask[i] * std::abs(force[i]);
      const auto   boundary_local = model.local_boundary_force_sums();
      const double local[3]       = {sum,
                                     boundary_local.first,
                                     boundary_local.second};
      double       global[3];
      dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(local, 3),
                                  model.get_communicator(),
                                  dealii::ArrayView<double>(global, 3));
      return ratio_of_sums(global[0], global[1], global[2]);
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::scale_nodal_masses()
    {
      model.assemble(u, true);
      const Model::VectorType rows = model.stiffness_row_sums();
      const double           *r    = rows.trilinos_vector()[0];
      double                 *m    = mass.trilinos_vector()[0];
      const unsigned int      n    = free_mask.size();
      std::vector<double>     local_steps;
      for (unsigned int i = 0; i < n; ++i)
        if (free_mask[i] > 0 && r[i] > 0)
          local_steps.push_back(2. / std::sqrt(r[i] / m[i]));
      std::vector<double> steps_all;
      for (const auto &part :
           dealii::Utilities::MPI::all_gather(model.get_communicator(),
                                              local_steps))
        steps_all.insert(steps_all.end(), part.begin(), part.end());
      if (steps_all.empty())
        return;
      std::sort(steps_all.begin(), steps_all.end());
      const auto quantile = [&](const double q) {
        return steps_all[static_cast<std::size_t>(q * (steps_all.size() - 1))];
      };
      const double target = parameters.nodal_mass_scaling * quantile(0.5);
      double       added = 0, total = 0;
      unsigned int heavier = 0;
      for (unsigned int i = 0; i < n; ++i)
        {
          total += m[i];
          if (free_mask[i] > 0 && r[i] > 0)
            {
              const double needed = r[i] * target * target / 4.;
              if (needed > m[i])
                {
                  added += needed - m[i];
                  m[i]                 = needed;
                  free_inverse_mass[i] = 1. / needed;
                  ++heavier;
                }
            }
        }
      const MPI_Comm comm = model.get_communicator();
      added_mass_fraction = dealii::Utilities::MPI::sum(added, comm) /
                            dealii::Utilities::MPI::sum(total, comm);
      std::ostringstream out;
      out << "nodal mass scaling: DoF steps (min / 1 % / 10 % / median) "
          << quantile(0) << " / " << quantile(0.01) << " / " << quantile(0.1)
          << " / " << quantile(0.5) << " s; "
          << dealii::Utilities::MPI::sum(heavier, comm)
          << " DoFs made heavier, the mass by " << 100. * added_mass_fraction
          << " %; ";
      mass_report = out.str();
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::stable_step(const double omega_max_squared,
                                       const bool   local_damping,
                                       const double alpha)
    {
      // Local damping adds alpha |f| to a force that decelerates a DoF, so
      // in that half of an oscillation the DoF feels 1 + alpha times its
      // stiffness (doc/explicit.md).
      return 2. / std::sqrt(omega_max_squared) /
             (local_damping ? std::sqrt(1. + alpha) : 1.);
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::update_time_step()
    {
      model.assemble(u, true);
      const auto [full, grains] = model.max_frequency_squared(mass);
      const bool local =
        parameters.damping == ExplicitParameters::Damping::local;
      const double stable = stable_step(full, local, parameters.local_damping);
      std::ostringstream out;
      out << mass_report << "stable limit 2/omega_max"
          << (local ? "/sqrt(1 + alpha)" : "") << " = " << stable
          << " s (omega_max from "
          << "the Gershgorin bound of M^-1 K"
          << (local ? ", alpha the local damping" : "")
          << "); the grains alone would allow "
          << stable_step(grains, local, parameters.local_damping)
          << " s, so the limit comes from "
          << (full > 1.01 * grains ? "the interface springs" :
                                     "the grain elements");
      if (parameters.prescribed_time_step > 0)
        {
          if (parameters.prescribed_time_step > stable)
            {
              if (steps == 0)
                throw InputError(
                  "Explicit/Time step (s) = " +
                  std::to_string(parameters.prescribed_time_step) +
                  " is above the stable limit " + std::to_string(stable) +
                  " s of this mesh (2/omega_max): use at most that, or 0 "
                  "for the computed step.");
              dt = parameters.time_step_safety * stable;
              out << "; the prescribed step is no longer stable: " << dt
                  << " s";
            }
          else
            dt = parameters.prescribed_time_step;
        }
      else
        dt = parameters.time_step_safety * stable;
      out << "; Delta t = " << dt << " s";
      report = out.str();
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::step(const double speed)
    {
      if (steps > 0 && steps % parameters.time_step_update_interval == 0)
        update_time_step();
      // Forces at u_n; the history follows every step.
      model.assemble_and_commit(u);
      const double *force = model.right_hand_side().trilinos_vector()[0];
      const double *m     = mass.trilinos_vector()[0];
      double       *v     = velocity.trilinos_vector()[0];
      double       *x     = u.trilinos_vector()[0];
      // One pass over the DoFs (the step is bound by memory traffic):
      // prescribed DoFs have free_inverse_mass 0 and so keep v = 0, and
      // free_mask 0 keeps their reactions out of the unbalanced force.
      double sum_force = 0, kinetic = 0, dissipated = 0;
      // The platens' penalty springs are taken implicitly (backward Euler):
      // their force at u_n+1 is the force at u_n less k (dt v_new + the
      // platen's travel in the step), so that m (v_new - v) = dt (f +
      // damping - k dt v_new - k_platen speed dt). The stable step is then
      // the grains' and interfaces' alone, and an equilibrium is the same as
      // with the springs taken explicitly. Such a DoF is first stepped as
      // any other, then stepped again from its old state.
      const auto &springs = model.platen_springs();
      spring_start.resize(springs.size());
      for (unsigned int s = 0; s < springs.size(); ++s)
        spring_start[s] = {{v[springs[s].index], x[springs[s].index]}};
      const auto advance = [&](const auto damping_of) {
        for (unsigned int i = 0; i < free_mask.size(); ++i)
          {
            const double f       = force[i];
            const double damping = damping_of(f, v[i], i);
            const double v_new =
              v[i] + dt * (f + damping) * free_inverse_mass[i];
            const double v_mid = 0.5 * (v[i] + v_new);
            dissipated -= damping * v_mid * dt;
            sum_force += free_mask[i] * std::abs(f);
            kinetic += m[i] * v_mid * v_mid;
            v[i] = v_new;
            x[i] += dt * v_new;
          }
        for (unsigned int s = 0; s < springs.size(); ++s)
          {
            const unsigned int i      = springs[s].index;
            const double       k      = springs[s].stiffness;
            const double       travel = speed * dt;
            const auto [v_old, x_old] = spring_start[s];
            const double f            = force[i];
            const double v_explicit   = v[i];
            // Damping acts on the force that moves the DoF: the spring's at
            // the new state, as the step without damping finds it.
            const double effective_mass = m[i] + dt * dt * k;
            const double v_undamped =
              (m[i] * v_old + dt * (f - springs[s].platen_stiffness * travel)) /
              effective_mass;
            const double moving_force =
              f - springs[s].platen_stiffness * travel - dt * k * v_undamped;
            const double damping = damping_of(moving_force, v_old, i);
            const double v_new   = v_undamped + dt * damping / effective_mass;
            const double mid_explicit = 0.5 * (v_old + v_explicit),
                         mid          = 0.5 * (v_old + v_new);
            dissipated -= damping * (mid - mid_explicit) * dt;
            // The model books the spring's work on the DoF with the mean of
            // its forces before and after the step; the step applied the
            // force after it. The difference is the implicit spring's loss.
            const double increment = dt * v_new;
            dissipated +=
              0.5 * (k * increment + springs[s].platen_stiffness * travel) *
              increment;
            kinetic += m[i] * (mid * mid - mid_explicit * mid_explicit);
            v[i] = v_new;
            x[i] = x_old + increment;
          }
      };
      const double alpha = parameters.local_damping;
      switch (parameters.damping)
        {
          case ExplicitParameters::Damping::local:
            advance([alpha](const double f, const double vi, unsigned int) {
              return vi > 0 ? -alpha * std::abs(f) :
                     vi < 0 ? alpha * std::abs(f) :
                              0.;
            });
            break;
          case ExplicitParameters::Damping::viscous:
            {
              const double c = parameters.viscous_damping;
              advance([m, c](double, const double vi, const unsigned int i) {
                return -c * m[i] * vi;
              });
              break;
            }
          default:
            advance([](double, double, unsigned int) { return 0.; });
            break;
        }
      // The lateral strain only where the servo reads it.
      double lateral = 0;
      if (lateral_held)
        for (const auto &[i, weight] : lateral_weights)
          lateral += weight * x[i];
      // One reduction per step for every global figure the step needs.
      const auto   boundary_local = model.local_boundary_force_sums();
      const double local[6]       = {sum_force,
                                     0.5 * kinetic,
                                     dissipated,
                                     boundary_local.first,
                                     boundary_local.second,
                                     lateral};
      double       global[6];
      dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(local, 6),
                                  model.get_communicator(),
                                  dealii::ArrayView<double>(global, 6));
      if (lateral_held)
        last_lateral = global[5];
      const double kinetic_energy = global[1];
      damping_energy += global[2];
      last_ratio   = ratio_of_sums(global[0], global[3], global[4]);
      last_kinetic = kinetic_energy;
      platen += speed * dt;
      current_time += dt;
      model.set_platen_shortening(platen);
      model.apply_boundary_values(u);
      ++steps;
    }

    template <int dim>
    StageResult
    ExplicitDynamics<dim>::run_stage(const double                 increment,
                                     const ProgressReport        &progress,
                                     const std::function<bool()> &give_up)
    {
      StageResult result;
      // What the interfaces dissipated before the stage, if its cycles may
      // be corrected: the scale of its cracks' growth.
      const bool correct =
        corrector && last_stage_equilibrated && !lateral_held;
      const double stage_dissipation = correct ? model.dissipated_energy() : 0.;
      // Whole steps at (about) the platen velocity; if Delta t changed on
      // the way the platen is put on the target at the end.
      const double       target   = platen + increment;
      const double       distance = std::abs(increment);
      const unsigned int n_moving = std::max(
        1., std::ceil(distance / (parameters.platen_velocity * dt) - 1e-9));
      const double speed = increment / (n_moving * dt);
      // The progress line is asked now and then: it reads the clock.
      constexpr unsigned int report_every = 256;
      const auto             ratio_text   = [&]() {
        std::ostringstream out;
        out.precision(2);
        out << "unbalanced ratio " << last_ratio;
        return out.str();
      };
      // Under lateral control the target rises over the moving steps.
      const double lateral_start = lateral_target,
                   lateral_increment =
                     lateral_pace * increment / model.height();
      const auto moving_speed = [&](const unsigned int s) {
        if (!lateral_held)
          return speed;
        lateral_target =
          lateral_start + lateral_increment * (s + 1.) / n_moving;
        return servo_speed(lateral_target);
      };
      const auto holding_speed = [&]() {
        return lateral_held ? servo_speed(lateral_target) : 0.;
      };
      const auto on_target = [&]() {
        return !lateral_held || std::abs(lateral_target - last_lateral) <=
                                  0.01 * std::abs(lateral_increment);
      };
      for (unsigned int s = 0; s < n_moving; ++s)
        {
          step(moving_speed(s));
          if (s % report_every == 0)
            progress([&]() {
              return "moving, " + std::to_string(s + 1) + " of " +
                     std::to_string(n_moving) + " time steps, " + ratio_text();
            });
        }
      if (!lateral_held)
        {
          platen = target;
          model.set_platen_shortening(platen);
          model.apply_boundary_values(u);
        }
      result.moving_steps = n_moving;
      // Static corrections: at the first cycle, then after each interval,
      // which doubles after a step that was not kept. Once the cracks have
      // stopped growing (checked every interval) a step is tried at once,
      // and from then on a step may unload softening points.
      unsigned int next_correction = 0, wait = parameters.correction_interval;
      bool         cracks_stopped     = false;
      double       window_dissipation = 0.;
      if (correct)
        {
          corrector->start_stage();
          window_dissipation = model.dissipated_energy();
        }
      const double cycling_start = current_time;
      if (parameters.staged)
        while (current_time - cycling_start < parameters.max_cycling_time)
          {
            if (correct && !(last_ratio < parameters.unbalanced_tolerance))
              {
                if (result.cycling_steps > 0 &&
                    result.cycling_steps % parameters.correction_interval == 0)
                  {
                    const double dissipated = model.dissipated_energy();
                    const bool   stopped    = dissipated - window_dissipation <=
                                         arrested_dissipation_fraction *
                                           (dissipated - stage_dissipation);
                    if (stopped && !cracks_stopped)
                      next_correction = result.cycling_steps;
                    cracks_stopped     = stopped;
                    window_dissipation = dissipated;
                  }
                if (result.cycling_steps == next_correction)
                  {
                    ++result.corrections_tried;
                    if (correct_statically(cracks_stopped))
                      {
                        ++result.corrections_kept;
                        if (cracks_stopped)
                          ++result.arrested_corrections_kept;
                      }
                    else
                      wait *= 2;
                    next_correction += wait;
                  }
              }
            step(holding_speed());
            ++result.cycling_steps;
            const bool ratio_met =
              last_ratio < parameters.unbalanced_tolerance && on_target();
            if (ratio_met && parameters.platen_force_tolerance > 0.)
              last_platen_difference = platen_force_difference();
            if (ratio_met && (parameters.platen_force_tolerance == 0. ||
                              std::abs(last_platen_difference) <
                                parameters.platen_force_tolerance))
              break;
            if (give_up && result.cycling_steps % report_every == 0 &&
                give_up())
              {
                result.abandoned = true;
                return result;
              }
            if (result.cycling_steps % report_every == 0)
              progress([&]() {
                std::ostringstream out;
                out.precision(2);
                out << "cycling, " << result.cycling_steps << " cycles, "
                    << 1e3 * (current_time - cycling_start) << " of at most "
                    << 1e3 * parameters.max_cycling_time << " ms, "
                    << ratio_text() << " (to "
                    << parameters.unbalanced_tolerance << ")";
                if (ratio_met)
                  out << ", platen forces " << 100 * last_platen_difference
                      << " % apart (to "
                      << 100 * parameters.platen_force_tolerance << " %)";
                return out.str();
              });
          }
      // The state at the end: forces and history at the final u.
      model.assemble_and_commit(u);
      result.unbalanced_ratio        = last_ratio;
      result.platen_force_difference = platen_force_difference();
      result.equilibrated =
        last_ratio < parameters.unbalanced_tolerance && on_target() &&
        (!parameters.staged || parameters.platen_force_tolerance == 0. ||
         std::abs(result.platen_force_difference) <
           parameters.platen_force_tolerance);
      last_stage_equilibrated = result.equilibrated;
      return result;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::platen_force_difference() const
    {
      if (!model.has_platens())
        return 0.; // a user's supports: no two platens to compare
      const double top = model.top_reaction(), bottom = model.bottom_reaction();
      return top + bottom != 0 ? 2 * (top - bottom) / (top + bottom) : 0.;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::servo_speed(const double target) const
    {
      const double limit = 2 * parameters.platen_velocity;
      return std::clamp((target - last_lateral) * model.height() /
                          parameters.lateral_servo_time,
                        -limit,
                        limit);
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::hold_lateral_strain(const double pace)
    {
      AssertThrow(pace > 0, dealii::ExcMessage("the lateral pace must be > 0"));
      lateral_held   = true;
      lateral_pace   = pace;
      lateral_target = model.lateral_strain(u);
      last_lateral   = lateral_target;
    }

    template <int dim>
    bool
    ExplicitDynamics<dim>::holds_lateral_strain() const
    {
      return lateral_held;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::lateral_strain_target() const
    {
      return lateral_target;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::lateral_strain() const
    {
      return last_lateral;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::time() const
    {
      return current_time;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::mass_added_by_nodal_scaling() const
    {
      return added_mass_fraction;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::time_step() const
    {
      return dt;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::platen_displacement() const
    {
      return platen;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::kinetic_energy() const
    {
      return last_kinetic;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::damping_work() const
    {
      return damping_energy;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::unbalanced_ratio() const
    {
      return last_ratio;
    }

    template <int dim>
    const Model::VectorType &
    ExplicitDynamics<dim>::displacement() const
    {
      return u;
    }

    template <int dim>
    unsigned long
    ExplicitDynamics<dim>::n_steps() const
    {
      return steps;
    }

    template <int dim>
    const std::string &
    ExplicitDynamics<dim>::time_step_report() const
    {
      return report;
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::write_state(std::ostream &out) const
    {
      boost::archive::binary_oarchive archive(out);
      const std::vector<double>       displacement = Model::owned_entries(u),
                                v = Model::owned_entries(velocity);
      archive << displacement << v << dt << current_time << platen
              << damping_energy << last_ratio << last_kinetic << steps << report
              << last_stage_equilibrated << lateral_held << lateral_pace
              << lateral_target << last_lateral;
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::read_state(std::istream      &in,
                                      const std::string &source)
    {
      std::vector<double> displacement, v;
      try
        {
          boost::archive::binary_iarchive archive(in);
          archive >> displacement >> v >> dt >> current_time >> platen >>
            damping_energy >> last_ratio >> last_kinetic >> steps >> report >>
            last_stage_equilibrated >> lateral_held >> lateral_pace >>
            lateral_target >> last_lateral;
        }
      catch (const std::exception &error)
        {
          throw InputError("'" + source +
                           "' is not a readable solver state (truncated or "
                           "corrupt: " +
                           error.what() + ").");
        }
      Model::restore_owned_entries(displacement, u, source, "displacements");
      Model::restore_owned_entries(v, velocity, source, "velocities");
      model.set_platen_shortening(platen);
    }

    template class ExplicitDynamics<2>;
  } // namespace Solvers
} // namespace grainczm
