// The suite's report: Table 4 of the seed against grainczm (means and
// deviations over realizations, the Mohr-Coulomb envelope), report.md,
// results.csv and results.json.
#include <grainczm/lab/report.h>

#include "text.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace grainczm
{
  namespace Lab
  {
    namespace
    {
      using Text::MPa;
      using Text::mpa;
      using Text::number;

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
      out << "\n";
      if (suite.brazilian)
        out << "The Brazilian peak is the tensile strength 2P/(πDt). ";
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
          out
            << "\n**" << r.test.name
            << ": the peak is the end of a stage that did not reach "
               "equilibrium** (unbalanced force ratio "
            << number(r.peak_unbalanced_ratio, 2) << " against "
            << number(unbalanced_tolerance(r.test, suite), 2)
            << ", platen forces " << number(100 * r.peak_platen_difference, 2)
            << " % apart against "
            << number(100 * suite.platen_force_tolerance, 2)
            << " %). The stage stopped at Explicit/Maximum cycling time "
               "per stage (s) while cracks still ran, so the stress may stand "
               "above the quasi-static peak (doc/validation.md). A "
               "longer cycling time, or "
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
      // The plots that scripts/plot_report.py draws for these tests: the
      // UCS curves and fracture picture of the first UCS test (by name),
      // the disc's curves and picture, the envelope.
      std::string first_ucs, first_disc;
      const auto  keep_first = [](std::string &first, const std::string &name) {
        if (first.empty() || name < first)
          first = name;
      };
      for (const auto &r : results)
        if (r.test.kind == TestSpecification::Kind::ucs)
          keep_first(first_ucs, r.test.name);
        else if (r.test.kind == TestSpecification::Kind::brazilian)
          keep_first(first_disc, r.test.name);
      out << "\n## Plots\n\n";
      if (!first_ucs.empty())
        out << "![UCS: axial stress against axial and lateral strain, "
               "incremental crack counts](ucs_stress_strain.png)\n\n"
            << "![UCS: volumetric strain](ucs_volumetric.png)\n\n";
      if (!first_disc.empty())
        out << "![Brazilian: tensile stress against axial "
               "strain](brazilian.png)\n\n";
      out << "![Strength envelope](envelope.png)\n\n";
      if (!first_ucs.empty())
        out << "![Fracture pattern of the UCS test near the peak and at the "
               "end](fracture_"
            << first_ucs << ".png)\n\n";
      if (!first_disc.empty())
        out << "![Fracture pattern of the Brazilian test near the peak and "
               "at the end](fracture_"
            << first_disc << ".png)\n\n";
      out << "Every snapshot: each test's `interfaces.pvd` and "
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
