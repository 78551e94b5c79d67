#include <grainczm/base/exceptions.h>
#include <grainczm/base/mpi_tools.h>

#include <string>

namespace grainczm
{
  bool
  is_root(const MPI_Comm communicator)
  {
    return dealii::Utilities::MPI::this_mpi_process(communicator) == 0;
  }

  void
  on_root(const MPI_Comm communicator, const std::function<void()> &work)
  {
    std::string error;
    if (is_root(communicator))
      {
        try
          {
            work();
          }
        catch (const InputError &e)
          {
            error = e.what();
          }
        catch (const std::exception &e)
          {
            error = std::string("internal error on process 0: ") + e.what();
          }
      }
    error = dealii::Utilities::MPI::broadcast(communicator, error, 0);
    if (!error.empty())
      throw InputError(error);
  }
} // namespace grainczm
