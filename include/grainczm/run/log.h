#ifndef grainczm_run_log_h
#define grainczm_run_log_h

#include <grainczm/run/progress_line.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace grainczm
{
  namespace Run
  {
    /// Writes to the console and to log.txt, on process 0 only, and keeps
    /// the progress line (console only) out of the way of both.
    class Log
    {
    public:
      /// @p active: this process writes (process 0); @p console: echo to
      /// standard output too (not when tests of a suite run side by side,
      /// whose lines would interleave); @p append: go on with the file.
      Log(const std::filesystem::path &file,
          const bool                   active,
          const bool                   console,
          const bool                   append,
          const ProgressLine::Mode     progress_mode = ProgressLine::Mode::off,
          const std::string           &progress_prefix   = "",
          const double                 progress_interval = 10.)
          : active(active)
          , console(console)
          , progress_line(progress_mode,
                          progress_prefix,
                          progress_interval,
                          std::cout)
      {
        if (active)
          this->file.open(file, append ? std::ios::app : std::ios::out);
      }

      template <typename T>
      Log &
      operator<<(const T &value)
      {
        if (active)
          {
            if (console)
              {
                progress_line.clear();
                std::cout << value;
              }
            file << value;
          }
        return *this;
      }

      /// Whether progress() would show anything now (cheap).
      bool
      progress_due() const
      {
        return active && progress_line.due();
      }

      /// Where the run is, on the console only (ProgressLine).
      void
      progress(const std::string &text)
      {
        if (active)
          progress_line.show(text);
      }

      void
      flush()
      {
        if (active)
          {
            std::cout.flush();
            file.flush();
          }
      }

    private:
      bool          active;
      bool          console;
      ProgressLine  progress_line;
      std::ofstream file;
    };
  } // namespace Run
} // namespace grainczm

#endif
