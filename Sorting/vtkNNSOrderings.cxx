// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSOrderings.h"

#include "vtkNNSCandidatePairs.h"
#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSCycleBreaking.h"
#include "vtkNNSExteriorSpace.h"
#include "vtkNNSFaceRelations.h"
#include "vtkNNSNearestFirst.h"
#include "vtkNNSPairVerdicts.h"
#include "vtkNNSPhaseTimer.h"
#include "vtkNNSRelationThenDepth.h"
#include "vtkNNSScreenBins.h"
#include "vtkNNSScreenDepth.h"

#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace nnsvolume
{

namespace
{
// GraphOrder's phases.  Each frees what the next does not need, in the order that keeps the
// sort's memory peak where docs/benchmarks.md ("Sort memory") says it is.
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

/**
 * Can the exterior space order this view?  Not when a point is on or behind the eye plane
 * (the eye inside the grid: the relations of faces behind the eye are given up there, see
 * SharedFaceDirections), nor when a perspective eye is inside the box the leaves fill: the
 * leaf around it would hold relations along rays behind the eye too.
 */
bool ExteriorOrders(const ExteriorSpace* exterior, const ScreenView& view)
{
  if (!exterior || !exterior->IsBuilt() || view.AnyBehindEye)
  {
    return false;
  }
  if (view.Parallel)
  {
    return true;
  }
  const double* b = exterior->GetBounds();
  return !(view.Eye[0] >= b[0] && view.Eye[0] <= b[1] && view.Eye[1] >= b[2] &&
    view.Eye[1] <= b[3] && view.Eye[2] >= b[4] && view.Eye[2] <= b[5]);
}

/**
 * The side of each plane of the exterior space's pieces of plane the eye is on: +1, the
 * front side (a piece's Back drawn first), -1 the back side, 0 in the plane.  (Per plane, not
 * per piece: the relation reads a piece's through its plane.)
 */
std::vector<std::int8_t> ExteriorPlaneSides(const ExteriorSpace& exterior, const ScreenView& view)
{
  const std::vector<ExteriorSpace::Plane>& planes = exterior.GetPlanes();
  std::vector<std::int8_t> planeSide(planes.size());
  const double scale =
    view.Parallel ? 1.0 : vtkMath::Norm(view.Eye) + vtkMath::Norm(exterior.GetBounds(), 6);
  for (size_t k = 0; k < planes.size(); ++k)
  {
    const ExteriorSpace::Plane& p = planes[k];
    const double s =
      view.Parallel ? -vtkMath::Dot(p.N, view.Direction) : vtkMath::Dot(p.N, view.Eye) + p.D;
    planeSide[k] = s > 1e-12 * scale ? 1 : s < -1e-12 * scale ? -1 : 0;
  }
  return planeSide;
}

/**
 * Order the exterior graph's strongly connected components of more than one node, each in
 * its own small graph (local indices).  One of cells only is a cycle of the mesh itself,
 * broken by the paper's rule as GraphOrder does.  One that holds a leaf -- the convex
 * leaves, unlike the cells of a good mesh, can close cycles with the cells around them --
 * is first tried with its leaves' relations contracted into relations between its cells
 * (paths through leaves only): if they are acyclic, their order is the component's.  Else
 * it is ordered without its leaves as GraphOrder orders a whole mesh: its cells' own
 * relations (shared faces, interfaces) plus the paper's tests on its boundary cells whose
 * screen boxes overlap.  That is exact: every ray's relation between two of its cells runs
 * through the component.  Except in a component that holds cells which overlap (or may: a
 * cell of a tested pair, `overlappingCells`): no exact order exists there, and its boundary
 * pairs can be many (the decomposed flange tetrahedralised, before the relations through
 * the leaves of cells that overlap for certain were left out: one component of 235,108 cells
 * with 445,316 boundary pairs) -- it is ordered by its cells' own relations and, where they
 * say nothing, by depth (OrderByRelationThenDepth, walked on the graph's own rows with
 * `graphWalker`, the graph's).  `graph` holds each node's successors.  Returns each component's
 * cells in order (no leaves).
 */
std::vector<std::vector<vtkIdType>> OrderExteriorCycles(const ConvexCells& cells, ScreenView& view,
  const CompressedRows& graph, ComponentWalker& graphWalker, vtkIdType n,
  std::vector<std::vector<std::int32_t>>& components, const std::vector<CellPair>& testedPairs,
  const std::vector<std::int32_t>& overlappingCells, OrderingStatistics& statistics)
{
  std::vector<std::vector<vtkIdType>> ordered(components.size());
  constexpr size_t ContractionLimit = 4096; // nodes of a component
  std::vector<std::uint8_t> tested(components.size(), 0);
  // A node's position in the component being worked on, -1 for other nodes (made when a
  // component is met; reset after each).
  std::vector<std::int32_t> position;
  std::vector<std::int32_t> stamps;
  std::int32_t nextStamp = 1;
  // A component's cells' own relation in local indices (into `members`, its cells): the
  // graph's edges among them, straight from their rows of successors through one
  // cell-to-index map (an edge may repeat: no harm to an order).
  std::vector<std::int32_t> local; // a cell's index in the component being ordered, or -1
  auto cellRelation = [&](const std::vector<std::int32_t>& members)
  {
    if (local.empty())
    {
      local.assign(n, -1);
    }
    for (size_t i = 0; i < members.size(); ++i)
    {
      local[members[i]] = static_cast<std::int32_t>(i);
    }
    std::vector<Edge> edges;
    for (size_t i = 0; i < members.size(); ++i)
    {
      const std::int32_t v = members[i];
      for (std::int32_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
      {
        const std::int32_t w = graph.Cells[e];
        if (w < n && local[w] >= 0)
        {
          edges.emplace_back(static_cast<std::int32_t>(i), local[w]);
        }
      }
    }
    for (std::int32_t c : members)
    {
      local[c] = -1;
    }
    return edges;
  };
  // A component's relation in local indices (into `kept`, its cells) with the paths through
  // its leaves contracted: an edge between two cells wherever one reaches the other directly
  // or through leaves only (along the rows of successors).
  auto contractedRelation =
    [&](const std::vector<std::int32_t>& nodes, const std::vector<std::int32_t>& kept)
  {
    if (position.empty())
    {
      position.assign(graph.Offsets.size() - 1, -1);
    }
    std::vector<std::int32_t> keptIndex(nodes.size(), -1); // by position: index in kept
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      position[nodes[i]] = static_cast<std::int32_t>(i);
    }
    for (size_t i = 0; i < kept.size(); ++i)
    {
      keptIndex[position[kept[i]]] = static_cast<std::int32_t>(i);
    }
    std::vector<Edge> edges;
    std::vector<std::int32_t> stack;
    std::vector<std::int32_t> seen(nodes.size(), -1); // by position: the last cell it was met from
    for (size_t i = 0; i < kept.size(); ++i)
    {
      const auto c = static_cast<std::int32_t>(i);
      stack.assign(1, kept[i]);
      while (!stack.empty())
      {
        const std::int32_t v = stack.back();
        stack.pop_back();
        for (std::int32_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
        {
          const std::int32_t w = graph.Cells[e];
          const std::int32_t p = position[w];
          if (p < 0 || seen[p] == c)
          {
            continue;
          }
          seen[p] = c;
          if (keptIndex[p] >= 0)
          {
            edges.emplace_back(c, keptIndex[p]);
          }
          else
          {
            stack.push_back(w);
          }
        }
      }
    }
    for (std::int32_t v : nodes)
    {
      position[v] = -1;
    }
    return edges;
  };
  // Its order: components of the relation, each cycle broken by the paper's rule.
  auto orderLocal = [&](const std::vector<std::int32_t>& kept, const std::vector<Edge>& edges,
                      std::vector<vtkIdType>& out)
  {
    const auto m = static_cast<vtkIdType>(kept.size());
    CompressedRows relation;
    relation.Build(m, edges);
    ComponentWalker walker(m);
    stamps.assign(m, -1);
    std::vector<std::int32_t> roots(m);
    std::iota(roots.begin(), roots.end(), 0);
    std::vector<std::vector<std::int32_t>> parts;
    walker.Walk(relation, roots, nullptr, 0,
      [&parts](const std::vector<std::int32_t>& part) { parts.push_back(part); });
    const std::vector<Edge> noUncertain;
    for (const std::vector<std::int32_t>& part : parts)
    {
      if (part.size() == 1)
      {
        out.push_back(kept[part[0]]);
      }
      else
      {
        BreakCycles(cells, view, relation, noUncertain, part, walker, stamps, nextStamp, out,
          statistics, &kept);
      }
    }
  };

  std::vector<std::vector<std::int32_t>> kept(components.size());
  for (size_t k = 0; k < components.size(); ++k)
  {
    const std::vector<std::int32_t>& component = components[k];
    kept[k] = component;
    std::vector<std::int32_t>& cellsOnly = kept[k];
    cellsOnly.erase(
      std::remove_if(cellsOnly.begin(), cellsOnly.end(), [n](std::int32_t v) { return v >= n; }),
      cellsOnly.end());
    auto overlapping = [&overlappingCells](std::int32_t c)
    { return std::binary_search(overlappingCells.begin(), overlappingCells.end(), c); };
    if (cellsOnly.size() < component.size() &&
      std::any_of(cellsOnly.begin(), cellsOnly.end(), overlapping))
    {
      // (In the walk's order: this order needs no sorted cells.)  Walked on the graph's rows
      // by the graph's walker, which has finished every node: a walk from the component's
      // cells sees only them, their own relation with no leaf.
      if (position.empty())
      {
        position.assign(graph.Offsets.size() - 1, -1);
      }
      ordered[k].reserve(cellsOnly.size());
      RelationThenDepth(
        cells, view, cellsOnly, graph, graphWalker, nullptr, position, ordered[k], statistics);
      continue;
    }
    std::sort(cellsOnly.begin(), cellsOnly.end());
    if (cellsOnly.size() == component.size())
    {
      // Cells only: a cycle of the mesh itself.
      orderLocal(cellsOnly, cellRelation(cellsOnly), ordered[k]);
      continue;
    }
    if (component.size() <= ContractionLimit)
    {
      const std::vector<Edge> contracted = contractedRelation(component, cellsOnly);
      CompressedRows relation;
      relation.Build(static_cast<vtkIdType>(cellsOnly.size()), contracted);
      ComponentWalker walker(static_cast<vtkIdType>(cellsOnly.size()));
      std::vector<std::int32_t> roots(cellsOnly.size());
      std::iota(roots.begin(), roots.end(), 0);
      bool acyclic = true;
      walker.Walk(relation, roots, nullptr, 0,
        [&](const std::vector<std::int32_t>& part)
        {
          acyclic = acyclic && part.size() == 1;
          ordered[k].push_back(cellsOnly[part[0]]);
        });
      if (acyclic)
      {
        continue;
      }
      ordered[k].clear();
    }
    tested[k] = 1;
  }
  if (std::find(tested.begin(), tested.end(), 1) == tested.end())
  {
    return ordered;
  }

  // The tested components: their cells' own relations and the pair tests.
  // The pairs of all tested components found and tested at once (one parallel pass, not
  // one per component), each kept when both cells are in one component.
  std::vector<std::int32_t> componentOf(n, -1); // the tested component a cell is in
  std::vector<std::int32_t> testedCells;
  for (size_t k = 0; k < components.size(); ++k)
  {
    if (!tested[k])
    {
      continue;
    }
    for (std::int32_t c : kept[k])
    {
      componentOf[c] = static_cast<std::int32_t>(k);
      testedCells.push_back(c);
    }
  }
  std::sort(testedCells.begin(), testedCells.end());
  std::vector<std::int32_t> compared; // the boundary cells among them
  std::copy_if(testedCells.begin(), testedCells.end(), std::back_inserter(compared),
    [&cells](std::int32_t c) { return cells.IsBoundary(c) && cells.HasPlanes(c); });
  view.ComputeExtents(cells, &compared, true);
  std::vector<std::int32_t>().swap(compared);
  // (A pair the exterior space has the tests decide already is not tested again.)
  std::vector<CellPair> pairs = OverlappingBoundaryPairs(cells, view, &testedCells);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                [&](const CellPair& p)
                {
                  return componentOf[p.first] != componentOf[p.second] ||
                    std::binary_search(testedPairs.begin(), testedPairs.end(), p);
                }),
    pairs.end());
  const std::vector<std::int8_t> verdict = TestPairs(cells, view, pairs, statistics.Pairs);
  statistics.CandidatePairs += static_cast<long long>(pairs.size());
  std::vector<std::vector<Edge>> edges(components.size());
  for (size_t k = 0; k < components.size(); ++k)
  {
    if (tested[k])
    {
      edges[k] = cellRelation(kept[k]);
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p)
  {
    if (verdict[p] == 0)
    {
      continue;
    }
    const std::int32_t k = componentOf[pairs[p].first];
    const std::vector<std::int32_t>& members = kept[k];
    auto index = [&members](std::int32_t c)
    {
      return static_cast<std::int32_t>(
        std::lower_bound(members.begin(), members.end(), c) - members.begin());
    };
    const std::int32_t a = index(pairs[p].first), b = index(pairs[p].second);
    edges[k].push_back(verdict[p] > 0 ? Edge(a, b) : Edge(b, a));
    ++statistics.PairRelations;
  }
  for (size_t k = 0; k < components.size(); ++k)
  {
    if (tested[k])
    {
      orderLocal(kept[k], edges[k], ordered[k]);
    }
  }
  view.ClearCaches();
  return ordered;
}

/**
 * GraphOrder with the exterior space: the shared-face relations, the relations across the
 * pieces of plane between cells and empty leaves, and the paper's tests only on the pairs
 * of the cells the exterior space cannot order (overlapping cells, folded faces).
 */
void ExteriorGraphOrder(const ConvexCells& cells, ScreenView& view, const ExteriorSpace& exterior,
  std::vector<vtkIdType>& order, OrderingStatistics& statistics)
{
  PhaseTimer timer(statistics);
  const vtkIdType n = cells.GetNumberOfCells();
  std::vector<std::int8_t> direction;
  const size_t faceEdges = SharedFaceDirections(cells, view, direction);
  statistics.FaceRelations = static_cast<long long>(faceEdges);
  timer.Mark("shared-faces");

  std::vector<std::int8_t> planeSide = ExteriorPlaneSides(exterior, view);
  timer.Mark("exterior-space");

  // The paper's tests on the pairs the exterior space cannot order.
  const std::vector<std::int32_t>& tested = exterior.GetTestedCells();
  const std::vector<CellPair>& pairs = exterior.GetTestedPairs();
  const std::vector<std::uint8_t>& overlap = exterior.GetPairsOverlap();
  std::vector<std::int8_t> verdict;
  if (!pairs.empty())
  {
    // The screen data of the cells of the pairs that may not overlap (a pair that does for
    // certain needs none: CompareOverlapping).  (Every pair has its plane but where a cell
    // has no planes or its points are not numbers: no facing signs, CompareCells makes them
    // where it needs them.)
    view.ComputeExtents(cells, &exterior.GetScreenTestedCells(), true, false);
    timer.Mark("pair-data");
    verdict =
      TestPairs(cells, view, pairs, statistics.Pairs, &exterior.GetSeparatingPlanes(), &overlap);
    view.ClearCaches();
  }
  statistics.CandidatePairs = static_cast<long long>(pairs.size());
  timer.Mark("pair-tests");

  // The relation, straight into compressed rows (no list of edges in between): the face
  // relations, the pairs' in pair order, the pieces of plane's.  (No relation is uncertain:
  // no cell reaches behind the eye, see ExteriorOrders.)
  const std::vector<SharedFace>& shared = cells.GetSharedFaces();
  // (Not the pieces of plane between a leaf and a cell that overlaps another for certain:
  // see ExteriorSpace::Build.)
  const std::vector<ExteriorSpace::Adjacency>& adjacencies = exterior.GetAdjacencies();
  const size_t orderingAdjacencies = exterior.GetNumberOfOrderingAdjacencies();
  // (An edge's way round by a select, not a branch: the faces and pieces of plane face the eye
  // or away from it about as often, and a branch on it missed half the time.)
  auto orient = [](std::int8_t side, std::int32_t back, std::int32_t front, auto&& add)
  {
    if (side != 0)
    {
      const bool forward = side > 0;
      add(forward ? back : front, forward ? front : back);
    }
  };
  auto forEachEdge = [&](auto&& add)
  {
    for (size_t i = 0; i < shared.size(); ++i)
    {
      orient(direction[i], shared[i].A, shared[i].B, add);
    }
    for (size_t k = 0; k < pairs.size(); ++k)
    {
      orient(verdict[k], pairs[k].first, pairs[k].second, add);
    }
    for (size_t k = 0; k < orderingAdjacencies; ++k)
    {
      const ExteriorSpace::Adjacency& adjacency = adjacencies[k];
      orient(planeSide[adjacency.Plane], adjacency.Back, adjacency.Front, add);
    }
  };
  statistics.PairRelations += static_cast<long long>(
    std::count_if(verdict.begin(), verdict.end(), [](std::int8_t v) { return v != 0; }));
  const vtkIdType total = n + exterior.GetNumberOfLeaves();
  // (Rows of successors, the nodes to be drawn after each: the components of overlapping
  // cells are then walked on these rows, OrderByRelationThenDepth's, with no relation of
  // their own gathered.)
  CompressedRows graph;
  graph.BuildFrom(total,
    [&forEachEdge](auto&& add)
    { forEachEdge([&add](std::int32_t first, std::int32_t second) { add(second, first); }); });
  std::vector<std::int8_t>().swap(direction);
  std::vector<std::int8_t>().swap(planeSide);
  timer.Mark("graph-build");
  // The components, front to back (a walk of the successors), then back to front: a single
  // cell or leaf as itself, a larger one as ~k (components[k]).
  std::vector<std::int32_t> sequence;
  std::vector<std::vector<std::int32_t>> components;
  ComponentWalker walker(total);
  {
    // The walk's roots: the nodes in their order (the cells' spatial order, then the leaves)
    // -- or, where the overlapping cells' relations through leaves are left out
    // (ExteriorSpace::LeavesLeftOut), the cells nearest first, then the leaves.  Without those
    // relations the overlapping cells, and the cells around them, are partly unordered; from
    // roots nearest first the walk gives them their depth order wherever the relation allows
    // it (as OrderByRelationThenDepth does within a component).  With the nodes in order they
    // came out in the walk's order: the oracle's violations on TestNNSRealMeshes' decomposed
    // flange tetrahedralised were 1,115 and 1,810 (in a first form) instead of 37 and 20.
    // Every other mesh keeps the walk in order, which reads the graph in order.
    std::vector<std::int32_t> roots(total);
    std::iota(roots.begin(), roots.end(), 0);
    if (exterior.LeavesLeftOut())
    {
      const std::vector<std::array<float, 3>>& centres = exterior.GetCellCentres();
      // Each cell's depth: its centre's, along the view direction.
      const double* o = exterior.GetCentreOrigin();
      const double* d = view.Depth;
      const double offset = d[0] * o[0] + d[1] * o[1] + d[2] * o[2] + d[3];
      std::vector<double> depth(n);
      for (vtkIdType c = 0; c < n; ++c)
      {
        depth[c] = d[0] * centres[c][0] + d[1] * centres[c][1] + d[2] * centres[c][2] + offset;
      }
      const std::vector<std::int32_t> nearestFirst = NearestFirst(depth);
      std::copy(nearestFirst.begin(), nearestFirst.end(), roots.begin());
      timer.Mark("depth-roots");
    }
    walker.Walk(graph, roots, nullptr, 0,
      [&](const std::vector<std::int32_t>& component)
      {
        if (component.size() == 1)
        {
          sequence.push_back(component[0]);
        }
        else
        {
          sequence.push_back(~static_cast<std::int32_t>(components.size()));
          components.push_back(component);
        }
      });
  }
  std::reverse(sequence.begin(), sequence.end());
  timer.Mark("components");
  size_t inComponents = 0;
  for (const auto& component : components)
  {
    inComponents += component.size();
  }
  std::vector<std::vector<vtkIdType>> ordered =
    OrderExteriorCycles(cells, view, graph, walker, n, components, pairs, tested, statistics);
  timer.Mark("exterior-cycles");
  graph = CompressedRows(); // freed before the order is made (the sort's memory peak)
  walker = ComponentWalker(0);
  order.clear();
  order.reserve(n);
  for (std::int32_t entry : sequence)
  {
    if (entry < 0)
    {
      order.insert(order.end(), ordered[~entry].begin(), ordered[~entry].end());
    }
    else if (entry < n)
    {
      order.push_back(entry);
    }
  }
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  timer.Mark("cycles");
  statistics.Counters = { { "exterior fragments", exterior.Fragments },
    { "exterior tree nodes", exterior.Nodes }, { "exterior leaves", exterior.AllLeaves },
    { "exterior empty leaves", exterior.GetNumberOfLeaves() },
    { "exterior conflicts", exterior.Conflicts }, { "exterior facing pairs", exterior.FacingPairs },
    { "adjacencies", static_cast<long long>(adjacencies.size()) },
    { "tested pairs", static_cast<long long>(tested.size()) },
    { "cells with screen data", static_cast<long long>(exterior.GetScreenTestedCells().size()) },
    { "candidate pairs", static_cast<long long>(pairs.size()) },
    { "overlapping pairs", static_cast<long long>(std::count(overlap.begin(), overlap.end(), 1)) },
    { "overlapping cells", static_cast<long long>(exterior.GetOverlappingCells().size()) },
    { "leaves' pieces left out", static_cast<long long>(adjacencies.size() - orderingAdjacencies) },
    { "components", static_cast<long long>(components.size()) },
    { "nodes in components", static_cast<long long>(inComponents) } };
}
}

//------------------------------------------------------------------------------
void GraphOrder(const ConvexCells& cells, ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics, const ExteriorSpace* exterior)
{
  if (ExteriorOrders(exterior, view))
  {
    ExteriorGraphOrder(cells, view, *exterior, order, statistics);
    return;
  }
  PhaseTimer timer(statistics);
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