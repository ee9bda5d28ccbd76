// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSExteriorCycles.h
 * @brief  The order within the exterior graph's strongly connected components (private).
 *
 * With the exterior space (vtkNNSExteriorSpace.h) the graph sort's relation holds the empty
 * space's convex leaves as nodes too (vtkNNSExteriorGraphOrder.h).  The leaves, unlike the
 * cells of a good mesh, can close cycles with the cells around them; this orders the cells
 * of each such cycle, where the rule of Stein, Becker & Max (1994), "The Sorting Algorithm",
 * breaks the cycles that remain among the cells themselves.
 */

#ifndef vtkNNSExteriorCycles_h
#define vtkNNSExteriorCycles_h

#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSConvexCells.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSPairTests.h"  // For ScreenView
#include "vtkNNSScreenBins.h" // For CellPair

#include <cstdint>
#include <vector>

namespace nnsvolume
{

/**
 * Order the exterior graph's strongly connected components of more than one node, each in
 * its own small graph (local indices).  One of cells only is a cycle of the mesh itself,
 * broken by the paper's rule as GraphOrder does.  One of a single cell and leaves needs no
 * order.  One of more cells and leaves is ordered without its leaves as GraphOrder orders a
 * whole mesh: its cells' own relations (shared faces, interfaces) plus the paper's tests on
 * its boundary cells whose screen boxes overlap.  That is exact: every ray's relation between
 * two of its cells runs through the component.  (Its leaves' relations contracted into
 * relations between its cells, paths through leaves alone, would not do: in a strongly
 * connected component each of its cells reaches each other, so those relations always
 * close a cycle.)
 * Except in a component that holds cells which overlap (or may: a cell of a tested pair,
 * `overlappingCells`): no exact order exists there, and its boundary pairs can be very many
 * -- it is ordered by its cells' own relations and, where they say nothing, by depth
 * (OrderByRelationThenDepth, walked on the graph's own rows with the graph's walker).
 */
class ExteriorCycles
{
public:
  /// `graph` holds each node's successors, cells 0 .. n-1 and leaves from n on;
  /// `graphWalker` is the walker that found the components (and has finished every node).
  ExteriorCycles(const ConvexCells& cells, ScreenView& view, const CompressedRows& graph,
    ComponentWalker& graphWalker, vtkIdType n, const std::vector<std::int32_t>& overlappingCells,
    OrderingStatistics& statistics);

  /// Each component's cells in order (no leaves).  `testedPairs`: the pairs the exterior
  /// space has the tests decide already (sorted), not tested again.
  std::vector<std::vector<vtkIdType>> Order(
    const std::vector<std::vector<std::int32_t>>& components,
    const std::vector<CellPair>& testedPairs);

private:
  /// Orders a component that holds a cell which may overlap another; false where it holds
  /// none, or no leaf.
  bool OrderOverlapping(const std::vector<std::int32_t>& component,
    const std::vector<std::int32_t>& cellsOnly, std::vector<vtkIdType>& out);
  /// The tested components (`tested`, by component): their cells' own relations and the
  /// pair tests, on all of them at once (one parallel pass, not one per component).
  void OrderTested(const std::vector<std::vector<std::int32_t>>& kept,
    const std::vector<std::uint8_t>& tested, const std::vector<CellPair>& testedPairs,
    std::vector<std::vector<vtkIdType>>& ordered);
  /// The boundary pairs of the tested components' cells each within one component, less
  /// those in `testedPairs`; `componentOf` becomes each cell's tested component, or -1.
  std::vector<CellPair> TestedComponentPairs(const std::vector<std::vector<std::int32_t>>& kept,
    const std::vector<std::uint8_t>& tested, const std::vector<CellPair>& testedPairs,
    std::vector<std::int32_t>& componentOf);
  /// A component's cells' own relation in indices into `members` (its cells).
  std::vector<Edge> CellRelation(const std::vector<std::int32_t>& members);
  /// The order of cells `kept` related by `edges` (indices into kept): components of the
  /// relation, each cycle broken by the paper's rule.
  void OrderLocal(const std::vector<std::int32_t>& kept, const std::vector<Edge>& edges,
    std::vector<vtkIdType>& out);

  const ConvexCells& Cells;
  ScreenView& View;
  const CompressedRows& Graph;
  ComponentWalker& GraphWalker;
  const vtkIdType N;
  const std::vector<std::int32_t>& OverlappingCells;
  OrderingStatistics& Statistics;
  // A node's position in the component being worked on, -1 for other nodes (made when a
  // component is met; reset after each).
  std::vector<std::int32_t> Position;
  // A cell's index in the component being ordered, or -1 (likewise).
  std::vector<std::int32_t> Local;
  std::vector<std::int32_t> Stamps;
  std::int32_t NextStamp = 1;
};

}

#endif
