// SPDX-License-Identifier: BSD-3-Clause
// The graph sort's algorithms on small hand-made graphs whose answer is worked out by hand:
// the relation in compressed rows, its strongly connected components (Pearce's form of
// Tarjan's walk), a cycle broken by the rule of Stein, Becker & Max (1994), "The Sorting
// Algorithm" (the cell whose nearest vertex is farthest from the eye goes first), the depth
// keys nearest first, and the order by the relation, then by depth.
#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSConvexCells.h"
#include "vtkNNSCycleBreaking.h"
#include "vtkNNSNearestFirst.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSPairTests.h"
#include "vtkNNSRelationThenDepth.h"

#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

using namespace nnsvolume;

namespace
{
using Nodes = std::vector<std::int32_t>;

/// Every component a walk from `roots` emits, in the order emitted.
std::vector<Nodes> Components(const CompressedRows& graph, vtkIdType n, const Nodes& roots,
  const std::vector<Edge>* skip = nullptr)
{
  ComponentWalker walker(n);
  std::vector<Nodes> components;
  walker.Walk(
    graph, roots, nullptr, 0, [&](const Nodes& component) { components.push_back(component); },
    skip);
  return components;
}

Nodes Sorted(Nodes nodes)
{
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

/**
 * Boxes one behind the other along the view, apart in x so that their projections do not
 * overlap, seen by a parallel camera on +z: box i spans z from Z[i] to Z[i] + 1, so the
 * larger Z[i], the nearer the box.  Node i of the graphs below is box i (ConvexCells numbers
 * the cells in an order of its own: Ids maps nodes to the sort's cells).
 */
struct BoxScene
{
  ConvexCells Cells;
  ScreenView View;
  Nodes Ids; // node i's cell

  explicit BoxScene(const std::vector<double>& z)
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> points;
    for (size_t i = 0; i < z.size(); ++i)
    {
      const double x0 = 3.0 * i, x1 = x0 + 1, z0 = z[i], z1 = z[i] + 1;
      const double corners[8][3] = { { x0, 0, z0 }, { x1, 0, z0 }, { x1, 1, z0 }, { x0, 1, z0 },
        { x0, 0, z1 }, { x1, 0, z1 }, { x1, 1, z1 }, { x0, 1, z1 } };
      vtkIdType ids[8];
      for (int k = 0; k < 8; ++k)
      {
        ids[k] = points->InsertNextPoint(corners[k]);
      }
      grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
    }
    grid->SetPoints(points);
    vtkNew<vtkCamera> camera;
    camera->SetPosition(1.5 * z.size(), 0.5, 60);
    camera->SetFocalPoint(1.5 * z.size(), 0.5, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelProjection(true);
    camera->SetClippingRange(0.1, 100);
    this->Cells.Build(grid);
    this->Cells.ComputePlanes(grid, true, 1e-6);
    vtkNew<vtkMatrix4x4> identity;
    this->View.Transform(grid, camera, identity);
    this->View.ComputeExtents(this->Cells, nullptr);
    this->Ids.assign(z.size(), -1);
    for (vtkIdType c = 0; c < this->Cells.GetNumberOfCells(); ++c)
    {
      this->Ids[this->Cells.InputId(c)] = static_cast<std::int32_t>(c);
    }
  }

  /// The nodes (boxes) of an order of the sort's cells.
  Nodes NodesOf(const std::vector<vtkIdType>& order) const
  {
    Nodes nodes;
    for (vtkIdType c : order)
    {
      nodes.push_back(static_cast<std::int32_t>(this->Cells.InputId(c)));
    }
    return nodes;
  }

  /// BreakCycles on the component `component` of the relation `edges` among the boxes.
  Nodes Break(const std::vector<Edge>& edges, const Nodes& component,
    const std::vector<Edge>& uncertain, OrderingStatistics& statistics) const
  {
    const auto n = static_cast<vtkIdType>(this->Ids.size());
    CompressedRows graph;
    graph.Build(n, edges);
    ComponentWalker walker(n);
    std::vector<std::int32_t> stamps(n, -1);
    std::int32_t nextStamp = 1;
    std::vector<vtkIdType> order;
    BreakCycles(this->Cells, this->View, graph, uncertain, component, walker, stamps, nextStamp,
      order, statistics, &this->Ids);
    return this->NodesOf(order);
  }

  /// OrderByRelationThenDepth on every box, related by `edges`.
  Nodes RelationThenDepth(const std::vector<Edge>& edges, OrderingStatistics& statistics) const
  {
    std::vector<vtkIdType> out;
    OrderByRelationThenDepth(this->Cells, this->View, this->Ids, edges, out, statistics);
    return this->NodesOf(out);
  }
};
}

// Rows of predecessors from an edge list: row v holds, in the order of the edges, the first
// node of each edge into v; a node with no edge has an empty row.  With the two nodes of each
// edge swapped, rows of successors.
TEST(GraphAlgorithms, CompressedRowsFromEdges)
{
  const std::vector<Edge> edges = { { 0, 2 }, { 1, 2 }, { 3, 0 }, { 2, 3 }, { 0, 1 } };
  CompressedRows predecessors;
  predecessors.Build(5, edges);
  // row 0: (3, 0); row 1: (0, 1); row 2: (0, 2) then (1, 2); row 3: (2, 3); row 4: none.
  EXPECT_EQ(predecessors.Offsets, (Nodes{ 0, 1, 2, 4, 5, 5 }));
  EXPECT_EQ(predecessors.Cells, (Nodes{ 3, 0, 0, 1, 2 }));

  CompressedRows successors;
  successors.BuildFrom(5,
    [&edges](auto&& add)
    {
      for (const Edge& e : edges)
      {
        add(e.second, e.first);
      }
    });
  // row 0: (0, 2) then (0, 1); row 1: (1, 2); row 2: (2, 3); row 3: (3, 0); row 4: none.
  EXPECT_EQ(successors.Offsets, (Nodes{ 0, 2, 3, 4, 5, 5 }));
  EXPECT_EQ(successors.Cells, (Nodes{ 2, 1, 2, 3, 0 }));

  CompressedRows empty;
  empty.Build(3, {});
  EXPECT_EQ(empty.Offsets, (Nodes{ 0, 0, 0, 0 }));
  EXPECT_TRUE(empty.Cells.empty());
}

// A DAG on rows of predecessors: every component is one node, and each comes after the
// nodes to be drawn before it.  2 before 0, 0 before 1, 3 before 1; from roots 0, 1, 2, 3 the
// walk goes down from 0 to 2 (emitted, then 0), from 1 to 0 (done) and 3 (emitted, then 1).
TEST(GraphAlgorithms, ComponentsOfADag)
{
  CompressedRows graph;
  graph.Build(4, { { 2, 0 }, { 0, 1 }, { 3, 1 } });
  EXPECT_EQ(
    Components(graph, 4, { 0, 1, 2, 3 }), (std::vector<Nodes>{ { 2 }, { 0 }, { 3 }, { 1 } }));
  // From the roots the other way round: 3 and 2 first (nothing before them), then 0, 1.
  EXPECT_EQ(
    Components(graph, 4, { 3, 2, 1, 0 }), (std::vector<Nodes>{ { 3 }, { 2 }, { 0 }, { 1 } }));
}

// A single cycle 0 -> 1 -> 2 -> 0 is one component; the node the walk entered it by (root
// 0) comes last.
TEST(GraphAlgorithms, ComponentOfASingleCycle)
{
  CompressedRows graph;
  graph.Build(3, { { 0, 1 }, { 1, 2 }, { 2, 0 } });
  const std::vector<Nodes> components = Components(graph, 3, { 0, 1, 2 });
  ASSERT_EQ(components.size(), 1u);
  EXPECT_EQ(Sorted(components[0]), (Nodes{ 0, 1, 2 }));
  EXPECT_EQ(components[0].back(), 0);
}

// Two cycles, {0, 1} and {2, 3}, joined by the edge 1 -> 2: two components, {0, 1} first
// (drawn before), even from roots that start in {2, 3}.  Node 4 has no edges: a component
// of its own, where its root comes.
TEST(GraphAlgorithms, TwoCyclesJoinedByAnEdge)
{
  CompressedRows graph;
  graph.Build(5, { { 0, 1 }, { 1, 0 }, { 2, 3 }, { 3, 2 }, { 1, 2 } });
  const std::vector<Nodes> components = Components(graph, 5, { 4, 2, 3, 0, 1 });
  ASSERT_EQ(components.size(), 3u);
  EXPECT_EQ(components[0], (Nodes{ 4 }));
  EXPECT_EQ(Sorted(components[1]), (Nodes{ 0, 1 }));
  EXPECT_EQ(Sorted(components[2]), (Nodes{ 2, 3 }));
  EXPECT_EQ(components[2].back(), 2); // the walk entered {2, 3} by root 2
}

// Isolated nodes and a lone edge, no self-loops: each node is its own component, in the
// roots' order but for 0, which comes before 1 (0 -> 1).
TEST(GraphAlgorithms, ComponentsWithoutCycles)
{
  CompressedRows graph;
  graph.Build(4, { { 0, 1 } });
  EXPECT_EQ(
    Components(graph, 4, { 3, 1, 2, 0 }), (std::vector<Nodes>{ { 3 }, { 0 }, { 1 }, { 2 } }));
  CompressedRows none;
  none.Build(1, {});
  EXPECT_EQ(Components(none, 1, { 0 }), (std::vector<Nodes>{ { 0 } }));
}

// A skipped edge is not followed: the cycle 0 <-> 1 without 1 -> 0 is two components, 0
// first.  A walk on the same walker from the nodes of one component an earlier walk found
// sees only them.
TEST(GraphAlgorithms, SkippedEdgesAndSecondWalks)
{
  CompressedRows pair;
  pair.Build(2, { { 0, 1 }, { 1, 0 } });
  const std::vector<Edge> skip = { { 1, 0 } };
  EXPECT_EQ(Components(pair, 2, { 0, 1 }, &skip), (std::vector<Nodes>{ { 0 }, { 1 } }));

  CompressedRows graph;
  graph.Build(4, { { 0, 1 }, { 1, 0 }, { 2, 3 }, { 3, 2 }, { 1, 2 } });
  ComponentWalker walker(4);
  int first = 0;
  walker.Walk(graph, { 0, 1, 2, 3 }, nullptr, 0, [&first](const Nodes&) { ++first; });
  EXPECT_EQ(first, 2);
  std::vector<Nodes> second;
  walker.Walk(graph, { 3, 2 }, nullptr, 0,
    [&second](const Nodes& component) { second.push_back(component); });
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(Sorted(second[0]), (Nodes{ 2, 3 }));
}

// The cycle 0 -> 1 -> 2 -> 0 among boxes whose nearest vertices lie at z = 5, 1, 3: box 1's
// is the farthest from the eye, so the paper's rule draws box 1 first; of 0 and 2 what is
// left says 2 before 0.
TEST(GraphAlgorithms, CycleBrokenAtTheNearestVertexFarthestAway)
{
  const BoxScene scene({ 4, 0, 2 });
  OrderingStatistics statistics;
  EXPECT_EQ(
    scene.Break({ { 0, 1 }, { 1, 2 }, { 2, 0 } }, { 0, 1, 2 }, {}, statistics), (Nodes{ 1, 2, 0 }));
  EXPECT_EQ(statistics.CyclesBroken, 1);
  std::vector<vtkIdType> cycleCells = statistics.CycleCells;
  std::sort(cycleCells.begin(), cycleCells.end());
  std::vector<vtkIdType> all(scene.Ids.begin(), scene.Ids.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(cycleCells, all);
}

// Boxes at one depth: the rule's tie goes to the lowest node, wherever it is in the
// component.
TEST(GraphAlgorithms, CycleBreakingTieGoesToTheLowestNode)
{
  const BoxScene scene({ 0, 0 });
  OrderingStatistics statistics;
  EXPECT_EQ(scene.Break({ { 0, 1 }, { 1, 0 } }, { 1, 0 }, {}, statistics), (Nodes{ 0, 1 }));
  EXPECT_EQ(statistics.CyclesBroken, 1);
}

// An uncertain edge is given up before the rule is applied: without 1 -> 0 the cycle
// 0 <-> 1 splits, and 0 goes first (0 -> 1), though the rule would take box 1 (nearest
// vertex at z = 1, box 0's at 5) first.  No cycle is broken by the rule.
TEST(GraphAlgorithms, UncertainEdgesGivenUpFirst)
{
  const BoxScene scene({ 4, 0 });
  OrderingStatistics statistics;
  EXPECT_EQ(
    scene.Break({ { 0, 1 }, { 1, 0 } }, { 0, 1 }, { { 1, 0 } }, statistics), (Nodes{ 0, 1 }));
  EXPECT_EQ(statistics.CyclesBroken, 0);
  OrderingStatistics certain;
  EXPECT_EQ(scene.Break({ { 0, 1 }, { 1, 0 } }, { 0, 1 }, {}, certain), (Nodes{ 1, 0 }));
  EXPECT_EQ(certain.CyclesBroken, 1);
}

// Keys nearest first, ties in index order.  Five keys make 64 buckets over [1, 3]: key 1
// falls in bucket 0, 2 in bucket 31, 3 in bucket 63.
TEST(GraphAlgorithms, NearestFirstWithTies)
{
  EXPECT_EQ(NearestFirst({ 3.0, 1.0, 2.0, 1.0, 3.0 }), (Nodes{ 1, 3, 2, 0, 4 }));
  // 50.0001 and 50 share bucket 31 of [0, 100] (31.50006 and 31.5): index order.
  EXPECT_EQ(NearestFirst({ 0.0, 100.0, 50.0001, 50.0 }), (Nodes{ 0, 2, 3, 1 }));
  // A key that is not a number goes in the nearest bucket, before key 1 (a later index).
  EXPECT_EQ(
    NearestFirst({ 2.0, std::numeric_limits<double>::quiet_NaN(), 1.0 }), (Nodes{ 1, 2, 0 }));
  EXPECT_EQ(NearestFirst({ 7.0 }), (Nodes{ 0 }));
  EXPECT_TRUE(NearestFirst({}).empty());
}

// The relation where it says something, depth where it does not.  Box i at z = 2 i: box 0 is
// the farthest, so depth alone gives 0, 1, 2, 3, 4.
TEST(GraphAlgorithms, RelationThenDepth)
{
  const BoxScene scene({ 0, 2, 4, 6, 8 });
  OrderingStatistics statistics;
  // Unordered cells come by depth, farthest first.
  EXPECT_EQ(scene.RelationThenDepth({}, statistics), (Nodes{ 0, 1, 2, 3, 4 }));
  // A chain against the depth order is kept.
  EXPECT_EQ(scene.RelationThenDepth({ { 4, 3 }, { 3, 2 }, { 2, 1 }, { 1, 0 } }, statistics),
    (Nodes{ 4, 3, 2, 1, 0 }));
  // Box 0 waits for box 2: drawn right after it, box 2 at its own depth's place.
  EXPECT_EQ(scene.RelationThenDepth({ { 2, 0 } }, statistics), (Nodes{ 1, 2, 0, 3, 4 }));
  // Box 0 waits for boxes 2 and 3: right after the last of them.
  EXPECT_EQ(scene.RelationThenDepth({ { 2, 0 }, { 3, 0 } }, statistics), (Nodes{ 1, 2, 3, 0, 4 }));
  EXPECT_EQ(statistics.CyclesBroken, 0);
  // A cycle 1 <-> 3 is broken by the paper's rule (box 1's nearest vertex, z = 3, is farther
  // than box 3's, z = 7: 1 first) and drawn at the place of its nearest cell, box 3.
  EXPECT_EQ(scene.RelationThenDepth({ { 1, 3 }, { 3, 1 } }, statistics), (Nodes{ 0, 2, 1, 3, 4 }));
  EXPECT_EQ(statistics.CyclesBroken, 1);
}
