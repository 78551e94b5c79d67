#ifndef grainczm_base_output_directory_h
#define grainczm_base_output_directory_h

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <string>

namespace grainczm
{
  /// Creates @p directory (InputError naming the prm @p entry if it cannot)
  /// and writes the full resolved parameters.prm into it, as ASPECT does.
  std::filesystem::path
  prepare_output_directory(const std::string              &directory,
                           const std::string              &entry,
                           const dealii::ParameterHandler &prm);

  /// Creates the folder that will hold @p file; InputError naming @p entry.
  void
  create_parent_directory(const std::string &file, const std::string &entry);
} // namespace grainczm

#endif
