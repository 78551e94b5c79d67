#ifndef grainczm_run_log_h
#define grainczm_run_log_h

#include <filesystem>
#include <fstream>
#include <iostream>

namespace grainczm
{
  namespace Run
  {
    /// Writes to the console and to log.txt, on process 0 only.
    class Log
    {
    public:
      /// @p active: this process writes (process 0); @p console: echo to
      /// standard output too (not when tests of a suite run side by side,
      /// whose lines would interleave); @p append: go on with the file.
      Log(const std::filesystem::path &file,
          const bool                   active,
          const bool                   console,
          const bool                   append)
          : active(active)
          , console(console)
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
              std::cout << value;
            file << value;
          }
        return *this;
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
      std::ofstream file;
    };
  } // namespace Run
} // namespace grainczm

#endif
