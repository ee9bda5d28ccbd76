// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSConvexPolygon.h"

#include "vtkMath.h"
#include "vtkNNSConvexCells.h" // For Infinity

#include <algorithm>

namespace nnsvolume
{

//------------------------------------------------------------------------------
ConvexPolygon::Side ConvexPolygon::Classify(const Plane& plane, double eps) const
{
  bool front = false, back = false;
  for (const Point& x : *this)
  {
    const double s = Evaluate(plane, x);
    front = front || s > eps;
    back = back || s < -eps;
  }
  return front && back ? Both : front ? Front : back ? Back : On;
}

//------------------------------------------------------------------------------
ConvexPolygon ConvexPolygon::Clip(const Plane& plane, double eps, int side) const
{
  ConvexPolygon out;
  const double sign = side == Front ? 1.0 : -1.0;
  const size_t n = this->size();
  for (size_t i = 0; i < n; ++i)
  {
    const Point& a = (*this)[i];
    const Point& b = (*this)[(i + 1) % n];
    const double sa = sign * Evaluate(plane, a), sb = sign * Evaluate(plane, b);
    if (sa >= -eps)
    {
      out.push_back(a);
    }
    if ((sa > eps && sb < -eps) || (sa < -eps && sb > eps))
    {
      const double t = sa / (sa - sb);
      out.push_back(
        { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
    }
  }
  return out.size() >= 3 ? out : ConvexPolygon();
}

//------------------------------------------------------------------------------
double ConvexPolygon::TwiceArea() const
{
  double normal[3] = { 0, 0, 0 };
  for (size_t i = 0; i < this->size(); ++i)
  {
    const Point& a = (*this)[i];
    const Point& b = (*this)[(i + 1) % this->size()];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return vtkMath::Norm(normal);
}

//------------------------------------------------------------------------------
bool ConvexPolygon::Overlap(
  const ConvexPolygon& a, const ConvexPolygon& b, const double n[3], double eps)
{
  // Separating axes: the in-plane normals of both polygons' edges.
  for (const ConvexPolygon* p : { &a, &b })
  {
    const size_t m = p->size();
    for (size_t i = 0; i < m; ++i)
    {
      const Point& x = (*p)[i];
      const Point& y = (*p)[(i + 1) % m];
      double edge[3] = { y[0] - x[0], y[1] - x[1], y[2] - x[2] }, axis[3];
      vtkMath::Cross(n, edge, axis);
      const double length = vtkMath::Norm(axis);
      if (length <= 0)
      {
        continue;
      }
      double lo[2] = { Infinity, Infinity }, hi[2] = { -Infinity, -Infinity };
      int k = 0;
      for (const ConvexPolygon* q : { &a, &b })
      {
        for (const Point& v : *q)
        {
          const double s = vtkMath::Dot(axis, v.data()) / length;
          lo[k] = std::min(lo[k], s);
          hi[k] = std::max(hi[k], s);
        }
        ++k;
      }
      if (hi[0] <= lo[1] + eps || hi[1] <= lo[0] + eps)
      {
        return false;
      }
    }
  }
  return true;
}

}
