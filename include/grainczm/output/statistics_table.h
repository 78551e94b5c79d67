#ifndef grainczm_output_statistics_table_h
#define grainczm_output_statistics_table_h

#include <deal.II/lac/full_matrix.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace grainczm
{
  namespace Output
  {
    /**
     * The statistics of a run, one row per accepted step, kept on disk as it
     * grows: statistics.csv and statistics.txt are appended and flushed row
     * by row (ASPECT-style numbered header in the text file);
     * statistics.h5 (dataset "statistics", rows x columns, column names in
     * the attribute "columns") is rewritten after every row, beside the last
     * one and renamed over it. A run that is stopped keeps every row it
     * accepted; one killed at any moment leaves whole rows (and at most a
     * last CSV line without its newline) and a whole statistics.h5.
     */
    class StatisticsTable
    {
    public:
      /// @p columns: names carrying their SI unit, e.g. "axial_stress_Pa".
      StatisticsTable(const std::filesystem::path    &directory,
                      const std::vector<std::string> &columns);

      void
      add_row(const std::vector<double> &values);
      /// The rows so far (a checkpoint keeps them; a resumed run adds them
      /// again to a new table, which rewrites the same files).
      const std::vector<std::vector<double>> &
      all_rows() const;

    private:
      std::filesystem::path            directory;
      std::vector<std::string>         columns;
      std::vector<std::vector<double>> rows;
      std::ofstream                    csv, text;
    };
  } // namespace Output
} // namespace grainczm

#endif
