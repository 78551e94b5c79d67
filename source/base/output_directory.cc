#include <grainczm/base/exceptions.h>
#include <grainczm/base/output_directory.h>

#include <fstream>

namespace grainczm
{
  namespace
  {
    void
    create(const std::filesystem::path &path, const std::string &entry)
    {
      if (path.empty())
        return;
      std::error_code error;
      std::filesystem::create_directories(path, error);
      if (error)
        throw InputError(entry + ": cannot create '" + path.string() +
                         "': " + error.message());
    }
  } // namespace

  std::filesystem::path
  prepare_output_directory(const std::string              &directory,
                           const std::string              &entry,
                           const dealii::ParameterHandler &prm)
  {
    const std::filesystem::path path(directory);
    create(path, entry);
    std::ofstream resolved(path / "parameters.prm");
    if (!resolved)
      throw InputError(entry + ": cannot write into '" + directory + "'.");
    prm.print_parameters(resolved, dealii::ParameterHandler::PRM);
    return path;
  }

  void
  create_parent_directory(const std::string &file, const std::string &entry)
  {
    create(std::filesystem::path(file).parent_path(), entry);
  }
} // namespace grainczm
