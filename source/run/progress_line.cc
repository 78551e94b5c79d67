#include <grainczm/base/exceptions.h>
#include <grainczm/run/progress_line.h>

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdlib>
#include <ostream>

namespace grainczm
{
  namespace Run
  {
    namespace
    {
      /// Columns of the terminal on standard output (80 if unknown).
      unsigned int
      terminal_width()
      {
        winsize size{};
        if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
          return size.ws_col;
        return 80;
      }
    } // namespace

    ProgressLine::Mode
    ProgressLine::mode_of(const std::string &name)
    {
      if (name == "auto")
        {
          // mpirun gives its processes a pseudo-terminal whatever its own
          // output is (a file, a pipe): under a launcher, plain lines.
          const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") ||
                                std::getenv("PMI_RANK") ||
                                std::getenv("PMIX_RANK");
          return isatty(STDOUT_FILENO) && !launched ? Mode::terminal :
                                                      Mode::lines;
        }
      if (name == "terminal")
        return Mode::terminal;
      if (name == "lines")
        return Mode::lines;
      if (name == "off")
        return Mode::off;
      throw InputError("Run/Progress = '" + name +
                       "': allowed are auto, terminal, lines and off.");
    }

    ProgressLine::ProgressLine(const Mode         mode,
                               const std::string &prefix,
                               const double       interval,
                               std::ostream      &out)
        : mode(mode)
        , prefix(prefix.empty() ? prefix : prefix + ": ")
        , interval(interval)
        , out(out)
    {}

    bool
    ProgressLine::due() const
    {
      if (mode == Mode::off)
        return false;
      if (!started)
        return true;
      // A terminal line follows the run closely; plain lines are rationed.
      const double wait = mode == Mode::terminal ? 0.25 : interval;
      return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                           last)
               .count() >= wait;
    }

    void
    ProgressLine::show(const std::string &text)
    {
      if (!due())
        return;
      started          = true;
      last             = std::chrono::steady_clock::now();
      std::string line = prefix + text;
      if (mode == Mode::terminal)
        {
          // A line longer than the terminal would wrap, and the carriage
          // return would then rewrite only its last part.
          const unsigned int width = terminal_width();
          if (line.size() >= width)
            line = line.substr(0, width - 1);
          out << "\r\033[K" << line << std::flush;
          showing = true;
        }
      else
        out << line + "\n" << std::flush; // one write: no interleaving
    }

    void
    ProgressLine::clear()
    {
      if (showing)
        {
          out << "\r\033[K";
          showing = false;
        }
    }
  } // namespace Run
} // namespace grainczm
