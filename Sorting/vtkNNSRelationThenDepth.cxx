// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSRelationThenDepth.h"

#include "vtkNNSCycleBreaking.h"
#include "vtkNNSNearestFirst.h"

#include <algorithm>
#include <cstddef>
#include <numeric>

namespace nnsvolume
{
namespace
{

/// A node's cell id: (*ids)[node], or the node itself without `ids`.
std::int32_t CellOf(const std::vector<std::int32_t>* ids, std::int32_t node)
{
  return ids ? (*ids)[node] : node;
}

/// The nodes, nearest first by their cells' depth keys: each centre's screen Z (which grows
/// away from the eye).
std::vector<std::int32_t> NearestNodesFirst(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>& nodes, const std::vector<std::int32_t>* ids)
{
  const auto m = static_cast<vtkIdType>(nodes.size());
  std::vector<double> depth(m);
  for (vtkIdType i = 0; i < m; ++i)
  {
    const std::int32_t c = CellOf(ids, nodes[i]);
    const ConvexCells::PointId* points = cells.Points(c);
    const int n = cells.NumberOfPoints(c);
    double z = 0;
    for (int k = 0; k < n; ++k)
    {
      z += view.Point(points[k])[2];
    }
    depth[i] = z / n;
  }
  std::vector<std::int32_t> nearestFirst = NearestFirst(depth);
  std::vector<double>().swap(depth);
  for (std::int32_t& i : nearestFirst)
  {
    i = nodes[i];
  }
  return nearestFirst;
}

/// The relation among the nodes of `part`, in indices into it, as rows of predecessors:
/// gathered from their rows of `successors` through `localOf` (one -1 per node of the
/// graph; left so).
CompressedRows PartPredecessors(const CompressedRows& successors,
  const std::vector<std::int32_t>& part, std::vector<std::int32_t>& localOf)
{
  const auto size = static_cast<std::int32_t>(part.size());
  for (std::int32_t i = 0; i < size; ++i)
  {
    localOf[part[i]] = i;
  }
  CompressedRows relation;
  relation.BuildFrom(size,
    [&](auto&& add)
    {
      for (std::int32_t i = 0; i < size; ++i)
      {
        for (std::int32_t e = successors.Offsets[part[i]]; e < successors.Offsets[part[i] + 1]; ++e)
        {
          const std::int32_t j = localOf[successors.Cells[e]];
          if (j >= 0)
          {
            add(i, j);
          }
        }
      }
    });
  for (std::int32_t v : part)
  {
    localOf[v] = -1;
  }
  return relation;
}

/// A cycle of the relation (a component of more than one node), broken by the paper's rule,
/// back to front, on its own predecessors, into `broken` (cell ids).
void BreakPart(const ConvexCells& cells, const ScreenView& view, const CompressedRows& successors,
  const std::vector<std::int32_t>& part, const std::vector<std::int32_t>* nodeIds,
  std::vector<std::int32_t>& localOf, std::vector<vtkIdType>& broken,
  OrderingStatistics& statistics)
{
  if (localOf.empty())
  {
    localOf.assign(successors.Offsets.size() - 1, -1);
  }
  const auto size = static_cast<std::int32_t>(part.size());
  std::vector<std::int32_t> ids(size), members(size);
  for (std::int32_t i = 0; i < size; ++i)
  {
    ids[i] = CellOf(nodeIds, part[i]);
    members[i] = i;
  }
  const CompressedRows relation = PartPredecessors(successors, part, localOf);
  ComponentWalker breaker(size);
  std::vector<std::int32_t> stamps(size, -1);
  std::int32_t nextStamp = 1;
  const std::vector<Edge> noUncertain;
  broken.clear();
  BreakCycles(cells, view, relation, noUncertain, members, breaker, stamps, nextStamp, broken,
    statistics, &ids);
}

}

//------------------------------------------------------------------------------
void RelationThenDepth(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>& nodes, const CompressedRows& successors, ComponentWalker& walker,
  const std::vector<std::int32_t>* ids, std::vector<std::int32_t>& localOf,
  std::vector<vtkIdType>& out, OrderingStatistics& statistics)
{
  const std::vector<std::int32_t> nearestFirst = NearestNodesFirst(cells, view, nodes, ids);
  // One depth-first walk of the successors (the cells to be drawn after a cell), from the
  // nearest cell on: each of the relation's components comes out after every component to
  // be drawn after it -- front to back -- and the cells the relation leaves unordered come
  // out nearest first.  Backwards, that is a back-to-front order that keeps the depth order
  // wherever the relation allows it.  A relation that holds a far cell until a near one is
  // drawn draws the far one just after the near one, the near one at its own depth's place
  // (as a queue of the ready cells, farthest first, would; the walk needs no queue).  A walk
  // of the predecessors from the farthest cell on would draw the near one first of all
  // instead, before every cell farther than it.
  const size_t start = out.size();
  // A cycle is broken back to front and appended backwards.
  std::vector<vtkIdType> broken;
  // (Nodes from the number of cells on -- the exterior graph's leaves, all finished -- are
  // passed over without a look at their state.)
  walker.Walk(
    successors, nearestFirst, nullptr, 0,
    [&](const std::vector<std::int32_t>& part)
    {
      if (part.size() == 1)
      {
        out.push_back(CellOf(ids, part[0]));
        return;
      }
      BreakPart(cells, view, successors, part, ids, localOf, broken, statistics);
      out.insert(out.end(), broken.rbegin(), broken.rend());
    },
    nullptr, static_cast<std::int32_t>(cells.GetNumberOfCells()));
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(start), out.end());
}

//------------------------------------------------------------------------------
void OrderByRelationThenDepth(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>& kept, const std::vector<Edge>& edges,
  std::vector<vtkIdType>& out, OrderingStatistics& statistics)
{
  const auto m = static_cast<vtkIdType>(kept.size());
  CompressedRows successors;
  successors.BuildFrom(m,
    [&edges](auto&& add)
    {
      for (const auto& e : edges)
      {
        add(e.second, e.first);
      }
    });
  std::vector<std::int32_t> nodes(m);
  std::iota(nodes.begin(), nodes.end(), 0);
  ComponentWalker walker(m);
  std::vector<std::int32_t> localOf;
  RelationThenDepth(cells, view, nodes, successors, walker, &kept, localOf, out, statistics);
}

}
