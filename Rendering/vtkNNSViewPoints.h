// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSViewPoints.h
 * @brief  The input's points in eye and clip coordinates for one view, and the eye and the
 * view direction in model coordinates, with no OpenGL in it (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering": each tetrahedron is projected to
 * the screen and classified there, and the length of the ray through it is measured in eye
 * space; both come from these coordinates, computed once per frame for every point.  The
 * eye and the direction in model coordinates order the tetrahedra of one cell
 * (vtkNNSCellTetrahedra.h).  Not part of the public API.
 */

#ifndef vtkNNSViewPoints_h
#define vtkNNSViewPoints_h

#include "vtkType.h"

#include <vector>

class vtkCamera;
class vtkMatrix4x4;

namespace nnsvolume
{

class ViewPoints
{
public:
  /**
   * The `numberOfPoints` points (3 doubles each, model coordinates) seen by `camera` at
   * aspect ratio `aspect` (width over height) through the model transform `model`.
   */
  void Transform(vtkCamera* camera, double aspect, vtkMatrix4x4* model, const double* points,
    vtkIdType numberOfPoints);

  /// Eye coordinates, 3 per point.
  const double* GetEyePoints() const { return this->EyePoints.data(); }
  /// Clip coordinates (the projection with near and far at -1 and 1), 4 per point.
  const double* GetClipPoints() const { return this->ClipPoints.data(); }
  /// The eye (the camera's position) in model coordinates.
  const double* GetEye() const { return this->Eye; }
  /// The view direction in model coordinates (not normalised).
  const double* GetDirection() const { return this->Direction; }

private:
  std::vector<double> EyePoints;
  std::vector<double> ClipPoints;
  double Eye[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, -1 };
};

}

#endif
