#ifndef grainczm_model_partition_h
#define grainczm_model_partition_h

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/shared_tria.h>

#include <memory>

namespace grainczm
{
  namespace Model
  {
    /**
     * A parallel::shared::Triangulation (every process holds the whole
     * mesh) whose cells are given to the processes in slabs across its
     * longer extent, by cell centre. Graph partitioners (METIS, Zoltan) see
     * a grain mesh as thousands of disconnected grains (the node copies
     * share no face) and scatter them; slabs keep the interface pairs that
     * cross processes few: only those on the cuts.
     */
    template <int dim>
    std::unique_ptr<dealii::parallel::shared::Triangulation<dim>>
    make_slab_partitioned_triangulation(const MPI_Comm communicator);

    /// Gives the active cells of @p triangulation to the processes in
    /// equal-count slabs (the partition callback of the above).
    template <int dim>
    void
    partition_in_slabs(
      dealii::parallel::shared::Triangulation<dim> &triangulation);
  } // namespace Model
} // namespace grainczm

#endif
