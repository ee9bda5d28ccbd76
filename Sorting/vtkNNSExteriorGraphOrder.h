// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSExteriorGraphOrder.h
 * @brief  The graph order through the exterior space's leaves (private).
 *
 * The graph sort (vtkNNSGraphOrder.h) orders face neighbours by their shared face and
 * compares the boundary cells whose screen boxes overlap with the tests of Stein, Becker &
 * Max (1994), "The Sorting Algorithm".  With an exterior space (vtkNNSExteriorSpace.h) the
 * boundary pairs are not compared: the empty space's convex leaves become nodes of the
 * relation too, each piece of plane between two regions an edge, and only what the leaves
 * cannot order is compared.
 */

#ifndef vtkNNSExteriorGraphOrder_h
#define vtkNNSExteriorGraphOrder_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSPairTests.h" // For ScreenView

#include <vector>

namespace nnsvolume
{
class ExteriorSpace;

/**
 * Can the exterior space order this view?  Not without one built, nor when a point is on or
 * behind the eye plane (the eye inside the grid: the relations of faces behind the eye are
 * given up there, see SharedFaceDirections), nor when a perspective eye is inside the box the
 * leaves fill: the leaf around it would hold relations along rays behind the eye too.
 */
bool ExteriorOrders(const ExteriorSpace* exterior, const ScreenView& view);

/**
 * GraphOrder with the exterior space: the shared-face relations, the relations across the
 * pieces of plane between cells and empty leaves, and the paper's tests only on the pairs
 * of the cells the exterior space cannot order (overlapping cells, folded faces).  For the
 * views ExteriorOrders accepts.
 */
void ExteriorGraphOrder(const ConvexCells& cells, ScreenView& view, const ExteriorSpace& exterior,
  std::vector<vtkIdType>& order, OrderingStatistics& statistics);

}

#endif
