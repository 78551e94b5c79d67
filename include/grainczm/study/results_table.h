#ifndef grainczm_study_results_table_h
#define grainczm_study_results_table_h

#include <grainczm/lab/suite.h>
#include <grainczm/study/study_parameters.h>

#include <ostream>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Study
  {
    /// What one case measured: one result per lab test it ran.
    struct CaseResult
    {
      Case                         the_case;
      std::vector<Lab::TestResult> tests;
      double                       wall_time = 0; ///< [s], all its runs
    };

    /// One row per case and test: the varied values, then E and nu
    /// (apparent plane-strain and 3D-equivalent), peak (the BTS for the
    /// disc), CI, CD, cracked points and lengths by mode, wall time.
    void
    write_results_csv(std::ostream                  &out,
                      const StudyParameters         &study,
                      const std::vector<CaseResult> &results);

    /// The same rows as JSON, with the mesh sequences.
    void
    write_results_json(std::ostream                  &out,
                       const StudyParameters         &study,
                       const std::vector<CaseResult> &results);

    /// study.md: a table per test over the cases and, for a mesh
    /// sequence, each property's changes, order and Richardson estimate.
    void
    write_report(std::ostream                  &out,
                 const StudyParameters         &study,
                 const std::string             &study_file,
                 const std::vector<CaseResult> &results);
  } // namespace Study
} // namespace grainczm

#endif
