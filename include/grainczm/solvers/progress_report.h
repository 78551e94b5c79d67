#ifndef grainczm_solvers_progress_report_h
#define grainczm_solvers_progress_report_h

#include <functional>
#include <string>

namespace grainczm
{
  namespace Solvers
  {
    /**
     * How a solver tells the run's progress line where a long step is
     * (the driver supplies both; either may be empty). The text may only
     * use values every process already has: due() holds on process 0
     * alone, so nothing collective may be computed for it.
     */
    struct ProgressReport
    {
      /// Whether a text would be shown now (cheap; ask before building it).
      std::function<bool()> due;
      /// Shows where the step is ("moving, 4,000 of 13,538 time steps").
      std::function<void(const std::string &)> show;

      /// Calls show(@p text()) if due().
      template <typename TextFunction>
      void
      operator()(const TextFunction &text) const
      {
        if (due && show && due())
          show(text());
      }
    };
  } // namespace Solvers
} // namespace grainczm

#endif
