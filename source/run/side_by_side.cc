#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/run/interruption.h>
#include <grainczm/run/side_by_side.h>

namespace grainczm
{
  namespace Run
  {
    void
    run_side_by_side(const ProcessGroups                            &groups,
                     const unsigned int                              n_items,
                     const std::function<void(unsigned int)>        &run_item,
                     const std::function<std::string(unsigned int)> &item_name,
                     const std::string &how_to_resume)
    {
      std::string error;
      int         interruption = 0;
      for (unsigned int i = 0; i < n_items; ++i)
        {
          if (!groups.runs(i) || !error.empty() || interruption != 0)
            continue;
          try
            {
              run_item(i);
            }
          catch (const Interrupted &e)
            {
              if (!groups.side_by_side())
                throw Interrupted(e.signal, e.what() + how_to_resume);
              interruption = e.signal;
            }
          catch (const InputError &e)
            {
              if (!groups.side_by_side())
                throw;
              error = item_name(i) + ": " + e.what();
            }
          catch (const std::exception &e)
            {
              if (!groups.side_by_side())
                throw;
              error = "internal error in " + item_name(i) + ": " + e.what();
            }
        }
      if (!groups.side_by_side())
        return;
      if (const int signal =
            dealii::Utilities::MPI::max(interruption, groups.whole()))
        throw Interrupted(signal,
                          "interrupted by " + signal_name(signal) +
                            "; each run stopped has its checkpoint." +
                            how_to_resume);
      for (const auto &message :
           dealii::Utilities::MPI::all_gather(groups.whole(), error))
        if (!message.empty())
          throw InputError(message);
    }
  } // namespace Run
} // namespace grainczm
