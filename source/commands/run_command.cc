#include <deal.II/base/timer.h>
#include <deal.II/numerics/data_out.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/mpi_tools.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/commands/commands.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/lab/suite.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/model/grain_model.h>
#include <grainczm/model/partition.h>
#include <grainczm/output/checkpoint.h>
#include <grainczm/output/snapshots.h>
#include <grainczm/output/statistics_table.h>
#include <grainczm/solvers/explicit_dynamics.h>
#include <grainczm/solvers/newton.h>
#include <grainczm/solvers/path_following.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace grainczm
{
  namespace Commands
  {
    namespace
    {
      using dealii::ParameterHandler;

      /// Subsection "Run": the mesh, the loading and the output of a run.
      struct RunParameters
      {
        std::string  mesh_file; ///< empty: generate from the grain sections
        bool         explicit_solver;
        double       final_shortening; ///< [m], negative pulls
        unsigned int n_steps;
        unsigned int max_cut_backs;
        unsigned int max_steps;     ///< 0: ten times n_steps
        double       stop_fraction; ///< of the peak stress; 0: never
        std::string  output_directory;
        unsigned int output_every;
        unsigned int checkpoint_every; ///< explicit stages; 0: never
        bool         resume;

        static void
        declare_parameters(ParameterHandler &prm)
        {
          namespace Patterns = dealii::Patterns;
          prm.enter_subsection("Run");
          prm.declare_entry("Mesh file",
                            "",
                            Patterns::Anything(),
                            "A grain mesh (.msh, meshes/README.md) to run on; "
                            "empty: generate one from the Specimen, Grain "
                            "structure and Mesh sections.");
          prm.declare_entry("Final platen displacement (mm)",
                            "0.1",
                            Patterns::Double(),
                            "Total approach of the platens, in mm (negative "
                            "pulls the specimen apart).");
          prm.declare_entry("Solver",
                            "implicit",
                            Patterns::Selection("implicit|explicit"),
                            "implicit: Newton under platen displacement "
                            "control (subsections Newton, Linear solver); "
                            "explicit: damped central differences with "
                            "staged loading (subsection Explicit).");
          prm.declare_entry("Number of steps",
                            "10",
                            Patterns::Integer(1),
                            "Equal platen displacement steps [-].");
          prm.declare_entry("Maximum step cut-backs",
                            "4",
                            Patterns::Integer(0),
                            "Times a step whose Newton iteration fails is "
                            "halved before the run stops [-].");
          prm.declare_entry("Maximum steps",
                            "0",
                            Patterns::Integer(0),
                            "Implicit: accepted steps after which the run "
                            "stops (path following can take many more than "
                            "Number of steps); explicit: stages after which "
                            "the run stops, to be resumed later (Resume); 0: "
                            "ten times Number of steps.");
          prm.declare_entry("Stop at fraction of peak stress",
                            "0",
                            Patterns::Double(0, 1),
                            "Stop once the axial stress has fallen below this "
                            "fraction of its peak (0.5: at 50 % post-peak; "
                            "explicit: checked after each stage); 0: never "
                            "[-].");
          prm.declare_entry(
            "Snapshot every (steps)",
            "5",
            Patterns::Integer(0),
            "Write solution-NNNN.vtu and interfaces-NNNN.vtu "
            "(with .pvd series) every this many accepted "
            "steps, and after the last; 0: after the last only.");
          prm.declare_entry(
            "Checkpoint every (stages)",
            "1",
            Patterns::Integer(0),
            "Write what a resumed run needs (the model's and the solver's "
            "state, the statistics so far) into <Output directory>/checkpoint "
            "every this many stages (explicit solver) or steps (implicit) and "
            "at the end; a new checkpoint replaces the old one only once it "
            "is whole. 0: never.");
          prm.declare_entry(
            "Resume",
            "false",
            Patterns::Bool(),
            "Continue the run whose checkpoint is in Output directory "
            "instead of starting anew; statistics, log and snapshots go on "
            "where it stopped, and the stages (explicit) or steps (implicit: "
            "on one process with the direct solver; MUMPS on several is not "
            "bitwise repeatable) come out as they would have in one run. "
            "Every parameter but Run/Maximum steps, Run/Checkpoint every "
            "(stages), Run/Resume and Suite/Resume must be the checkpoint's, "
            "and so must the number of MPI processes.");
          prm.declare_entry("Output directory",
                            "output/run",
                            Patterns::DirectoryName(),
                            "Where parameters.prm, log.txt, statistics.csv "
                            "and solution.vtu are written.");
          prm.leave_subsection();
        }

        void
        parse_parameters(ParameterHandler &prm)
        {
          prm.enter_subsection("Run");
          mesh_file = prm.get("Mesh file");
          final_shortening =
            prm.get_double("Final platen displacement (mm)") * 1e-3;
          n_steps          = prm.get_integer("Number of steps");
          explicit_solver  = prm.get("Solver") == "explicit";
          max_cut_backs    = prm.get_integer("Maximum step cut-backs");
          max_steps        = prm.get_integer("Maximum steps");
          stop_fraction    = prm.get_double("Stop at fraction of peak stress");
          output_directory = prm.get("Output directory");
          output_every     = prm.get_integer("Snapshot every (steps)");
          checkpoint_every = prm.get_integer("Checkpoint every (stages)");
          resume           = prm.get_bool("Resume");
          prm.leave_subsection();
          if (final_shortening == 0.)
            throw InputError(
              "Run/Final platen displacement (mm) must not be 0: "
              "the increment per step would be zero.");
        }
      };


      /// Writes to the console and to log.txt, on process 0 only.
      class Log
      {
      public:
        /// @p console: echo to standard output too (not when tests of a
        /// suite run side by side, whose lines would interleave).
        Log(const std::filesystem::path &file,
            const bool                   active,
            const bool                   console,
            const bool                   append)
            : active(active)
            , console(console)
        {
          if (active)
            this->file.open(file, append ? std::ios::app : std::ios::out);
        }
        template <typename T>
        Log &
        operator<<(const T &value)
        {
          if (active)
            {
              if (console)
                std::cout << value;
              file << value;
            }
          return *this;
        }
        void
        flush()
        {
          if (active)
            {
              std::cout.flush();
              file.flush();
            }
        }

      private:
        bool          active;
        bool          console;
        std::ofstream file;
      };

      /**
       * The resolved parameters that decide a run's path, as text: those a
       * resumed run may change (where it stops, how often it checkpoints,
       * the resume switch, where the folder is) set to fixed values.
       */
      std::string
      run_path_text(ParameterHandler &prm)
      {
        // (subsection, entry, the fixed value); Suite/Resume too, since a
        // suite's tests include the suite file.
        const std::vector<std::array<std::string, 3>> free = {
          {"Run", "Maximum steps", "0"},
          {"Run", "Checkpoint every (stages)", "0"},
          {"Run", "Resume", "false"},
          {"Run", "Output directory", "."},
          {"Suite", "Resume", "false"}};
        std::vector<std::string> kept;
        for (const auto &[section, name, value] : free)
          {
            prm.enter_subsection(section);
            kept.push_back(prm.get(name));
            prm.set(name, value);
            prm.leave_subsection();
          }
        std::ostringstream text;
        prm.print_parameters(text, ParameterHandler::ShortPRM);
        for (unsigned int i = 0; i < free.size(); ++i)
          {
            prm.enter_subsection(free[i][0]);
            prm.set(free[i][1], kept[i]);
            prm.leave_subsection();
          }
        return text.str();
      }

      /// Section/entry -> value, from ParameterHandler's ShortPRM text.
      std::map<std::string, std::string>
      parameter_entries(const std::string &text)
      {
        const auto trimmed = [](const std::string &text) {
          const auto first = text.find_first_not_of(' ');
          if (first == std::string::npos)
            return std::string();
          return text.substr(first, text.find_last_not_of(' ') - first + 1);
        };
        std::map<std::string, std::string> entries;
        std::vector<std::string>           sections;
        std::istringstream                 in(text);
        std::string                        line;
        while (std::getline(in, line))
          {
            line = trimmed(line);
            if (line.rfind("subsection ", 0) == 0)
              sections.push_back(trimmed(line.substr(11)));
            else if (line == "end" && !sections.empty())
              sections.pop_back();
            else if (line.rfind("set ", 0) == 0 &&
                     line.find('=') != std::string::npos)
              {
                std::string key;
                for (const auto &section : sections)
                  key += section + "/";
                const auto equals = line.find('=');
                entries[key + trimmed(line.substr(4, equals - 4))] =
                  trimmed(line.substr(equals + 1));
              }
          }
        return entries;
      }

      /**
       * Why a run with the parameters @p current cannot go on from a
       * checkpoint written with @p checkpoint ("" if it can): an entry of
       * different value, or one the checkpoint has and this version of
       * grainczm not. An entry that this version has and the checkpoint not
       * (a parameter added since) must hold its default, @p defaults: then
       * the run is the one the checkpoint's version ran.
       */
      std::string
      parameter_difference(const std::string &checkpoint,
                           const std::string &current,
                           const std::string &defaults)
      {
        const auto then    = parameter_entries(checkpoint),
                   now     = parameter_entries(current),
                   initial = parameter_entries(defaults);
        for (const auto &[key, value] : then)
          {
            const auto found = now.find(key);
            if (found == now.end())
              return key + " (the checkpoint's: '" + value +
                     "') is no parameter of this version";
            if (found->second != value)
              return key + " = '" + found->second + "' (the checkpoint's: '" +
                     value + "')";
          }
        for (const auto &[key, value] : now)
          if (then.count(key) == 0)
            {
              const auto found = initial.find(key);
              if (found == initial.end() || found->second != value)
                return key + " = '" + value +
                       "', a parameter the checkpoint's version did not have, "
                       "not at its default";
            }
        return "";
      }

      /// Throws InputError unless @p record is a checkpoint that a run with
      /// the parameters @p path_text (@p defaults: the defaults) in @p out
      /// can go on from.
      void
      check_resumable(const Output::RunRecord     &record,
                      const std::string           &path_text,
                      const std::string           &defaults,
                      const std::filesystem::path &out)
      {
        const std::string difference =
          parameter_difference(record.parameters, path_text, defaults);
        if (!difference.empty())
          throw InputError(
            "Run/Resume: the checkpoint in '" + out.string() +
            "' was written with other parameters; the first that differs: " +
            difference +
            ". Resume with the checkpoint's parameters (only Run/Maximum "
            "steps, Run/Checkpoint every (stages), Run/Resume and "
            "Suite/Resume may change), or start anew without Resume.");
        if (record.finished)
          throw InputError("Run/Resume: the run in '" + out.string() +
                           "' ended at stage (explicit) or step (implicit) " +
                           std::to_string(record.stage) +
                           "; there is nothing to resume.");
      }

      /// Reads the checkpoint of a run to resume (@p read_states: the
      /// model's and the solver's), checks that the run can go on from it,
      /// and continues the tables and series from it (process 0 holds
      /// them).
      Output::RunRecord
      resume_from(const Output::Checkpoint &checkpoint,
                  const std::function<void(std::istream &, const std::string &)>
                                                         &read_states,
                  const std::string                      &path_text,
                  const std::string                      &defaults,
                  const std::filesystem::path            &out,
                  std::optional<Output::StatisticsTable> &statistics,
                  Output::Snapshots                      &snapshots)
      {
        const Output::RunRecord record = checkpoint.read(read_states);
        check_resumable(record, path_text, defaults, out);
        if (statistics)
          {
            for (const auto &row : record.statistics_rows)
              statistics->add_row(row);
            snapshots.restore(record.grains_series, record.interfaces_series);
          }
        return record;
      }

      /// The run's side of a checkpoint: where it is, whether it ended, the
      /// wall time so far, and (process 0) the tables and series.
      void
      record_outputs(Output::RunRecord                            &record,
                     const unsigned int                            stage,
                     const bool                                    finished,
                     const double                                  wall_time,
                     const std::optional<Output::StatisticsTable> &statistics,
                     const Output::Snapshots                      &snapshots)
      {
        record.stage     = stage;
        record.finished  = finished;
        record.wall_time = wall_time;
        if (statistics)
          {
            record.statistics_rows   = statistics->all_rows();
            record.grains_series     = snapshots.grains();
            record.interfaces_series = snapshots.interfaces();
          }
      }

      /// The default of every entry a run file can set (ShortPRM text).
      std::string
      default_parameter_text(const ParameterFile &file)
      {
        ParameterHandler prm;
        Materials::MaterialLibrary::declare_parameters(prm, file);
        declare_run_sections(prm);
        std::ostringstream text;
        prm.print_parameters(text, ParameterHandler::ShortPRM);
        return text.str();
      }
    } // namespace

    void
    declare_run_sections(ParameterHandler &prm)
    {
      Geometry::Specimen::declare_parameters(prm);
      Geometry::TessellationParameters::declare_parameters(prm);
      Mesh::MeshParameters::declare_parameters(prm);
      declare_mesh_output_parameters(prm);
      Model::ModelParameters::declare_parameters(prm);
      Solvers::NewtonParameters::declare_parameters(prm);
      Solvers::ExplicitParameters::declare_parameters(prm);
      Solvers::PathFollowingParameters::declare_parameters(prm);
      RunParameters::declare_parameters(prm);
      // A suite file is a valid run file: each test's run.prm includes it.
      Lab::SuiteParameters::declare_parameters(prm);
    }

    void
    declare_run_defaults(ParameterHandler &prm)
    {
      Materials::MaterialLibrary::declare_parameters(prm);
      declare_run_sections(prm);
    }

    RunProgress
    run_progress(const ParameterFile &file)
    {
      return run_progress(file, MPI_COMM_WORLD);
    }

    RunProgress
    run_progress(const ParameterFile &file, const MPI_Comm communicator)
    {
      ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      declare_run_sections(prm);
      file.parse(prm);
      RunParameters run;
      run.parse_parameters(prm);
      RunProgress              progress;
      const Output::Checkpoint checkpoint(run.output_directory, communicator);
      if (!std::filesystem::exists(checkpoint.directory()))
        {
          progress.note = "no checkpoint";
          return progress;
        }
      try
        {
          const Output::RunRecord record = checkpoint.read();
          if (!parameter_difference(record.parameters,
                                    run_path_text(prm),
                                    default_parameter_text(file))
                 .empty())
            progress.note = "its checkpoint is of other parameters";
          else
            progress.state = record.finished ? RunProgress::State::finished :
                                               RunProgress::State::stopped;
        }
      catch (const InputError &error)
        {
          progress.note = error.what();
        }
      return progress;
    }

    void
    run_run(const ParameterFile &file)
    {
      run_run(file, false);
    }

    void
    run_resume(const ParameterFile &file)
    {
      run_run(file, true);
    }

    void
    run_run(const ParameterFile &file, const bool resume)
    {
      run_run(file, resume, MPI_COMM_WORLD, true);
    }

    void
    run_run(const ParameterFile &file,
            const bool           resume,
            const MPI_Comm       communicator,
            const bool           console)
    {
      ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      declare_run_sections(prm);
      file.parse(prm);
      if (resume)
        {
          prm.enter_subsection("Run");
          prm.set("Resume", true);
          prm.leave_subsection();
        }

      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);
      Model::ModelParameters model_parameters;
      model_parameters.parse_parameters(prm);
      Solvers::NewtonParameters newton;
      newton.parse_parameters(prm);
      Solvers::ExplicitParameters explicit_parameters;
      explicit_parameters.parse_parameters(prm);
      Solvers::PathFollowingParameters path_parameters;
      path_parameters.parse_parameters(prm);
      RunParameters run;
      run.parse_parameters(prm);

      const bool                  root = is_root(communicator);
      const std::filesystem::path out(run.output_directory);
      // A resume is checked before anything in the folder is overwritten.
      const std::string path_text = run_path_text(prm);
      const std::string defaults  = default_parameter_text(file);
      if (run.resume)
        check_resumable(Output::Checkpoint(out, communicator).read(),
                        path_text,
                        defaults,
                        out);
      on_root(communicator, [&]() {
        prepare_output_directory(run.output_directory,
                                 "Run/Output directory",
                                 prm);
      });
      Log log(out / "log.txt", root, console, run.resume);

      // The grain mesh: read, or generated (on process 0) and written
      // beside the results.
      std::string mesh_file = run.mesh_file;
      if (mesh_file.empty())
        {
          Geometry::Specimen specimen;
          specimen.parse_parameters(prm);
          Geometry::TessellationParameters tessellation;
          tessellation.parse_parameters(prm);
          Mesh::MeshParameters mesh_parameters;
          mesh_parameters.parse_parameters(prm);
          if (specimen.shape == Geometry::Specimen::Shape::disc &&
              model_parameters.platen_condition !=
                Model::ModelParameters::PlatenCondition::contact)
            throw InputError(
              "Specimen/Shape = disc needs Model/Platen condition = contact: "
              "a disc has no flat ends to prescribe displacements on.");
          mesh_file = (out / "specimen.msh").string();
          on_root(communicator, [&]() {
            const Geometry::GrainStructure structure(specimen,
                                                     tessellation,
                                                     materials);
            const Mesh::GrainMesh          mesh =
              Mesh::mesh_grain_structure(structure, mesh_parameters);
            std::ofstream msh(mesh_file);
            mesh.write_msh(msh, materials);
            log << "Generated " << structure.grains().size() << " grains -> "
                << mesh_file << "\n";
          });
        }
      // Every process holds the whole mesh and owns a slab of it.
      const auto triangulation =
        Model::make_slab_partitioned_triangulation<2>(communicator);
      const Mesh::GrainMeshData data =
        Mesh::read_grain_mesh(mesh_file, materials, *triangulation);
      Model::GrainModel<2> model(*triangulation,
                                 data,
                                 materials,
                                 model_parameters);
      log << "Model: " << triangulation->n_active_cells() << " cells, "
          << model.n_dofs() << " DoFs, " << data.interfaces.size()
          << " interface segments, " << model.n_interface_points()
          << " interface points, "
          << dealii::Utilities::MPI::n_mpi_processes(communicator)
          << " MPI process(es)\n";

      // The columns both solvers write, then their own.
      std::vector<std::string> columns = {"step",
                                          "platen_displacement_m",
                                          "axial_stress_Pa",
                                          "axial_strain",
                                          "lateral_strain",
                                          "volumetric_strain",
                                          "top_reaction_N_per_m",
                                          "bottom_reaction_N_per_m",
                                          "external_work_J_per_m",
                                          "grain_energy_J_per_m",
                                          "interface_work_J_per_m",
                                          "elastic_energy_J_per_m",
                                          "dissipated_energy_J_per_m"};
      for (unsigned int s = 0; s < CohesiveLaw::n_crack_states; ++s)
        {
          std::string name =
            CohesiveLaw::to_string(static_cast<CohesiveLaw::CrackState>(s));
          std::replace(name.begin(), name.end(), ' ', '_');
          columns.push_back("points_" + name);
        }
      columns.push_back("gauge_axial_strain");
      columns.push_back("gauge_lateral_strain");
      for (const char *mode : {"tensile", "shear", "mixed"})
        columns.push_back(std::string("crack_length_") + mode + "_m");
      for (unsigned int type = 1; type <= materials.n_interface_types(); ++type)
        columns.push_back("cracked_points_type_" + std::to_string(type));
      const auto common_row = [&](const unsigned int       step,
                                  const double             displacement,
                                  const Model::VectorType &u) {
        const double        force   = model.top_reaction();
        const double        axial   = displacement / model.height();
        const double        lateral = model.lateral_strain(u);
        std::vector<double> row     = {static_cast<double>(step),
                                       displacement,
                                       force / model.width(),
                                       axial,
                                       lateral,
                                       axial - lateral,
                                       force,
                                       model.bottom_reaction(),
                                       model.external_work(),
                                       model.grain_energy(u),
                                       model.interface_work(),
                                       model.grain_energy(u) +
                                         model.interface_elastic_energy(),
                                       model.dissipated_energy()};
        for (const unsigned int count : model.crack_state_counts())
          row.push_back(count);
        const auto [gauge_axial, gauge_lateral] = model.gauge_strains(u);
        row.push_back(gauge_axial);
        row.push_back(gauge_lateral);
        for (const double length : model.crack_length_by_mode())
          row.push_back(length);
        for (const unsigned int count : model.cracked_points_by_type())
          row.push_back(count);
        return row;
      };
      Output::Snapshots snapshots(out);
      if (run.explicit_solver)
        {
          for (const char *name : {"time_s",
                                   "kinetic_energy_J_per_m",
                                   "damping_work_J_per_m",
                                   "energy_balance_error",
                                   "kinetic_over_external_work",
                                   "platen_force_difference",
                                   "unbalanced_force_ratio",
                                   "time_steps"})
            columns.push_back(name);
          std::optional<Output::StatisticsTable> statistics;
          on_root(communicator, [&]() { statistics.emplace(out, columns); });
          dealii::Timer                timer;
          Solvers::ExplicitDynamics<2> solver(model, explicit_parameters);
          log << "Explicit: " << solver.time_step_report() << "; K_grains u by "
              << model.grain_product() << "\n";
          const double       increment = run.final_shortening / run.n_steps;
          const unsigned int max_stages =
            run.max_steps > 0 ? run.max_steps : 10 * run.n_steps;
          const Output::Checkpoint checkpoint(out, communicator);
          Output::RunRecord        record;
          record.parameters = path_text;
          if (run.resume)
            {
              record = resume_from(
                checkpoint,
                [&](std::istream &in, const std::string &file) {
                  model.read_state(in, file);
                  solver.read_state(in, file);
                },
                path_text,
                defaults,
                out,
                statistics,
                snapshots);
              log << "Resumed from the checkpoint of stage " << record.stage
                  << " (" << solver.n_steps() << " time steps, "
                  << static_cast<long>(record.wall_time)
                  << " s of wall time before)\n";
            }
          const unsigned long steps_before = solver.n_steps();
          const double        wall_before  = record.wall_time;
          // Everything a resumed run needs, written after the stage's row
          // and snapshot.
          const auto save = [&](const unsigned int stage, const bool finished) {
            record_outputs(record,
                           stage,
                           finished,
                           wall_before + timer.wall_time(),
                           statistics,
                           snapshots);
            checkpoint.write(record, [&](std::ostream &stream) {
              model.write_state(stream);
              solver.write_state(stream);
            });
          };
          double      &peak_stress = record.peak_stress;
          unsigned int last_stage  = record.stage;
          bool         finished    = true;
          for (unsigned int stage = record.stage + 1; stage <= run.n_steps;
               ++stage)
            {
              if (stage > max_stages)
                {
                  log << "Stopped after Run/Maximum steps = " << max_stages
                      << " stages; Run/Resume = true (with a larger Maximum "
                         "steps) continues from its checkpoint.\n";
                  finished = false;
                  break;
                }
              const auto  result = solver.run_stage(increment);
              const auto &u      = solver.displacement();
              auto row = common_row(stage, solver.platen_displacement(), u);
              const double external = model.external_work();
              const double balance =
                external - (model.grain_energy(u) + model.interface_work() +
                            solver.kinetic_energy() + solver.damping_work());
              const double top    = model.top_reaction(),
                           bottom = model.bottom_reaction();
              for (const double value :
                   {solver.time(),
                    solver.kinetic_energy(),
                    solver.damping_work(),
                    external != 0 ? balance / external : 0.,
                    external != 0 ? solver.kinetic_energy() / external : 0.,
                    top + bottom != 0 ? 2 * (top - bottom) / (top + bottom) :
                                        0.,
                    result.unbalanced_ratio,
                    static_cast<double>(solver.n_steps())})
                row.push_back(value);
              if (root) // a long run never loses what it computed
                statistics->add_row(row);
              last_stage = stage;
              log << "stage " << std::setw(4) << stage << "  displacement "
                  << std::setw(12) << solver.platen_displacement()
                  << " m  axial stress " << std::setw(12)
                  << top / model.width() * 1e-6 << " MPa  steps "
                  << result.moving_steps << " + " << result.cycling_steps
                  << " cycles, unbalanced " << result.unbalanced_ratio
                  << (result.equilibrated ? "" : " (cycle limit reached)")
                  // The wall time so far: what a stage costs, for a user
                  // who plans a long run (the table stays deterministic).
                  << "  [" << static_cast<long>(wall_before + timer.wall_time())
                  << " s]"
                  << "\n";
              log.flush();
              if (run.output_every > 0 && stage % run.output_every == 0)
                snapshots.write(
                  stage, solver.time(), model, data, u, *triangulation);
              const double stress = top / model.width();
              if (std::abs(stress) > std::abs(peak_stress))
                peak_stress = stress;
              if (run.stop_fraction > 0 &&
                  std::abs(stress) < run.stop_fraction * std::abs(peak_stress))
                {
                  log << "Stopped post-peak: the axial stress " << stress * 1e-6
                      << " MPa is below " << run.stop_fraction
                      << " of the peak " << peak_stress * 1e-6 << " MPa.\n";
                  break;
                }
              if (run.checkpoint_every > 0 &&
                  stage % run.checkpoint_every == 0 && stage < run.n_steps)
                save(stage, false);
            }
          const unsigned long steps_now = solver.n_steps() - steps_before;
          log << "Done: " << last_stage << " stages, " << solver.n_steps()
              << " time steps in " << wall_before + timer.wall_time() << " s ("
              << steps_now * model.n_dofs() / timer.wall_time()
              << " DoF steps/s" << (run.resume ? " since resuming" : "")
              << "); results in " << out.string() << "\n";
          if (finished &&
              (run.output_every == 0 || last_stage % run.output_every != 0))
            snapshots.write(last_stage,
                            solver.time(),
                            model,
                            data,
                            solver.displacement(),
                            *triangulation);
          // The end's state: a stopped run resumes from it; an ended one
          // says so when asked to.
          if (run.checkpoint_every > 0)
            save(last_stage, finished);
          return;
        }

      for (const char *name : {"newton_iterations",
                               "constraint",
                               "path_increment",
                               "step_dissipation_J_per_m",
                               "relaxation_factor",
                               "relaxation_dissipation_J_per_m"})
        columns.push_back(name);
      std::optional<Output::StatisticsTable> statistics;
      on_root(communicator, [&]() { statistics.emplace(out, columns); });

      const double              increment = run.final_shortening / run.n_steps;
      Solvers::PathFollowing<2> solver(
        model, newton, path_parameters, increment, run.max_cut_backs);
      Model::VectorType        u = model.create_vector();
      const Output::Checkpoint checkpoint(out, communicator);
      Output::RunRecord        record;
      record.parameters = path_text;
      if (run.resume)
        {
          record = resume_from(
            checkpoint,
            [&](std::istream &in, const std::string &file) {
              model.read_state(in, file);
              solver.read_state(in, file, u);
            },
            path_text,
            defaults,
            out,
            statistics,
            snapshots);
          log << "Resumed from the checkpoint of step " << record.stage << " ("
              << static_cast<long>(record.wall_time)
              << " s of wall time before)\n";
        }
      double        displacement = solver.load_factor();
      double       &peak_stress  = record.peak_stress;
      unsigned int  step         = record.stage;
      const double  wall_before  = record.wall_time;
      dealii::Timer timer;
      // Everything a resumed run needs, written after the step's row and
      // snapshot.
      const auto save = [&](const bool finished) {
        record_outputs(record,
                       step,
                       finished,
                       wall_before + timer.wall_time(),
                       statistics,
                       snapshots);
        checkpoint.write(record, [&](std::ostream &stream) {
          model.write_state(stream);
          solver.write_state(stream, u);
        });
      };
      bool finished = true;
      // Where the time goes, summed over the run (printed at its end).
      std::ostringstream  timing;
      dealii::TimerOutput timers(communicator,
                                 timing,
                                 dealii::TimerOutput::never,
                                 dealii::TimerOutput::wall_times);
      const unsigned int  max_steps =
        run.max_steps > 0 ? run.max_steps : 10 * run.n_steps;
      // (Staged loading: the last stage relaxes at the final displacement.)
      while (std::abs(displacement) <
               std::abs(run.final_shortening) * (1 - 1e-12) ||
             (path_parameters.staged_loading && solver.relaxing()))
        {
          if (step >= max_steps)
            {
              log << "Stopped after Run/Maximum steps = " << max_steps
                  << " steps at platen displacement " << displacement
                  << " m; Run/Resume = true (with a larger Maximum steps) "
                     "continues from its checkpoint.\n";
              finished = false;
              break;
            }
          // The last displacement step ends on the final displacement.
          solver.set_displacement_increment(std::abs(displacement + increment) >
                                                std::abs(run.final_shortening) ?
                                              run.final_shortening -
                                                displacement :
                                              increment);
          const Solvers::PathStep result = solver.advance(u, &timers);
          log << result.notes;
          if (!result.converged)
            {
              log << "Stopped at platen displacement " << displacement
                  << " m: no step converges even after " << run.max_cut_backs
                  << " cut-backs"
                  << (path_parameters.damage_integration ==
                          Solvers::PathFollowingParameters::DamageIntegration::
                            impl_ex ?
                        (path_parameters.relaxation_factor > 0 ?
                           " at the smallest IMPL-EX step, and relaxation "
                           "steps do not converge even with the stiffest "
                           "dashpots (Path following/Relaxation factor; "
                           "doc/path_following.md)" :
                           " at the smallest IMPL-EX step (there is no "
                           "static equilibrium near this state: past the "
                           "peak, the cracks have most likely joined into a "
                           "mechanism that slides on the residual friction; "
                           "Path following/Relaxation factor > 0 follows it "
                           "as the explicit solver does)") :
                      path_parameters.constraint ==
                          Solvers::PathFollowingParameters::Constraint::
                            displacement ?
                        " (a snap-back: Path following/Constraint = "
                        "automatic traces it)" :
                        "")
                  << ". Every accepted step is in statistics.csv.\n";
              break;
            }
          ++step;
          displacement       = result.load_factor;
          const double force = model.top_reaction();
          // Staged loading records each stage once it has relaxed, as the
          // explicit solver records its stages: the stage's platen step
          // alone, with the damage held, is no equilibrium of the law.
          const bool stage_end =
            !path_parameters.staged_loading || !solver.relaxing();
          auto row = common_row(step, displacement, u);
          for (const double value : {static_cast<double>(result.iterations),
                                     static_cast<double>(result.constraint),
                                     result.path_increment,
                                     result.dissipation,
                                     result.relaxation_factor,
                                     solver.relaxation_dissipation()})
            row.push_back(value);
          if (root && stage_end) // a long run never loses what it computed
            statistics->add_row(row);
          log << "step " << std::setw(4) << step << "  displacement "
              << std::setw(12) << displacement << " m  axial stress "
              << std::setw(12) << force / model.width() * 1e-6
              << " MPa  Newton " << result.iterations;
          if (newton.linear.type ==
              Solvers::LinearSolverParameters::Type::iterative)
            log << " (GMRES " << result.linear_iterations << ")";
          if (result.constraint !=
              Solvers::PathFollowingParameters::Constraint::displacement)
            log << "  [" << Solvers::to_string(result.constraint) << " "
                << result.path_increment << "]";
          if (path_parameters.damage_integration ==
              Solvers::PathFollowingParameters::DamageIntegration::impl_ex)
            {
              log << "  [impl-ex step " << result.path_increment << " m, error "
                  << result.step_error << "]";
              if (result.relaxation_factor > 0)
                log << "  [relaxation: dashpots " << result.relaxation_factor
                    << " x interface stiffness, "
                    << (path_parameters.relaxation_damage ==
                            Solvers::PathFollowingParameters::RelaxationDamage::
                              lagged ?
                          "out of balance " :
                          "carrying ")
                    << result.imbalance << " of the reactions]";
            }
          log << "\n";
          log.flush();
          if (run.output_every > 0 && step % run.output_every == 0)
            snapshots.write(step, displacement, model, data, u, *triangulation);
          // Post-peak stop: once the stress has fallen to the given
          // fraction of the peak.
          const double stress = force / model.width();
          if (stage_end && std::abs(stress) > std::abs(peak_stress))
            peak_stress = stress;
          if (stage_end && run.stop_fraction > 0 &&
              std::abs(stress) < run.stop_fraction * std::abs(peak_stress))
            {
              log << "Stopped post-peak: the axial stress " << stress * 1e-6
                  << " MPa is below " << run.stop_fraction << " of the peak "
                  << peak_stress * 1e-6 << " MPa.\n";
              break;
            }
          if (run.checkpoint_every > 0 && step % run.checkpoint_every == 0)
            save(false);
        }
      if (solver.relaxation_dissipation() > 0)
        log << "Relaxation steps: their dashpots "
            << (path_parameters.relaxation_damage ==
                    Solvers::PathFollowingParameters::RelaxationDamage::lagged ?
                  "and lagged damage " :
                  "")
            << "dissipated " << solver.relaxation_dissipation()
            << " J/m, against " << model.dissipated_energy()
            << " J/m dissipated by the interfaces.\n";
      log << "Done: " << step << " steps in " << wall_before + timer.wall_time()
          << " s; results in " << out.string() << "\n";
      timers.print_wall_time_statistics(communicator);
      log << timing.str();

      if (run.output_every == 0 || step % run.output_every != 0)
        snapshots.write(step, displacement, model, data, u, *triangulation);
      // The end's state: a stopped run resumes from it; an ended one says
      // so when asked to.
      if (run.checkpoint_every > 0)
        save(finished);
    }
  } // namespace Commands
} // namespace grainczm
