// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCycleBreaking.h
 * @brief  A cycle of the graph sort's relation, broken by the paper's rule (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": where cells obscure each other in a
 * cycle no order is exact, and the one whose nearest vertex is farthest from the eye is
 * drawn first.  GraphOrder's strongly connected components of more than one cell are such
 * cycles (vtkNNSComponentWalker.h).
 */

#ifndef vtkNNSCycleBreaking_h
#define vtkNNSCycleBreaking_h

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
 * Order one strongly connected component of more than one cell, back to front, appended to
 * `order` (cell ids).  `graph` holds rows of predecessors.  First the uncertain edges
 * (sorted; relations of cells reaching behind the eye, which hold along the whole line
 * through the eye and so may not be needed by any viewing ray) are given up: if that splits
 * the component, its parts are ordered as they come.  Otherwise the paper's rule takes out
 * first the cell whose nearest vertex is farthest from the eye (of equal ones, the lowest
 * node), and what is left is ordered again (it may still hold smaller cycles).
 *
 * The graph's nodes are cells, or with `ids` indices into it (node v is cell ids[v]).
 * `walker` is sized for the graph and `stamps` holds a stamp per node below `nextStamp`
 * (both reused from one component to the next).  Each cell of the component goes to
 * statistics.CycleCells, each cell taken out counts as a cycle broken.
 */
void BreakCycles(const ConvexCells& cells, const ScreenView& view, const CompressedRows& graph,
  const std::vector<Edge>& uncertain, const std::vector<std::int32_t>& component,
  ComponentWalker& walker, std::vector<std::int32_t>& stamps, std::int32_t& nextStamp,
  std::vector<vtkIdType>& order, OrderingStatistics& statistics,
  const std::vector<std::int32_t>* ids = nullptr);

}

#endif
