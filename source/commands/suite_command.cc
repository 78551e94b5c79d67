#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/mpi_tools.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/base/process_groups.h>
#include <grainczm/commands/commands.h>
#include <grainczm/lab/report.h>
#include <grainczm/lab/suite.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/run/side_by_side.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace grainczm
{
  namespace Commands
  {
    void
    declare_suite_defaults(dealii::ParameterHandler &prm)
    {
      // A suite file is a run file with a "Suite" subsection (which run
      // declares too).
      declare_run_defaults(prm);
    }

    void
    run_suite(const ParameterFile &file)
    {
      run_suite(file, MPI_COMM_WORLD, true, "");
    }

    void
    run_suite(const ParameterFile &file,
              const MPI_Comm       communicator,
              const bool           console,
              const std::string   &label)
    {
      dealii::ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      declare_run_defaults(prm);
      file.parse(prm);
      Lab::SuiteParameters suite;
      suite.parse_parameters(prm);
      prm.enter_subsection("Grain structure");
      const unsigned int first_seed = prm.get_integer("Random seed");
      prm.leave_subsection();

      const MPI_Comm              world = communicator;
      const bool                  root  = is_root(world);
      const std::filesystem::path report(suite.report_directory);
      const ProcessGroups         groups(suite.processes_per_test,
                                 world,
                                 "Suite/Processes per test");
      on_root(world, [&]() {
        prepare_output_directory(suite.report_directory,
                                 "Suite/Report directory",
                                 prm);
      });
      const std::string suite_file =
        std::filesystem::absolute(file.path()).string();

      // Every test's run file first, so that the groups need not wait for
      // each other.
      const auto tests    = Lab::test_programme(suite, first_seed);
      const auto run_file = [&](const Lab::TestSpecification &test) {
        return std::filesystem::absolute(report / test.name / "run.prm")
          .string();
      };
      on_root(world, [&]() {
        for (const auto &test : tests)
          {
            const std::filesystem::path folder = report / test.name;
            std::filesystem::create_directories(folder);
            std::ofstream(run_file(test)) << Lab::test_parameters(
              test,
              suite,
              suite_file,
              std::filesystem::absolute(folder).string());
          }
      });
      const auto measure_test = [&](const Lab::TestSpecification &test) {
        const bool disc = test.kind == Lab::TestSpecification::Kind::brazilian;
        const auto curve =
          Lab::read_curve((report / test.name / "statistics.csv").string(),
                          disc);
        return Lab::measure(test, curve, suite);
      };
      const auto say = [](const std::string &line) {
        // One write per line: the groups' lines must not interleave.
        std::cout << line + "\n" << std::flush;
      };

      std::vector<Lab::TestResult> results;
      const auto                   run_test = [&](const unsigned int i) {
        const auto       &test = tests[i];
        const std::string name = "test " + std::to_string(i + 1) + " of " +
                                 std::to_string(tests.size()) + " (" +
                                 test.name + ")";
        if (groups.leads())
          say("\n=== " + (label.empty() ? "" : label + ", ") + name +
              groups.description() + " (" + run_file(test) + ")");
        const RunProgress progress =
          suite.resume ?
                              run_progress(ParameterFile(run_file(test)), groups.group()) :
                              RunProgress();
        if (groups.leads() && suite.resume)
          say("=== " + test.name + ": " + describe(progress));
        if (progress.state != RunProgress::State::finished)
          run_run(ParameterFile(run_file(test)),
                  progress.state == RunProgress::State::stopped,
                  groups.group(),
                  !groups.side_by_side() && console,
                  (label.empty() ? "" : label + ", ") + name);
        if (groups.leads())
          {
            const auto         r = measure_test(test);
            std::ostringstream line;
            line << "=== " << test.name << ": "
                 << (r.peak_found ? "peak " : "no peak; largest ")
                 << r.largest_stress * 1e-6 << " MPa";
            say(line.str());
            if (!groups.side_by_side())
              {
                results.push_back(r);
                // A long suite never loses what it measured.
                std::ofstream csv(report / "results.csv");
                Lab::write_results_csv(csv, results);
              }
          }
      };
      Run::run_side_by_side(
        groups,
        tests.size(),
        run_test,
        [&](const unsigned int i) { return "test " + tests[i].name; },
        " The suite: Suite/Resume = true in its file goes on, reading back "
        "the tests that are done.");
      if (groups.side_by_side() && root)
        {
          for (const auto &test : tests)
            results.push_back(measure_test(test));
          std::ofstream csv(report / "results.csv");
          Lab::write_results_csv(csv, results);
        }
      if (!root)
        return;
      {
        std::ofstream md(report / "report.md");
        Lab::write_report(md,
                          suite,
                          results,
                          suite.explicit_solver ?
                            "damped central differences, staged loading" :
                          suite.impl_ex ?
                            "Newton, displacement control, IMPL-EX damage" :
                            "Newton with automatic path following");
        std::ofstream json(report / "results.json");
        Lab::write_results_json(json, results);
      }
      const std::string command = "/usr/bin/python3 '" GRAINCZM_SOURCE_DIR
                                  "/scripts/plot_report.py' '" +
                                  report.string() + "'";
      if (std::system(command.c_str()) != 0)
        std::cerr << "Warning: the report's plots could not be drawn (is "
                     "python3-matplotlib installed?); report.md, results.csv "
                     "and results.json are complete.\n";
      std::cout << "\nReport: " << (report / "report.md").string() << "\n";
      if (!label.empty())
        return;
      std::ifstream md(report / "report.md");
      std::string   line;
      // The Table 4 comparison on the console too.
      bool in_table = false;
      while (std::getline(md, line))
        {
          if (line.rfind("## Table 4", 0) == 0)
            in_table = true;
          else if (line.rfind("## ", 0) == 0)
            in_table = false;
          if (in_table)
            std::cout << line << "\n";
        }
    }
  } // namespace Commands
} // namespace grainczm
