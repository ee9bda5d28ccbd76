// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSScreenDepth.h
 * @brief  A cell's extent in screen Z, and whether a point is in front of the eye
 *         (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": the rough sort orders the cells by
 * the Z of their rearmost vertex (stage 2), and a cycle is broken by drawing first the cell
 * whose nearest vertex is farthest from the eye.  Screen Z is ScreenView's
 * (vtkNNSScreenView.h): it grows away from the eye, and is -infinity on or behind the eye
 * plane.
 */

#ifndef vtkNNSScreenDepth_h
#define vtkNNSScreenDepth_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSPairTests.h" // For ScreenView

namespace nnsvolume
{

/// The Z extent (nearest, rearmost) of cell c: the rough key and the cycle-breaking key.
inline void ZExtent(
  const ConvexCells& cells, const ScreenView& view, vtkIdType c, double& front, double& rear)
{
  front = Infinity;
  rear = -Infinity;
  const ConvexCells::PointId* ids = cells.Points(c);
  for (int i = 0; i < cells.NumberOfPoints(c); ++i)
  {
    const double z = view.Point(ids[i])[2];
    // A NaN Z never wins a comparison, so the keys stay numbers.
    if (z < front)
    {
      front = z;
    }
    if (z > rear)
    {
      rear = z;
    }
  }
  if (front > rear)
  {
    front = rear = -Infinity;
  }
}

/// Is the point in front of the eye plane?  Cells wholly behind it are not seen.
inline bool InFront(const ScreenView& view, vtkIdType point)
{
  return view.Point(point)[2] > -Infinity;
}

}

#endif
