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
     * It only counts: PathFollowing decides when a platen step has failed
     * after a relaxation and what a relaxation step is.
     */
    class ViscousLoading
    {
    public:
      /// @p first_spell relaxation steps in a first spell; 0: never.
      explicit ViscousLoading(const unsigned int first_spell);

      /// A platen step failed right after a relaxation: a spell starts.
      /// Returns its length (0 if viscous loading is off).
      unsigned int
      start_spell();

      /// Whether the next relaxation step loads (takes the
      /// error-controlled platen step).
      bool
      loading() const;

      /// A relaxation step was accepted. Returns whether it was one of a
      /// spell (then the relaxation may not end on it).
      bool
      relaxation_step_accepted();

      /// A platen step was accepted: the next spell is a first one.
      void
      platen_step_accepted();

    private:
      unsigned int first_spell;
      /// The length of the last spell since the last accepted platen step
      /// (0: none), and the steps left of the current one.
      unsigned int last_spell = 0, steps_left = 0;
    };
  } // namespace Solvers
} // namespace grainczm

#endif
