// The statistics table on disk: every row in CSV, text and HDF5 as soon as
// it is added; the progress line on the console.
#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/output/statistics_table.h>
#include <grainczm/run/progress_line.h>
#include <grainczm/run/time_left.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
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

TEST(ProgressLine, PlainLinesAreWholeLinesAtMostOnePerInterval)
{
  using grainczm::Run::ProgressLine;
  std::ostringstream every, rationed;
  ProgressLine       all(ProgressLine::Mode::lines, "ucs", 0., every);
  all.show("stage 1 of 4");
  all.show("stage 2 of 4");
  all.clear(); // nothing to erase in a plain line
  EXPECT_EQ(every.str(), "ucs: stage 1 of 4\nucs: stage 2 of 4\n");
  // A long interval: the first line shows, the next not yet.
  ProgressLine few(ProgressLine::Mode::lines, "", 1e6, rationed);
  few.show("first");
  EXPECT_FALSE(few.due());
  few.show("second");
  EXPECT_EQ(rationed.str(), "first\n");
}

TEST(ProgressLine, TerminalLineIsRewrittenInPlaceAndCutToTheWidth)
{
  using grainczm::Run::ProgressLine;
  std::ostringstream out;
  ProgressLine       line(ProgressLine::Mode::terminal, "", 0., out);
  // Standard output is not a terminal under ctest: 80 columns are assumed,
  // and a longer line is cut so that it cannot wrap.
  line.show(std::string(200, 'x'));
  EXPECT_EQ(out.str(), "\r\033[K" + std::string(79, 'x'));
  // Within a quarter of a second nothing is rewritten.
  line.show("too soon");
  EXPECT_EQ(out.str(), "\r\033[K" + std::string(79, 'x'));
  // Other output first erases the line, once.
  line.clear();
  line.clear();
  EXPECT_EQ(out.str(), "\r\033[K" + std::string(79, 'x') + "\r\033[K");
  std::ostringstream off_out;
  ProgressLine       off(ProgressLine::Mode::off, "", 0., off_out);
  off.show("never");
  EXPECT_TRUE(off_out.str().empty());
}

TEST(ProgressLine, AnUnknownModeIsANamedError)
{
  using grainczm::Run::ProgressLine;
  EXPECT_EQ(ProgressLine::mode_of("lines"), ProgressLine::Mode::lines);
  EXPECT_EQ(ProgressLine::mode_of("off"), ProgressLine::Mode::off);
  try
    {
      ProgressLine::mode_of("sometimes");
      FAIL() << "no error";
    }
  catch (const grainczm::InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("Run/Progress"),
                std::string::npos);
    }
}

// A compression test to 50 % post-peak: 1 s per step of 1 um towards 1 mm;
// the stress rises by 1 MPa a step to 100 MPa at step 100, then falls by
// 2 MPa a step. Before the fall the estimate is the bound to the final
// displacement; once the stress has fallen by more than 2 % of the peak,
// the time to 50 MPa at 2 MPa a second.
TEST(TimeLeftEstimate, FollowsTheFallToThePostPeakStopOnceThereIsOne)
{
  using grainczm::Run::TimeLeftEstimate;
  TimeLeftEstimate left(0., 1e-3, 0.5, false);
  EXPECT_LT(left.estimate().seconds, 0.);
  double peak = 0.;
  for (int step = 1; step <= 100; ++step)
    {
      peak = step * 1e6;
      left.record(step * 1e-6, -peak, -peak, step);
    }
  EXPECT_DOUBLE_EQ(left.estimate().seconds, 900.);
  EXPECT_EQ(left.estimate().target,
            "at most, to the final platen displacement");
  left.record(101e-6, -99e6, -peak, 101.); // 1 % down: not yet a fall
  EXPECT_NEAR(left.estimate().seconds, 101. * 899. / 101., 1e-9);
  left.record(102e-6, -96e6, -peak, 102.); // 4 MPa in 2 s
  EXPECT_DOUBLE_EQ(left.estimate().seconds, (96. - 50.) / 2.);
  EXPECT_EQ(left.estimate().target, "to the post-peak stop at the fall so far");

  // A peak confirmed under the rule of the displacement past it: the
  // travel to that rule's stop, 8 um from step 102's 102 um at 1 s a um.
  left.set_end_past_peak(108e-6);
  EXPECT_DOUBLE_EQ(left.estimate().seconds, 6.);
  EXPECT_EQ(left.estimate().target,
            "at most, to the end past the confirmed peak");
  // Confirmed only beyond that displacement: the run stops at this step.
  left.set_end_past_peak(100e-6);
  EXPECT_DOUBLE_EQ(left.estimate().seconds, 0.);
  left.set_end_past_peak(std::nullopt);
  EXPECT_DOUBLE_EQ(left.estimate().seconds, (96. - 50.) / 2.);

  // Without a stop rule the bound is the final displacement, said plainly.
  TimeLeftEstimate to_the_end(0., 1e-3, 0., false);
  to_the_end.record(1e-4, 5e6, 5e6, 10.);
  EXPECT_DOUBLE_EQ(to_the_end.estimate().seconds, 90.);
  EXPECT_EQ(to_the_end.estimate().target, "to the final platen displacement");
}
