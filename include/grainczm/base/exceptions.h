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
} // namespace grainczm

#endif
