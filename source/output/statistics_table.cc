#include <deal.II/base/hdf5.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/output/statistics_table.h>

#include <iomanip>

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
      for (unsigned int c = 0; c < values.size(); ++c)
        {
          csv << (c ? "," : "") << values[c];
          text << (c ? " " : "") << std::setw(15) << values[c];
        }
      csv << '\n';
      text << '\n';
      csv.flush();
      text.flush();

      dealii::FullMatrix<double> table(rows.size(), columns.size());
      for (unsigned int r = 0; r < rows.size(); ++r)
        for (unsigned int c = 0; c < columns.size(); ++c)
          table(r, c) = rows[r][c];
      std::string names;
      for (const auto &column : columns)
        names += (names.empty() ? "" : ",") + column;
      dealii::HDF5::File file((directory / "statistics.h5").string(),
                              dealii::HDF5::File::FileAccessMode::create);
      file.write_dataset("statistics", table);
      file.set_attribute("columns", names);
    }

    const std::vector<std::vector<double>> &
    StatisticsTable::all_rows() const
    {
      return rows;
    }
  } // namespace Output
} // namespace grainczm
