#include <grainczm/base/exceptions.h>
#include <grainczm/output/line_cells_vtu.h>

#include <fstream>
#include <iomanip>

namespace grainczm
{
  namespace Output
  {
    void
    write_line_cells_vtu(const std::filesystem::path &file,
                         const LineCells             &cells)
    {
      std::ofstream out(file);
      if (!out)
        throw InputError("Cannot write '" + file.string() + "'.");
      const std::size_t n = cells.points.size() / 2;
      out << std::setprecision(9)
          << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
             "version=\"0.1\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
          << 2 * n << "\" NumberOfCells=\"" << n << "\">\n<Points>\n<DataArray "
          << "type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto &p : cells.points)
        out << p[0] << ' ' << p[1] << " 0\n";
      out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" "
             "Name=\"connectivity\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i)
        out << 2 * i << ' ' << 2 * i + 1 << '\n';
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i)
        out << 2 * (i + 1) << '\n';
      out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i)
        out << "3\n";
      out << "</DataArray>\n</Cells>\n";
      const auto section = [&](const char *tag, const auto &fields) {
        out << '<' << tag << ">\n";
        for (const auto &[name, values] : fields)
          {
            out << "<DataArray type=\"Float64\" Name=\"" << name
                << "\" format=\"ascii\">\n";
            for (const double v : values)
              out << v << '\n';
            out << "</DataArray>\n";
          }
        out << "</" << tag << ">\n";
      };
      section("PointData", cells.point_data);
      section("CellData", cells.cell_data);
      out << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    }
  } // namespace Output
} // namespace grainczm
