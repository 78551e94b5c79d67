#ifndef grainczm_output_checkpoint_h
#define grainczm_output_checkpoint_h

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace grainczm
{
  namespace Output
  {
    /// What a run records beside the model's and the solver's state, so
    /// that a resumed run continues its tables, series and log.
    struct RunRecord
    {
      /// The resolved parameters that decide the run's path (those that may
      /// change on resuming set to fixed values): a resume compares them.
      std::string  parameters;
      unsigned int stage       = 0;     ///< the last stage done
      bool         finished    = false; ///< the run ended there
      double       peak_stress = 0.;    ///< largest |axial stress| so far [Pa]
      double       wall_time   = 0.;    ///< summed over the run's sessions [s]
      /// Process 0: the statistics rows and the snapshot series so far.
      std::vector<std::vector<double>>            statistics_rows;
      std::vector<std::pair<double, std::string>> grains_series,
        interfaces_series;
    };

    /**
     * A run's restart point on disk: `<run directory>/checkpoint/`, one
     * file per MPI process (`process-<rank>-of-<n>.bin`) holding the
     * RunRecord and whatever the model and solver write after it (boost
     * binary archives). A new checkpoint is written into `checkpoint.new/`
     * and takes the old one's place only when every process has closed its
     * file, so a run stopped while writing keeps the previous checkpoint
     * whole. The files are specific to this build and machine (binary
     * archives), like a core dump: they are for resuming, not for keeping.
     */
    class Checkpoint
    {
    public:
      Checkpoint(const std::filesystem::path &run_directory,
                 const MPI_Comm               communicator);

      /// Collective: writes @p record, then calls @p write_states on the
      /// same stream (the model's and the solver's state).
      void
      write(const RunRecord                           &record,
            const std::function<void(std::ostream &)> &write_states) const;

      /**
       * Collective: reads the record, then calls @p read_states with the
       * stream and the file's name. Throws InputError on every process,
       * naming the file, if there is no checkpoint, if it was written by
       * another number of processes, or if it cannot be read. Without
       * @p read_states only the record is read (to check a resume before
       * anything is set up or written).
       */
      RunRecord
      read(const std::function<void(std::istream &, const std::string &)>
             &read_states = {}) const;

      /// The folder of the current checkpoint.
      std::filesystem::path
      directory() const;

    private:
      std::filesystem::path
      file_in(const std::filesystem::path &folder) const;

      std::filesystem::path run_directory;
      MPI_Comm              communicator;
      unsigned int          rank, n_processes;
    };
  } // namespace Output
} // namespace grainczm

#endif
