#include <grainczm/model/partition.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace grainczm
{
  namespace Model
  {
    template <int dim>
    void
    partition_in_slabs(
      dealii::parallel::shared::Triangulation<dim> &triangulation)
    {
      const unsigned int n_parts = dealii::Utilities::MPI::n_mpi_processes(
        triangulation.get_communicator());
      dealii::Point<dim> low, high;
      bool               first = true;
      for (const auto &v : triangulation.get_vertices())
        for (unsigned int d = 0; d < dim; ++d)
          {
            low[d]  = first ? v[d] : std::min(low[d], v[d]);
            high[d] = first ? v[d] : std::max(high[d], v[d]);
            if (d == dim - 1)
              first = false;
          }
      unsigned int axis = 0;
      for (unsigned int d = 1; d < dim; ++d)
        if (high[d] - low[d] > high[axis] - low[axis])
          axis = d;
      using Cell = typename dealii::Triangulation<dim>::active_cell_iterator;
      std::vector<std::pair<dealii::Point<dim>, Cell>> cells;
      for (const auto &cell : triangulation.active_cell_iterators())
        cells.emplace_back(cell->center(), cell);
      // Sorted by the long axis, ties by the others: the same order on
      // every process, whatever the mesh file's cell order.
      std::sort(cells.begin(),
                cells.end(),
                [axis](const auto &a, const auto &b) {
                  if (a.first[axis] != b.first[axis])
                    return a.first[axis] < b.first[axis];
                  for (unsigned int d = 0; d < dim; ++d)
                    if (a.first[d] != b.first[d])
                      return a.first[d] < b.first[d];
                  return false;
                });
      for (unsigned int i = 0; i < cells.size(); ++i)
        cells[i].second->set_subdomain_id(
          static_cast<dealii::types::subdomain_id>(
            (static_cast<unsigned long>(i) * n_parts) / cells.size()));
    }

    template <int dim>
    std::unique_ptr<dealii::parallel::shared::Triangulation<dim>>
    make_slab_partitioned_triangulation(const MPI_Comm communicator)
    {
      using Tria = dealii::parallel::shared::Triangulation<dim>;
      auto triangulation =
        std::make_unique<Tria>(communicator,
                               dealii::Triangulation<dim>::none,
                               false,
                               Tria::partition_custom_signal);
      Tria *tria = triangulation.get();
      triangulation->signals.create.connect(
        [tria]() { partition_in_slabs(*tria); });
      triangulation->signals.post_refinement.connect(
        [tria]() { partition_in_slabs(*tria); });
      return triangulation;
    }

    template std::unique_ptr<dealii::parallel::shared::Triangulation<2>>
    make_slab_partitioned_triangulation<2>(const MPI_Comm);
    template void
    partition_in_slabs(dealii::parallel::shared::Triangulation<2> &);
  } // namespace Model
} // namespace grainczm
