// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSFaceRelations.h
 * @brief  The order of face neighbours for one view: which side of their shared face the
 *         eye is on (private).
 *
 * Two cells that share a face are separated by its plane, and the one on the eye's side is
 * in front: the graph sort orders face neighbours with no test at all (the separating plane
 * of Stein, Becker & Max 1994, "The Sorting Algorithm", known from the mesh).
 */

#ifndef vtkNNSFaceRelations_h
#define vtkNNSFaceRelations_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSPairTests.h" // For ScreenView

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nnsvolume
{

/**
 * Face neighbours: the shared face's plane separates them; the one on the eye's side is in
 * front (per shared face, ConvexCells::GetSharedFaces(): +1: B in front, A drawn first; -1:
 * the other way; 0: no relation).  A face seen edge-on orders nothing.  Nor does a face
 * wholly behind the eye (perspective, the eye inside the grid): no viewing ray crosses it,
 * and the relation across such faces -- the order along rays pointing backwards -- can close
 * cycles with the one in front that would cost a visible pair its order when broken.
 * Returns the number of relations.  A byte per shared face is kept until the edges are made,
 * after the pair tests, instead of an edge (the sort's memory peak).
 */
size_t SharedFaceDirections(
  const ConvexCells& cells, const ScreenView& view, std::vector<std::int8_t>& direction);

}

#endif
