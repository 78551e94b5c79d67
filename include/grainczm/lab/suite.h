#ifndef grainczm_lab_suite_h
#define grainczm_lab_suite_h

#include <deal.II/base/parameter_handler.h>

#include <grainczm/lab/measurements.h>

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Lab
  {
    /**
     * Subsection "Suite": the seed's test programme (UCS, biaxial at the
     * given confining stresses, Brazilian) on the default specimens, with
     * either solver, at a quick or the full resolution, over a number of
     * grain-structure realizations. Declared by `run` too, so that a suite
     * file is a valid run file (every test's run.prm includes it).
     */
    struct SuiteParameters
    {
      bool explicit_solver = true;
      /// Implicit solver: IMPL-EX damage integration under displacement
      /// control (default), or the law itself under automatic path
      /// following (doc/path_following.md).
      bool impl_ex         = true;
      bool full_resolution = false;
      /// The explicit stages' equilibrium (Explicit/Unbalanced force
      /// tolerance, Platen force tolerance), to say whether a peak's stage
      /// reached it.
      double unbalanced_tolerance = 1e-5, platen_force_tolerance = 0.01;
      /// Mesh/Element type = auto: triangles at full resolution.
      bool                automatic_element_type = true;
      std::vector<double> confining_stresses; ///< [Pa]
      bool                ucs = true, biaxial = true, brazilian = true;
      unsigned int        n_realizations = 1;
      double              size_factor    = 1.; ///< of the specimens
      double              final_axial_strain;  ///< compression [-]
      /// Compression: strain past the peak that ends a test; 0: never [-].
      double       strain_past_peak = 0.;
      double       final_brazilian_strain;     ///< disc, P/D [-]
      unsigned int n_steps;                    ///< per test
      double       crack_initiation_threshold; ///< fraction of points
      std::string  report_directory;
      /// Reuse finished tests and resume stopped ones (explicit solver).
      bool resume = false;
      /// Size of the process groups that run tests side by side; 0: all.
      unsigned int processes_per_test = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// One test of the programme.
    struct TestSpecification
    {
      enum class Kind
      {
        ucs,
        biaxial,
        brazilian
      } kind;
      double       confining_stress = 0.; ///< [Pa]
      unsigned int realization      = 0;
      unsigned int seed             = 1;
      /// Folder name in the report: ucs, biaxial_10MPa, brazilian (+ _rN).
      std::string name;
    };

    /// The tests in the order they run.
    std::vector<TestSpecification>
    test_programme(const SuiteParameters &suite, const unsigned int first_seed);

    /// The explicit stages' unbalanced force tolerance of @p test: the
    /// suite file's, and a tenth of it for the Brazilian test, whose
    /// splitting stage depends on how far the cracks before it settled
    /// (doc/lab.md).
    double
    unbalanced_tolerance(const TestSpecification &test,
                         const SuiteParameters   &suite);

    /// The run.prm of one test: includes @p suite_file, sets specimen,
    /// confinement, solver, loading and output (doc/lab.md).
    std::string
    test_parameters(const TestSpecification &test,
                    const SuiteParameters   &suite,
                    const std::string       &suite_file,
                    const std::string       &output_directory);

    /// What one test measured (absent: the curve does not show it).
    struct TestResult
    {
      TestSpecification test;
      bool              peak_found = false;
      /// After the peak the curve climbed back towards it and was still
      /// rising at the end (Lab::Peak::recovering).
      bool peak_recovering = false;
      /// The explicit stage of the peak: its unbalanced force ratio and
      /// platen force difference (< 0: not recorded, the implicit solver),
      /// and whether they meet the suite's equilibrium tolerances.
      double peak_unbalanced_ratio = -1., peak_platen_difference = -1.;
      std::optional<bool> peak_in_equilibrium;
      double              peak_stress; ///< axial (sigma_1) or 2P/(pi D) [Pa]
      double              largest_stress;
      ElasticConstants    apparent{0, 0}, three_d{0, 0};
      /// The same from the gauge points (has_gauges: recorded).
      bool                  has_gauges = false;
      ElasticConstants      gauge_apparent{0, 0}, gauge_three_d{0, 0};
      std::optional<double> crack_initiation, crack_initiation_volumetric,
        crack_damage;
      double tensile_cracks = 0, shear_cracks = 0; ///< at the end
      /// At the end: cracked length by mode (tensile, shear, mixed) [m] and
      /// cracked points by interface type.
      std::vector<double> crack_length, cracked_by_type;
    };

    /// Reads a statistics.csv of grainczm run into a curve (Brazilian:
    /// stress 2P/(pi D)); InputError naming the file if it is missing or
    /// lacks a column.
    LoadingCurve
    read_curve(const std::string &statistics_file, const bool brazilian);

    /// The measurements of one test from its curve.
    TestResult
    measure(const TestSpecification &test,
            const LoadingCurve      &curve,
            const SuiteParameters   &suite);

  } // namespace Lab
} // namespace grainczm

#endif
