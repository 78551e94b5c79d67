// dump_statistics_h5 <statistics.h5>: prints the column names and every row
// of a run's statistics.h5 as CSV (17 digits), for the kill test
// (check_kill.sh), which compares them with statistics.csv. Exit status 1
// if the file cannot be read as a statistics table.
#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  if (argc != 2)
    {
      std::cerr << "usage: dump_statistics_h5 <statistics.h5>\n";
      return 2;
    }
  try
    {
      dealii::HDF5::File file(argv[1],
                              dealii::HDF5::File::FileAccessMode::open);
      const auto         table =
        file.open_dataset("statistics").read<dealii::FullMatrix<double>>();
      std::cout << file.get_attribute<std::string>("columns") << "\n"
                << std::setprecision(17);
      for (unsigned int r = 0; r < table.m(); ++r)
        for (unsigned int c = 0; c < table.n(); ++c)
          std::cout << table(r, c) << (c + 1 < table.n() ? "," : "\n");
    }
  catch (const std::exception &e)
    {
      std::cerr << "dump_statistics_h5: " << argv[1]
                << " is not a readable statistics table: " << e.what() << "\n";
      return 1;
    }
  return 0;
}
