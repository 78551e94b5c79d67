#include <grainczm/model/node_block_stiffness.h>

#include <Epetra_CrsMatrix.h>

#include <algorithm>
#include <map>

namespace grainczm
{
  namespace Model
  {
    template <int dim>
    void
    NodeBlockStiffness<dim>::reinit(
      const dealii::TrilinosWrappers::SparseMatrix &matrix,
      const Epetra_BlockMap                        &owned_map,
      const Epetra_BlockMap                        &ghost_map)
    {
      usable = false;
      row_start.clear();
      column.clear();
      values.clear();
      const Epetra_CrsMatrix &crs        = matrix.trilinos_matrix();
      const Epetra_BlockMap  &column_map = crs.ColMap();
      const int               n_rows     = owned_map.NumMyElements();
      if (n_rows % dim != 0)
        return;
      // Each node's DoFs consecutive and starting at a multiple of dim in
      // the owned layout.
      for (int row = 0; row < n_rows; row += dim)
        for (int c = 1; c < dim; ++c)
          if (owned_map.GID(row + c) != owned_map.GID(row) + c)
            return;
      row_start.reserve(n_rows / dim + 1);
      for (int node = 0; node < n_rows / dim; ++node)
        {
          row_start.push_back(column.size());
          // Blocks of this node's dim rows, by the global DoF of the
          // block's first column; zero entries (the tangent's interface
          // couplings) are left out.
          std::map<long long, std::array<double, dim * dim>> blocks;
          for (int c = 0; c < dim; ++c)
            {
              const int row = crs.RowMap().LID(owned_map.GID(dim * node + c));
              if (row < 0)
                return;
              int     n_entries;
              double *entries;
              int    *indices;
              crs.ExtractMyRowView(row, n_entries, entries, indices);
              for (int k = 0; k < n_entries; ++k)
                {
                  if (entries[k] == 0.)
                    continue;
                  const long long gid   = column_map.GID(indices[k]);
                  const long long first = gid - gid % dim;
                  auto           &block = blocks[first];
                  block[c * dim + (gid - first)] += entries[k];
                }
            }
          for (const auto &[first, block] : blocks)
            {
              const int local = ghost_map.LID(static_cast<int>(first));
              // The first column's partners must follow it in the ghosted
              // layout too.
              if (local < 0)
                return;
              for (int c = 1; c < dim; ++c)
                if (ghost_map.LID(static_cast<int>(first + c)) != local + c)
                  return;
              column.push_back(local);
              values.insert(values.end(), block.begin(), block.end());
            }
        }
      row_start.push_back(column.size());
      usable = true;
    }

    template <int dim>
    bool
    NodeBlockStiffness<dim>::applicable() const
    {
      return usable;
    }

    template <int dim>
    std::size_t
    NodeBlockStiffness<dim>::n_blocks() const
    {
      return column.size();
    }

    template <>
    void
    NodeBlockStiffness<2>::vmult(const double *u, double *f) const
    {
      const std::size_t n_nodes = row_start.size() - 1;
      const double     *a       = values.data();
      for (std::size_t node = 0; node < n_nodes; ++node)
        {
          double fx = 0, fy = 0;
          for (unsigned int b = row_start[node]; b < row_start[node + 1]; ++b)
            {
              const double  ux = u[column[b]], uy = u[column[b] + 1];
              const double *block = a + 4 * b;
              fx += block[0] * ux + block[1] * uy;
              fy += block[2] * ux + block[3] * uy;
            }
          f[2 * node]     = fx;
          f[2 * node + 1] = fy;
        }
    }

    template class NodeBlockStiffness<2>;
  } // namespace Model
} // namespace grainczm
