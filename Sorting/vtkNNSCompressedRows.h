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

/// A graph in compressed rows: node v's row is Cells[Offsets[v] .. End(v)), its
/// predecessors or its successors as built.  Built by BuildFrom, the rows follow one another
/// (End(v) is Offsets[v + 1]); filled by FillFrom, each row has room for every edge that may
/// come to it and ends where its edges do.
struct CompressedRows
{
  std::vector<std::int32_t> Offsets;
  std::vector<std::int32_t> Ends;
  std::vector<std::int32_t> Cells;

  std::int32_t End(std::int32_t v) const { return this->Ends[v]; }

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
    this->Ends = std::move(fill);
  }

  /// As BuildFrom, in one pass over the edges: `room` (n + 1 offsets) gives each row room for
  /// at least the edges that come to it.  (Where the same edges come every time with only
  /// their way round changing, a row's room is the number of edges at its node, and the pass
  /// that counts them is saved.)
  template <typename ForEach>
  void FillFrom(const std::vector<std::int32_t>& room, ForEach&& forEach)
  {
    this->Offsets = room;
    this->Cells.resize(room.back());
    this->Ends.assign(room.begin(), room.end() - 1);
    forEach([this](std::int32_t first, std::int32_t second)
      { this->Cells[this->Ends[second]++] = first; });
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
