#ifndef grainczm_model_node_block_stiffness_h
#define grainczm_model_node_block_stiffness_h

#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <Epetra_BlockMap.h>

#include <vector>

namespace grainczm
{
  namespace Model
  {
    /**
     * The grains' stiffness K_grains as dim x dim blocks, one per pair of
     * nodes that share a cell, for the product f = K_grains u that every
     * residual (and so every explicit time step) needs.
     *
     * Why not Epetra's own product: an explicit step is bound by memory
     * traffic, and the CSR matrix spends 12 bytes per entry (value and column
     * index) and carries the interface couplings of the tangent's pattern as
     * stored zeros. Blocks need one column index per dim x dim values and
     * only the nodes a grain element couples, and they read u from the
     * ghosted vector that the interface loop imports anyway, so the product
     * needs no import of its own.
     *
     * It requires each node's dim DoFs to be consecutive and owned by one
     * process (deal.II's numbering of an FESystem of one vector-valued Q1
     * or P1 element); applicable() says whether that holds.
     */
    template <int dim>
    class NodeBlockStiffness
    {
    public:
      /// Blocks from the owned rows of @p matrix. @p ghost_map: the map of
      /// the ghosted vector the product reads; @p owned_map: that of the
      /// owned vector it writes.
      void
      reinit(const dealii::TrilinosWrappers::SparseMatrix &matrix,
             const Epetra_BlockMap                        &owned_map,
             const Epetra_BlockMap                        &ghost_map);

      /// Whether reinit() found the DoF layout this class needs.
      bool
      applicable() const;

      /// f = K u on the owned rows: @p u_ghost in the ghosted layout,
      /// @p f in the owned one.
      void
      vmult(const double *u_ghost, double *f) const;

      /// Stored blocks (for the log and the benchmark notes).
      std::size_t
      n_blocks() const;

    private:
      bool usable = false;
      /// Per owned node: where its blocks start in column and values.
      std::vector<unsigned int> row_start;
      /// Ghosted local index of each block's first (x) column.
      std::vector<int> column;
      /// dim x dim values per block, row-major.
      std::vector<double> values;
    };
  } // namespace Model
} // namespace grainczm

#endif
