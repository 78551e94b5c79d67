#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

#include <grainczm/postprocess/postprocessors.h>
#include <grainczm/run/statistics_columns.h>

namespace grainczm
{
  namespace Postprocess
  {
    std::pair<double, double>
    GaugeStrains::measure(const Model::GrainModel<2> &model,
                          const Model::VectorType    &u)
    {
      if (!model.has_platens())
        return {0., 0.}; // a lab specimen's gauges
      const dealii::Point<2> centre     = model.specimen_centre();
      const double           half_width = 0.25 * model.width(),
                   half_height          = 0.25 * model.height();
      const auto &dof_handler           = model.get_dof_handler();
      if (gauges.empty())
        for (const dealii::Point<2> &p :
             {dealii::Point<2>(centre[0], centre[1] - half_height),
              dealii::Point<2>(centre[0], centre[1] + half_height),
              dealii::Point<2>(centre[0] - half_width, centre[1]),
              dealii::Point<2>(centre[0] + half_width, centre[1])})
          {
            const auto found = dealii::GridTools::find_active_cell_around_point(
              model.get_mapping(), dof_handler, p);
            gauges.emplace_back(found.first, found.second);
          }
      const Model::VectorType &v = model.ghosted(u);
      std::array<double, 4>    value{};
      for (unsigned int g = 0; g < 4; ++g)
        if (gauges[g].first->is_locally_owned())
          {
            // The owner evaluates, the others add zero.
            const dealii::Quadrature<2> quadrature(gauges[g].second);
            dealii::FEValues<2>         fe_values(model.get_mapping(),
                                          dof_handler.get_fe(),
                                          quadrature,
                                          dealii::update_values);
            fe_values.reinit(gauges[g].first);
            std::vector<dealii::Tensor<1, 2>> displacement(1);
            fe_values[dealii::FEValuesExtractors::Vector(0)]
              .get_function_values(v, displacement);
            value[g] = displacement[0][g < 2 ? 1 : 0];
          }
      for (auto &x : value)
        x = dealii::Utilities::MPI::sum(x, model.get_communicator());
      return {-(value[1] - value[0]) / (2 * half_height),
              (value[3] - value[2]) / (2 * half_width)};
    }

    std::vector<std::string>
    Gauges::columns() const
    {
      return {Run::Columns::gauge_axial_strain,
              Run::Columns::gauge_lateral_strain};
    }

    void
    Gauges::append_values(const Model::GrainModel<2> &model,
                          const StepState            &state,
                          std::vector<double>        &row)
    {
      const auto [axial, lateral] = gauges.measure(model, state.displacement);
      row.push_back(axial);
      row.push_back(lateral);
    }
  } // namespace Postprocess
} // namespace grainczm
