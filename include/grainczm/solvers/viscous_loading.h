#ifndef grainczm_solvers_viscous_loading_h
#define grainczm_solvers_viscous_loading_h

namespace grainczm
{
  namespace Solvers
  {
    /**
     * The bookkeeping of IMPL-EX's viscous loading (doc/path_following.md):
     * where a platen step fails right after a relaxation ended, a spell of
     * relaxation steps follows whose platen step is the error-controlled one
     * instead of the shortest, the dashpots still on. A spell that recurs
     * before a platen step succeeds is twice as long as the one before (the
     * sliding blocks need more travel to lock again); an accepted platen
     * step makes the next spell a first one again.
     *
     * Within a spell the platen moves on only while the dashpots carry no
     * more than a bound on their share of the reactions; otherwise it waits
     * (the shortest step) until they have relaxed, as an explicit stage
     * cycles at a stopped platen before the next one. Without that bound the
     * dashpots held the sliding boundaries and the specimen reloaded almost
     * elastically, far above the explicit peak.
     * Only the steps that moved the platen count towards a spell's length.
     *
     * It only counts and compares: PathFollowing decides when a platen step
     * has failed after a relaxation and what a relaxation step is.
     */
    class ViscousLoading
    {
    public:
      /// @p first_spell platen-moving relaxation steps in a first spell
      /// (0: never); @p imbalance_bound the dashpots' largest share of the
      /// reactions at which the platen moves on (0: no bound).
      ViscousLoading(const unsigned int first_spell,
                     const double       imbalance_bound);

      /// A platen step failed right after a relaxation: a spell starts.
      /// Returns its length (0 if viscous loading is off).
      unsigned int
      start_spell();

      /// Whether a spell is on (its steps never end the relaxation).
      bool
      in_spell() const;

      /// Whether the next relaxation step moves the platen by the
      /// error-controlled step: in a spell, while the dashpots of the last
      /// step carried at most the bound (@p last_imbalance).
      bool
      loading(const double last_imbalance) const;

      /// For a platen-moving step of @p step after which the dashpots carry
      /// @p imbalance: the shorter step to redo it with where that is more
      /// than twice the bound (by bound / imbalance, within 0.1 and 0.5, not
      /// below @p shortest), 0 where the step stands.
      double
      shorter_step(const double step,
                   const double imbalance,
                   const double shortest) const;

      /// A relaxation step was accepted; @p moved_platen: it was a loading
      /// one, which counts towards the spell.
      void
      relaxation_step_accepted(const bool moved_platen);

      /// A platen step was accepted: the next spell is a first one.
      void
      platen_step_accepted();

      /// Checkpoints (boost serialization): the count, not the parameters.
      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &last_spell &steps_left;
      }

    private:
      unsigned int first_spell;
      double       imbalance_bound;
      /// The length of the last spell since the last accepted platen step
      /// (0: none), and the platen-moving steps left of the current one.
      unsigned int last_spell = 0, steps_left = 0;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
