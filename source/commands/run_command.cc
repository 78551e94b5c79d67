#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/commands/commands.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/lab/suite.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/model/grain_model.h>
#include <grainczm/output/checkpoint.h>
#include <grainczm/run/driver.h>
#include <grainczm/run/parameters.h>
#include <grainczm/run/resume.h>
#include <grainczm/solvers/stepper.h>

#include <filesystem>
#include <sstream>

namespace grainczm
{
  namespace Commands
  {
    namespace
    {
      using dealii::ParameterHandler;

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
    read_run_file(ParameterHandler &prm, const ParameterFile &file)
    {
      Materials::MaterialLibrary::declare_parameters(prm, file);
      declare_run_sections(prm);
      file.parse(prm);
    }

    void
    declare_run_sections(ParameterHandler &prm)
    {
      Geometry::Specimen::declare_parameters(prm);
      Geometry::TessellationParameters::declare_parameters(prm);
      Mesh::MeshParameters::declare_parameters(prm);
      declare_mesh_output_parameters(prm);
      Model::ModelParameters::declare_parameters(prm);
      for (const auto &solver : Solvers::solver_registry())
        solver.declare_parameters(prm);
      Run::Parameters::declare_parameters(prm);
      // A suite file is a valid run file: each test's run.prm includes it.
      Lab::SuiteParameters::declare_parameters(prm);
    }

    void
    declare_run_defaults(ParameterHandler &prm)
    {
      Materials::MaterialLibrary::declare_parameters(prm);
      declare_run_sections(prm);
    }

    std::string
    describe(const RunProgress &progress)
    {
      return progress.state == RunProgress::State::finished ?
               "done before, its results are read back" :
             progress.state == RunProgress::State::stopped ?
               "stopped before, resumed from its checkpoint" :
               "run anew (" + progress.note + ")";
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
      read_run_file(prm, file);
      Run::Parameters run;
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
          if (!Run::parameter_difference(record.parameters,
                                         Run::path_text(prm),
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
            const bool           console,
            const std::string   &label)
    {
      ParameterHandler prm;
      read_run_file(prm, file);
      if (resume)
        {
          prm.enter_subsection("Run");
          prm.set("Resume", true);
          prm.leave_subsection();
        }
      Run::run(prm, default_parameter_text(file), communicator, console, label);
    }
  } // namespace Commands
} // namespace grainczm
