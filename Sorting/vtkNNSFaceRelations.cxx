// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSFaceRelations.h"

#include "vtkNNSScreenDepth.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace nnsvolume
{
namespace
{

/**
 * The direction of one shared face (see SharedFaceDirections).  A face's float plane
 * (GetSharedPlanes()) decides where the eye lies farther from it than the plane's rounding
 * (each coefficient within 2^-24 of its own size: off by at most 2^-24 (|e|_1 + |d|) at the
 * eye e) could move it, with a factor 4 to spare; the points decide the rest, and every face
 * when some point is behind the eye.  Where both decide they agree: a triangle in front of
 * the eye turns on screen as the eye's side of its plane says, and another face's plane is
 * the one the points give (SharedFaceNormal).
 */
class FaceDirection
{
public:
  FaceDirection(const ConvexCells& cells, const ScreenView& view)
    : Cells(cells)
    , View(view)
    , Shared(cells.GetSharedFaces())
    , Planes(cells.GetSharedPlanes())
  {
    this->Fast = !view.AnyBehindEye && this->Planes.size() == this->Shared.size();
    for (int k = 0; k < 3; ++k)
    {
      this->Eye[k] = view.Parallel ? -view.Direction[k] : view.Eye[k];
    }
    this->Eye[3] = view.Parallel ? 0 : 1; // (parallel: the direction towards the eye, no offset)
    this->EyeSize = std::abs(this->Eye[0]) + std::abs(this->Eye[1]) + std::abs(this->Eye[2]);
  }

  /// +1, -1 or 0 for shared face i.
  std::int8_t operator()(size_t i) const
  {
    if (this->Fast)
    {
      const std::int8_t d = this->ByFloatPlane(this->Planes[i]);
      if (d != 0)
      {
        return d;
      }
    }
    const SharedFace& face = this->Shared[i];
    if (this->View.AnyBehindEye && this->WhollyBehindEye(face))
    {
      return 0;
    }
    const int* local;
    const int nv = this->Cells.FaceVertices(face.A, face.FaceOfA, local);
    if (nv == 3 && !this->View.AnyBehindEye)
    {
      return this->ByTriangleTurn(face, local);
    }
    return this->ByNormal(face, nv, local);
  }

private:
  /// The eye's side of the face's float plane, where the plane's rounding cannot move it.
  std::int8_t ByFloatPlane(const std::array<float, 4>& p) const
  {
    const double* eye = this->Eye;
    const double side = p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3] * eye[3];
    const double error = this->Reach * (this->EyeSize + std::abs(p[3]) * eye[3]);
    // (No branch on the side: it goes either way as often.)
    return static_cast<std::int8_t>((side > error) - (side < -error));
  }

  bool WhollyBehindEye(const SharedFace& face) const
  {
    const int* local;
    const int nv = this->Cells.FaceVertices(face.A, face.FaceOfA, local);
    const auto* ids = this->Cells.Points(face.A);
    return std::none_of(local, local + nv, [&](int k) { return InFront(this->View, ids[k]); });
  }

  /// A triangle in front of the eye: which way it turns on screen.
  std::int8_t ByTriangleTurn(const SharedFace& face, const int* local) const
  {
    const ScreenView& view = this->View;
    const auto* ids = this->Cells.Points(face.A);
    const double* a = view.Point(ids[local[0]]);
    const double* b = view.Point(ids[local[1]]);
    const double* c = view.Point(ids[local[2]]);
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
    const double turn = (ux * vy - uy * vx) * (face.Sign * view.ScreenTurn);
    const double size =
      std::max(std::max(std::abs(ux), std::abs(uy)), std::max(std::abs(vx), std::abs(vy)));
    if (std::abs(turn) > 1e-12 * size * size)
    {
      return turn > 0 ? 1 : -1;
    }
    return 0;
  }

  /// The eye's side of the plane the face's model points give.
  std::int8_t ByNormal(const SharedFace& face, int nv, const int* local) const
  {
    const ScreenView& view = this->View;
    double normal[3], centroid[3];
    if (nv == 3)
    {
      // A triangle is flat: its normal by one cross product, through a vertex.
      const double* model = view.Model;
      const auto* ids = this->Cells.Points(face.A);
      const double* a = model + 3 * static_cast<vtkIdType>(ids[local[0]]);
      const double* b = model + 3 * static_cast<vtkIdType>(ids[local[1]]);
      const double* c = model + 3 * static_cast<vtkIdType>(ids[local[2]]);
      double u[3], v[3];
      vtkMath::Subtract(b, a, u);
      vtkMath::Subtract(c, a, v);
      vtkMath::Cross(u, v, normal);
      for (int k = 0; k < 3; ++k)
      {
        normal[k] *= face.Sign;
        centroid[k] = a[k];
      }
    }
    else if (!this->Cells.SharedFaceNormal(face, view.Model, normal, centroid))
    {
      return 0;
    }
    double toEye[3];
    if (view.Parallel)
    {
      toEye[0] = -view.Direction[0];
      toEye[1] = -view.Direction[1];
      toEye[2] = -view.Direction[2];
    }
    else
    {
      vtkMath::Subtract(view.Eye, centroid, toEye);
    }
    // |facing| beyond 1e-12 |normal| |toEye|, compared squared (no square roots).
    const double facing = vtkMath::Dot(normal, toEye);
    if (facing * facing > 1e-24 * vtkMath::Dot(normal, normal) * vtkMath::Dot(toEye, toEye))
    {
      return facing > 0 ? 1 : -1;
    }
    return 0;
  }

  const ConvexCells& Cells;
  const ScreenView& View;
  const std::vector<SharedFace>& Shared;
  const std::vector<std::array<float, 4>>& Planes;
  const double Reach = 4 * std::ldexp(1.0, -24); // the float plane's rounding, 4 times
  bool Fast;
  double Eye[4];
  double EyeSize;
};

}

//------------------------------------------------------------------------------
size_t SharedFaceDirections(
  const ConvexCells& cells, const ScreenView& view, std::vector<std::int8_t>& direction)
{
  direction.assign(cells.GetSharedFaces().size(), 0);
  const FaceDirection faceDirection(cells, view);
  vtkSMPTools::For(0, static_cast<vtkIdType>(direction.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        direction[i] = faceDirection(static_cast<size_t>(i));
      }
    });
  return static_cast<size_t>(
    std::count_if(direction.begin(), direction.end(), [](std::int8_t d) { return d != 0; }));
}

}
