// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSGraphOrder.h
 * @brief  The exact graph order of the cells, back to front (private).
 *
 * Along any viewing ray the cells met one after the other either share the face the ray
 * crosses -- and that face's plane says which is in front, with no test at all
 * (vtkNNSFaceRelations.h) -- or both have a face no other cell shares (a boundary: the mesh's
 * outside, a cavity, a sliding interface).  So the "must be drawn before" relation on face
 * neighbours plus the tests of Stein, Becker & Max (1994), "The Sorting Algorithm", on the
 * pairs of boundary cells whose projections overlap (vtkNNSCandidatePairs.h) orders every
 * pair of cells on every ray, by transitivity.  A topological order of that relation is
 * therefore exact; its strongly connected components (vtkNNSComponentWalker.h) are the
 * cycles, broken by the paper's rule (vtkNNSCycleBreaking.h).  With an exterior space the
 * order runs through its leaves instead (vtkNNSExteriorGraphOrder.h).  docs/sorting.md
 * tells the whole design.
 */

#ifndef vtkNNSGraphOrder_h
#define vtkNNSGraphOrder_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSPairTests.h" // For ScreenView

#include <vector>

namespace nnsvolume
{
class ExteriorSpace;

/**
 * The exact graph order, back to front.  Needs planes for the boundary cells; computes the
 * screen extents of the cells it compares (all boundary cells without the exterior space,
 * only those of the pairs it cannot order with it).  The exterior space is used where
 * ExteriorOrders says it can order the view.
 */
void GraphOrder(const ConvexCells& cells, ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics, const ExteriorSpace* exterior = nullptr);

}

#endif
