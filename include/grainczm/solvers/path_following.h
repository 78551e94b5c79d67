#ifndef grainczm_solvers_path_following_h
#define grainczm_solvers_path_following_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <grainczm/model/grain_model.h>
#include <grainczm/solvers/impl_ex_relaxation.h>
#include <grainczm/solvers/newton.h>
#include <grainczm/solvers/viscous_loading.h>

#include <iosfwd>
#include <sstream>
#include <string>

namespace grainczm
{
  namespace Solvers
  {
    /**
     * Subsection "Path following": which constraint closes the equilibrium
     * equations r(a, lambda) = 0, lambda being the top platen's shortening,
     * and how its increment adapts (doc/path_following.md).
     */
    struct PathFollowingParameters
    {
      enum class Constraint
      {
        displacement, ///< lambda prescribed step by step
        dissipation,  ///< energy dissipated per step prescribed
        crisfield,    ///< |Delta a| prescribed (cylindrical arc length)
        automatic,    ///< displacement, dissipation once cracking starts
        jump,         ///< the opening or sliding across a named curve
        /// The mean lateral strain (not a parameter value: IMPL-EX's steps
        /// under Step control = lateral strain once the specimen dilates).
        lateral_strain
      } constraint = Constraint::displacement;
      /// IMPL-EX: what a step prescribes. platen: the platen's motion;
      /// lateral strain: the platen's, until a step widens the specimen
      /// lateral_control_dilation_onset (stepper.h) times as fast as the
      /// first one did or cracks run at the shortest platen step, then the
      /// specimen's mean lateral strain, the platen free to go back (a
      /// class II post-peak; as Explicit/Stage control).
      enum class StepControl
      {
        platen,
        lateral_strain
      } step_control = StepControl::platen;
      /// Jump control: the named curve, opening (else sliding), and the
      /// increment of its mean jump per step [m] (the largest; it shrinks
      /// where Newton needs more iterations, down to a thousandth).
      std::string controlled_curve;
      bool        controlled_opening = true;
      double      jump_increment     = 0.;
      /// Automatic: switch to dissipation control after a displacement step
      /// that dissipates more than this fraction of the work done in it.
      double switch_fraction = 0.01;
      /// First dissipation increment [J/m]; 0: that of the switching step.
      double initial_dissipation = 0.;
      /// Bounds of the dissipation increment [J/m]; 0: 1e-3 and 10 times
      /// the first one.
      double minimum_dissipation = 0., maximum_dissipation = 0.;
      /// Crisfield: arc length [m]; 0: the norm of the first step.
      double arc_length = 0.;
      /// Newton iterations a step should take; the increment adapts as
      /// Delta tau *= 0.5^((n - n_opt) / 4).
      unsigned int optimal_iterations = 5;
      /// A dissipation step whose platen motion exceeds this many
      /// displacement increments asks for a jump (elastic unloading or
      /// reloading): it is rejected and the step is taken under
      /// displacement control.
      double maximum_jump = 10.;
      /// A displacement step that drops the axial force by more than this
      /// fraction of the peak force has jumped over a snap-back to another
      /// branch of equilibrium: it counts as failed.
      double maximum_load_drop = 0.1;
      /// Converged when |dissipation - Delta tau| < this x Delta tau.
      double constraint_tolerance = 1e-6;
      /// How the interface damage is integrated in a step: implicitly (the
      /// law itself), or IMPL-EX: held at its extrapolation from the last
      /// step, then updated implicitly once the step has converged
      /// (doc/path_following.md). IMPL-EX needs displacement control.
      enum class DamageIntegration
      {
        implicit,
        impl_ex
      } damage_integration = DamageIntegration::implicit;
      /// IMPL-EX: the error a step may make at a point whose damage grows,
      /// max(damage increment, |held - implicit traction| / strength); the
      /// platen step shrinks after steps that exceed it and grows (at most
      /// doubling) after those that stay below [-].
      double target_step_error = 0.05;
      /// IMPL-EX: the smallest platen step, as a fraction of the nominal
      /// one [-].
      double minimum_step_fraction = 1e-3;
      /// IMPL-EX: the first relaxation factor, the dashpots' stiffness over
      /// the interfaces' (ImplExRelaxation), of the
      /// relaxation steps taken where no platen step finds an equilibrium
      /// within the error; 0: none, the run stops there [-].
      double relaxation_factor = 1.;
      /// IMPL-EX: relaxation ends once the dashpots carry less than this
      /// fraction of the reactions (GrainModel::relaxation_imbalance()).
      double relaxation_tolerance = 1e-4;
      /// IMPL-EX: relaxation steps that take the error-controlled platen
      /// step after a platen step fails right after a relaxation (doubled
      /// at each recurrence), while the dashpots carry at most
      /// viscous_loading_imbalance of the reactions; 0: none, the run stops
      /// there (doc/path_following.md) [-].
      unsigned int viscous_loading_steps = 20;
      /// IMPL-EX, viscous loading: a step of a spell moves the platen by
      /// the error-controlled step only while the dashpots carry at most
      /// this fraction of the reactions, and is redone shorter where they
      /// carry more than twice it afterwards; otherwise the platen waits
      /// (the shortest step) while they relax, as an explicit stage cycles
      /// before the platen moves on. 0: no bound (the overstressing rule
      /// that lets the dashpots carry the sliding boundaries) [-].
      double viscous_loading_imbalance = 1e-3;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    const char *
    to_string(PathFollowingParameters::Constraint constraint);

    /// One accepted (or finally failed) step of PathFollowing.
    struct PathStep
    {
      bool converged = false;
      /// The constraint the step was solved with (never automatic).
      PathFollowingParameters::Constraint constraint =
        PathFollowingParameters::Constraint::displacement;
      double load_factor    = 0.; ///< lambda after the step [m]
      double load_increment = 0.; ///< its change in the step [m]
      /// The prescribed increment: Delta lambda [m], Delta tau [J/m] or
      /// Delta l [m], by constraint.
      double path_increment = 0.;
      double dissipation    = 0.; ///< dissipated in the step [J/m]
      /// Energy released in the step (the dissipation constraint's
      /// quantity, GrainModel::trial_energy_release()) [J/m].
      double       energy_release    = 0.;
      unsigned int iterations        = 0; ///< Newton, of the accepted try
      unsigned int linear_iterations = 0;
      /// IMPL-EX: the step's error (GrainModel::update_damage_implicitly()).
      double step_error = 0.;
      /// A relaxation step: its dashpots' factor (0 for a plain step), the
      /// fraction of the reactions they carry at its end, and the energy
      /// they dissipated in it [J/m].
      double relaxation_factor      = 0.;
      double imbalance              = 0.;
      double relaxation_dissipation = 0.;
      /// Switches and cut-backs, one line each, for the log.
      std::string notes;
    };

    /**
     * Implicit path following on a GrainModel: each step solves
     * r(a, lambda) = 0 together with the constraint in force by a bordered
     * Newton iteration (two right-hand sides, r and f-hat = dr/dlambda, on
     * one factorization), commits the model, and adapts the next
     * increment. Under automatic control it starts with displacement
     * control, switches to dissipation control once the interfaces
     * dissipate, and back when the dissipation constraint cannot be met or
     * would make the platens jump.
     */
    template <int dim>
    class PathFollowing
    {
    public:
      /// @p displacement_increment: the platen step of displacement control
      /// [m] (its sign sets the loading direction).
      PathFollowing(Model::GrainModel<dim>        &model,
                    const NewtonParameters        &newton,
                    const PathFollowingParameters &parameters,
                    const double                   displacement_increment,
                    const unsigned int             max_cut_backs);
      /// Hands the model back to the law alone.
      ~PathFollowing();
      PathFollowing(const PathFollowing &) = delete;
      PathFollowing &
      operator=(const PathFollowing &) = delete;

      /// Finds and commits the next equilibrium state; @p u is the
      /// committed displacement (updated on success).
      PathStep
      advance(Model::VectorType &u, dealii::TimerOutput *timer = nullptr);

      /// The platen step of displacement control from now on [m].
      void
      set_displacement_increment(const double increment);

      /// The platen shortening of the last accepted step [m].
      double
      load_factor() const;
      /// Jump control: the controlled jump in the committed state @p u [m]
      /// (0 under other constraints).
      double
      controlled_jump(const Model::VectorType &u) const;
      /// What the dashpots of the relaxation steps dissipated so far [J/m].
      double
      relaxation_dissipation() const;
      /// Whether the steps now prescribe the lateral strain (Step control
      /// = lateral strain, after the switch).
      bool
      holds_lateral_strain() const;
      /// Step control = lateral strain: switches to lateral steps now, a
      /// nominal step prescribing @p pace times a nominal platen step's
      /// axial strain (a run switches by itself once the specimen dilates;
      /// this is for a test of the constraint on an elastic specimen).
      void
      hold_lateral_strain(const double pace);

      /**
       * The solver's state for a checkpoint (with the model's,
       * GrainModel::write_state()): this process's entries of the committed
       * displacement @p u and of the last increment (the predictor), the
       * platen position, the constraint in force and its increments, the
       * IMPL-EX step fraction and relaxation factor, the viscous loading's
       * count and the reactions so far. A run resumed from it takes the
       * same steps as the run that wrote it (on one process with the
       * direct solver: MUMPS on several schedules its work dynamically and
       * is not bitwise repeatable; the iterative solver rebuilds its
       * preconditioner on resuming).
       */
      void
      write_state(std::ostream &out, const Model::VectorType &u) const;
      /// Restores what write_state() wrote, @p u among it; throws
      /// InputError naming @p source if it does not fit this model.
      void
      read_state(std::istream      &in,
                 const std::string &source,
                 Model::VectorType &u);


    private:
      using Constraint = PathFollowingParameters::Constraint;

      /// advance() without the bookkeeping of what all steps sum up.
      PathStep
      advance_step(Model::VectorType &u, dealii::TimerOutput *timer);
      /// write_state() and read_state() in one (boost serialization).
      template <class Archive>
      void
      transfer_state(Archive &archive);

      /// Newton under displacement control to lambda + @p increment; why it
      /// failed, or empty.
      /// (IMPL-EX: the damage extrapolated by @p extrapolation_ratio times
      /// the last step's increment; negative: by the ratio of this
      /// platen step to the last one.)
      std::string
      solve_displacement(Model::VectorType   &trial,
                         const double         increment,
                         PathStep            &step,
                         dealii::TimerOutput *timer,
                         const double         extrapolation_ratio = -1.);

      /// IMPL-EX under lateral control: bordered Newton with the damage held
      /// (extrapolated by @p extrapolation_ratio; negative: by the ratio of
      /// this lateral increment to the last one) to the lateral strain of
      /// u plus @p increment, starting from @p predictor_scale times the
      /// last increment (negative: the ratio of the increments); why it
      /// failed, or empty.
      std::string
      solve_lateral(const Model::VectorType &u,
                    Model::VectorType       &trial,
                    const double             increment,
                    PathStep                &step,
                    dealii::TimerOutput     *timer,
                    const double             extrapolation_ratio = -1.,
                    const double             predictor_scale     = -1.);
      /// solve_displacement() or solve_lateral(), by the control in force;
      /// @p increment of the platen or of the lateral strain.
      std::string
      solve_impl_ex(const Model::VectorType &u,
                    Model::VectorType       &trial,
                    const double             increment,
                    PathStep                &step,
                    dealii::TimerOutput     *timer,
                    const double             extrapolation_ratio = -1.);
      /// IMPL-EX: the nominal increment of a step under the control in
      /// force, the platen's [m] or the lateral strain's [-].
      double
      nominal_increment() const;
      /// IMPL-EX: the constraint its steps are solved with now.
      Constraint
      impl_ex_constraint() const;
      /// Step control = lateral strain: after an accepted platen step,
      /// whether the specimen now dilates (see StepControl); switches.
      void
      watch_dilation(const PathStep &step, std::ostringstream &notes);
      /// Switches to lateral control with the pace measured so far.
      void
      hold_lateral_strain(std::ostringstream &notes, const std::string &why);

      /// One step under IMPL-EX: a platen step whose length the step error
      /// controls, or, where none finds an equilibrium within the error, a
      /// relaxation step.
      PathStep
      advance_impl_ex(Model::VectorType &u, dealii::TimerOutput *timer);

      /**
       * A relaxation step with dashpots beside the interface law
       * (ImplExRelaxation): the `first` of a relaxation takes the shortest
       * platen step, the others hold the platen; the dashpots are stiffer
       * until the step converges within the error, softer after steps
       * that stay below it. Relaxation ends when the dashpots carry less
       * than Relaxation tolerance of the reactions: the state is then a
       * static equilibrium of the law alone.
       *
       * Viscous loading: where a platen step fails right after a
       * relaxation ended (the state is in equilibrium, but a mechanism of
       * sliding blocks leaves Newton no equilibrium a platen step further
       * without the dashpots), the next `Relaxation steps with loading`
       * relaxation steps take the error-controlled platen step instead of
       * the shortest, twice as many at each recurrence before a platen
       * step succeeds; as the explicit solver moves its platen on in the
       * next stage when the cycling did not reach equilibrium. Within a
       * spell the platen waits while the dashpots
       * carry more than Viscous loading imbalance of the reactions, and a
       * loading step that leaves them more than twice it is redone shorter
       * (ViscousLoading), so that the dashpots carry little of the load
       * while the specimen is reloaded.
       */
      PathStep
      relax(Model::VectorType   &u,
            std::ostringstream  &notes,
            dealii::TimerOutput *timer,
            const bool           first);

      /// Bordered Newton under the dissipation, jump, lateral strain or
      /// Crisfield constraint, from @p trial and the committed load plus
      /// @p load_predictor.
      bool
      solve_bordered(const Model::VectorType &u,
                     Model::VectorType       &trial,
                     const Constraint         constraint,
                     const double             target,
                     PathStep                &step,
                     dealii::TimerOutput     *timer,
                     const double             load_predictor = 0.);

      /// Sets the first dissipation increment and its bounds.
      void
      start_dissipation_control(const double first);

      /// Commits a converged trial state and records the step.
      void
      accept(Model::VectorType       &u,
             const Model::VectorType &trial,
             PathStep                &step);

      Model::GrainModel<dim> &model;
      /// IMPL-EX's held damage and relaxation's dashpots, which the model's
      /// assembly asks at every interface point.
      ImplExRelaxation<dim>   point_integration;
      NewtonParameters        newton_parameters;
      PathFollowingParameters parameters;
      Newton<dim>             newton;
      LinearSolver            linear;
      double                  displacement_increment;
      unsigned int            max_cut_backs;

      Constraint active;
      double     lambda = 0.; ///< committed platen shortening [m]
      double     dissipation_increment = 0., minimum_dissipation = 0.,
             maximum_dissipation = 0.;
      double arc_length          = 0.;
      /// Jump control: the functional c (c.u the controlled jump) and the
      /// increment of the next step [m].
      Model::VectorType jump_functional;
      double            jump_target = 0.;
      /// Step control = lateral strain: the mean lateral strain as a linear
      /// functional (empty without sides: a disc stays under platen
      /// control), the first platen step's lateral over axial strain (the
      /// pace), whether the steps hold it now, and the nominal lateral
      /// increment of a step (the pace times a nominal platen step's axial
      /// strain).
      Model::VectorType lateral_functional;
      bool              lateral_control = false;
      double            lateral_pace    = 0.;
      bool              holds_lateral   = false;
      double            lateral_nominal = 0.;
      /// Last accepted increment of u and of lambda (the predictor).
      Model::VectorType last_increment;
      double            last_load_increment = 0.;
      Constraint        last_constraint     = Constraint::displacement;
      /// IMPL-EX: the platen step as a fraction of the nominal one.
      double step_fraction = 1.;
      /// IMPL-EX: the relaxation factor in force (0: not relaxing), and
      /// that of the last accepted step (0: a platen step).
      double relaxation_factor = 0.;
      double last_relaxation   = 0.;
      /// IMPL-EX: the dashpots' share of the reactions after the last
      /// accepted step (GrainModel::relaxation_imbalance()).
      double last_imbalance = 0.;
      /// IMPL-EX: the spells of relaxation steps whose platen step is the
      /// error-controlled one instead of the shortest (see relax()).
      ViscousLoading viscous_loading;
      double         committed_reaction = 0.;
      double         peak_reaction      = 0.;
      unsigned int   n_accepted         = 0;
      /// Summed over the accepted steps [J/m].
      double relaxation_work = 0.;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
