#include <grainczm/materials/material_library.h>
#include <grainczm/postprocess/postprocessors.h>

namespace grainczm
{
  namespace Postprocess
  {
    std::vector<std::unique_ptr<Postprocessor>>
    make_postprocessors(const Materials::MaterialLibrary &materials,
                        const double                      thickness)
    {
      std::vector<std::unique_ptr<Postprocessor>> list;
      list.push_back(std::make_unique<LoadAndStrains>(thickness));
      list.push_back(std::make_unique<Energies>());
      list.push_back(std::make_unique<CrackStates>());
      list.push_back(std::make_unique<Gauges>());
      list.push_back(
        std::make_unique<CrackLengths>(materials.n_interface_types()));
      return list;
    }
  } // namespace Postprocess
} // namespace grainczm
