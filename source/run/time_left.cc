#include <grainczm/run/time_left.h>

#include <algorithm>
#include <cmath>

namespace grainczm
{
  namespace Run
  {
    TimeLeftEstimate::TimeLeftEstimate(const double start_displacement,
                                       const double final_displacement,
                                       const double stop_fraction,
                                       const bool   stops_at_drop)
        : start_displacement(start_displacement)
        , final_displacement(final_displacement)
        , stop_fraction(stop_fraction)
        , stops_at_drop(stops_at_drop)
    {}

    void
    TimeLeftEstimate::record(const double displacement,
                             const double load,
                             const double peak_load,
                             const double wall_time)
    {
      this->displacement = displacement;
      this->load         = std::abs(load);
      this->peak_load    = std::abs(peak_load);
      wall               = wall_time;
      if (!recorded || this->load >= session_highest)
        {
          session_highest = this->load;
          wall_at_highest = wall_time;
        }
      recorded = true;
    }

    void
    TimeLeftEstimate::set_end_past_peak(
      const std::optional<double> &displacement)
    {
      end_past_peak = displacement;
    }

    TimeLeft
    TimeLeftEstimate::estimate() const
    {
      TimeLeft     left;
      const double moved = std::abs(displacement - start_displacement),
                   to_go = std::abs(final_displacement - displacement);
      if (!recorded || moved <= 0 || wall <= 0)
        return left;
      left.seconds = wall * to_go / moved;
      left.target  = stop_fraction > 0 || stops_at_drop ?
                       "at most, to the final platen displacement" :
                       "to the final platen displacement";

      if (end_past_peak)
        {
          // Once confirmed beyond that displacement, the run stops now.
          const double direction =
            final_displacement >= start_displacement ? 1. : -1.;
          const double to_end =
            wall * std::max(0., direction * (*end_past_peak - displacement)) /
            moved;
          if (to_end < left.seconds)
            {
              left.seconds = to_end;
              left.target  = "at most, to the end past the confirmed peak";
            }
        }

      // Post-peak: the load's fall since this session's highest, extrapolated
      // to the stop. Only once the fall is clear (2 % of the peak), so that
      // the noise of a plateau does not give an estimate.
      const double stop_load = stop_fraction * peak_load,
                   fallen    = session_highest - load;
      if (stop_fraction > 0 && load > stop_load && fallen > 0.02 * peak_load &&
          wall > wall_at_highest)
        {
          const double rate    = fallen / (wall - wall_at_highest);
          const double to_stop = (load - stop_load) / rate;
          if (to_stop < left.seconds)
            {
              left.seconds = to_stop;
              left.target  = "to the post-peak stop at the fall so far";
            }
        }
      return left;
    }
  } // namespace Run
} // namespace grainczm
