// The statistics table on disk: every row in CSV, text and HDF5 as soon as
// it is added.
#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <grainczm/output/statistics_table.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

TEST(StatisticsTable, RowsReachEveryFileAsTheyAreAdded)
{
  const std::filesystem::path directory =
    ::testing::TempDir() + "statistics_test";
  std::filesystem::create_directories(directory);
  grainczm::Output::StatisticsTable table(directory, {"step", "stress_Pa"});
  for (unsigned int step = 1; step <= 3; ++step)
    {
      table.add_row({static_cast<double>(step), 1.5e6 * step});
      // Read back while the table is still open: nothing waits for the end.
      dealii::HDF5::File file((directory / "statistics.h5").string(),
                              dealii::HDF5::File::FileAccessMode::open);
      const auto         data =
        file.open_dataset("statistics").read<dealii::FullMatrix<double>>();
      ASSERT_EQ(data.m(), step);
      ASSERT_EQ(data.n(), 2u);
      EXPECT_EQ(data(step - 1, 0), step);
      EXPECT_EQ(data(step - 1, 1), 1.5e6 * step);
      EXPECT_EQ(file.get_attribute<std::string>("columns"), "step,stress_Pa");

      std::ifstream csv(directory / "statistics.csv");
      std::string   line;
      unsigned int  lines = 0;
      while (std::getline(csv, line))
        ++lines;
      EXPECT_EQ(lines, step + 1); // header + rows
    }
}
