// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCompressedRows.h
 * @brief  A graph of the "must be drawn before" relation in compressed rows (private).
 *
 * The graph sort's relation (GraphOrder, vtkNNSGraphOrder.h) is a directed graph on the
 * cells: an edge (first, second) says that first must be drawn before second.  Its
 * strongly connected components (vtkNNSComponentWalker.h) are walked on these rows.
 */

#ifndef vtkNNSCompressedRows_h
#define vtkNNSCompressedRows_h

#include "vtkType.h"

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace nnsvolume
{

/// An edge of the relation: first must be drawn before second.
using Edge = std::pair<std::int32_t, std::int32_t>;

/// A graph in compressed rows: node v's row is Cells[Offsets[v] .. Offsets[v + 1]), its
/// predecessors or its successors as built.
struct CompressedRows
{
  std::vector<std::int32_t> Offsets;
  std::vector<std::int32_t> Cells;

  /// From the edges `forEach` lists: forEach(add) calls add(first, second) for each edge
  /// (first drawn before second), the same edges in the same order each time it is called.
  /// Node second's row holds first: rows of predecessors.  (An add that swaps its two
  /// arguments makes rows of successors.)  Each row keeps the order the edges came in.
  template <typename ForEach>
  void BuildFrom(vtkIdType n, ForEach&& forEach)
  {
    this->Offsets.assign(n + 1, 0);
    forEach([this](std::int32_t, std::int32_t second) { ++this->Offsets[second + 1]; });
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    this->Cells.resize(this->Offsets.back());
    std::vector<std::int32_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    forEach([this, &fill](std::int32_t first, std::int32_t second)
      { this->Cells[fill[second]++] = first; });
  }

  /// The rows of predecessors of `n` nodes from a list of edges.
  void Build(vtkIdType n, const std::vector<Edge>& edges)
  {
    this->BuildFrom(n,
      [&edges](auto&& add)
      {
        for (const auto& e : edges)
        {
          add(e.first, e.second);
        }
      });
  }
};

}

#endif
