// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSExteriorGraphOrder.h"

#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSExteriorCycles.h"
#include "vtkNNSExteriorSpace.h"
#include "vtkNNSFaceRelations.h"
#include "vtkNNSNearestFirst.h"
#include "vtkNNSPairVerdicts.h"
#include "vtkNNSPhaseTimer.h"

#include "vtkMath.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <utility>

namespace nnsvolume
{
namespace
{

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

/// The paper's tests on the pairs the exterior space cannot order (GetTestedPairs()), one
/// verdict per pair as TestPairs gives them.
std::vector<std::int8_t> ExteriorPairVerdicts(const ConvexCells& cells, ScreenView& view,
  const ExteriorSpace& exterior, OrderingStatistics& statistics, PhaseTimer& timer)
{
  const std::vector<CellPair>& pairs = exterior.GetTestedPairs();
  std::vector<std::int8_t> verdict;
  if (!pairs.empty())
  {
    // The screen data of the cells of the pairs that may not overlap (a pair that does for
    // certain needs none: CompareOverlapping).  (Every pair has its plane but where a cell
    // has no planes or its points are not numbers: no facing signs, CompareCells makes them
    // where it needs them.)
    view.ComputeExtents(cells, &exterior.GetScreenTestedCells(), true, false);
    timer.Mark("pair-data");
    verdict = TestPairs(cells, view, pairs, statistics.Pairs, &exterior.GetSeparatingPlanes(),
      &exterior.GetPairsOverlap());
    view.ClearCaches();
  }
  statistics.CandidatePairs = static_cast<long long>(pairs.size());
  timer.Mark("pair-tests");
  return verdict;
}

/**
 * The exterior graph's edges, for CompressedRows::BuildFrom: the face relations, the pairs'
 * in pair order, the pieces of plane's.  (No relation is uncertain: no cell reaches behind
 * the eye, see ExteriorOrders.)  Not the pieces of plane between a leaf and a cell that
 * overlaps another for certain: see ExteriorSpace::Build.
 */
class ExteriorEdges
{
public:
  ExteriorEdges(const ConvexCells& cells, const ExteriorSpace& exterior,
    const std::vector<std::int8_t>& direction, const std::vector<std::int8_t>& verdict,
    const std::vector<std::int8_t>& planeSide)
    : Shared(cells.GetSharedFaces())
    , Pairs(exterior.GetTestedPairs())
    , Adjacencies(exterior.GetAdjacencies())
    , OrderingAdjacencies(exterior.GetNumberOfOrderingAdjacencies())
    , Direction(direction)
    , Verdict(verdict)
    , PlaneSide(planeSide)
  {
  }

  /// add(first, second) for each edge, first drawn before second.
  template <typename Add>
  void operator()(Add&& add) const
  {
    for (size_t i = 0; i < this->Shared.size(); ++i)
    {
      Orient(this->Direction[i], this->Shared[i].A, this->Shared[i].B, add);
    }
    for (size_t k = 0; k < this->Pairs.size(); ++k)
    {
      Orient(this->Verdict[k], this->Pairs[k].first, this->Pairs[k].second, add);
    }
    for (size_t k = 0; k < this->OrderingAdjacencies; ++k)
    {
      const ExteriorSpace::Adjacency& adjacency = this->Adjacencies[k];
      Orient(this->PlaneSide[adjacency.Plane], adjacency.Back, adjacency.Front, add);
    }
  }

private:
  // An edge's way round by a select, not a branch: the faces and pieces of plane face the eye
  // or away from it about as often, and a branch on it would miss half the time.
  template <typename Add>
  static void Orient(std::int8_t side, std::int32_t back, std::int32_t front, Add&& add)
  {
    if (side != 0)
    {
      const bool forward = side > 0;
      add(forward ? back : front, forward ? front : back);
    }
  }

  const std::vector<SharedFace>& Shared;
  const std::vector<CellPair>& Pairs;
  const std::vector<ExteriorSpace::Adjacency>& Adjacencies;
  const size_t OrderingAdjacencies;
  const std::vector<std::int8_t>& Direction;
  const std::vector<std::int8_t>& Verdict;
  const std::vector<std::int8_t>& PlaneSide;
};

/**
 * The walk's roots: the nodes in their order (the cells' spatial order, then the leaves) --
 * or, where the overlapping cells' relations through leaves are left out
 * (ExteriorSpace::LeavesLeftOut), the cells nearest first, then the leaves.  Without those
 * relations the overlapping cells, and the cells around them, are partly unordered; from
 * roots nearest first the walk gives them their depth order wherever the relation allows it
 * (as OrderByRelationThenDepth does within a component), where roots in node order would
 * leave them in the walk's order, far from any depth order.  Every other mesh keeps the walk
 * in order, which reads the graph in order.
 */
std::vector<std::int32_t> WalkRoots(const ConvexCells& cells, const ScreenView& view,
  const ExteriorSpace& exterior, vtkIdType total, PhaseTimer& timer)
{
  const vtkIdType n = cells.GetNumberOfCells();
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
  return roots;
}

/// The components, front to back (a walk of the successors): each single cell or leaf as
/// itself in `sequence`, each larger one as ~k there, its nodes in components[k].
void FindComponents(const CompressedRows& graph, const std::vector<std::int32_t>& roots,
  ComponentWalker& walker, std::vector<std::int32_t>& sequence,
  std::vector<std::vector<std::int32_t>>& components)
{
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

/// The cells of `sequence` (back to front) in order, each component ~k's as `ordered`[k]
/// says; the leaves (n and on) left out.
void AssembleOrder(const std::vector<std::int32_t>& sequence,
  const std::vector<std::vector<vtkIdType>>& ordered, vtkIdType n, std::vector<vtkIdType>& order)
{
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
}

/// The sizes of what the exterior order built, for the profile.
std::vector<std::pair<const char*, long long>> ExteriorCounters(
  const ExteriorSpace& exterior, size_t components, size_t inComponents)
{
  const std::vector<std::uint8_t>& overlap = exterior.GetPairsOverlap();
  const size_t adjacencies = exterior.GetAdjacencies().size();
  return { { "exterior fragments", exterior.Fragments }, { "exterior tree nodes", exterior.Nodes },
    { "exterior leaves", exterior.AllLeaves },
    { "exterior empty leaves", exterior.GetNumberOfLeaves() },
    { "exterior conflicts", exterior.Conflicts }, { "exterior facing pairs", exterior.FacingPairs },
    { "adjacencies", static_cast<long long>(adjacencies) },
    { "tested pairs", static_cast<long long>(exterior.GetTestedCells().size()) },
    { "cells with screen data", static_cast<long long>(exterior.GetScreenTestedCells().size()) },
    { "candidate pairs", static_cast<long long>(exterior.GetTestedPairs().size()) },
    { "overlapping pairs", static_cast<long long>(std::count(overlap.begin(), overlap.end(), 1)) },
    { "overlapping cells", static_cast<long long>(exterior.GetOverlappingCells().size()) },
    { "leaves' pieces left out",
      static_cast<long long>(adjacencies - exterior.GetNumberOfOrderingAdjacencies()) },
    { "components", static_cast<long long>(components) },
    { "nodes in components", static_cast<long long>(inComponents) } };
}

}

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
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
  const std::vector<std::int8_t> verdict =
    ExteriorPairVerdicts(cells, view, exterior, statistics, timer);
  statistics.PairRelations += static_cast<long long>(
    std::count_if(verdict.begin(), verdict.end(), [](std::int8_t v) { return v != 0; }));

  // The relation, straight into compressed rows (no list of edges in between), as rows of
  // successors, the nodes to be drawn after each: the components of overlapping cells are
  // then walked on these rows, OrderByRelationThenDepth's, with no relation of their own
  // gathered.
  const vtkIdType total = n + exterior.GetNumberOfLeaves();
  const ExteriorEdges edges(cells, exterior, direction, verdict, planeSide);
  CompressedRows graph;
  graph.BuildFrom(total,
    [&edges](auto&& add)
    { edges([&add](std::int32_t first, std::int32_t second) { add(second, first); }); });
  std::vector<std::int8_t>().swap(direction);
  std::vector<std::int8_t>().swap(planeSide);
  timer.Mark("graph-build");

  // The components front to back, then back to front.
  std::vector<std::int32_t> sequence;
  std::vector<std::vector<std::int32_t>> components;
  ComponentWalker walker(total);
  FindComponents(
    graph, WalkRoots(cells, view, exterior, total, timer), walker, sequence, components);
  std::reverse(sequence.begin(), sequence.end());
  timer.Mark("components");
  size_t inComponents = 0;
  for (const auto& component : components)
  {
    inComponents += component.size();
  }
  const std::vector<std::vector<vtkIdType>> ordered =
    ExteriorCycles(cells, view, graph, walker, n, exterior.GetTestedCells(), statistics)
      .Order(components, exterior.GetTestedPairs());
  timer.Mark("exterior-cycles");
  graph = CompressedRows(); // freed before the order is made (the sort's memory peak)
  walker = ComponentWalker(0);
  AssembleOrder(sequence, ordered, n, order);
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  timer.Mark("cycles");
  statistics.Counters = ExteriorCounters(exterior, components.size(), inComponents);
}

}
