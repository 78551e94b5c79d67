#ifndef grainczm_lab_report_h
#define grainczm_lab_report_h

#include <grainczm/lab/suite.h>

#include <ostream>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Lab
  {
    /// report.md: the Table 4 comparison (lab with scatter, DEM, grainczm,
    /// differences in % and in lab standard deviations), the per-test
    /// table, the Mohr-Coulomb fit, the plots (written by
    /// scripts/plot_report.py beside it).
    void
    write_report(std::ostream                  &out,
                 const SuiteParameters         &suite,
                 const std::vector<TestResult> &results,
                 const std::string             &solver_note);

    /// One CSV row (and header) per test.
    void
    write_results_csv(std::ostream                  &out,
                      const std::vector<TestResult> &results);

    /// The same as JSON, with the Table 4 summary.
    void
    write_results_json(std::ostream                  &out,
                       const std::vector<TestResult> &results);
  } // namespace Lab
} // namespace grainczm

#endif
