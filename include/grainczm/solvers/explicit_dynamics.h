#ifndef grainczm_solvers_explicit_dynamics_h
#define grainczm_solvers_explicit_dynamics_h

#include <deal.II/base/parameter_handler.h>

#include <grainczm/model/grain_model.h>
#include <grainczm/solvers/progress_report.h>

#include <array>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Solvers
  {
    template <int dim>
    class StaticCorrection;

    /// Subsection "Explicit": the damped central-difference solver.
    struct ExplicitParameters
    {
      /// Delta t = safety x 2 / omega_max (Gershgorin bound) [-].
      double time_step_safety = 0.8;
      /// A prescribed Delta t [s]; 0: the computed stable one.
      double prescribed_time_step = 0.;
      /// Steps between re-estimates of the stable Delta t (Bandis
      /// stiffening, contact) [-].
      unsigned int time_step_update_interval = 200;
      enum class Damping
      {
        local,   ///< Cundall's non-viscous: -alpha |F| sign(v)
        viscous, ///< mass proportional: -c m v
        none
      } damping              = Damping::local;
      double local_damping   = 0.8; ///< alpha [-]
      double viscous_damping = 0.;  ///< c [1/s]
      double mass_scaling    = 1.;  ///< densities multiplied by [-]
      double nodal_mass_scaling =
        0.5;                         ///< target step over the median DoF's [-]
      double platen_velocity = 0.02; ///< [m/s]
      bool   staged          = true; ///< stop and cycle after each stage
      /// Stages hold the lateral strain once the specimen dilates.
      bool lateral_control = false;
      /// The platen servo's time constant under lateral control [s].
      double lateral_servo_time   = 5e-5;
      double unbalanced_tolerance = 1e-5; ///< mean unbalanced-force ratio
      /// Simulated time a stage may cycle with the platens stopped [s].
      double max_cycling_time = 3.6e-3;
      /// A stage ends only once the top and bottom platen forces differ by
      /// less than this fraction of their mean too (0: not checked) [-].
      double platen_force_tolerance = 0.01;
      /// Halvings of a stage that falls from the peak [-]; 0: none.
      unsigned int peak_refinements = 0;
      /// The fall within such a stage, of its starting stress [-].
      double peak_drop = 0.05;
      /// Newton steps toward a stage's equilibrium while it cycles
      /// (StaticCorrection).
      bool static_corrections = true;
      /// Cycles between two of them (doubled after one not kept) [-].
      unsigned int correction_interval = 1000;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// What one stage did.
    struct StageResult
    {
      unsigned int moving_steps = 0, cycling_steps = 0;
      bool         equilibrated     = false; ///< ratio below the tolerance
      double       unbalanced_ratio = 0.;
      /// (top - bottom) / their mean at the stage's end [-].
      double platen_force_difference = 0.;
      /// give_up() said so: the stage did not finish.
      bool abandoned = false;
      /// Static corrections tried and kept.
      unsigned int corrections_tried = 0, corrections_kept = 0;
      /// Of those kept, the ones taken once the cracks had stopped, which
      /// may unload softening points.
      unsigned int arrested_corrections_kept = 0;
    };

    /**
     * Central-difference (leapfrog) integration of M a = f_ext - f_int(u)
     * with a lumped mass, the interface law with its history committed
     * every step, and quasi-static control by damping: the DEM way of the
     * seed (section 5), on the same GrainModel as the implicit solver.
     * The platens move at a constant velocity for a stage, then stop while
     * the model is cycled until the mean unbalanced-force ratio (the mean
     * |f_ext - f_int| over the free DoFs divided by the mean force the
     * platens apply per loaded DoF) falls below the tolerance (staged
     * loading); or they move all the time (continuous).
     */
    template <int dim>
    class ExplicitDynamics
    {
    public:
      ExplicitDynamics(Model::GrainModel<dim>   &model,
                       const ExplicitParameters &parameters);
      ~ExplicitDynamics();

      /// The largest stable step of central differences for the highest
      /// frequency squared @p omega_max_squared: 2 / omega_max, and with
      /// local damping of coefficient @p alpha 2 / (omega_max sqrt(1 +
      /// alpha)), since the damping stiffens every deceleration by 1 + alpha.
      static double
      stable_step(const double omega_max_squared,
                  const bool   local_damping,
                  const double alpha);

      /// Moves the platens by @p increment (at the platen velocity, then
      /// cycles if staged), telling @p progress how far it has got. While
      /// cycling it asks @p give_up now and then (collectively) whether the
      /// stage is not worth finishing; then it returns at once, abandoned.
      StageResult
      run_stage(const double                 increment,
                const ProgressReport        &progress = ProgressReport(),
                const std::function<bool()> &give_up  = {});

      /**
       * From now on the stages hold the lateral strain instead of the
       * platen: run_stage(increment) raises the target lateral strain,
       * starting from the present one, by @p pace x increment / height
       * (with pace the elastic d epsilon_l / d epsilon_a, as far as a
       * platen stage widens the elastic specimen), over the moving steps
       * of a platen stage, and holds it while the model cycles; each step
       * the platen moves at (target - lateral strain) x height /
       * Explicit/Lateral servo time, at most at twice the platen velocity
       * either way. The stage ends once the
       * target is met to 1 % of its increment besides the usual tests.
       * No static corrections then. Collective.
       */
      void
      hold_lateral_strain(const double pace);
      bool
      holds_lateral_strain() const;
      /// The target lateral strain under lateral control [-].
      double
      lateral_strain_target() const;
      /// The mean lateral strain of the last step under lateral control [-].
      double
      lateral_strain() const;

      double
      time() const;
      double
      time_step() const;
      /// The mass that Nodal mass scaling added, over the specimen's [-].
      double
      mass_added_by_nodal_scaling() const;
      double
      platen_displacement() const;
      double
      kinetic_energy() const;
      /// Energy taken out by the damping so far [J/m].
      double
      damping_work() const;
      /// Mean unbalanced-force ratio of the last step [-].
      double
      unbalanced_ratio() const;
      const Model::VectorType &
      displacement() const;
      unsigned long
      n_steps() const;
      /// How Delta t was chosen (for the log).
      const std::string &
      time_step_report() const;

      /**
       * The solver's state for a checkpoint (with the model's,
       * GrainModel::write_state()): this process's displacements and
       * velocities, Delta t, time, platen position, damping work, the last
       * step's figures and the step count. A run resumed from it continues
       * exactly as the run that wrote it would have.
       */
      void
      write_state(std::ostream &out) const;
      /// Restores what write_state() wrote; throws InputError naming
      /// @p source if it does not fit this model.
      void
      read_state(std::istream &in, const std::string &source);

    private:
      /// One central-difference step with the platens moving at @p speed.
      void
      step(const double speed);
      /// The platen speed the lateral servo asks for, toward @p target.
      double
      servo_speed(const double target) const;
      void
      update_time_step();
      void
      scale_nodal_masses();
      /// One static correction (StaticCorrection::try_step(), which may
      /// unload softening points if @p may_unload); if it is
      /// kept, the velocities are zeroed, its energy is booked as damping
      /// and Delta t is estimated anew. Returns whether it was kept
      /// (collective).
      bool
      correct_statically(const bool may_unload);
      /// After static steps that took the specimen to a state at rest:
      /// zeroes the motion, books the energy released since
      /// @p balance_before (the balance's error then) as damping, sets the
      /// ratio to @p ratio and estimates Delta t anew.
      void
      settle_after_static_steps(const double balance_before,
                                const double ratio);
      /// External work less the energies held and damped (committed).
      double
      energy_balance() const;
      /// The mean unbalanced-force ratio from the global sums of |f| over
      /// the free DoFs, of the boundary forces' magnitudes and of the
      /// loaded DoFs.
      double
      ratio_of_sums(const double unbalanced,
                    const double boundary,
                    const double loaded) const;
      /// The mean unbalanced-force ratio of the last assemble() (collective).
      double
      assembled_unbalanced_ratio() const;
      /// (top - bottom platen force) / their mean; 0 without load.
      /// Collective.
      double
      platen_force_difference() const;

      Model::GrainModel<dim> &model;
      ExplicitParameters      parameters;
      Model::VectorType       u, velocity, mass;
      /// Per local entry: 1 if free, 0 if prescribed; and the free
      /// entries' inverse mass (0 on prescribed ones).
      std::vector<double> free_mask, free_inverse_mass;
      /// Free DoFs over all processes.
      double n_free = 0;
      double dt, current_time = 0, platen = 0, damping_energy = 0;
      double last_ratio = 1., last_kinetic = 0.;
      /// platen_force_difference() at the last cycle that checked it.
      double        last_platen_difference    = 0.;
      double        initial_frequency_squared = 0.;
      double        added_mass_fraction       = 0.;
      unsigned long steps                     = 0;
      std::string   report, mass_report;
      /// Velocity and displacement of each platen spring's DoF before the
      /// step (scratch of step()).
      std::vector<std::array<double, 2>> spring_start;
      /// The static corrections; nullptr if they are off.
      std::unique_ptr<StaticCorrection<dim>> corrector;
      /// Whether the last stage ended in equilibrium: only then may the
      /// next one be corrected statically.
      bool last_stage_equilibrated = true;
      /// The lateral strain as (local entry, weight) pairs of this process.
      std::vector<std::pair<unsigned int, double>> lateral_weights;
      /// Lateral control: on, the target, the last step's lateral strain.
      bool   lateral_held = false;
      double lateral_pace = 1., lateral_target = 0., last_lateral = 0.;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
