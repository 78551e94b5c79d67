#include <grainczm/postprocess/postprocessors.h>
#include <grainczm/run/statistics_columns.h>

namespace grainczm
{
  namespace Postprocess
  {
    std::vector<std::string>
    LoadAndStrains::columns() const
    {
      namespace C = Run::Columns;
      return {C::step,
              C::platen_displacement,
              C::axial_stress,
              C::axial_strain,
              C::lateral_strain,
              C::volumetric_strain,
              C::top_reaction,
              C::bottom_reaction,
              C::load};
    }

    void
    LoadAndStrains::append_values(const Model::GrainModel<2> &model,
                                  const StepState            &state,
                                  std::vector<double>        &row)
    {
      const double force   = model.top_reaction();
      const double axial   = state.platen_displacement / model.height();
      const double lateral = model.lateral_strain(state.displacement);
      row.insert(row.end(),
                 {static_cast<double>(state.step),
                  state.platen_displacement,
                  force / model.width(),
                  axial,
                  lateral,
                  axial - lateral,
                  force,
                  model.bottom_reaction(),
                  force * thickness});
    }

    std::vector<std::string>
    Energies::columns() const
    {
      namespace C = Run::Columns;
      return {C::external_work,
              C::grain_energy,
              C::interface_work,
              C::elastic_energy,
              C::dissipated_energy};
    }

    void
    Energies::append_values(const Model::GrainModel<2> &model,
                            const StepState            &state,
                            std::vector<double>        &row)
    {
      const auto &u = state.displacement;
      row.insert(row.end(),
                 {model.external_work(),
                  model.grain_energy(u),
                  model.interface_work(),
                  model.grain_energy(u) + model.interface_elastic_energy(),
                  model.dissipated_energy()});
    }
  } // namespace Postprocess
} // namespace grainczm
