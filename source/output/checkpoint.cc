#include <grainczm/base/exceptions.h>
#include <grainczm/output/checkpoint.h>

#include <boost/archive/basic_archive.hpp>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace grainczm
{
  namespace Output
  {
    namespace
    {
      /// First line of every checkpoint file, with the format's version:
      /// raise it whenever the record or a state written into the file
      /// changes its layout, so that an older checkpoint is refused by name
      /// rather than read wrong.
      const std::string magic_start = "grainczm checkpoint, format ";
      const std::string magic       = magic_start + "6";
      /// Second line: what else the binary layout depends on (the boost
      /// archive's version; the build's word sizes).
      const std::string build_line =
        "boost archive " +
        std::to_string(boost::archive::BOOST_ARCHIVE_VERSION()) +
        ", sizeof(long) " + std::to_string(sizeof(long)) + ", sizeof(double) " +
        std::to_string(sizeof(double));

      /// Throws on every process if @p message is non-empty on any: a
      /// process that stopped alone would leave the others waiting.
      void
      throw_if_any(const MPI_Comm communicator, const std::string &message)
      {
        for (const std::string &m :
             dealii::Utilities::MPI::all_gather(communicator, message))
          if (!m.empty())
            throw InputError(m);
      }

      template <class Archive>
      void
      transfer(Archive &archive, RunRecord &record)
      {
        archive &record.parameters;
        archive &record.stage;
        archive &record.finished;
        archive &record.peak_stress;
        archive &record.wall_time;
        archive &record.statistics_rows;
        archive &record.grains_series;
        archive &record.interfaces_series;
      }
    } // namespace

    Checkpoint::Checkpoint(const std::filesystem::path &run_directory,
                           const MPI_Comm               communicator)
        : run_directory(run_directory)
        , communicator(communicator)
        , rank(dealii::Utilities::MPI::this_mpi_process(communicator))
        , n_processes(dealii::Utilities::MPI::n_mpi_processes(communicator))
    {}

    std::filesystem::path
    Checkpoint::file_in(const std::filesystem::path &folder) const
    {
      return folder / ("process-" + std::to_string(rank) + "-of-" +
                       std::to_string(n_processes) + ".bin");
    }

    std::filesystem::path
    Checkpoint::directory() const
    {
      // Between the two renames of write() only the old one is there.
      const auto current = run_directory / "checkpoint";
      const auto old     = run_directory / "checkpoint.old";
      return !std::filesystem::exists(current) && std::filesystem::exists(old) ?
               old :
               current;
    }

    void
    Checkpoint::write(
      const RunRecord                           &record,
      const std::function<void(std::ostream &)> &write_states) const
    {
      const auto  fresh   = run_directory / "checkpoint.new";
      const auto  current = run_directory / "checkpoint";
      const auto  old     = run_directory / "checkpoint.old";
      std::string error;
      // Each part ends in a collective check, so that no process waits for
      // one that failed.
      if (rank == 0)
        try
          {
            std::filesystem::remove_all(fresh);
            std::filesystem::create_directories(fresh);
          }
        catch (const std::exception &e)
          {
            error = "Cannot create the checkpoint folder '" + fresh.string() +
                    "': " + e.what();
          }
      throw_if_any(communicator, error);
      try
        {
          std::ofstream out(file_in(fresh), std::ios::binary);
          out << magic << '\n' << build_line << '\n';
          {
            boost::archive::binary_oarchive archive(out);
            RunRecord                       copy = record;
            transfer(archive, copy);
          }
          write_states(out);
          out.close();
          if (!out)
            error = "Cannot write the checkpoint '" + file_in(fresh).string() +
                    "': " + std::strerror(errno) + ".";
        }
      catch (const std::exception &e)
        {
          error = "Cannot write the checkpoint in '" + fresh.string() +
                  "': " + e.what() + " (" + std::strerror(errno) + ").";
        }
      try
        {
          throw_if_any(communicator, error);
        }
      catch (const InputError &failure)
        {
          // A half-written checkpoint is never left behind (a full disk
          // gets its space back); the last whole one stays in place.
          std::error_code ignored;
          if (rank == 0)
            std::filesystem::remove_all(fresh, ignored);
          throw InputError(std::string(failure.what()) +
                           " The partial checkpoint was removed; the last "
                           "whole one, if any, is in '" +
                           current.string() +
                           "', and statistics.csv is whole up to its last "
                           "complete row.");
        }
      // Every process has closed its file: the new one replaces the old.
      if (rank == 0)
        try
          {
            std::filesystem::remove_all(old);
            if (std::filesystem::exists(current))
              std::filesystem::rename(current, old);
            std::filesystem::rename(fresh, current);
            std::filesystem::remove_all(old);
          }
        catch (const std::exception &e)
          {
            error = "Cannot put the new checkpoint in place in '" +
                    run_directory.string() + "': " + e.what();
          }
      throw_if_any(communicator, error);
    }

    RunRecord
    Checkpoint::read(
      const std::function<void(std::istream &, const std::string &)>
        &read_states) const
    {
      const auto  folder = directory();
      const auto  file   = file_in(folder);
      std::string error;
      RunRecord   record;
      if (!std::filesystem::exists(folder))
        error = "Run/Resume = true, but '" + run_directory.string() +
                "' holds no checkpoint (no folder 'checkpoint'): run without "
                "Resume first (Run/Checkpoint every (stages) > 0).";
      else if (!std::filesystem::exists(file))
        {
          std::string found;
          for (const auto &entry : std::filesystem::directory_iterator(folder))
            found +=
              (found.empty() ? "" : ", ") + entry.path().filename().string();
          error = "The checkpoint in '" + folder.string() + "' has no '" +
                  file.filename().string() + "' (it holds: " + found +
                  "): resume on as many MPI processes as the run that "
                  "wrote it.";
        }
      else
        try
          {
            std::ifstream in(file, std::ios::binary);
            std::string   first_line, second_line;
            std::getline(in, first_line);
            if (first_line != magic)
              throw InputError(
                first_line.rfind(magic_start, 0) == 0 ?
                  "'" + file.string() + "' is a checkpoint of format " +
                    first_line.substr(magic_start.size()) +
                    ", written by another version of grainczm; this one "
                    "reads format " +
                    magic.substr(magic_start.size()) +
                    ": resume with the version that wrote it, or run anew "
                    "(Run/Resume = false)." :
                  "it does not start with '" + magic + "'");
            std::getline(in, second_line);
            if (second_line != build_line)
              throw InputError("'" + file.string() +
                               "' was written by a build whose binary "
                               "layout differs (" +
                               second_line + "; this build: " + build_line +
                               "): resume with the build that wrote it, or "
                               "run anew (Run/Resume = false).");
            {
              boost::archive::binary_iarchive archive(in);
              transfer(archive, record);
            }
            if (read_states)
              read_states(in, file.string());
          }
        catch (const std::exception &e)
          {
            const std::string what = e.what();
            error = what.rfind("'" + file.string() + "'", 0) == 0 ?
                      what :
                      "The checkpoint '" + file.string() +
                        "' cannot be read (" + what +
                        "): it is truncated, corrupt or from another "
                        "version of grainczm.";
          }
      throw_if_any(communicator, error);
      // Every process must be at the same stage (a copy mixed from two
      // checkpoints would not be).
      const unsigned int lowest =
        dealii::Utilities::MPI::min(record.stage, communicator);
      if (lowest != dealii::Utilities::MPI::max(record.stage, communicator))
        throw InputError("The checkpoint in '" + folder.string() +
                         "' mixes files of different stages.");
      return record;
    }
  } // namespace Output
} // namespace grainczm
