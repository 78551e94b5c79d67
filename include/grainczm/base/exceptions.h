#ifndef grainczm_base_exceptions_h
#define grainczm_base_exceptions_h

#include <stdexcept>
#include <string>

namespace grainczm
{
  /**
   * Bad user input: a parameter, a file or a geometry that cannot be used.
   * The message names the parameter or file and what is allowed; main()
   * prints it without a stack trace and exits with status 1.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
        : std::runtime_error(message)
    {}
  };

  /**
   * A run whose state is no longer a solution: a non-finite value, or an
   * integration that has gone unstable. The message names what failed,
   * where, and the last checkpoint to go on from; main() prints it and
   * exits with status 3. Nothing of the faulty step is recorded.
   */
  class NumericalFault : public std::runtime_error
  {
  public:
    explicit NumericalFault(const std::string &message)
        : std::runtime_error(message)
    {}
  };

  /**
   * A run stopped by SIGINT, SIGTERM or SIGUSR1 after its current step,
   * with a checkpoint written; the message says how to go on. main()
   * prints it and exits with status 128 + the signal's number.
   */
  class Interrupted : public std::runtime_error
  {
  public:
    Interrupted(const int signal, const std::string &message)
        : std::runtime_error(message)
        , signal(signal)
    {}
    int signal;
  };
} // namespace grainczm

#endif
