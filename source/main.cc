// grainczm: only parses the command line and hands a parameter file to the
// command (doc/architecture.md).
#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/base/parameter_listing.h>
#include <grainczm/commands/commands.h>
#include <grainczm/run/interruption.h>

#include <iostream>
#include <string>

namespace
{
  void
  print_help(std::ostream &out)
  {
    out << "grainczm: grain-based cohesive finite-element model of granite\n\n"
           "Usage:\n"
           "  grainczm <command> <file.prm>       run a command\n"
           "  grainczm --print-parameters <command>\n"
           "                                      list every entry the command "
           "reads,\n"
           "                                      with default, allowed values "
           "and doc\n"
           "  grainczm --help                     this text\n\n"
           "Commands:\n";
    for (const auto &command : grainczm::Commands::all())
      out << "  " << command.name << std::string(12 - command.name.size(), ' ')
          << command.summary << "\n";
    out << "\nExamples:\n"
           "  grainczm law prm/law_demo.prm\n"
           "  grainczm materials prm/materials/lac_du_bonnet.prm\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  grainczm::Run::install_interruption_handlers();
  try
    {
      const std::vector<std::string> args(argv + 1, argv + argc);
      if (args.empty() || args[0] == "--help" || args[0] == "-h")
        {
          print_help(std::cout);
          return args.empty() ? 1 : 0;
        }
      if (args[0] == "--print-parameters")
        {
          if (args.size() != 2)
            throw grainczm::InputError(
              "--print-parameters takes one command name, e.g. "
              "'grainczm --print-parameters law'.");
          const auto              &command = grainczm::Commands::find(args[1]);
          dealii::ParameterHandler prm;
          command.declare_defaults(prm);
          grainczm::print_parameter_listing(prm, std::cout);
          return 0;
        }
      const auto &command = grainczm::Commands::find(args[0]);
      if (args.size() != 2)
        throw grainczm::InputError("'grainczm " + args[0] +
                                   "' takes exactly one parameter file, e.g. "
                                   "'grainczm " +
                                   args[0] + " prm/law_demo.prm'.");
      command.run(grainczm::ParameterFile(args[1]));
    }
  catch (const grainczm::InputError &error)
    {
      // Every process meets the same bad input; one message is enough.
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << "grainczm: error: " << error.what() << std::endl;
      return 1;
    }
  catch (const grainczm::Interrupted &error)
    {
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << "grainczm: " << error.what() << std::endl;
      return 128 + error.signal;
    }
  catch (const grainczm::NumericalFault &error)
    {
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << "grainczm: numerical fault: " << error.what() << std::endl;
      return 3;
    }
  catch (const std::exception &error)
    {
      std::cerr << "grainczm: internal error (please report): " << error.what()
                << std::endl;
      return 2;
    }
  return 0;
}
