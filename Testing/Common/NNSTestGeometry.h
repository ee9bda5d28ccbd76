// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSTestGeometry.h
 * @brief Geometry the tests of both the sort and the renderer build with.
 */
#ifndef NNSTestGeometry_h
#define NNSTestGeometry_h

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnstructuredGrid.h"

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

/// A deep copy of grid with every point multiplied by scale (about the origin).
inline vtkSmartPointer<vtkUnstructuredGrid> ScaledGrid(vtkUnstructuredGrid* grid, double scale)
{
  auto scaled = vtkSmartPointer<vtkUnstructuredGrid>::New();
  scaled->DeepCopy(grid);
  vtkPoints* points = scaled->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] * scale, p[1] * scale, p[2] * scale);
  }
  return scaled;
}

/// camera for ScaledGrid(grid, scale): position, focal point, parallel scale and clipping
/// range multiplied by scale, the rest as camera's.
inline vtkSmartPointer<vtkCamera> ScaledCamera(vtkCamera* camera, double scale)
{
  auto scaled = vtkSmartPointer<vtkCamera>::New();
  scaled->DeepCopy(camera);
  double p[3], f[3], range[2];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  camera->GetClippingRange(range);
  scaled->SetPosition(p[0] * scale, p[1] * scale, p[2] * scale);
  scaled->SetFocalPoint(f[0] * scale, f[1] * scale, f[2] * scale);
  scaled->SetClippingRange(range[0] * scale, range[1] * scale);
  scaled->SetParallelScale(camera->GetParallelScale() * scale);
  return scaled;
}
}

#endif
