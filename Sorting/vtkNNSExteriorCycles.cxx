// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSExteriorCycles.h"

#include "vtkNNSCandidatePairs.h"
#include "vtkNNSCycleBreaking.h"
#include "vtkNNSPairVerdicts.h"
#include "vtkNNSRelationThenDepth.h"

#include <algorithm>
#include <iterator>
#include <numeric>

namespace nnsvolume
{

//------------------------------------------------------------------------------
ExteriorCycles::ExteriorCycles(const ConvexCells& cells, ScreenView& view,
  const CompressedRows& graph, ComponentWalker& graphWalker, vtkIdType n,
  const std::vector<std::int32_t>& overlappingCells, OrderingStatistics& statistics)
  : Cells(cells)
  , View(view)
  , Graph(graph)
  , GraphWalker(graphWalker)
  , N(n)
  , OverlappingCells(overlappingCells)
  , Statistics(statistics)
{
}

//------------------------------------------------------------------------------
std::vector<std::vector<vtkIdType>> ExteriorCycles::Order(
  const std::vector<std::vector<std::int32_t>>& components,
  const std::vector<CellPair>& testedPairs)
{
  std::vector<std::vector<vtkIdType>> ordered(components.size());
  std::vector<std::uint8_t> tested(components.size(), 0);
  std::vector<std::vector<std::int32_t>> kept(components.size());
  const vtkIdType n = this->N;
  for (size_t k = 0; k < components.size(); ++k)
  {
    const std::vector<std::int32_t>& component = components[k];
    kept[k] = component;
    std::vector<std::int32_t>& cellsOnly = kept[k];
    cellsOnly.erase(
      std::remove_if(cellsOnly.begin(), cellsOnly.end(), [n](std::int32_t v) { return v >= n; }),
      cellsOnly.end());
    if (cellsOnly.size() <= 1)
    {
      // A cell in a cycle with leaves alone: nothing to order.
      ordered[k].assign(cellsOnly.begin(), cellsOnly.end());
      continue;
    }
    if (this->OrderOverlapping(component, cellsOnly, ordered[k]))
    {
      continue;
    }
    std::sort(cellsOnly.begin(), cellsOnly.end());
    if (cellsOnly.size() == component.size())
    {
      // Cells only: a cycle of the mesh itself.
      this->OrderLocal(cellsOnly, this->CellRelation(cellsOnly), ordered[k]);
      continue;
    }
    tested[k] = 1;
  }
  if (std::find(tested.begin(), tested.end(), 1) != tested.end())
  {
    this->OrderTested(kept, tested, testedPairs, ordered);
  }
  return ordered;
}

//------------------------------------------------------------------------------
bool ExteriorCycles::OrderOverlapping(const std::vector<std::int32_t>& component,
  const std::vector<std::int32_t>& cellsOnly, std::vector<vtkIdType>& out)
{
  const std::vector<std::int32_t>& overlappingCells = this->OverlappingCells;
  auto overlapping = [&overlappingCells](std::int32_t c)
  { return std::binary_search(overlappingCells.begin(), overlappingCells.end(), c); };
  if (cellsOnly.size() == component.size() ||
    std::none_of(cellsOnly.begin(), cellsOnly.end(), overlapping))
  {
    return false;
  }
  // (In the walk's order: this order needs no sorted cells.)  Walked on the graph's rows
  // by the graph's walker, which has finished every node: a walk from the component's
  // cells sees only them, their own relation with no leaf.
  if (this->Position.empty())
  {
    this->Position.assign(this->Graph.Offsets.size() - 1, -1);
  }
  out.reserve(cellsOnly.size());
  RelationThenDepth(this->Cells, this->View, cellsOnly, this->Graph, this->GraphWalker, nullptr,
    this->Position, out, this->Statistics);
  return true;
}

//------------------------------------------------------------------------------
void ExteriorCycles::OrderTested(const std::vector<std::vector<std::int32_t>>& kept,
  const std::vector<std::uint8_t>& tested, const std::vector<CellPair>& testedPairs,
  std::vector<std::vector<vtkIdType>>& ordered)
{
  std::vector<std::int32_t> componentOf;
  const std::vector<CellPair> pairs =
    this->TestedComponentPairs(kept, tested, testedPairs, componentOf);
  const std::vector<std::int8_t> verdict =
    TestPairs(this->Cells, this->View, pairs, this->Statistics.Pairs);
  this->Statistics.CandidatePairs += static_cast<long long>(pairs.size());
  std::vector<std::vector<Edge>> edges(kept.size());
  for (size_t k = 0; k < kept.size(); ++k)
  {
    if (tested[k])
    {
      edges[k] = this->CellRelation(kept[k]);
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
    ++this->Statistics.PairRelations;
  }
  for (size_t k = 0; k < kept.size(); ++k)
  {
    if (tested[k])
    {
      this->OrderLocal(kept[k], edges[k], ordered[k]);
    }
  }
  this->View.ClearCaches();
}

//------------------------------------------------------------------------------
std::vector<CellPair> ExteriorCycles::TestedComponentPairs(
  const std::vector<std::vector<std::int32_t>>& kept, const std::vector<std::uint8_t>& tested,
  const std::vector<CellPair>& testedPairs, std::vector<std::int32_t>& componentOf)
{
  componentOf.assign(this->N, -1);
  std::vector<std::int32_t> testedCells;
  for (size_t k = 0; k < kept.size(); ++k)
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
  const ConvexCells& cells = this->Cells;
  std::vector<std::int32_t> compared; // the boundary cells among them
  std::copy_if(testedCells.begin(), testedCells.end(), std::back_inserter(compared),
    [&cells](std::int32_t c) { return cells.IsBoundary(c) && cells.HasPlanes(c); });
  this->View.ComputeExtents(cells, &compared, true);
  std::vector<std::int32_t>().swap(compared);
  // (A pair the exterior space has the tests decide already is not tested again.)
  std::vector<CellPair> pairs = OverlappingBoundaryPairs(cells, this->View, &testedCells);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                [&](const CellPair& p)
                {
                  return componentOf[p.first] != componentOf[p.second] ||
                    std::binary_search(testedPairs.begin(), testedPairs.end(), p);
                }),
    pairs.end());
  return pairs;
}

//------------------------------------------------------------------------------
std::vector<Edge> ExteriorCycles::CellRelation(const std::vector<std::int32_t>& members)
{
  // The graph's edges among them, straight from their rows of successors through one
  // cell-to-index map (an edge may repeat: no harm to an order).
  if (this->Local.empty())
  {
    this->Local.assign(this->N, -1);
  }
  std::vector<std::int32_t>& local = this->Local;
  for (size_t i = 0; i < members.size(); ++i)
  {
    local[members[i]] = static_cast<std::int32_t>(i);
  }
  const CompressedRows& graph = this->Graph;
  std::vector<Edge> edges;
  for (size_t i = 0; i < members.size(); ++i)
  {
    const std::int32_t v = members[i];
    for (std::int32_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
    {
      const std::int32_t w = graph.Cells[e];
      if (w < this->N && local[w] >= 0)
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
}

//------------------------------------------------------------------------------
void ExteriorCycles::OrderLocal(const std::vector<std::int32_t>& kept,
  const std::vector<Edge>& edges, std::vector<vtkIdType>& out)
{
  const auto m = static_cast<vtkIdType>(kept.size());
  CompressedRows relation;
  relation.Build(m, edges);
  ComponentWalker walker(m);
  this->Stamps.assign(m, -1);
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
      BreakCycles(this->Cells, this->View, relation, noUncertain, part, walker, this->Stamps,
        this->NextStamp, out, this->Statistics, &kept);
    }
  }
}

}
