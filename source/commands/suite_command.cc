#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/mpi_tools.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/commands/commands.h>
#include <grainczm/lab/suite.h>
#include <grainczm/materials/material_library.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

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
      dealii::ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      declare_run_defaults(prm);
      file.parse(prm);
      Lab::SuiteParameters suite;
      suite.parse_parameters(prm);
      prm.enter_subsection("Grain structure");
      const unsigned int first_seed = prm.get_integer("Random seed");
      prm.leave_subsection();

      const MPI_Comm              communicator = MPI_COMM_WORLD;
      const bool                  root         = is_root(communicator);
      const std::filesystem::path report(suite.report_directory);
      on_root(communicator, [&]() {
        prepare_output_directory(suite.report_directory,
                                 "Suite/Report directory",
                                 prm);
      });
      const std::string suite_file =
        std::filesystem::absolute(file.path()).string();

      std::vector<Lab::TestResult> results;
      const auto tests = Lab::test_programme(suite, first_seed);
      for (unsigned int i = 0; i < tests.size(); ++i)
        {
          const auto                 &test   = tests[i];
          const std::filesystem::path folder = report / test.name;
          const std::string           run_file =
            std::filesystem::absolute(folder / "run.prm").string();
          if (root)
            {
              std::filesystem::create_directories(folder);
              std::ofstream(run_file) << Lab::test_parameters(
                test,
                suite,
                suite_file,
                std::filesystem::absolute(folder).string());
              std::cout << "\n=== test " << i + 1 << " of " << tests.size()
                        << ": " << test.name << " (" << run_file << ")\n";
            }
          MPI_Barrier(communicator);
          const RunProgress progress = suite.resume ?
                                         run_progress(ParameterFile(run_file)) :
                                         RunProgress();
          if (root && suite.resume)
            std::cout << "=== " << test.name << ": "
                      << (progress.state == RunProgress::State::finished ?
                            "done before, its results are read back" :
                          progress.state == RunProgress::State::stopped ?
                            "stopped before, resumed from its checkpoint" :
                            "run anew (" + progress.note + ")")
                      << "\n";
          if (progress.state != RunProgress::State::finished)
            run_run(ParameterFile(run_file),
                    progress.state == RunProgress::State::stopped);
          if (root)
            {
              const bool disc =
                test.kind == Lab::TestSpecification::Kind::brazilian;
              const auto curve =
                Lab::read_curve((folder / "statistics.csv").string(), disc);
              results.push_back(
                Lab::measure(test, curve, suite.crack_initiation_threshold));
              const auto &r = results.back();
              std::cout << "=== " << test.name << ": "
                        << (r.peak_found ? "peak " : "no peak; largest ")
                        << r.largest_stress * 1e-6 << " MPa\n";
              // A long suite never loses what it measured.
              std::ofstream csv(report / "results.csv");
              Lab::write_results_csv(csv, results);
            }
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
