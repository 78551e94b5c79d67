#include <grainczm/base/exceptions.h>
#include <grainczm/boundary_conditions/boundary_conditions.h>
#include <grainczm/lab/suite.h>
#include <grainczm/run/statistics_columns.h>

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
      constexpr double MPa = 1e6;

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

      std::string
      mpa(const double value, const int digits = 4)
      {
        std::ostringstream s;
        s << std::setprecision(digits) << value / MPa;
        return s.str();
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
        // A disc splits within one stage: its peak is found to an eighth of
        // a stage. (Compression tests soften over stages, and their crack
        // bursts that reload would be hunted as peaks.)
        << "  set Peak refinements      = " << (disc ? 3 : 0) << "\nend\n\n"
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
        << (disc ? "  set Stop at drop within a step      = 0.2\n" : "")
        << "  set Snapshot every (steps)          = "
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
            result.peak_unbalanced_ratio < suite.unbalanced_tolerance &&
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

    namespace
    {
      struct Statistic
      {
        double       mean = 0, deviation = 0;
        unsigned int n = 0;
      };
      Statistic
      statistic(const std::vector<double> &values)
      {
        Statistic s;
        s.n = values.size();
        if (s.n == 0)
          return s;
        for (const double v : values)
          s.mean += v / s.n;
        for (const double v : values)
          s.deviation += (v - s.mean) * (v - s.mean);
        s.deviation = s.n > 1 ? std::sqrt(s.deviation / (s.n - 1)) : 0.;
        return s;
      }

      /// Table 4 of the seed: laboratory (Martin 1993) and DEM values.
      struct Reference
      {
        const char *property;
        const char *unit;
        double      lab, lab_deviation, dem; ///< deviation 0: none given
      };
      const std::vector<Reference> table_4 = {
        {"Young's modulus", "GPa", 69, 5.8, 67.9},
        {"Poisson's ratio", "-", 0.26, 0.04, 0.26},
        {"Tensile strength", "MPa", 9.3, 1.3, 10.8},
        {"UCS", "MPa", 200, 22, 207},
        {"Crack initiation stress", "MPa", 90, 0, 86},
        {"Crack damage stress", "MPa", 172, 0, 181},
        {"Friction angle", "degree", 59, 0, 58.2},
        {"Cohesion", "MPa", 30, 0, 29.3}};

      /// grainczm's value of each Table 4 row over the realizations, or a
      /// note why there is none.
      struct Value
      {
        std::optional<Statistic> value;
        std::string              note;
      };

      std::vector<Value>
      summarize(const std::vector<TestResult> &results,
                std::optional<MohrCoulomb>    &envelope,
                std::string                   &envelope_note)
      {
        std::vector<double> E, nu, bts, ucs, ci, cd;
        double              ucs_largest = 0, bts_largest = 0;
        bool                ucs_run = false, bts_run = false;
        std::vector<double> s3, s1;
        double              envelope_largest  = 0;
        bool                envelope_complete = true;
        // Peaks after which the curve climbed back and was still rising
        // (TestResult::peak_recovering): the test may be stronger, so the
        // fit leaves them out while enough settled peaks remain.
        std::vector<double>      unsettled_s3, unsettled_s1;
        std::vector<std::string> unsettled;
        for (const auto &r : results)
          {
            using K = TestSpecification::Kind;
            if (r.test.kind == K::brazilian)
              {
                bts_run     = true;
                bts_largest = std::max(bts_largest, r.largest_stress);
                if (r.peak_found)
                  bts.push_back(r.peak_stress / MPa);
                continue;
              }
            // The platen force per width is sigma_1 itself (the
            // confinement acts on the sides).
            if (r.peak_found && r.peak_recovering)
              {
                unsettled_s3.push_back(r.test.confining_stress);
                unsettled_s1.push_back(r.peak_stress);
                unsettled.push_back(r.test.name);
              }
            else if (r.peak_found)
              {
                s3.push_back(r.test.confining_stress);
                s1.push_back(r.peak_stress);
              }
            else
              {
                envelope_complete = false;
                envelope_largest = std::max(envelope_largest, r.largest_stress);
              }
            if (r.test.kind == K::ucs)
              {
                ucs_run     = true;
                ucs_largest = std::max(ucs_largest, r.largest_stress);
                E.push_back(r.three_d.modulus / 1e9);
                nu.push_back(r.three_d.poisson);
                if (r.peak_found)
                  ucs.push_back(r.peak_stress / MPa);
                if (r.crack_initiation)
                  ci.push_back(*r.crack_initiation / MPa);
                if (r.crack_damage)
                  cd.push_back(*r.crack_damage / MPa);
              }
          }
        const auto value = [](const std::vector<double> &v,
                              const std::string         &missing) -> Value {
          if (v.empty())
            return {std::nullopt, missing};
          return {statistic(v), ""};
        };
        const std::string no_ucs =
          ucs_run ? "no peak up to " + mpa(ucs_largest) + " MPa" : "not run";
        std::vector<Value> values = {
          value(E, ucs_run ? "" : "not run"),
          value(nu, ucs_run ? "" : "not run"),
          value(bts,
                bts_run ? "no peak up to " + mpa(bts_largest) + " MPa" :
                          "not run"),
          value(ucs, no_ucs),
          value(ci, ucs_run ? "no tensile cracks" : "not run"),
          value(cd, ucs_run ? "no volumetric reversal" : "not run")};
        // The fit needs peaks at two confinements at least. Tests without a
        // peak are left out and said so: they were stronger than their
        // largest stress, so the fit over the others is biased low there.
        std::string unsettled_note;
        if (!unsettled.empty())
          {
            std::string names;
            for (const auto &name : unsettled)
              names += (names.empty() ? "" : ", ") + name;
            if (std::set<double>(s3.begin(), s3.end()).size() >= 2)
              unsettled_note = "; left out as well: " + names +
                               ", whose peak may not be the strength";
            else
              {
                // Too few settled peaks for a fit: all of them, said so.
                s3.insert(s3.end(), unsettled_s3.begin(), unsettled_s3.end());
                s1.insert(s1.end(), unsettled_s1.begin(), unsettled_s1.end());
                unsettled_note = "; including " + names +
                                 ", whose peak may not be the strength (too "
                                 "few settled peaks without it)";
              }
          }
        const std::set<double> confinements(s3.begin(), s3.end());
        // The confinements the suite ran at all (Suite/Tests may leave
        // the envelope out).
        std::set<double> run_confinements;
        for (const auto &r : results)
          if (r.test.kind != TestSpecification::Kind::brazilian)
            run_confinements.insert(r.test.confining_stress);
        const unsigned int n_missing =
          std::count_if(results.begin(), results.end(), [](const auto &r) {
            return r.test.kind != TestSpecification::Kind::brazilian &&
                   !r.peak_found;
          });
        if (confinements.size() >= 2)
          {
            envelope = fit_mohr_coulomb(s3, s1);
            if (!envelope_complete)
              envelope_note = "over the " + std::to_string(s3.size()) +
                              " compression tests with a peak; " +
                              std::to_string(n_missing) +
                              " without one (up to " + mpa(envelope_largest) +
                              " MPa) left out" + unsettled_note;
            else if (!unsettled_note.empty())
              envelope_note = "over " + std::to_string(s3.size()) +
                              " compression tests" + unsettled_note;
            values.push_back(
              {Statistic{envelope->friction_angle * 180 / M_PI, 0, 1},
               envelope_note});
            values.push_back(
              {Statistic{envelope->cohesion / MPa, 0, 1}, envelope_note});
          }
        else if (run_confinements.size() < 2)
          {
            envelope_note =
              std::string("not measured: ") +
              (run_confinements.empty() ?
                 "the suite ran no compression test" :
                 "the suite's compression tests are at one confining "
                 "stress") +
              "; a Mohr-Coulomb fit needs two or more (Suite/Tests, "
              "Suite/Confining stresses (MPa))";
            values.push_back({std::nullopt, envelope_note});
            values.push_back({std::nullopt, envelope_note});
          }
        else
          {
            envelope_note = envelope_complete ?
                              "fewer than two confinements with a peak" :
                              "peaks at fewer than two confinements (no "
                              "peak in " +
                                std::to_string(n_missing) +
                                " compression test(s), up to " +
                                mpa(envelope_largest) + " MPa)";
            values.push_back({std::nullopt, envelope_note});
            values.push_back({std::nullopt, envelope_note});
          }
        return values;
      }

      std::string
      number(const double v, const int digits = 4)
      {
        std::ostringstream s;
        s << std::setprecision(digits) << v;
        return s.str();
      }
    } // namespace

    void
    write_report(std::ostream                  &out,
                 const SuiteParameters         &suite,
                 const std::vector<TestResult> &results,
                 const std::string             &solver_note)
    {
      std::optional<MohrCoulomb> envelope;
      std::string                envelope_note;
      const auto values = summarize(results, envelope, envelope_note);
      out << "# grainczm virtual laboratory: Lac du Bonnet granite\n\n"
          << "Solver: " << (suite.explicit_solver ? "explicit" : "implicit")
          << " (" << solver_note << "); resolution: "
          << (suite.full_resolution ? "full (the seed's specimens)" :
                                      "quick (10 x 20 mm, 12 mm disc)")
          << "; " << suite.n_realizations
          << " realization(s). Definitions of every measurement: "
             "doc/lab.md. Values are 3D-equivalent (plane-strain apparent "
             "values in the test table below).\n\n"
          << "## Table 4 of the seed against grainczm\n\n"
          << "| property | laboratory | DEM (seed) | grainczm | grainczm vs "
             "lab | in lab std. dev. |\n|---|---|---|---|---|---|\n";
      for (unsigned int i = 0; i < table_4.size(); ++i)
        {
          const auto &ref = table_4[i];
          out << "| " << ref.property << " (" << ref.unit << ") | "
              << number(ref.lab)
              << (ref.lab_deviation > 0 ? " ± " + number(ref.lab_deviation) :
                                          std::string())
              << " | " << number(ref.dem) << " | ";
          if (!values[i].value)
            {
              out << values[i].note << " | — | — |\n";
              continue;
            }
          const auto &v = *values[i].value;
          out << number(v.mean)
              << (v.n > 1 ? " ± " + number(v.deviation, 2) : std::string())
              << (values[i].note.empty() ? std::string() :
                                           " (" + values[i].note + ")")
              << " | " << number(100 * (v.mean - ref.lab) / ref.lab, 3)
              << " % | "
              << (ref.lab_deviation > 0 ?
                    number((v.mean - ref.lab) / ref.lab_deviation, 3) :
                    std::string("—"))
              << " |\n";
        }
      out << "\n## Tests\n\nE', ν': apparent plane-strain values from the "
             "platen displacement and the sides' mean displacement; E, ν: "
             "3D-equivalent; gauges: the same from gauge points at the "
             "quarter points of the specimen's axes.\n\n"
             "| test | σ₃ (MPa) | peak (MPa) | E' (GPa) | ν' | "
             "E (GPa) | ν | E, gauges (GPa) | ν, gauges | CI, cracks (MPa) | "
             "CI, volumetric (MPa) | CD (MPa) | tensile / shear cracked "
             "points |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      const auto optional = [](const std::optional<double> &v) {
        return v ? mpa(*v) : std::string("—");
      };
      for (const auto &r : results)
        {
          const bool disc = r.test.kind == TestSpecification::Kind::brazilian;
          out << "| " << r.test.name << " | " << mpa(r.test.confining_stress)
              << " | "
              << (r.peak_found ? mpa(r.peak_stress) :
                                 "none (largest " + mpa(r.largest_stress) + ")")
              << " | ";
          if (disc)
            out << "— | — | — | — | — | — | — | — | — | ";
          else
            out << number(r.apparent.modulus / 1e9) << " | "
                << number(r.apparent.poisson, 3) << " | "
                << number(r.three_d.modulus / 1e9) << " | "
                << number(r.three_d.poisson, 3) << " | "
                << (r.has_gauges ? number(r.gauge_three_d.modulus / 1e9) :
                                   std::string("—"))
                << " | "
                << (r.has_gauges ? number(r.gauge_three_d.poisson, 3) :
                                   std::string("—"))
                << " | " << optional(r.crack_initiation) << " | "
                << optional(r.crack_initiation_volumetric) << " | "
                << optional(r.crack_damage) << " | ";
          out << r.tensile_cracks << " / " << r.shear_cracks << " |\n";
        }
      out << "\nThe Brazilian peak is the tensile strength 2P/(πDt). ";
      if (envelope)
        out << "Mohr–Coulomb fit of peak σ₁ against σ₃: c = "
            << mpa(envelope->cohesion)
            << " MPa, φ = " << number(envelope->friction_angle * 180 / M_PI)
            << "°, rms "
            << "residual " << mpa(envelope->rms_residual) << " MPa"
            << (envelope_note.empty() ? std::string() :
                                        " (" + envelope_note + ")")
            << ".\n";
      else
        out << "No Mohr–Coulomb fit: " << envelope_note << ".\n";
      for (const auto &r : results)
        if (r.peak_recovering)
          out << "\n**" << r.test.name
              << ": the peak may not be the strength.** After it the stress "
                 "fell, then climbed back to at least 90 % of it and was "
                 "still rising when the platen travel ended; the test may "
                 "have more strength to show. Run it further (Suite/Final "
                 "axial strain (%)) before reading this peak as a strength "
                 "(doc/lab.md). The Mohr–Coulomb fit leaves it out while "
                 "two confinements or more with settled peaks remain.\n";
      for (const auto &r : results)
        if (r.peak_found && r.peak_in_equilibrium == false)
          out << "\n**" << r.test.name
              << ": the peak is the end of a stage that did not reach "
                 "equilibrium** (unbalanced force ratio "
              << number(r.peak_unbalanced_ratio, 2) << " against "
              << number(suite.unbalanced_tolerance, 2) << ", platen forces "
              << number(100 * r.peak_platen_difference, 2)
              << " % apart against "
              << number(100 * suite.platen_force_tolerance, 2)
              << " %). The stage stopped at Explicit/Maximum cycles per "
                 "stage while cracks still ran, so the stress may stand "
                 "above the quasi-static peak (by 3–5 % on the factor-2 "
                 "UCS: doc/validation.md). A higher cycle limit, or "
                 "triangles (Mesh/Element type), let such a stage settle.\n";
      out << "\n## Cracks at the end of each test\n\nCracked (softening or "
             "broken) interface length by mode, and cracked points by "
             "interface type (Table 3's ids; mineral pairs in "
             "prm/materials/lac_du_bonnet.prm).\n\n| test | tensile (mm) | "
             "shear (mm) | mixed (mm) | by type 1, 2, … |\n|---|---|---|---|"
             "---|\n";
      for (const auto &r : results)
        {
          out << "| " << r.test.name;
          for (unsigned int m = 0; m < 3; ++m)
            out << " | "
                << (m < r.crack_length.size() ?
                      number(r.crack_length[m] * 1e3, 3) :
                      std::string("—"));
          out << " | ";
          for (unsigned int t = 0; t < r.cracked_by_type.size(); ++t)
            out << (t ? ", " : "") << r.cracked_by_type[t];
          out << " |\n";
        }
      out << "\n## Plots\n\n"
          << "![UCS: axial stress against axial and lateral strain, "
             "incremental crack counts](ucs_stress_strain.png)\n\n"
          << "![UCS: volumetric strain](ucs_volumetric.png)\n\n"
          << "![Brazilian: tensile stress against axial "
             "strain](brazilian.png)\n\n"
          << "![Strength envelope](envelope.png)\n\n"
          << "![Fracture pattern of the UCS test near the peak and at the "
             "end](fracture_ucs.png)\n\n"
          << "![Fracture pattern of the Brazilian test near the peak and at "
             "the end](fracture_brazilian.png)\n\n"
          << "Every snapshot: each test's `interfaces.pvd` and "
             "`solution.pvd` (ParaView; colour by crack_state).\n";
    }

    void
    write_results_csv(std::ostream &out, const std::vector<TestResult> &results)
    {
      out << "test,kind,realization,seed,confining_stress_Pa,peak_found,"
             "peak_stress_Pa,largest_stress_Pa,apparent_modulus_Pa,"
             "apparent_poisson,modulus_3d_Pa,poisson_3d,"
             "crack_initiation_Pa,crack_initiation_volumetric_Pa,"
             "crack_damage_Pa,tensile_cracks,shear_cracks,"
             "gauge_modulus_3d_Pa,gauge_poisson_3d\n";
      const auto optional = [](const std::optional<double> &v) {
        return v ? number(*v, 9) : std::string("");
      };
      for (const auto &r : results)
        out << r.test.name << ","
            << (r.test.kind == TestSpecification::Kind::ucs     ? "ucs" :
                r.test.kind == TestSpecification::Kind::biaxial ? "biaxial" :
                                                                  "brazilian")
            << "," << r.test.realization << "," << r.test.seed << ","
            << r.test.confining_stress << "," << r.peak_found << ","
            << number(r.peak_stress, 9) << "," << number(r.largest_stress, 9)
            << "," << number(r.apparent.modulus, 9) << ","
            << number(r.apparent.poisson, 9) << ","
            << number(r.three_d.modulus, 9) << ","
            << number(r.three_d.poisson, 9) << ","
            << optional(r.crack_initiation) << ","
            << optional(r.crack_initiation_volumetric) << ","
            << optional(r.crack_damage) << "," << r.tensile_cracks << ","
            << r.shear_cracks << ","
            << (r.has_gauges ? number(r.gauge_three_d.modulus, 9) : "") << ","
            << (r.has_gauges ? number(r.gauge_three_d.poisson, 9) : "") << "\n";
    }

    void
    write_results_json(std::ostream                  &out,
                       const std::vector<TestResult> &results)
    {
      std::optional<MohrCoulomb> envelope;
      std::string                envelope_note;
      const auto values = summarize(results, envelope, envelope_note);
      out << "{\n  \"table_4\": [\n";
      for (unsigned int i = 0; i < table_4.size(); ++i)
        {
          const auto &ref = table_4[i];
          out << "    {\"property\": \"" << ref.property << "\", \"unit\": \""
              << ref.unit << "\", \"laboratory\": " << ref.lab
              << ", \"laboratory_deviation\": " << ref.lab_deviation
              << ", \"dem\": " << ref.dem << ", \"grainczm\": ";
          if (values[i].value)
            out << number(values[i].value->mean, 9)
                << ", \"grainczm_deviation\": "
                << number(values[i].value->deviation, 9) << ", \"note\": \""
                << values[i].note << "\"";
          else
            out << "null, \"grainczm_deviation\": null, \"note\": \""
                << values[i].note << "\"";
          out << "}" << (i + 1 < table_4.size() ? "," : "") << "\n";
        }
      out << "  ],\n  \"mohr_coulomb\": ";
      if (envelope)
        out << "{\"cohesion_Pa\": " << number(envelope->cohesion, 9)
            << ", \"friction_angle_deg\": "
            << number(envelope->friction_angle * 180 / M_PI, 9)
            << ", \"rms_residual_Pa\": " << number(envelope->rms_residual, 9)
            << "}";
      else
        out << "null";
      out << ",\n  \"tests\": [\n";
      for (unsigned int i = 0; i < results.size(); ++i)
        {
          const auto &r = results[i];
          out << "    {\"test\": \"" << r.test.name
              << "\", \"confining_stress_Pa\": " << r.test.confining_stress
              << ", \"peak_found\": " << (r.peak_found ? "true" : "false")
              << ", \"peak_recovering\": "
              << (r.peak_recovering ? "true" : "false")
              << ", \"peak_in_equilibrium\": "
              << (!r.peak_in_equilibrium ? "null" :
                  *r.peak_in_equilibrium ? "true" :
                                           "false")
              << ", \"peak_stress_Pa\": " << number(r.peak_stress, 9)
              << ", \"modulus_3d_Pa\": " << number(r.three_d.modulus, 9)
              << ", \"poisson_3d\": " << number(r.three_d.poisson, 9) << "}"
              << (i + 1 < results.size() ? "," : "") << "\n";
        }
      out << "  ]\n}\n";
    }
  } // namespace Lab
} // namespace grainczm
