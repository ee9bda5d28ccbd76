// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCycleBreaking.h"

#include "vtkNNSScreenDepth.h"

#include <utility>

namespace nnsvolume
{
namespace
{

/// The strongly connected components among the nodes `left`, in the walk's order, without
/// the `skipped` edges.  The nodes are stamped with a new stamp of their own.
std::vector<std::vector<std::int32_t>> Split(const CompressedRows& graph,
  const std::vector<std::int32_t>& left, const std::vector<Edge>& skipped, ComponentWalker& walker,
  std::vector<std::int32_t>& stamps, std::int32_t& nextStamp)
{
  const std::int32_t stamp = nextStamp++;
  for (std::int32_t c : left)
  {
    stamps[c] = stamp;
  }
  std::vector<std::vector<std::int32_t>> parts;
  walker.Walk(
    graph, left, &stamps, stamp,
    [&parts](const std::vector<std::int32_t>& part) { parts.push_back(part); }, &skipped);
  return parts;
}

/// Puts the parts on the stack of those to order so that the first comes off it first.
void PushInOrder(
  std::vector<std::vector<std::int32_t>>& parts, std::vector<std::vector<std::int32_t>>& pending)
{
  for (auto it = parts.rbegin(); it != parts.rend(); ++it)
  {
    pending.push_back(std::move(*it));
  }
}

/// The paper's rule: the index in `nodes` of the cell whose nearest vertex is farthest from
/// the eye (of equal ones, the lowest node).
size_t NearestVertexFarthest(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>& nodes, const std::vector<std::int32_t>* ids)
{
  size_t pick = 0;
  double pickFront = -Infinity;
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    double front, rear;
    ZExtent(cells, view, ids ? (*ids)[nodes[i]] : nodes[i], front, rear);
    if (front > pickFront || (front == pickFront && nodes[i] < nodes[pick]))
    {
      pick = i;
      pickFront = front;
    }
  }
  return pick;
}

}

//------------------------------------------------------------------------------
void BreakCycles(const ConvexCells& cells, const ScreenView& view, const CompressedRows& graph,
  const std::vector<Edge>& uncertain, const std::vector<std::int32_t>& component,
  ComponentWalker& walker, std::vector<std::int32_t>& stamps, std::int32_t& nextStamp,
  std::vector<vtkIdType>& order, OrderingStatistics& statistics,
  const std::vector<std::int32_t>* ids)
{
  // The graph's nodes are cells, or with `ids` indices into it.
  auto cell = [ids](std::int32_t v) { return ids ? (*ids)[v] : v; };
  std::vector<std::vector<std::int32_t>> pending;
  pending.push_back(component);
  for (std::int32_t v : component)
  {
    statistics.CycleCells.push_back(cell(v));
  }
  bool uncertainKept = !uncertain.empty();
  while (!pending.empty())
  {
    std::vector<std::int32_t> current = std::move(pending.back());
    pending.pop_back();
    if (current.size() == 1)
    {
      order.push_back(cell(current[0]));
      continue;
    }
    if (uncertainKept)
    {
      // The first component still holds its uncertain edges: split it without them.
      uncertainKept = false;
      auto parts = Split(graph, current, uncertain, walker, stamps, nextStamp);
      if (parts.size() > 1)
      {
        PushInOrder(parts, pending);
        continue;
      }
    }
    const size_t pick = NearestVertexFarthest(cells, view, current, ids);
    order.push_back(cell(current[pick]));
    ++statistics.CyclesBroken;
    current.erase(current.begin() + pick);

    // Draw the parts in the order they came out.
    auto parts = Split(graph, current, uncertain, walker, stamps, nextStamp);
    PushInOrder(parts, pending);
  }
}

}
