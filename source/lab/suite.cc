#include <grainczm/base/exceptions.h>
#include <grainczm/boundary_conditions/boundary_conditions.h>
#include <grainczm/lab/suite.h>
#include <grainczm/run/statistics_columns.h>

#include "text.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace grainczm
{
  namespace Lab
  {
    namespace
    {
      using Text::MPa;
      using Text::mpa;

      /// Specimen sizes [mm]: quick (minutes on 2 cores) and the seed's.
      struct Sizes
      {
        double width, height, diameter;
      };
      Sizes
      sizes(const bool full, const double factor)
      {
        return full ? Sizes{50 * factor, 100 * factor, 50 * factor} :
                      Sizes{10 * factor, 20 * factor, 12 * factor};
      }

    } // namespace

    void
    SuiteParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      namespace Patterns = dealii::Patterns;
      prm.enter_subsection("Suite");
      prm.declare_entry(
        "Tests",
        "ucs, biaxial, brazilian",
        Patterns::List(Patterns::Selection("ucs|biaxial|brazilian"), 1),
        "Which tests of the seed's programme `grainczm suite` "
        "runs (doc/lab.md).");
      prm.declare_entry("Confining stresses (MPa)",
                        "5, 10, 15",
                        Patterns::List(Patterns::Double(0)),
                        "sigma_3 of the biaxial tests.");
      prm.declare_entry(
        "Implicit damage integration",
        "impl-ex",
        Patterns::Selection("impl-ex|implicit"),
        "Run/Solver = implicit: impl-ex (the damage of a step held at its "
        "extrapolation, displacement control; reaches the compression "
        "peaks) or implicit (the law itself, automatic path following; "
        "traces the snap-backs of the disc but stops before the "
        "compression peaks). doc/path_following.md.");
      prm.declare_entry("Resolution",
                        "quick",
                        Patterns::Selection("quick|full"),
                        "quick: 10 x 20 mm specimens and a 12 mm disc, "
                        "minutes on 2 cores; full: the seed's 50 x 100 mm and "
                        "50 mm disc (hours).");
      prm.declare_entry(
        "Size factor",
        "1",
        Patterns::Double(0),
        "Scales the specimens of the resolution (the grains "
        "keep Table 1's sizes): below 1 for miniature suites "
        "(the regression test uses 0.8; a specimen must hold two of the largest grains).");
      prm.declare_entry("Number of realizations",
                        "1",
                        Patterns::Integer(0),
                        "Grain structures per test (seeds Grain structure/"
                        "Random seed + 0, 1, ...); the report gives mean and "
                        "standard deviation, as the lab reports n tests.");
      prm.declare_entry("Final axial strain (%)",
                        "1",
                        Patterns::Double(0),
                        "Compression tests end here unless the stress has "
                        "fallen to half its peak before.");
      prm.declare_entry(
        "Axial strain past the peak (%)",
        "auto",
        Patterns::Anything(),
        "A compression test also ends once its platens have shortened the "
        "specimen by this much more than at its peak stress, with no "
        "stage or step since ending above the peak: the peak counts as "
        "confirmed (Run/Stop at displacement past the peak). auto: three "
        "stages' strain (0.06 % with 50 stages to 1 %) at Resolution = "
        "full, where a post-peak stage costs minutes, and never at quick; "
        "0: never [%].");
      prm.declare_entry("Final Brazilian displacement (% of diameter)",
                        "0.5",
                        Patterns::Double(0),
                        "The Brazilian test ends here unless its load has "
                        "fallen to half its peak before.");
      prm.declare_entry("Number of steps",
                        "50",
                        Patterns::Integer(1),
                        "Steps (implicit) or stages (explicit) of each test "
                        "to its final displacement.");
      prm.declare_entry("Crack initiation threshold (% of points)",
                        "0.1",
                        Patterns::Double(0, 100),
                        "Crack initiation (the seed's definition): the axial "
                        "stress at which this share of the interface points "
                        "has cracked in tension (at least one point).");
      prm.declare_entry("Report directory",
                        "output/suite",
                        Patterns::DirectoryName(),
                        "Where report.md, results.csv/json, the plots and "
                        "one folder per test (its run.prm and results) go.");
      prm.declare_entry(
        "Processes per test",
        "0",
        Patterns::Integer(0),
        "0: every test runs on all the suite's MPI processes, one test after "
        "the other. n > 0: the processes form groups of n, and the groups "
        "run different tests side by side (test i on group i mod the number "
        "of groups); the number of processes must be a multiple of n. On "
        "small specimens, and for the implicit solver, whose direct solves "
        "scale poorly, 1 is the fastest. A test's results depend on its "
        "process count in the last digits, and after a crack run sometimes "
        "more (doc/lab.md).");
      prm.declare_entry(
        "Resume",
        "false",
        Patterns::Bool(),
        "true: a test whose folder holds the checkpoint of its finished run "
        "with the same parameters is not run again (its results are read "
        "back), one stopped on the way goes on from its checkpoint "
        "(Run/Resume), the others run anew; so a long suite can be spread "
        "over several sessions, and a report redrawn without rerunning.");
      prm.leave_subsection();
    }

    void
    SuiteParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Suite");
      const auto tests = dealii::Utilities::split_string_list(prm.get("Tests"));
      ucs              = std::count(tests.begin(), tests.end(), "ucs") > 0;
      biaxial          = std::count(tests.begin(), tests.end(), "biaxial") > 0;
      brazilian = std::count(tests.begin(), tests.end(), "brazilian") > 0;
      confining_stresses.clear();
      for (const auto &s : dealii::Utilities::split_string_list(
             prm.get("Confining stresses (MPa)")))
        confining_stresses.push_back(std::stod(s) * MPa);
      impl_ex            = prm.get("Implicit damage integration") == "impl-ex";
      full_resolution    = prm.get("Resolution") == "full";
      n_realizations     = prm.get_integer("Number of realizations");
      size_factor        = prm.get_double("Size factor");
      final_axial_strain = prm.get_double("Final axial strain (%)") / 100;
      final_brazilian_strain =
        prm.get_double("Final Brazilian displacement (% of diameter)") / 100;
      n_steps = prm.get_integer("Number of steps");
      {
        const std::string past = prm.get("Axial strain past the peak (%)");
        if (past == "auto")
          strain_past_peak =
            full_resolution ? 3 * final_axial_strain / n_steps : 0.;
        else
          {
            std::size_t end = 0;
            try
              {
                strain_past_peak = std::stod(past, &end) / 100;
              }
            catch (const std::exception &)
              {
                end = 0;
              }
            if (end == 0 ||
                past.find_first_not_of(" \t", end) != std::string::npos ||
                !(strain_past_peak >= 0) || !std::isfinite(strain_past_peak))
              throw InputError("Suite/Axial strain past the peak (%) = '" +
                               past +
                               "': expected auto or a number >= 0 (0: "
                               "never).");
          }
      }
      crack_initiation_threshold =
        prm.get_double("Crack initiation threshold (% of points)") / 100;
      report_directory   = prm.get("Report directory");
      resume             = prm.get_bool("Resume");
      processes_per_test = prm.get_integer("Processes per test");
      prm.leave_subsection();
      prm.enter_subsection("Mesh");
      automatic_element_type = prm.get("Element type") == "auto";
      prm.leave_subsection();
      prm.enter_subsection("Explicit");
      unbalanced_tolerance   = prm.get_double("Unbalanced force tolerance");
      platen_force_tolerance = prm.get_double("Platen force tolerance");
      prm.leave_subsection();
      // The solver is the run's (Run/Solver): each test's run file includes
      // the suite file.
      prm.enter_subsection("Run");
      explicit_solver = prm.get("Solver") == "explicit";
      prm.leave_subsection();
      if (n_realizations == 0)
        throw InputError("Suite/Number of realizations = 0: at least one "
                         "grain structure is needed per test.");
      // The lab's tests load through the platens; a user's boundary
      // conditions in the suite file would silently replace them.
      BoundaryConditions::Parameters boundary_conditions;
      boundary_conditions.parse_parameters(prm);
      if (boundary_conditions.given())
        throw InputError(
          "A suite's tests load the specimen through the lab's platens; its "
          "file must not set Boundary conditions (they are for a user's "
          "own specimen, run with `grainczm run`).");
      if (biaxial && confining_stresses.empty())
        throw InputError("Suite/Tests includes biaxial, but Suite/Confining "
                         "stresses (MPa) is empty.");
      if (!(size_factor > 0))
        throw InputError("Suite/Size factor must be > 0.");
      if (final_axial_strain <= 0 || final_brazilian_strain <= 0)
        throw InputError("Suite/Final axial strain (%) and Final Brazilian "
                         "displacement (% of diameter) must be > 0.");
    }

    std::vector<TestSpecification>
    test_programme(const SuiteParameters &suite, const unsigned int first_seed)
    {
      std::vector<TestSpecification> tests;
      for (unsigned int r = 0; r < suite.n_realizations; ++r)
        {
          const std::string suffix =
            suite.n_realizations > 1 ? "_r" + std::to_string(r + 1) : "";
          const auto add = [&](const TestSpecification::Kind kind,
                               const double                  sigma_3,
                               const std::string            &name) {
            tests.push_back({kind, sigma_3, r, first_seed + r, name + suffix});
          };
          if (suite.ucs)
            add(TestSpecification::Kind::ucs, 0., "ucs");
          if (suite.biaxial)
            for (const double s : suite.confining_stresses)
              add(TestSpecification::Kind::biaxial,
                  s,
                  "biaxial_" + mpa(s) + "MPa");
          if (suite.brazilian)
            add(TestSpecification::Kind::brazilian, 0., "brazilian");
        }
      return tests;
    }

    double
    unbalanced_tolerance(const TestSpecification &test,
                         const SuiteParameters   &suite)
    {
      return test.kind == TestSpecification::Kind::brazilian ?
               0.1 * suite.unbalanced_tolerance :
               suite.unbalanced_tolerance;
    }

    std::string
    test_parameters(const TestSpecification &test,
                    const SuiteParameters   &suite,
                    const std::string       &suite_file,
                    const std::string       &output_directory)
    {
      const Sizes        size = sizes(suite.full_resolution, suite.size_factor);
      const bool         disc = test.kind == TestSpecification::Kind::brazilian;
      const double       final_mm = disc ?
                                      suite.final_brazilian_strain * size.diameter :
                                      suite.final_axial_strain * size.height;
      std::ostringstream p;
      p << "# Written by grainczm suite: test " << test.name
        << ". Rerun it alone with\n#   grainczm run <this file>\n"
        << "include " << suite_file << "\n\n"
        << "subsection Specimen\n";
      if (disc)
        p << "  set Shape         = disc\n  set Diameter (mm) = "
          << size.diameter << "\n";
      else
        p << "  set Shape       = rectangle\n  set Width (mm)  = " << size.width
          << "\n  set Height (mm) = " << size.height << "\n";
      // The seed's specimens are meshed with triangles unless the suite
      // file asks for an element type (doc/lab.md, "Resolution").
      if (suite.full_resolution && suite.automatic_element_type)
        p << "end\n\nsubsection Mesh\n  set Element type = triangle\n";
      p << "end\n\nsubsection Grain structure\n  set Random seed = "
        << test.seed
        << "\nend\n\nsubsection Model\n  set Platen condition       = contact\n"
        << "  set Confining stress (MPa) = " << test.confining_stress / MPa
        << "\nend\n\nsubsection Explicit\n  set Platen velocity (m/s) = "
        << (disc ? 0.01 : 0.02)
        << "\n"
        // A disc splits within one stage: its peak is found to a sixteenth
        // of a stage, and its stages settle to a tenth of the tolerance,
        // since which stage splits depends on how far the cracks before it
        // settled. (Compression tests soften over stages, and their crack
        // bursts that reload would be hunted as peaks.)
        << "  set Peak refinements      = " << (disc ? 4 : 0) << "\n"
        << "  set Unbalanced force tolerance = "
        << unbalanced_tolerance(test, suite) << "\nend\n\n"
        << "subsection Path following\n"
        << (suite.impl_ex ? "  set Constraint         = displacement\n"
                            "  set Damage integration = impl-ex\n" :
                            "  set Constraint = automatic\n")
        << "end\n\n"
        << "subsection Run\n"
        << "  set Mesh file                       =\n"
        << "  set Final platen displacement (mm)  = " << final_mm << "\n"
        << "  set Number of steps                 = " << suite.n_steps
        << "\n"
        // IMPL-EX shortens its steps while cracks run (down to Path
        // following/Minimum step fraction) and relaxes at a fixed platen
        // where they run on (the recalibrated quick UCS: 2,045 steps to
        // 50 % post-peak at 50 nominal ones), so it takes many more.
        << "  set Maximum steps                   = "
        << (suite.impl_ex && !suite.explicit_solver ? 100 : 10) * suite.n_steps
        << "\n"
        << "  set Stop at fraction of peak stress = 0.5\n"
        // The disc ends at its splitting drop: the split halves can take
        // load again between the flat platens (doc/lab.md).
        << (disc ? "  set Stop at drop within a step      = 0.2\n" : "");
      // A compression test's peak, confirmed (doc/lab.md).
      if (!disc && suite.strain_past_peak > 0)
        p << "  set Stop at displacement past the peak (mm) = "
          << suite.strain_past_peak * size.height << "\n";
      p << "  set Snapshot every (steps)          = "
        << std::max(1u, suite.n_steps / 5) << "\n"
        << "  set Output directory                = " << output_directory
        << "\nend\n";
      return p.str();
    }

    LoadingCurve
    read_curve(const std::string &statistics_file, const bool brazilian)
    {
      std::ifstream in(statistics_file);
      if (!in)
        throw InputError("Cannot read the test results " + statistics_file +
                         ".");
      std::string header;
      std::getline(in, header);
      std::vector<std::string> names;
      {
        std::stringstream s(header);
        std::string       name;
        while (std::getline(s, name, ','))
          names.push_back(name);
      }
      const auto column = [&](const std::string &name) {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end())
          throw InputError(statistics_file + " has no column " + name + ".");
        return static_cast<unsigned int>(it - names.begin());
      };
      namespace C                = Run::Columns;
      using State                = CohesiveLaw::CrackState;
      const unsigned int axial   = column(C::axial_strain),
                         lateral = column(C::lateral_strain),
                         stress  = column(C::axial_stress);
      const std::vector<unsigned int>
        tensile = {column(C::points_in(State::softening_tensile)),
                   column(C::points_in(State::softening_mixed)),
                   column(C::points_in(State::broken_tensile)),
                   column(C::points_in(State::broken_mixed))},
        shear   = {column(C::points_in(State::softening_shear)),
                   column(C::points_in(State::softening_mixed)),
                   column(C::points_in(State::broken_shear)),
                   column(C::points_in(State::broken_mixed))};
      const auto optional_column = [&](const std::string &name) {
        const auto it = std::find(names.begin(), names.end(), name);
        return it == names.end() ? -1 : static_cast<int>(it - names.begin());
      };
      const int gauge_axial   = optional_column(C::gauge_axial_strain),
                gauge_lateral = optional_column(C::gauge_lateral_strain),
                unbalanced    = optional_column(C::unbalanced_force_ratio),
                platens       = optional_column(C::platen_force_difference);
      LoadingCurve curve;
      std::string  line;
      // The disc's "axial stress" is P/D; its tensile stress 2P/(pi D).
      const double factor = brazilian ? 2 / M_PI : 1.;
      while (std::getline(in, line))
        {
          // A last line without its newline was cut by a killed run.
          if (in.eof())
            break;
          std::vector<double> row;
          std::stringstream   s(line);
          std::string         value;
          while (std::getline(s, value, ','))
            row.push_back(std::stod(value));
          if (row.size() < names.size())
            continue;
          if (gauge_axial >= 0 && gauge_lateral >= 0)
            {
              curve.gauge_axial_strain.push_back(row[gauge_axial]);
              curve.gauge_lateral_strain.push_back(row[gauge_lateral]);
            }
          if (unbalanced >= 0 && platens >= 0)
            {
              curve.unbalanced_ratio.push_back(row[unbalanced]);
              curve.platen_force_difference.push_back(row[platens]);
            }
          curve.axial_strain.push_back(row[axial]);
          curve.lateral_strain.push_back(row[lateral]);
          curve.axial_stress.push_back(factor * row[stress]);
          double t = 0, sh = 0;
          for (const auto c : tensile)
            t += row[c];
          for (const auto c : shear)
            sh += row[c];
          curve.tensile_cracks.push_back(t);
          curve.shear_cracks.push_back(sh);
          double all = 0;
          for (unsigned int state = 0; state < CohesiveLaw::n_crack_states;
               ++state)
            all += row[column(C::points_in(static_cast<State>(state)))];
          curve.n_points = all;
          curve.final_crack_length.clear();
          for (const char *mode : C::crack_modes)
            {
              const int c = optional_column(C::crack_length(mode));
              if (c >= 0)
                curve.final_crack_length.push_back(row[c]);
            }
          curve.final_cracked_by_type.clear();
          for (unsigned int type = 1;; ++type)
            {
              const int c = optional_column(C::cracked_points_of_type(type));
              if (c < 0)
                break;
              curve.final_cracked_by_type.push_back(row[c]);
            }
        }
      return curve;
    }

    TestResult
    measure(const TestSpecification &test,
            const LoadingCurve      &curve,
            const SuiteParameters   &suite)
    {
      const double crack_initiation_threshold =
        suite.crack_initiation_threshold;
      const double n_interface_points = curve.n_points;
      curve.check(("Test " + test.name).c_str());
      TestResult result;
      result.test            = test;
      const Peak peak        = find_peak(curve.axial_stress);
      result.peak_found      = peak.found;
      result.peak_recovering = peak.recovering;
      if (peak.index < curve.unbalanced_ratio.size())
        {
          result.peak_unbalanced_ratio = curve.unbalanced_ratio[peak.index];
          result.peak_platen_difference =
            std::abs(curve.platen_force_difference[peak.index]);
          result.peak_in_equilibrium =
            result.peak_unbalanced_ratio < unbalanced_tolerance(test, suite) &&
            (suite.platen_force_tolerance == 0 ||
             result.peak_platen_difference < suite.platen_force_tolerance);
        }
      result.largest_stress  = peak.stress;
      result.peak_stress     = peak.stress;
      result.tensile_cracks  = curve.tensile_cracks.back();
      result.shear_cracks    = curve.shear_cracks.back();
      result.crack_length    = curve.final_crack_length;
      result.cracked_by_type = curve.final_cracked_by_type;
      if (test.kind == TestSpecification::Kind::brazilian)
        return result;
      result.crack_initiation = crack_initiation_from_cracks(
        curve, std::max(1., crack_initiation_threshold * n_interface_points));
      // ISRM tangent at 50 % of the peak; without a peak, 50 % of it is no
      // defined stress, so the elastic constants are taken where the curve
      // is elastic: at 50 % of the crack initiation stress (doc/lab.md).
      const double reference =
        peak.found ?
          peak.stress :
          (result.crack_initiation ? *result.crack_initiation : peak.stress);
      const auto elastic = [&](const LoadingCurve &c) {
        return tangent_constants(c, reference);
      };
      result.apparent = elastic(curve);
      result.three_d  = three_dimensional(result.apparent);
      if (curve.gauge_axial_strain.size() == curve.size())
        {
          LoadingCurve gauges   = curve;
          gauges.axial_strain   = curve.gauge_axial_strain;
          gauges.lateral_strain = curve.gauge_lateral_strain;
          result.has_gauges     = true;
          result.gauge_apparent = elastic(gauges);
          result.gauge_three_d  = three_dimensional(result.gauge_apparent);
        }
      const unsigned int end = peak.found ? peak.index : curve.size() - 1;
      result.crack_damage    = crack_damage_stress(curve, end);
      result.crack_initiation_volumetric =
        crack_initiation_from_volumetric_strain(curve, result.apparent, end);
      return result;
    }

  } // namespace Lab
} // namespace grainczm
