#include <deal.II/base/hdf5.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/output/statistics_table.h>

#include <iomanip>
#include <sstream>

namespace grainczm
{
  namespace Output
  {
    StatisticsTable::StatisticsTable(const std::filesystem::path    &directory,
                                     const std::vector<std::string> &columns)
        : directory(directory)
        , columns(columns)
        , csv(directory / "statistics.csv")
        , text(directory / "statistics.txt")
    {
      if (!csv || !text)
        throw InputError("Cannot write the statistics into '" +
                         directory.string() + "'.");
      for (unsigned int c = 0; c < columns.size(); ++c)
        {
          csv << (c ? "," : "") << columns[c];
          text << "# " << c + 1 << ": " << columns[c] << '\n';
        }
      csv << '\n' << std::setprecision(10);
      text << std::setprecision(8);
    }

    void
    StatisticsTable::add_row(const std::vector<double> &values)
    {
      if (values.size() != columns.size())
        throw InputError("Internal error: a statistics row with " +
                         std::to_string(values.size()) + " values for " +
                         std::to_string(columns.size()) + " columns.");
      rows.push_back(values);
      // Each row goes out in one write, so that a run killed at any moment
      // leaves whole rows and at most a last line without its newline,
      // which readers skip (Lab::read_curve).
      std::ostringstream csv_row, text_row;
      csv_row << std::setprecision(10);
      text_row << std::setprecision(8);
      for (unsigned int c = 0; c < values.size(); ++c)
        {
          csv_row << (c ? "," : "") << values[c];
          text_row << (c ? " " : "") << std::setw(15) << values[c];
        }
      csv_row << '\n';
      text_row << '\n';
      csv << csv_row.str() << std::flush;
      text << text_row.str() << std::flush;

      dealii::FullMatrix<double> table(rows.size(), columns.size());
      for (unsigned int r = 0; r < rows.size(); ++r)
        for (unsigned int c = 0; c < columns.size(); ++c)
          table(r, c) = rows[r][c];
      std::string names;
      for (const auto &column : columns)
        names += (names.empty() ? "" : ",") + column;
      // Written beside and renamed over the last one: a kill during the
      // write leaves the previous file whole.
      const auto part = directory / "statistics.h5.part";
      {
        dealii::HDF5::File file(part.string(),
                                dealii::HDF5::File::FileAccessMode::create);
        file.write_dataset("statistics", table);
        file.set_attribute("columns", names);
      }
      std::filesystem::rename(part, directory / "statistics.h5");
    }

    const std::vector<std::vector<double>> &
    StatisticsTable::all_rows() const
    {
      return rows;
    }
  } // namespace Output
} // namespace grainczm
