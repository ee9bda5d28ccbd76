// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSRelationThenDepth.h
 * @brief  An order of cells by a relation where it says something and by depth where it
 *         does not (private).
 *
 * For the parts of a mesh where no exact order exists -- cells that overlap -- the graph
 * sort's relation leaves many cells unordered.  There the order falls back on the depth of
 * the cells' centres, as vtkCellCenterDepthSort's does everywhere, and the cycles the
 * relation holds are broken by the rule of Stein, Becker & Max (1994), "The Sorting
 * Algorithm" (vtkNNSCycleBreaking.h).
 */

#ifndef vtkNNSRelationThenDepth_h
#define vtkNNSRelationThenDepth_h

#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSConvexCells.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSPairTests.h" // For ScreenView

#include <cstdint>
#include <vector>

namespace nnsvolume
{

/**
 * The order GraphOrder gives a strongly connected component of cells and leaves that holds
 * cells which overlap (no exact order exists): the cells `kept` (cell ids),
 * related by `edges` (indices into kept, first drawn before second: the component's own
 * relations -- shared faces, interfaces, tested pairs), in a topological order of that
 * relation, each of its cycles broken by the paper's rule, and where it leaves cells
 * unordered, the one whose centre is farthest from the eye first: a depth order wherever the
 * relation says nothing, as vtkCellCenterDepthSort's everywhere.  A cell the relation holds
 * back is drawn right after the last cell it waits for.  Appended to `out`.
 */
void OrderByRelationThenDepth(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>& kept, const std::vector<Edge>& edges,
  std::vector<vtkIdType>& out, OrderingStatistics& statistics);

/**
 * OrderByRelationThenDepth on any graph of successors: `nodes` are the component's cells as
 * nodes of `successors` (each node's row: the nodes to be drawn after it), `walker` is sized
 * for the graph's nodes and walks from `nodes` only what they reach (all of the graph, or
 * a walker that has finished every other node: see ComponentWalker), and a node's cell id
 * is (*ids)[node], or the node itself where `ids` is null.  Nodes from the number of cells
 * on are passed over.  `localOf` is scratch, empty or one -1 per node of the graph (and left
 * so).
 */
void RelationThenDepth(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>& nodes, const CompressedRows& successors, ComponentWalker& walker,
  const std::vector<std::int32_t>* ids, std::vector<std::int32_t>& localOf,
  std::vector<vtkIdType>& out, OrderingStatistics& statistics);

}

#endif
