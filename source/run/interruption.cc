#include <deal.II/base/mpi.h>

#include <grainczm/run/interruption.h>

#include <unistd.h>

#include <csignal>

namespace grainczm
{
  namespace Run
  {
    namespace
    {
      volatile std::sig_atomic_t requested = 0;

      extern "C" void
      ask_to_stop(const int signal)
      {
        // Only async-signal-safe calls here.
        if (requested != 0 && signal != SIGUSR1)
          _exit(128 + signal);
        requested = signal;
      }
    } // namespace

    void
    install_interruption_handlers()
    {
      for (const int signal : {SIGINT, SIGTERM, SIGUSR1})
        std::signal(signal, ask_to_stop);
    }

    int
    requested_interruption(const MPI_Comm communicator)
    {
      return dealii::Utilities::MPI::max(static_cast<int>(requested),
                                         communicator);
    }

    std::string
    signal_name(const int signal)
    {
      return signal == SIGINT  ? "SIGINT" :
             signal == SIGTERM ? "SIGTERM" :
             signal == SIGUSR1 ? "SIGUSR1" :
                                 "signal " + std::to_string(signal);
    }
  } // namespace Run
} // namespace grainczm
