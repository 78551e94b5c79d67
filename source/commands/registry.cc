#include <grainczm/base/exceptions.h>
#include <grainczm/commands/commands.h>

namespace grainczm
{
  namespace Commands
  {
    const std::vector<Command> &
    all()
    {
      static const std::vector<Command> commands = {
        {"materials",
         "print the minerals, interface types and derived quantities "
         "(G_Ic, G_IIc, u_p, u_res, s_p, s_res, k_s)",
         &declare_materials_defaults,
         &run_materials},
        {"law",
         "drive one interface point along opening, shear, mixed, "
         "unload-reload and compression paths; write CSV and PNG curves",
         &declare_law_defaults,
         &run_law},
        {"mesh",
         "generate a Voronoi/Laguerre grain structure of the specimen, mesh "
         "it with gmsh, duplicate the grain-boundary nodes, write .msh, VTU "
         "and pictures",
         &declare_mesh_defaults,
         &run_mesh},
        {"run",
         "load a grain specimen between the platens and solve it: implicit "
         "(Newton with displacement control or arc-length path following) "
         "or explicit (damped central differences, staged loading); "
         "statistics.csv, log.txt, VTU",
         &declare_run_defaults,
         &run_run},
        {"resume",
         "continue a stopped explicit run from the checkpoint in its output "
         "directory (the run file it was started with; the same as run with "
         "Run/Resume = true)",
         &declare_run_defaults,
         &run_resume},
        {"suite",
         "run the seed's test programme (UCS, biaxial, Brazilian) and write "
         "a report against Table 4 (report.md, CSV, JSON, plots)",
         &declare_suite_defaults,
         &run_suite},
        {"study",
         "run a run or suite file over the values of one or two entries "
         "(sizes, mesh resolution, realizations, any law or solver entry), "
         "side by side; one results table, mesh-sequence orders, plots",
         &declare_study_defaults,
         &run_study}};
      return commands;
    }

    const Command &
    find(const std::string &name)
    {
      std::string names;
      for (const auto &command : all())
        {
          if (command.name == name)
            return command;
          names += (names.empty() ? "" : ", ") + command.name;
        }
      throw InputError("Unknown command '" + name + "'; the commands are: " +
                       names + ". See grainczm --help.");
    }
  } // namespace Commands
} // namespace grainczm
