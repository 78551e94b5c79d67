#ifndef grainczm_run_time_left_h
#define grainczm_run_time_left_h

#include <optional>
#include <string>

namespace grainczm
{
  namespace Run
  {
    /// An estimate of a run's time left and what it is the time to.
    struct TimeLeft
    {
      double      seconds = -1.; ///< < 0: nothing to say yet
      std::string target;        ///< e.g. "to the final platen displacement"
    };

    /**
     * The time a run has left, from the steps of this session. Before the
     * peak it is the time to the final platen displacement at the session's
     * rate of travel; a run that may stop earlier (post-peak at a fraction
     * of the peak, or at a drop) says that this is a bound. Once the load
     * has fallen from this session's highest, the fall's own rate gives the
     * time to the post-peak stop, which is what a compression test to 50 %
     * post-peak needs. Once a peak is confirmed under the rule of the
     * displacement past it, the time to that rule's stop at the rate of
     * travel bounds it too.
     */
    class TimeLeftEstimate
    {
    public:
      /// @p stop_fraction: Run/Stop at fraction of peak stress (0: none);
      /// @p stops_at_drop: whether Run/Stop at drop is set.
      TimeLeftEstimate(const double start_displacement,
                       const double final_displacement,
                       const double stop_fraction,
                       const bool   stops_at_drop);

      /// The state after a step: platen displacement, load (any sign, any
      /// unit), the run's peak load so far, and this session's wall time.
      void
      record(const double displacement,
             const double load,
             const double peak_load,
             const double wall_time);

      /**
       * Under Run/Stop at displacement past the peak: the platen
       * displacement at which the run will stop, once its peak is
       * confirmed; std::nullopt while it is not (again, after a new peak).
       */
      void
      set_end_past_peak(const std::optional<double> &displacement);
      TimeLeft
      estimate() const;

    private:
      double start_displacement, final_displacement, stop_fraction;
      bool   stops_at_drop;
      double displacement = 0., load = 0., peak_load = 0., wall = 0.;
      bool   recorded = false;
      /// This session's highest load and when it was reached.
      double                session_highest = 0., wall_at_highest = 0.;
      std::optional<double> end_past_peak;
    };
  } // namespace Run
} // namespace grainczm

#endif
