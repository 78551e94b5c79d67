#include <deal.II/base/timer.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/mpi_tools.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/model/grain_model.h>
#include <grainczm/model/partition.h>
#include <grainczm/model/vector_entries.h>
#include <grainczm/output/checkpoint.h>
#include <grainczm/output/snapshots.h>
#include <grainczm/output/statistics_table.h>
#include <grainczm/postprocess/postprocessor.h>
#include <grainczm/run/driver.h>
#include <grainczm/run/interruption.h>
#include <grainczm/run/log.h>
#include <grainczm/run/parameters.h>
#include <grainczm/run/resume.h>
#include <grainczm/run/time_left.h>
#include <grainczm/solvers/stepper.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

namespace grainczm
{
  namespace Run
  {
    namespace
    {
      /// The mesh file of the run: Run/Mesh file, or one generated (on
      /// process 0) from the grain sections and written beside the results.
      std::string
      mesh_file_of(dealii::ParameterHandler         &prm,
                   const Parameters                 &run,
                   const Materials::MaterialLibrary &materials,
                   const Model::ModelParameters     &model_parameters,
                   const MPI_Comm                    communicator,
                   Log                              &log)
      {
        if (!run.mesh_file.empty())
          return run.mesh_file;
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
        const std::string file =
          (std::filesystem::path(run.output_directory) / "specimen.msh")
            .string();
        on_root(communicator, [&]() {
          const Geometry::GrainStructure structure(specimen,
                                                   tessellation,
                                                   materials);
          const Mesh::GrainMesh          mesh =
            Mesh::mesh_grain_structure(structure, mesh_parameters);
          std::ofstream msh(file);
          mesh.write_msh(msh, materials);
          log << "Generated " << structure.grains().size() << " grains -> "
              << file << "\n";
        });
        return file;
      }

      /**
       * The end of a step's log line: the wall time so far (what a step
       * costs; the table stays deterministic), the cracked interface
       * points, and the time left (TimeLeftEstimate).
       */
      std::string
      progress(const unsigned int softening,
               const unsigned int broken,
               const double       wall_time,
               const TimeLeft    &left)
      {
        std::ostringstream out;
        out << static_cast<long>(wall_time) << " s; points softening "
            << softening << ", broken " << broken;
        if (left.seconds >= 0)
          out << "; about " << static_cast<long>(left.seconds) << " s left "
              << left.target << " at this session's rate";
        return out.str();
      }

      /// A run's peak as the stop rule past it needs: where it was reached
      /// (the first step at the largest stress) and whether a later step
      /// has ended far enough below it to confirm it.
      struct PeakTracker
      {
        double stress = 0., displacement = 0.;
        bool   confirmed = false;

        void
        record(const double step_displacement, const double step_stress)
        {
          if (std::abs(step_stress) > std::abs(stress))
            {
              stress       = step_stress;
              displacement = step_displacement;
              confirmed    = false;
            }
          else if (std::abs(step_stress) <
                   (1. - peak_confirmation_drop) * std::abs(stress))
            confirmed = true;
        }
      };

      /// @p seconds as "1 h 5 min", "12 min 5 s" or "42 s".
      std::string
      clock_text(const double seconds)
      {
        const long         total = std::lround(seconds);
        std::ostringstream out;
        if (total >= 3600)
          out << total / 3600 << " h " << (total % 3600) / 60 << " min";
        else if (total >= 60)
          out << total / 60 << " min " << total % 60 << " s";
        else
          out << total << " s";
        return out.str();
      }

      /// @p value as the log prints it.
      std::string
      text(const double value)
      {
        std::ostringstream out;
        out << value;
        return out.str();
      }

      /**
       * Why the state after a step is no solution ("" if it is): a
       * non-finite value in its statistics row, with the DoF of the
       * largest (or a non-finite) displacement, or the stepper's own
       * verdict. Collective.
       */
      std::string
      state_fault(const Model::GrainModel<2>     &model,
                  const Solvers::Stepper         &stepper,
                  const Solvers::StepOutcome     &outcome,
                  const std::vector<double>      &row,
                  const std::vector<std::string> &columns)
      {
        for (unsigned int i = 0; i < row.size(); ++i)
          if (!std::isfinite(row[i]))
            {
              // Where: the DoF whose displacement is not finite, or the
              // largest.
              const Model::LargestEntry where =
                Model::largest_entry(model, stepper.displacement());
              const std::string verdict = stepper.fault(outcome);
              return "the statistics column " + columns[i] + " is " +
                     text(row[i]) + " (largest displacement " +
                     (std::isfinite(where.value) ? text(where.value) + " m" :
                                                   std::string("not finite")) +
                     ", at " + Model::describe_location(where) + ")" +
                     (verdict.empty() ? "" : "; " + verdict);
            }
        return stepper.fault(outcome);
      }

    } // namespace

    void
    run(dealii::ParameterHandler &prm,
        const std::string        &defaults,
        const MPI_Comm            communicator,
        const bool                console,
        const std::string        &label)
    {
      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);
      Model::ModelParameters model_parameters;
      model_parameters.parse_parameters(prm);
      Parameters run;
      run.parse_parameters(prm);
      model_parameters.final_load_parameter = run.final_shortening;
      const Solvers::SolverEntry &solver_entry =
        Solvers::find_solver(run.solver);

      const bool                  root = is_root(communicator);
      const std::filesystem::path out(run.output_directory);
      // A resume is checked before anything in the folder is overwritten.
      const Output::Checkpoint checkpoint(out, communicator);
      Output::RunRecord        record;
      record.parameters = path_text(prm);
      if (run.resume)
        check_resumable(checkpoint.read(), record.parameters, defaults, out);
      on_root(communicator, [&]() {
        prepare_output_directory(run.output_directory,
                                 "Run/Output directory",
                                 prm);
      });
      // Tests of a suite run side by side share the console: plain lines.
      const ProgressLine::Mode progress_mode =
        console || run.progress == "off" ? ProgressLine::mode_of(run.progress) :
                                           ProgressLine::Mode::lines;
      Log log(out / "log.txt",
              root,
              console,
              run.resume,
              progress_mode,
              label,
              run.progress_interval);

      // Every process holds the whole mesh and owns a slab of it.
      const std::string mesh_file =
        mesh_file_of(prm, run, materials, model_parameters, communicator, log);
      const auto triangulation =
        Model::make_slab_partitioned_triangulation<2>(communicator);
      const Mesh::GrainMeshData data =
        Mesh::read_grain_mesh(mesh_file,
                              materials,
                              *triangulation,
                              Mesh::MeshParameters::cohesive_curves_of(prm));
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

      const std::unique_ptr<Solvers::Stepper> stepper =
        solver_entry.create(model, prm, run.loading());
      // The postprocessors' columns, then the solver's.
      const auto postprocessors =
        Postprocess::make_postprocessors(materials, model_parameters.thickness);
      std::vector<std::string> columns;
      for (const auto &postprocessor : postprocessors)
        for (const auto &name : postprocessor->columns())
          columns.push_back(name);
      for (const auto &name : stepper->columns())
        columns.push_back(name);
      std::optional<Output::StatisticsTable> statistics;
      on_root(communicator, [&]() { statistics.emplace(out, columns); });
      Output::Snapshots snapshots(out);
      log << stepper->start_report();
      const std::string name = stepper->step_name();

      if (run.resume)
        {
          record =
            checkpoint.read([&](std::istream &in, const std::string &file) {
              model.read_state(in, file);
              stepper->read_state(in, file);
            });
          check_resumable(record, path_text(prm), defaults, out);
          if (statistics)
            {
              for (const auto &row : record.statistics_rows)
                statistics->add_row(row);
              snapshots.restore(record.grains_series, record.interfaces_series);
            }
          log << "Resumed from the checkpoint of " << name << " "
              << record.stage << " (" << stepper->resume_report()
              << static_cast<long>(record.wall_time)
              << " s of wall time before)\n";
        }

      unsigned int step = record.stage;
      // The stress of the last row (process 0 holds the rows), for the
      // drop rule.
      double last_stress = 0.;
      if (statistics && !record.statistics_rows.empty())
        last_stress = record.statistics_rows.back()[2];
      last_stress =
        dealii::Utilities::MPI::broadcast(communicator, last_stress, 0);
      // The peak as the stop rule past it needs, replayed from the rows of
      // the resumed run (process 0 holds them).
      PeakTracker peak;
      if (statistics)
        for (const auto &row : record.statistics_rows)
          peak.record(row[1], row[2]);
      peak.displacement =
        dealii::Utilities::MPI::broadcast(communicator, peak.displacement, 0);
      peak.confirmed =
        dealii::Utilities::MPI::broadcast(communicator, peak.confirmed, 0);
      // Where this session started, for the estimate of the time left.
      const double     start_displacement = model.platen_shortening();
      TimeLeftEstimate time_left(start_displacement,
                                 run.final_shortening,
                                 run.stop_fraction,
                                 run.stop_drop > 0);
      double          &peak_stress = record.peak_stress;
      const double     wall_before = record.wall_time;
      dealii::Timer    timer;
      const auto       snapshot = [&]() {
        snapshots.write(step,
                        stepper->snapshot_time(),
                        model,
                        data,
                        stepper->displacement(),
                        *triangulation);
      };
      // Everything a resumed run needs, written after the step's row and
      // snapshot.
      unsigned int last_saved = run.resume ? record.stage : 0;
      const auto   save       = [&](const bool finished) {
        last_saved       = step;
        record.stage     = step;
        record.finished  = finished;
        record.wall_time = wall_before + timer.wall_time();
        if (statistics)
          {
            record.statistics_rows   = statistics->all_rows();
            record.grains_series     = snapshots.grains();
            record.interfaces_series = snapshots.interfaces();
          }
        checkpoint.write(record, [&](std::ostream &stream) {
          model.write_state(stream);
          stepper->write_state(stream);
        });
      };

      // The progress line: the step in progress, what the solver says of
      // it, and the state after the last step (values every process has).
      struct LastStep
      {
        double       stress = 0., wall = 0.;
        TimeLeft     left;
        unsigned int softening = 0, broken = 0;
      } last;
      // The cracks and the stress of the last step's state: after each
      // step, and at a resume from the restored one.
      const auto remember_last = [&](const double stress) {
        const auto counts = Postprocess::crack_state_counts(model);
        last.softening = last.broken = 0;
        for (unsigned int s = 1; s < counts.size(); ++s)
          (s < 4 ? last.softening : last.broken) += counts[s];
        last.stress = stress;
        last.wall   = timer.wall_time();
      };
      if (step > 0)
        remember_last(last_stress);
      const unsigned int n_nominal = run.loading().n_steps;
      // From the stress the driver tracks to a user's load in N.
      const double load_scale    = model.width() * model_parameters.thickness;
      const auto   show_progress = [&](const std::string &text) {
        const double now = timer.wall_time();
        // The state first: a terminal line is cut to the terminal's width.
        std::ostringstream line;
        // Adaptive (implicit) steps can outnumber the nominal ones.
        line << name << " " << step + 1;
        if (step < n_nominal)
          line << " of " << n_nominal;
        else
          line << " (" << n_nominal << " nominal)";
        line.precision(4);
        if (step > 0 && model.has_platens())
          line << "; last " << last.stress * 1e-6 << " MPa, peak "
               << peak_stress * 1e-6 << " MPa";
        else if (step > 0) // a user's load, in N
          line << "; load " << last.stress * load_scale << " N, peak "
               << peak_stress * load_scale << " N";
        if (step > 0)
          line << "; points softening " << last.softening << ", broken "
               << last.broken;
        line << "; " << clock_text(wall_before + now);
        if (last.left.seconds >= 0)
          line << ", about "
               << clock_text(
                    std::max(0., last.left.seconds - (now - last.wall)))
               << " left " << last.left.target << " at this session's rate";
        if (!text.empty())
          line << "; " << text;
        log.progress(line.str());
      };
      stepper->set_progress_report(
        {[&]() { return log.progress_due(); }, show_progress});

      bool finished = true;
      while (!stepper->reached_end(step))
        {
          if (step >= run.step_limit())
            {
              log << "Stopped after Run/Maximum steps = " << run.step_limit()
                  << " " << name << "s; Run/Resume = true (with a larger "
                  << "Maximum steps) continues from its checkpoint.\n";
              finished = false;
              break;
            }
          const Solvers::StepOutcome outcome = stepper->advance();
          log << outcome.notes;
          if (!outcome.converged)
            {
              // The state of the last accepted step is good: it ends the
              // run as its checkpoint.
              log << "Stopped in " << name << " " << step + 1 << " (time "
                  << stepper->snapshot_time() << "): " << outcome.failure
                  << " Every accepted " << name << " is in statistics.csv; "
                  << (run.checkpoint_every > 0 ?
                        "the last one, " + name + " " + std::to_string(step) +
                          ", is the run's end in the checkpoint in " +
                          checkpoint.directory().string() + "." :
                        std::string("there is no checkpoint (Run/"
                                    "Checkpoint every (stages) = 0)."))
                  << "\n";
              break;
            }
          ++step;
          const double stress = model.top_reaction() / model.width();
          // The lab's axial stress [MPa], or a user's load [N] (Boundary
          // conditions): what the log says, and a value of it in a field of
          // @p width with its unit.
          const char *load_name = model.has_platens() ? "axial stress" : "load";
          const auto  load_text = [&](const double value, const int width) {
            std::ostringstream out;
            if (model.has_platens())
              out << std::setw(width) << value * 1e-6 << " MPa";
            else
              out << std::setw(width)
                  << value * model.width() * model_parameters.thickness << " N";
            return out.str();
          };
          std::vector<double> row;
          for (const auto &postprocessor : postprocessors)
            postprocessor->append_values(model,
                                         {step,
                                          outcome.platen_displacement,
                                          stepper->displacement()},
                                         row);
          row.insert(row.end(), outcome.columns.begin(), outcome.columns.end());
          // A faulty state never reaches the statistics or a checkpoint.
          if (const std::string fault =
                state_fault(model, *stepper, outcome, row, columns);
              !fault.empty())
            {
              const std::string message =
                name + " " + std::to_string(step) + " (platen displacement " +
                text(outcome.platen_displacement) + " m, time " +
                text(stepper->snapshot_time()) + "): " + fault +
                ". Nothing of this " + name + " was recorded; " +
                (last_saved > 0 ?
                   "the last checkpoint, of " + name + " " +
                     std::to_string(last_saved) + ", is in " +
                     checkpoint.directory().string() +
                     " (Run/Resume goes on from it)." :
                   std::string("there is no checkpoint of this run."));
              log << "Numerical fault at " << message << "\n";
              log.flush();
              throw NumericalFault(message);
            }
          if (root) // a long run never loses what it computed
            statistics->add_row(row);
          if (std::abs(stress) > std::abs(peak_stress))
            peak_stress = stress;
          peak.record(outcome.platen_displacement, stress);
          time_left.record(outcome.platen_displacement,
                           stress,
                           peak_stress,
                           timer.wall_time());
          remember_last(stress);
          if (run.stop_past_peak > 0)
            time_left.set_end_past_peak(
              peak.confirmed ?
                std::optional<double>(
                  peak.displacement +
                  std::copysign(run.stop_past_peak, run.final_shortening)) :
                std::nullopt);
          last.left = time_left.estimate();
          log << name << " " << std::setw(4) << step << "  displacement "
              << std::setw(12) << outcome.platen_displacement << " m  "
              << load_name << " " << load_text(stress, 12) << outcome.details
              << "  ["
              << progress(last.softening,
                          last.broken,
                          wall_before + timer.wall_time(),
                          last.left)
              << "]\n";
          log.flush();
          if (run.output_every > 0 && step % run.output_every == 0)
            snapshot();
          if (log.progress_due())
            show_progress("");
          const double drop = std::abs(last_stress) - std::abs(stress);
          last_stress       = stress;
          if (run.stop_drop > 0 && drop > run.stop_drop * std::abs(peak_stress))
            {
              log << "Stopped at the drop: the " << load_name << " fell by "
                  << load_text(drop, 0) << " in this " << name << ", more than "
                  << run.stop_drop << " of the peak "
                  << load_text(peak_stress, 0) << ".\n";
              break;
            }
          if (run.stop_past_peak > 0 && peak.confirmed &&
              std::abs(outcome.platen_displacement - peak.displacement) >=
                run.stop_past_peak * (1. - 1e-9))
            {
              log << "Stopped past the peak: the platen is "
                  << std::abs(outcome.platen_displacement - peak.displacement) *
                       1e3
                  << " mm from where the peak " << load_text(peak_stress, 0)
                  << " was reached (Run/Stop at displacement past the peak "
                  << run.stop_past_peak * 1e3 << " mm); no " << name
                  << " since has ended above it, and one has ended more than "
                  << 100 * peak_confirmation_drop << " % below it.\n";
              break;
            }
          if (run.stop_fraction > 0 &&
              std::abs(stress) < run.stop_fraction * std::abs(peak_stress))
            {
              log << "Stopped post-peak: the " << load_name << " "
                  << load_text(stress, 0) << " is below " << run.stop_fraction
                  << " of the peak " << load_text(peak_stress, 0) << ".\n";
              break;
            }
          if (const int signal = requested_interruption(communicator))
            {
              save(false);
              const std::string message =
                "interrupted by " + signal_name(signal) + " after " + name +
                " " + std::to_string(step) + "; its checkpoint is in " +
                checkpoint.directory().string() +
                ", and 'grainczm resume' with the same run file (or "
                "Run/Resume = true) goes on from it.";
              log << "Stopped: " << message << "\n";
              log.flush();
              throw Interrupted(signal, message);
            }
          if (run.checkpoint_every > 0 && step % run.checkpoint_every == 0 &&
              !stepper->reached_end(step))
            save(false);
        }
      const std::string summary = stepper->end_summary(timer.wall_time());
      log << "Done: " << step << " " << name << "s in "
          << wall_before + timer.wall_time() << " s"
          << (summary.empty() ? "" : " (" + summary + ")") << "; results in "
          << out.string() << "\n";
      log << stepper->end_notes();
      if (finished && (run.output_every == 0 || step % run.output_every != 0))
        snapshot();
      // The end's state: a stopped run resumes from it; an ended one says
      // so when asked to.
      if (run.checkpoint_every > 0)
        save(finished);
    }
  } // namespace Run
} // namespace grainczm
