#ifndef grainczm_base_parameter_file_h
#define grainczm_base_parameter_file_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <utility>
#include <vector>

namespace grainczm
{
  /**
   * A parameter file on disk, read once. Two things are added to deal.II's
   * ParameterHandler reading:
   *  - `include other.prm` is resolved relative to the including file, at
   *    any depth (deal.II resolves it relative to the working directory), so
   *    `prm/ucs.prm` can include `materials/lac_du_bonnet.prm` from anywhere;
   *    the included text is inlined and error messages name the original
   *    file and line;
   *  - every deal.II parse error becomes an InputError whose message names the
   *    file, the line and the entry, without a stack trace.
   */
  class ParameterFile
  {
  public:
    /// Throws InputError if @p path cannot be read.
    explicit ParameterFile(const std::string &path);

    /// Parse into @p prm. With @p skip_undefined entries that @p prm does
    /// not declare are passed over (first pass of a two-pass read).
    void
    parse(dealii::ParameterHandler &prm,
          const bool                skip_undefined = false) const;

    const std::string &
    path() const;

  private:
    std::string file_path;
    /// The file with every include inlined.
    std::string text;
    /// For each line of text: the file and line number it came from.
    std::vector<std::pair<std::string, unsigned int>> line_origin;
  };

  /// Call inside a catch block: rethrows the exception being handled, a
  /// deal.II exception turned into an InputError that starts with @p context.
  void
  rethrow_as_input_error(const std::string &context);
} // namespace grainczm

#endif
