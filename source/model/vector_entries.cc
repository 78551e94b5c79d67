#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/model/vector_entries.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace grainczm
{
  namespace Model
  {
    std::vector<double>
    owned_entries(const VectorType &vector)
    {
      const double      *values = vector.trilinos_vector()[0];
      const unsigned int n      = vector.trilinos_vector().MyLength();
      return std::vector<double>(values, values + n);
    }

    void
    restore_owned_entries(const std::vector<double> &entries,
                          VectorType                &vector,
                          const std::string         &source,
                          const std::string         &what)
    {
      const std::size_t n = vector.trilinos_vector().MyLength();
      if (entries.size() != n)
        throw InputError("'" + source + "' holds " +
                         std::to_string(entries.size()) + " " + what +
                         " for this process, the model " + std::to_string(n) +
                         ": it belongs to another run.");
      std::copy(entries.begin(), entries.end(), vector.trilinos_vector()[0]);
    }

    LargestEntry
    largest_entry(const GrainModel<2> &model, const VectorType &vector)
    {
      // A non-finite entry ranks above every finite one.
      const auto size = [](const double value) {
        return std::isfinite(value) ? std::abs(value) :
                                      std::numeric_limits<double>::max();
      };
      const auto  &dof_handler = model.get_dof_handler();
      const auto  &fe          = dof_handler.get_fe();
      LargestEntry local;
      double       local_size = -1.;
      std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              if (vector.locally_owned_elements().is_element(dofs[i]) &&
                  size(vector(dofs[i])) > local_size)
                {
                  // Linear elements: shape function k of the base element
                  // belongs to vertex k.
                  const auto [component, vertex] =
                    fe.system_to_component_index(i);
                  local_size      = size(vector(dofs[i]));
                  local.value     = vector(dofs[i]);
                  local.dof       = dofs[i];
                  local.component = component;
                  local.position  = cell->vertex(vertex);
                }
          }
      const MPI_Comm communicator = vector.get_mpi_communicator();
      const auto     largest =
        dealii::Utilities::MPI::min_max_avg(local_size, communicator);
      std::array<double, 5> packed = {{local.value,
                                       static_cast<double>(local.dof),
                                       static_cast<double>(local.component),
                                       local.position[0],
                                       local.position[1]}};
      dealii::Utilities::MPI::broadcast(packed.data(),
                                        packed.size(),
                                        largest.max_index,
                                        communicator);
      LargestEntry entry;
      entry.value     = packed[0];
      entry.dof       = static_cast<dealii::types::global_dof_index>(packed[1]);
      entry.component = static_cast<unsigned int>(packed[2]);
      entry.position  = dealii::Point<2>(packed[3], packed[4]);
      return entry;
    }

    std::string
    describe_location(const LargestEntry &entry)
    {
      std::ostringstream out;
      out << "DoF " << entry.dof << " (" << (entry.component == 0 ? "x" : "y")
          << " at (" << entry.position[0] * 1e3 << ", "
          << entry.position[1] * 1e3 << ") mm)";
      return out.str();
    }
  } // namespace Model
} // namespace grainczm
