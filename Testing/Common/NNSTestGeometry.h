// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSTestGeometry.h
 * @brief Geometry the test scenes of both the sort and the renderer build with.
 */
#ifndef NNSTestGeometry_h
#define NNSTestGeometry_h

#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkType.h"

namespace nnstest
{
/// Six times the signed volume of the tetrahedron on points ids[0..3]:
/// (p1 - p0) x (p2 - p0) . (p3 - p0), positive for VTK's orientation of a VTK_TETRA.
inline double TetraVolume(vtkPoints* points, const vtkIdType ids[4])
{
  double p[4][3];
  for (int k = 0; k < 4; ++k)
  {
    points->GetPoint(ids[k], p[k]);
  }
  double u[3], v[3], w[3], c[3];
  vtkMath::Subtract(p[1], p[0], u);
  vtkMath::Subtract(p[2], p[0], v);
  vtkMath::Subtract(p[3], p[0], w);
  vtkMath::Cross(u, v, c);
  return vtkMath::Dot(c, w);
}
}

#endif
