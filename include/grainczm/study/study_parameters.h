#ifndef grainczm_study_study_parameters_h
#define grainczm_study_study_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace grainczm
{
  /**
   * `grainczm study`: a run or suite file varied over the values of one
   * entry, or over a grid of two, each combination a case run as the base
   * file would run, and the measured properties of all of them in one table
   * (doc/study.md).
   */
  namespace Study
  {
    /// One entry of the base file that the study varies.
    struct Variation
    {
      /// As written in the study file: subsections and entry joined by '/'.
      std::string name;
      /// The subsections and the entry, resolved against the declarations.
      std::vector<std::string> subsections;
      std::string              entry;
      std::vector<std::string> values;
    };

    /// How the first varied entry relates to the element size h, for the
    /// mesh-sequence analysis.
    enum class Refinement
    {
      none,        ///< not a mesh sequence
      resolution,  ///< h proportional to 1 / value (elements across a grain)
      element_size ///< h proportional to value
    };

    /// Subsection "Study" of a study file.
    struct StudyParameters
    {
      std::string            base_file; ///< absolute
      bool                   base_is_suite = true;
      std::vector<Variation> variations; ///< one or two, entries unresolved
      Refinement             refinement = Refinement::none;
      std::string            directory;
      unsigned int           processes_per_case = 0;
      bool                   resume             = false;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// @p study_file: the base file is relative to it. InputError naming
      /// the entry for an empty or repeated list of values, a second entry
      /// without values, or a mesh sequence of values that are no sizes.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const std::string        &study_file);
    };

    /**
     * Resolves every variation's name against @p prm, which declares what
     * the base file may hold and has parsed it, and checks every value
     * against the entry's pattern by setting it there (so @p prm ends up
     * holding the last values). InputError naming Study/Entry or
     * Study/Values: an entry that is not declared, one the study sets
     * itself (the output directory, resume), a value the entry's pattern
     * does not allow.
     */
    void
    resolve_and_check(std::vector<Variation>   &variations,
                      const bool                base_is_suite,
                      dealii::ParameterHandler &prm);

    /// One combination of values: case i of the study.
    struct Case
    {
      std::vector<std::string> values; ///< one per variation
      /// Folder name under Study/Directory/cases, from the entries' last
      /// names and the values.
      std::string label;
    };

    /// Every combination, the first entry's values varying slowest.
    std::vector<Case>
    cases(const std::vector<Variation> &variations);

    /// The case's parameter file: includes the base file, sets the case's
    /// values, its output directory @p case_directory and Resume.
    std::string
    case_parameters(const StudyParameters &study,
                    const Case            &c,
                    const std::string     &case_directory);
  } // namespace Study
} // namespace grainczm

#endif
