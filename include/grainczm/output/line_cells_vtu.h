#ifndef grainczm_output_line_cells_vtu_h
#define grainczm_output_line_cells_vtu_h

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grainczm
{
  namespace Output
  {
    /// Point and cell data of a set of line cells.
    struct LineCells
    {
      /// Two end points per line cell, cell after cell [m].
      std::vector<std::array<double, 2>> points;
      /// Fields with one value per point.
      std::vector<std::pair<std::string, std::vector<double>>> point_data;
      /// Fields with one value per line cell.
      std::vector<std::pair<std::string, std::vector<double>>> cell_data;
    };

    /// Writes @p cells as a VTU file of line cells (VTK type 3): the
    /// grain-boundary interfaces in ParaView.
    void
    write_line_cells_vtu(const std::filesystem::path &file,
                         const LineCells             &cells);
  } // namespace Output
} // namespace grainczm

#endif
