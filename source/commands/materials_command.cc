#include <grainczm/base/parameter_file.h>
#include <grainczm/commands/commands.h>
#include <grainczm/materials/material_library.h>

#include <iostream>

namespace grainczm
{
  namespace Commands
  {
    void
    declare_materials_defaults(dealii::ParameterHandler &prm)
    {
      Materials::MaterialLibrary::declare_parameters(prm);
    }

    void
    run_materials(const ParameterFile &file)
    {
      dealii::ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      // A material file is usually included by a lab-test or suite file;
      // either may be given here, and its other sections are read (and
      // checked) but not used.
      declare_run_sections(prm);
      file.parse(prm);

      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);
      materials.print(std::cout);
    }
  } // namespace Commands
} // namespace grainczm
