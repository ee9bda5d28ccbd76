// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSScreenHulls.h
 * @brief  The 2-D geometry of cells' projections on screen: convex hulls, their
 *         intersection, the centroid of an overlap, and whether two projections are apart
 *         (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": tests 1 and 2 compare the boxes of
 * two projections.  Where the boxes overlap, the graph sort compares the projections
 * themselves (the exact silhouette comparison, HullsApart and SilhouettesOverlap), and
 * where test 5 finds no crossing edges (Figure 5) one viewing ray through the middle of the
 * overlap (OverlapCentroid) settles the order.  The projection of a convex cell is the
 * convex hull of its projected vertices.
 */

#ifndef vtkNNSScreenHulls_h
#define vtkNNSScreenHulls_h

#include "vtkNNSScreenView.h"

namespace nnsvolume
{

/// Room for ProjectedHull's output for a cell of n points.  Finite points give at most
/// n + 1 (the first point repeated); with NaN or infinite screen coordinates (a degenerate
/// camera, a point on the eye plane) no comparison pops a point and both chains keep every
/// point: 2n - 1.  The hull is then meaningless but must stay inside its buffer.
inline int HullRoom(int n)
{
  return 2 * n + 1;
}

/// 2-D convex hull (monotone chain), counterclockwise, of the projected vertices of cell
/// c; returns its number of points.  `hull` has room for HullRoom(NumberOfPoints(c)).
int ProjectedHull(const ConvexCells& cells, const ScreenView& view, vtkIdType c, double (*hull)[2]);

/// Room for IntersectConvexPolygons' output.  Each clip edge adds at most one vertex to a
/// convex polygon, so the result has at most ns + nc; this leaves twice that, for round-off.
inline int IntersectionRoom(int ns, int nc)
{
  return 2 * (ns + nc) + 2;
}

/// Clip convex polygon `subject` (counterclockwise) by convex polygon `clip`
/// (counterclockwise), Sutherland-Hodgman; returns the vertex count of the intersection.
/// `out` holds IntersectionRoom(ns, nc) points.
int IntersectConvexPolygons(
  const double (*subject)[2], int ns, const double (*clip)[2], int nc, double (*out)[2]);

/// The centroid of the overlap of the projections of cells a and b, when the overlap has
/// an area (relative to the cells' projected size); false when they do not overlap.  Reads
/// the view's hulls where ComputeExtents made them, else makes them.
bool OverlapCentroid(
  const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b, double centroid[2]);

/// Do the projections of two cells (in front of the eye) overlap with positive area?
bool SilhouettesOverlap(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b);

/**
 * Are the projections of cells a and b apart or touching only -- a line parallel to an edge
 * of one hull with the other hull on its outer side, within a slack of it?  Two convex
 * polygons that meet with no area always have one (the edges of their Minkowski difference
 * are theirs).  Within a slack of 1e-13 of the cells' projected size, an overlap there has
 * less area than OverlapCentroid's least (1e-12 of the size squared): where this says
 * apart, OverlapCentroid says so too.  Without the view's hulls, !SilhouettesOverlap.
 */
bool HullsApart(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b);

}

#endif
