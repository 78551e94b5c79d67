#ifndef grainczm_run_progress_line_h
#define grainczm_run_progress_line_h

#include <chrono>
#include <iosfwd>
#include <string>

namespace grainczm
{
  namespace Run
  {
    /**
     * Where a run is, between its log lines: on a terminal one line that
     * is rewritten in place; elsewhere (CI, a file, tests of a suite run
     * side by side) plain lines, at most one every few seconds.
     */
    class ProgressLine
    {
    public:
      enum class Mode
      {
        off,
        terminal, ///< rewritten in place, at most a few times a second
        lines     ///< one plain line per interval
      };

      /// @p mode as Run/Progress names it (auto|terminal|lines|off); auto
      /// is terminal if standard output is one and no MPI launcher started
      /// the process, lines otherwise. An unknown name is an InputError.
      static Mode
      mode_of(const std::string &name);

      /// @p prefix starts every line (the test of a suite, or empty);
      /// @p interval: seconds between plain lines.
      ProgressLine(const Mode         mode,
                   const std::string &prefix,
                   const double       interval,
                   std::ostream      &out);

      /// Whether show() would print now.
      bool
      due() const;
      /// Shows @p text if due(): rewrites the terminal line (cut to the
      /// terminal's width), or prints a plain line.
      void
      show(const std::string &text);
      /// Erases a terminal line that is showing, so that other output
      /// starts at the beginning of a clean line.
      void
      clear();

    private:
      Mode                                  mode;
      std::string                           prefix;
      double                                interval;
      std::ostream                         &out;
      bool                                  showing = false;
      bool                                  started = false;
      std::chrono::steady_clock::time_point last;
    };
  } // namespace Run
} // namespace grainczm

#endif
