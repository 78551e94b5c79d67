#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/mpi_tools.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/base/process_groups.h>
#include <grainczm/commands/commands.h>
#include <grainczm/lab/suite.h>
#include <grainczm/run/side_by_side.h>
#include <grainczm/study/results_table.h>
#include <grainczm/study/study_parameters.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace grainczm
{
  namespace Commands
  {
    namespace
    {
      /// The lab tests a case ran, measured from their statistics.csv.
      std::vector<Lab::TestResult>
      measure_case(const std::string &case_file,
                   const std::string &case_directory,
                   const bool         suite)
      {
        const ParameterFile      file(case_file);
        dealii::ParameterHandler prm;
        read_run_file(prm, file);
        Lab::SuiteParameters parameters;
        parameters.parse_parameters(prm);
        const auto measure = [&](const Lab::TestSpecification &test,
                                 const std::filesystem::path  &statistics) {
          const bool disc =
            test.kind == Lab::TestSpecification::Kind::brazilian;
          return Lab::measure(test,
                              Lab::read_curve(statistics.string(), disc),
                              parameters);
        };
        const unsigned int seed =
          prm.get_integer({"Grain structure"}, "Random seed");
        std::vector<Lab::TestResult> results;
        if (suite)
          {
            for (const auto &test : Lab::test_programme(parameters, seed))
              results.push_back(measure(test,
                                        std::filesystem::path(case_directory) /
                                          test.name / "statistics.csv"));
            return results;
          }
        // One run: its specimen says which test it is.
        Lab::TestSpecification test;
        test.confining_stress =
          prm.get_double({"Model"}, "Confining stress (MPa)") * 1e6;
        test.kind = prm.get({"Specimen"}, "Shape") == "disc" ?
                      Lab::TestSpecification::Kind::brazilian :
                    test.confining_stress > 0 ?
                      Lab::TestSpecification::Kind::biaxial :
                      Lab::TestSpecification::Kind::ucs;
        test.seed = seed;
        test.name = "run";
        results.push_back(
          measure(test,
                  std::filesystem::path(case_directory) / "statistics.csv"));
        return results;
      }

      /// A suite sets some entries for each of its tests (the specimen,
      /// the platen velocity, the steps): a varied entry among them would
      /// silently not be used. InputError naming it.
      void
      check_not_set_by_suite(const Study::StudyParameters   &study,
                             const Study::Case              &c,
                             const std::string              &case_file,
                             const Lab::SuiteParameters     &suite,
                             const dealii::ParameterHandler &case_prm)
      {
        const std::filesystem::path probe =
          std::filesystem::path(case_file).parent_path() /
          "suite_test.check.prm";
        const unsigned int seed =
          case_prm.get_integer({"Grain structure"}, "Random seed");
        for (const auto &test : Lab::test_programme(suite, seed))
          {
            std::ofstream(probe) << Lab::test_parameters(
              test, suite, case_file, probe.parent_path().string());
            dealii::ParameterHandler prm;
            read_run_file(prm, ParameterFile(probe.string()));
            std::filesystem::remove(probe);
            for (unsigned int v = 0; v < study.variations.size(); ++v)
              {
                const auto       &variation = study.variations[v];
                const std::string used =
                  prm.get(variation.subsections, variation.entry);
                if (used !=
                    case_prm.get(variation.subsections, variation.entry))
                  throw InputError(
                    "Study/Entry '" + variation.name + "' = " + c.values[v] +
                    ": the suite sets this entry for each of its tests "
                    "(test " +
                    test.name + " runs with " + used +
                    "), so the case's value would not be used. Vary the "
                    "Suite entry that controls it (Suite/Size factor, "
                    "Suite/Number of steps, ...), or a run file with "
                    "Study/Base command = run.");
              }
          }
      }

      /// The wall time a case's runs took so far (a file in its folder, so
      /// that a resumed study keeps the time of what it read back).
      double
      read_wall_time(const std::filesystem::path &case_directory)
      {
        std::ifstream in(case_directory / "wall_time_s.txt");
        double        seconds = 0;
        return (in >> seconds) ? seconds : 0.;
      }
    } // namespace

    void
    declare_study_defaults(dealii::ParameterHandler &prm)
    {
      Study::StudyParameters::declare_parameters(prm);
    }

    void
    run_study(const ParameterFile &file)
    {
      dealii::ParameterHandler prm;
      Study::StudyParameters::declare_parameters(prm);
      file.parse(prm);
      Study::StudyParameters study;
      study.parse_parameters(prm, file.path());
      {
        dealii::ParameterHandler base;
        read_run_file(base, ParameterFile(study.base_file));
        Study::resolve_and_check(study.variations, study.base_is_suite, base);
      }
      const auto cases = Study::cases(study.variations);

      const MPI_Comm              world = MPI_COMM_WORLD;
      const ProcessGroups         groups(study.processes_per_case,
                                 world,
                                 "Study/Processes per case");
      const std::filesystem::path directory =
        std::filesystem::absolute(study.directory);
      const auto case_directory = [&](const unsigned int i) {
        return directory / "cases" / cases[i].label;
      };
      const auto case_file = [&](const unsigned int i) {
        return (case_directory(i) / "case.prm").string();
      };
      on_root(world, [&]() {
        prepare_output_directory(study.directory, "Study/Directory", prm);
        for (unsigned int i = 0; i < cases.size(); ++i)
          {
            std::filesystem::create_directories(case_directory(i));
            std::ofstream(case_file(i))
              << Study::case_parameters(study,
                                        cases[i],
                                        case_directory(i).string());
            // The values of one case must also go together (a suite's
            // checks across entries): said now, not after the others ran.
            dealii::ParameterHandler check;
            read_run_file(check, ParameterFile(case_file(i)));
            Lab::SuiteParameters suite;
            suite.parse_parameters(check);
            if (study.base_is_suite)
              check_not_set_by_suite(
                study, cases[i], case_file(i), suite, check);
          }
      });

      const auto say = [](const std::string &line) {
        std::cout << line + "\n" << std::flush;
      };
      const auto name = [&](const unsigned int i) {
        return "case " + std::to_string(i + 1) + " of " +
               std::to_string(cases.size()) + " (" + cases[i].label + ")";
      };
      const auto run_case = [&](const unsigned int i) {
        if (groups.leads())
          say("\n=== " + name(i) + groups.description() + " (" + case_file(i) +
              ")");
        const auto start   = std::chrono::steady_clock::now();
        const bool console = !groups.side_by_side();
        if (study.base_is_suite)
          run_suite(ParameterFile(case_file(i)),
                    groups.group(),
                    console,
                    name(i));
        else
          {
            const RunProgress progress =
              study.resume ?
                run_progress(ParameterFile(case_file(i)), groups.group()) :
                RunProgress();
            if (groups.leads() && study.resume)
              say("=== " + cases[i].label + ": " + describe(progress));
            if (progress.state != RunProgress::State::finished)
              run_run(ParameterFile(case_file(i)),
                      progress.state == RunProgress::State::stopped,
                      groups.group(),
                      console,
                      name(i));
          }
        if (groups.leads())
          {
            const double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                            start)
                .count() +
              (study.resume ? read_wall_time(case_directory(i)) : 0.);
            std::ofstream(case_directory(i) / "wall_time_s.txt")
              << seconds << "\n";
          }
      };
      Run::run_side_by_side(groups,
                            cases.size(),
                            run_case,
                            name,
                            " The study: Study/Resume = true in its file goes "
                            "on, reading back the cases that are done.");
      if (!is_root(world))
        return;

      std::vector<Study::CaseResult> results;
      for (unsigned int i = 0; i < cases.size(); ++i)
        results.push_back({cases[i],
                           measure_case(case_file(i),
                                        case_directory(i).string(),
                                        study.base_is_suite),
                           read_wall_time(case_directory(i))});
      {
        std::ofstream csv(directory / "results.csv");
        Study::write_results_csv(csv, study, results);
        std::ofstream json(directory / "results.json");
        Study::write_results_json(json, study, results);
        std::ofstream md(directory / "study.md");
        Study::write_report(md, study, file.path(), results);
      }
      const std::string command = "/usr/bin/python3 '" GRAINCZM_SOURCE_DIR
                                  "/scripts/plot_study.py' '" +
                                  directory.string() + "'";
      if (std::system(command.c_str()) != 0)
        std::cerr << "Warning: the study's plots could not be drawn (is "
                     "python3-matplotlib installed?); study.md, results.csv "
                     "and results.json are complete.\n";
      std::cout << "\nStudy: " << (directory / "study.md").string() << "\n\n";
      std::ifstream md(directory / "study.md");
      std::cout << md.rdbuf();
    }
  } // namespace Commands
} // namespace grainczm
