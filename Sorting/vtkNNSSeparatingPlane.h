// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSSeparatingPlane.h
 * @brief  A plane between two cells found once per mesh, and the per-view comparisons that
 *         read the eye's side of it in place of tests 3 to 5 (test 8; private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": "The goal of the fine tuning is to
 * find a separating plane between two polyhedra, P and Q".  Tests 3 to 5 look for one in
 * every view, among the face planes (tests 3 and 4) or where projected edges cross (test
 * 5).  For two disjoint convex cells such a plane exists whatever the view, along a face
 * normal or the cross product of an edge of each; found once, the eye's side of it orders
 * the pair in every view.  Its tolerance is the faces' delta (section "Non-planar Faces").
 * The comparisons answer as CompareCells does, and count into PairStatistics
 * (vtkNNSPairTests.h).
 */

#ifndef vtkNNSSeparatingPlane_h
#define vtkNNSSeparatingPlane_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSScreenView.h"

namespace nnsvolume
{

enum class Order;      // the answer of a comparison (vtkNNSPairTests.h)
struct PairStatistics; // the pair tests' counts (vtkNNSPairTests.h)

/**
 * A plane n.x + d (plane[0..2] = n, unit, plane[3] = d) with all of cell p's vertices on its
 * negative side and all of q's on its positive side, within the smaller of the two cells'
 * smallest face delta (round-off): along a face normal of p or of q (the planes of tests 3
 * and 4), else along the cross product of an edge of each (where test 5 decides), the two
 * cells' spans of vertices are apart, and the plane lies halfway between them.  Two
 * disjoint convex cells always have such a direction (the separating axis theorem for
 * convex polyhedra); every ray that meets both then meets the one on the eye's side of the
 * plane first, whatever the view.  Found once per mesh for the pairs the sort compares in
 * every view (CompareSeparated).  False when there is none: the cells overlap (or do within
 * a face's deviation from its plane), or a cell has no planes; cells with more than 4,096
 * edge pairs are tried along their face normals only.  `model`: 3 doubles per point.
 *
 * With `least` (4 doubles), also the plane of least overlap: among the same directions, the
 * one along which the two spans overlap least (for two convex polyhedra, the direction of
 * their penetration depth), through the middle of that overlap, oriented as the smaller
 * of the two ways apart; NaN when no direction has numbers.  The separating plane itself
 * when there is one.  With `least` and `overlapping`, whether the two overlap for certain:
 * every direction was tried (not beyond 4,096 edge pairs) and along each the spans overlap
 * by more than the tolerance.  Their overlap then has volume, and their projections
 * overlap from every eye (CompareOverlapping).
 */
bool FindSeparatingPlane(const ConvexCells& cells, const double* model, vtkIdType p, vtkIdType q,
  double plane[4], double* least = nullptr, bool* overlapping = nullptr);

/**
 * CompareCells for cells a and b with a plane from FindSeparatingPlane(a, b) (separating, or
 * of least overlap): the screen tests as there (extents, silhouettes), then the eye's side
 * of the plane in place of tests 3 to 5 -- one evaluation instead of every face plane and
 * edge pair.  Where the eye lies in the plane, within round-off, or a vertex is behind the
 * eye, CompareCells.
 */
Order CompareSeparated(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  const double plane[4], PairStatistics* statistics);

/**
 * CompareSeparated for two cells that overlap for certain (FindSeparatingPlane's
 * `overlapping`), with their plane of least overlap: their projections overlap from every
 * eye, so no screen test and no cell data -- the eye's side of the plane alone, counted as
 * test 8.  No order (None) where the eye lies in the plane within round-off: no order of
 * overlapping cells is right there, and the paper's tests would need the cells' screen data.
 */
Order CompareOverlapping(const ScreenView& view, const double plane[4], PairStatistics* statistics);

}

#endif
