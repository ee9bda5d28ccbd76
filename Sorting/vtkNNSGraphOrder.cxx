// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSGraphOrder.h"

#include "vtkNNSCandidatePairs.h"
#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSCycleBreaking.h"
#include "vtkNNSExteriorGraphOrder.h"
#include "vtkNNSFaceRelations.h"
#include "vtkNNSPairVerdicts.h"
#include "vtkNNSPhaseTimer.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>

namespace nnsvolume
{
namespace
{

/// The screen extents of the boundary cells, with their hulls and facing signs for the pair
/// tests.
void ComputeBoundaryExtents(const ConvexCells& cells, ScreenView& view)
{
  std::vector<std::int32_t> boundary;
  for (vtkIdType c = 0; c < cells.GetNumberOfCells(); ++c)
  {
    if (cells.IsBoundary(c))
    {
      boundary.push_back(static_cast<std::int32_t>(c));
    }
  }
  view.ComputeExtents(cells, &boundary, true);
}

/**
 * The relation's edges: the face relations, then the pairs' in pair order (one allocation,
 * not a doubling).  `uncertain`: the pair edges with a cell reaching behind the eye, sorted
 * (BreakCycles prefers them).
 */
std::vector<Edge> MakeEdges(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int8_t>& direction, size_t faceEdges, const std::vector<CellPair>& pairs,
  const std::vector<std::int8_t>& verdict, std::vector<Edge>& uncertain)
{
  const std::vector<SharedFace>& shared = cells.GetSharedFaces();
  std::vector<Edge> edges;
  edges.reserve(faceEdges +
    static_cast<size_t>(
      std::count_if(verdict.begin(), verdict.end(), [](std::int8_t v) { return v != 0; })));
  for (size_t i = 0; i < shared.size(); ++i)
  {
    if (direction[i] != 0)
    {
      edges.push_back(
        direction[i] > 0 ? Edge(shared[i].A, shared[i].B) : Edge(shared[i].B, shared[i].A));
    }
  }
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    if (verdict[k] == 0)
    {
      continue;
    }
    const std::int32_t a = pairs[k].first, b = pairs[k].second;
    edges.push_back(verdict[k] > 0 ? Edge(a, b) : Edge(b, a));
    if (view.GetExtent(a).BehindEye || view.GetExtent(b).BehindEye)
    {
      uncertain.push_back(edges.back());
    }
  }
  std::sort(uncertain.begin(), uncertain.end());
  return edges;
}

/// A topological order of the relation (freed on the way), cycles broken by the paper's rule.
void OrderComponents(const ConvexCells& cells, const ScreenView& view, std::vector<Edge>& edges,
  const std::vector<Edge>& uncertain, std::vector<vtkIdType>& order, OrderingStatistics& statistics,
  PhaseTimer& timer)
{
  const vtkIdType n = cells.GetNumberOfCells();
  CompressedRows graph;
  graph.Build(n, edges);
  std::vector<Edge>().swap(edges);
  std::vector<std::int32_t> roots(n);
  std::iota(roots.begin(), roots.end(), 0);
  timer.Mark("graph-build");
  ComponentWalker walker(n);
  std::unique_ptr<ComponentWalker> inner; // for the cycles, made when one is met
  std::vector<std::int32_t> stamps;
  std::int32_t nextStamp = 1;
  order.clear();
  order.reserve(n);
  walker.Walk(graph, roots, nullptr, 0,
    [&](const std::vector<std::int32_t>& component)
    {
      if (component.size() == 1)
      {
        order.push_back(component[0]);
        return;
      }
      if (!inner)
      {
        inner.reset(new ComponentWalker(n));
        stamps.assign(n, -1);
      }
      BreakCycles(
        cells, view, graph, uncertain, component, *inner, stamps, nextStamp, order, statistics);
    });
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  timer.Mark("components");
}

}

//------------------------------------------------------------------------------
// The phases each free what the next does not need, in the order that keeps the sort's memory
// peak where docs/benchmarks.md ("Sort memory") says it is.
void GraphOrder(const ConvexCells& cells, ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics, const ExteriorSpace* exterior)
{
  if (ExteriorOrders(exterior, view))
  {
    ExteriorGraphOrder(cells, view, *exterior, order, statistics);
    return;
  }
  PhaseTimer timer(statistics);
  ComputeBoundaryExtents(cells, view);
  timer.Mark("extents");
  std::vector<std::int8_t> direction;
  const size_t faceEdges = SharedFaceDirections(cells, view, direction);
  statistics.FaceRelations = static_cast<long long>(faceEdges);
  timer.Mark("shared-faces");

  PairSearch search;
  std::vector<CellPair> pairs = OverlappingBoundaryPairs(cells, view, nullptr, &timer, &search);
  statistics.CandidatePairs = static_cast<long long>(pairs.size());

  std::vector<std::int8_t> verdict = TestPairs(cells, view, pairs, statistics.Pairs);
  view.ClearCaches(); // the hulls and facing signs: nothing kept between frames
  timer.Mark("pair-tests");

  std::vector<Edge> uncertain;
  std::vector<Edge> edges = MakeEdges(cells, view, direction, faceEdges, pairs, verdict, uncertain);
  statistics.PairRelations += static_cast<long long>(edges.size() - faceEdges);
  std::vector<std::int8_t>().swap(direction);
  std::vector<CellPair>().swap(pairs);
  std::vector<std::int8_t>().swap(verdict);
  OrderComponents(cells, view, edges, uncertain, order, statistics, timer);
  statistics.Counters = { { "shared faces", static_cast<long long>(cells.GetSharedFaces().size()) },
    { "boundary cells", static_cast<long long>(search.BoundaryCells) },
    { "boundary faces", static_cast<long long>(search.BoundaryFaces) },
    { "boundary face pairs", static_cast<long long>(search.FacePairs) },
    { "candidate pairs", statistics.CandidatePairs },
    { "pair relations", statistics.PairRelations }, { "cycles", statistics.CyclesBroken } };
}

}
