// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSViewPoints.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

namespace nnsvolume
{

//------------------------------------------------------------------------------
void ViewPoints::Transform(vtkCamera* camera, double aspect, vtkMatrix4x4* model,
  const double* points, vtkIdType numberOfPoints)
{
  vtkNew<vtkMatrix4x4> toEye, toClip, fromEye;
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), model, toEye);
  vtkMatrix4x4::Multiply4x4(camera->GetProjectionTransformMatrix(aspect, -1, 1), toEye, toClip);
  vtkMatrix4x4::Invert(toEye, fromEye);
  {
    const double origin[4] = { 0, 0, 0, 1 }, forward[4] = { 0, 0, -1, 0 };
    double e[4], d[4];
    fromEye->MultiplyPoint(origin, e);
    fromEye->MultiplyPoint(forward, d);
    for (int k = 0; k < 3; ++k)
    {
      this->Eye[k] = e[3] != 0 ? e[k] / e[3] : e[k];
      this->Direction[k] = d[k];
    }
  }
  this->EyePoints.resize(3 * static_cast<size_t>(numberOfPoints));
  this->ClipPoints.resize(4 * static_cast<size_t>(numberOfPoints));
  const double* e = toEye->GetData();
  const double* m = toClip->GetData();
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const double* p = points + 3 * i;
    double* eo = this->EyePoints.data() + 3 * i;
    double* co = this->ClipPoints.data() + 4 * i;
    for (int r = 0; r < 3; ++r)
    {
      eo[r] = e[4 * r] * p[0] + e[4 * r + 1] * p[1] + e[4 * r + 2] * p[2] + e[4 * r + 3];
    }
    for (int r = 0; r < 4; ++r)
    {
      co[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
    }
  }
}

}
