#include <deal.II/numerics/data_out.h>

#include <grainczm/output/line_cells_vtu.h>
#include <grainczm/output/snapshots.h>

#include <cstdio>
#include <fstream>
#include <iomanip>

namespace grainczm
{
  namespace Output
  {
    namespace
    {
      void
      write_interfaces(const std::filesystem::path &file,
                       const Model::GrainModel<2>  &model,
                       const Mesh::GrainMeshData   &data)
      {
        // Two interface points per pair, in pair order: one line cell each.
        using Point = Model::InterfacePoint<2>;
        LineCells cells;
        for (const Point &p : model.interface_points())
          cells.points.push_back({{p.position[0], p.position[1]}});
        const auto field = [&](const char *name, const auto &value) {
          std::vector<double> values;
          for (const Point &p : model.interface_points())
            values.push_back(value(p));
          cells.point_data.emplace_back(name, values);
        };
        field("damage", [](const Point &p) { return p.committed.max_damage; });
        field("opening_m", [](const Point &p) { return p.committed_jump[0]; });
        field("slip_m", [](const Point &p) { return p.committed_jump[1]; });
        field("normal_traction_Pa",
              [](const Point &p) { return p.committed_traction[0]; });
        field("shear_traction_Pa",
              [](const Point &p) { return p.committed_traction[1]; });
        field("crack_state", [](const Point &p) {
          return static_cast<double>(p.committed.crack_state());
        });
        std::vector<double> types;
        for (const auto &pair : data.interfaces)
          types.push_back(pair.interface_type);
        cells.cell_data.emplace_back("interface_type", types);
        write_line_cells_vtu(file, cells);
      }
    } // namespace

    Snapshots::Snapshots(const std::filesystem::path &directory)
        : directory(directory)
    {}

    void
    Snapshots::write(const unsigned int              step,
                     const double                    time,
                     Model::GrainModel<2>           &model,
                     const Mesh::GrainMeshData      &data,
                     const Model::VectorType        &u,
                     const dealii::Triangulation<2> &triangulation)
    {
      const MPI_Comm communicator = model.get_communicator();
      const bool     root =
        dealii::Utilities::MPI::this_mpi_process(communicator) == 0;
      char number[16];
      std::snprintf(number, sizeof(number), "%04u", step);
      const std::string interfaces_file =
        std::string("interfaces-") + number + ".vtu";

      dealii::Vector<double> mineral(triangulation.n_active_cells()),
        grain(triangulation.n_active_cells()), xx, yy, xy;
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          mineral[cell->active_cell_index()] = cell->material_id();
          grain[cell->active_cell_index()] =
            data.cell_grain[cell->active_cell_index()];
        }
      model.cell_stresses(u, xx, yy, xy);
      dealii::DataOut<2> data_out;
      data_out.attach_dof_handler(model.get_dof_handler());
      data_out.add_data_vector(
        model.ghosted(u),
        std::vector<std::string>(2, "displacement"),
        dealii::DataOut<2>::type_dof_data,
        std::vector<
          dealii::DataComponentInterpretation::DataComponentInterpretation>(
          2, dealii::DataComponentInterpretation::component_is_part_of_vector));
      data_out.add_data_vector(mineral, "mineral");
      data_out.add_data_vector(grain, "grain");
      data_out.add_data_vector(xx, "stress_xx");
      data_out.add_data_vector(yy, "stress_yy");
      data_out.add_data_vector(xy, "stress_xy");
      data_out.build_patches(model.get_mapping());
      const std::string grains_file = data_out.write_vtu_with_pvtu_record(
        directory.string() + "/", "solution", step, communicator, 4);

      model.synchronize_interface_points();
      if (!root)
        return;
      write_interfaces(directory / interfaces_file, model, data);
      grains_series.emplace_back(time, grains_file);
      interfaces_series.emplace_back(time, interfaces_file);
      std::ofstream pvd(directory / "solution.pvd");
      dealii::DataOutBase::write_pvd_record(pvd, grains_series);
      std::ofstream pvd_interfaces(directory / "interfaces.pvd");
      dealii::DataOutBase::write_pvd_record(pvd_interfaces, interfaces_series);
    }

    const Snapshots::Series &
    Snapshots::grains() const
    {
      return grains_series;
    }

    const Snapshots::Series &
    Snapshots::interfaces() const
    {
      return interfaces_series;
    }

    void
    Snapshots::restore(const Series &grains, const Series &interfaces)
    {
      grains_series     = grains;
      interfaces_series = interfaces;
    }
  } // namespace Output
} // namespace grainczm
