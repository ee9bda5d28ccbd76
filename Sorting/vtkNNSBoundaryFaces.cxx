// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSBoundaryFaces.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace nnsvolume
{
namespace
{
using Point = ConvexPolygon::Point;
using Plane = ConvexPolygon::Plane;

/// Append polygon p on plane `plane` as a fragment of cell c, and take its size into
/// `smallest`.
void AddFragment(ConvexPolygon polygon, vtkIdType c, const Plane& plane,
  std::vector<BoundaryFaces::Fragment>& fragments, double& smallest)
{
  double size = 0;
  for (const Point& x : polygon)
  {
    size = std::max(size, std::sqrt(vtkMath::Distance2BetweenPoints(x.data(), polygon[0].data())));
  }
  smallest = std::min(smallest, size);
  fragments.push_back({ std::move(polygon), static_cast<std::int32_t>(c), plane });
}

/// The fan of triangles of warped face `raw` from its point `first`, each on its own plane
/// facing the way `plane` (the face's) does; degenerate triangles are left out.
void AddFan(const ConvexPolygon& raw, int first, vtkIdType c, const Plane& plane,
  std::vector<BoundaryFaces::Fragment>& fragments, double& smallest)
{
  const int nv = static_cast<int>(raw.size());
  for (int k = 1; k + 1 < nv; ++k)
  {
    const Point& a = raw[first];
    const Point& b = raw[(first + k) % nv];
    const Point& d = raw[(first + k + 1) % nv];
    double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    double v[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    Plane triangle;
    vtkMath::Cross(u, v, triangle.N);
    if (vtkMath::Normalize(triangle.N) <= 0)
    {
      continue;
    }
    if (vtkMath::Dot(triangle.N, plane.N) < 0)
    {
      triangle.N[0] = -triangle.N[0];
      triangle.N[1] = -triangle.N[1];
      triangle.N[2] = -triangle.N[2];
    }
    triangle.D = -vtkMath::Dot(triangle.N, a.data());
    AddFragment({ a, b, d }, c, triangle, fragments, smallest);
  }
}
}

//------------------------------------------------------------------------------
BoundaryFaces::BoundaryFaces(const ConvexCells& cells)
  : Cells(cells)
{
  for (const SharedFace& shared : cells.GetSharedFaces())
  {
    if (shared.FaceOfA >= 7)
    {
      this->SharedLate.push_back(256 * static_cast<std::int64_t>(shared.A) + shared.FaceOfA);
    }
    if (shared.FaceOfB >= 7)
    {
      this->SharedLate.push_back(256 * static_cast<std::int64_t>(shared.B) + shared.FaceOfB);
    }
  }
  std::sort(this->SharedLate.begin(), this->SharedLate.end());
}

//------------------------------------------------------------------------------
bool BoundaryFaces::IsBoundaryFace(vtkIdType c, int f) const
{
  return this->Cells.IsBoundaryFace(c, f) &&
    (f < 7 ||
      !std::binary_search(
        this->SharedLate.begin(), this->SharedLate.end(), 256 * static_cast<std::int64_t>(c) + f));
}

//------------------------------------------------------------------------------
void BoundaryFaces::ComputeBounds(const double* model, double bounds[6]) const
{
  bounds[0] = bounds[2] = bounds[4] = Infinity;
  bounds[1] = bounds[3] = bounds[5] = -Infinity;
  const ConvexCells& cells = this->Cells;
  this->ForEach(
    [&](vtkIdType c, int f, const FacePlane&)
    {
      const int* local;
      const int nv = cells.FaceVertices(c, f, local);
      for (int k = 0; k < nv; ++k)
      {
        const double* x = model + 3 * static_cast<vtkIdType>(cells.Points(c)[local[k]]);
        for (int i = 0; i < 3; ++i)
        {
          bounds[2 * i] = std::min(bounds[2 * i], x[i]);
          bounds[2 * i + 1] = std::max(bounds[2 * i + 1], x[i]);
        }
      }
    });
}

//------------------------------------------------------------------------------
std::vector<BoundaryFaces::Fragment> BoundaryFaces::MakeFragments(
  const double* model, double eps, double& smallest) const
{
  std::vector<Fragment> fragments;
  smallest = Infinity;
  this->ForEach([&](vtkIdType c, int f, const FacePlane& facePlane)
    { this->AddFace(c, f, facePlane, model, eps, fragments, smallest); });
  return fragments;
}

//------------------------------------------------------------------------------
void BoundaryFaces::AddFace(vtkIdType c, int f, const FacePlane& facePlane, const double* model,
  double eps, std::vector<Fragment>& fragments, double& smallest) const
{
  const int* local;
  const int nv = this->Cells.FaceVertices(c, f, local);
  const ConvexCells::PointId* ids = this->Cells.Points(c);
  ConvexPolygon raw(nv);
  int first = 0;
  bool flat = true;
  Plane plane{ { facePlane.N[0], facePlane.N[1], facePlane.N[2] }, facePlane.D };
  for (int k = 0; k < nv; ++k)
  {
    const double* x = model + 3 * static_cast<vtkIdType>(ids[local[k]]);
    raw[k] = { x[0], x[1], x[2] };
    flat = flat && std::abs(ConvexPolygon::Evaluate(plane, raw[k])) <= 100 * eps;
    if (ids[local[k]] < ids[local[first]])
    {
      first = k;
    }
  }
  if (!flat && nv != 3)
  {
    AddFan(raw, first, c, plane, fragments, smallest);
    return;
  }
  for (Point& x : raw)
  {
    const double s = ConvexPolygon::Evaluate(plane, x);
    for (int i = 0; i < 3; ++i)
    {
      x[i] -= s * plane.N[i];
    }
  }
  AddFragment(std::move(raw), c, plane, fragments, smallest);
}

}
