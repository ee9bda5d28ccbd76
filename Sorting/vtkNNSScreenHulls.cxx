// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSScreenHulls.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace nnsvolume
{
namespace
{

// Is there an edge of `hull` (counterclockwise: its inside on the left) with all of
// `other` on its right, within `slack` (relative to the edge's length)?
bool OuterEdge(const double (*hull)[2], int n, const double (*other)[2], int m, double slack)
{
  for (int i = 0; i < n; ++i)
  {
    const double* p = hull[i];
    const double* q = hull[i + 1 < n ? i + 1 : 0];
    const double ex = q[0] - p[0], ey = q[1] - p[1];
    const double room = slack * std::sqrt(ex * ex + ey * ey);
    int j = 0;
    while (j < m && ex * (other[j][1] - p[1]) - ey * (other[j][0] - p[0]) <= room)
    {
      ++j;
    }
    if (j == m)
    {
      return true;
    }
  }
  return false;
}

// The larger of the X and Y sizes of two cells' projections.
double ProjectedSize(const ScreenView& view, vtkIdType a, vtkIdType b)
{
  const ScreenView::Extent& ea = view.GetExtent(a);
  const ScreenView::Extent& eb = view.GetExtent(b);
  return std::max({ ea.X[1] - ea.X[0], ea.Y[1] - ea.Y[0], eb.X[1] - eb.X[0], eb.Y[1] - eb.Y[0] });
}
}

//------------------------------------------------------------------------------
int ProjectedHull(const ConvexCells& cells, const ScreenView& view, vtkIdType c, double (*hull)[2])
{
  const int n = cells.NumberOfPoints(c);
  ScratchArray<std::array<double, 2>, 64> scratch(n);
  std::array<double, 2>* p = scratch.data();
  for (int i = 0; i < n; ++i)
  {
    const double* s = view.Point(cells.Points(c)[i]);
    p[i] = { s[0], s[1] };
  }
  // Lexicographic, NaN taken as +infinity: a strict weak order for any input, so that
  // std::sort stays inside the array (a NaN breaks the plain < order).
  std::sort(p, p + n,
    [](const std::array<double, 2>& u, const std::array<double, 2>& v)
    {
      auto key = [](double x) { return std::isnan(x) ? Infinity : x; };
      return key(u[0]) < key(v[0]) || (!(key(v[0]) < key(u[0])) && key(u[1]) < key(v[1]));
    });
  auto cross = [](const double* o, const double* a, const std::array<double, 2>& b)
  { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
  int k = 0;
  for (int i = 0; i < n; ++i)
  {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
    {
      --k;
    }
    hull[k][0] = p[i][0];
    hull[k][1] = p[i][1];
    ++k;
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i)
  {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
    {
      --k;
    }
    hull[k][0] = p[i][0];
    hull[k][1] = p[i][1];
    ++k;
  }
  return std::max(k - 1, 0);
}

//------------------------------------------------------------------------------
int IntersectConvexPolygons(
  const double (*subject)[2], int ns, const double (*clip)[2], int nc, double (*out)[2])
{
  const int room = IntersectionRoom(ns, nc);
  ScratchArray<std::array<double, 2>, 132> aStore(room), bStore(room);
  auto a = reinterpret_cast<double(*)[2]>(aStore.data());
  auto b = reinterpret_cast<double(*)[2]>(bStore.data());
  int n = ns;
  for (int i = 0; i < ns; ++i)
  {
    a[i][0] = subject[i][0];
    a[i][1] = subject[i][1];
  }
  for (int e = 0; e < nc && n > 0; ++e)
  {
    const double* p = clip[e];
    const double* q = clip[e + 1 < nc ? e + 1 : 0];
    auto side = [&](const double* x)
    { return (q[0] - p[0]) * (x[1] - p[1]) - (q[1] - p[1]) * (x[0] - p[0]); };
    int m = 0;
    for (int i = 0; i < n && m + 2 <= room; ++i)
    {
      const double* u = a[i];
      const double* v = a[i + 1 < n ? i + 1 : 0];
      const double su = side(u), sv = side(v);
      if (su >= 0)
      {
        b[m][0] = u[0];
        b[m][1] = u[1];
        ++m;
      }
      if ((su >= 0) != (sv >= 0))
      {
        const double t = su / (su - sv);
        b[m][0] = u[0] + t * (v[0] - u[0]);
        b[m][1] = u[1] + t * (v[1] - u[1]);
        ++m;
      }
    }
    n = m;
    std::swap(a, b); // the clipped polygon is the next edge's subject
  }
  for (int i = 0; i < n; ++i)
  {
    out[i][0] = a[i][0];
    out[i][1] = a[i][1];
  }
  return n;
}

//------------------------------------------------------------------------------
bool OverlapCentroid(
  const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b, double centroid[2])
{
  const int ma = HullRoom(cells.NumberOfPoints(a)), mb = HullRoom(cells.NumberOfPoints(b));
  ScratchArray<std::array<double, 2>, 65> haStore(ma), hbStore(mb);
  ScratchArray<std::array<double, 2>, 132> overlapStore(IntersectionRoom(ma, mb));
  auto ha = reinterpret_cast<double(*)[2]>(haStore.data());
  auto hb = reinterpret_cast<double(*)[2]>(hbStore.data());
  auto overlap = reinterpret_cast<double(*)[2]>(overlapStore.data());
  const double(*hullA)[2] = view.Hull(a);
  const double(*hullB)[2] = view.Hull(b);
  const int na = hullA ? view.HullSize(a) : ProjectedHull(cells, view, a, ha);
  const int nb = hullB ? view.HullSize(b) : ProjectedHull(cells, view, b, hb);
  if (na < 3 || nb < 3)
  {
    return false; // seen edge-on: the projection has no area
  }
  const int n = IntersectConvexPolygons(hullA ? hullA : ha, na, hullB ? hullB : hb, nb, overlap);
  double area = 0, cx = 0, cy = 0;
  for (int i = 0; i < n; ++i)
  {
    const double* p = overlap[i];
    const double* q = overlap[i + 1 < n ? i + 1 : 0];
    const double cross = p[0] * q[1] - q[0] * p[1];
    area += cross;
    cx += (p[0] + q[0]) * cross;
    cy += (p[1] + q[1]) * cross;
  }
  const double size = ProjectedSize(view, a, b);
  if (!(area > 1e-12 * size * size))
  {
    return false; // apart, or touching along an edge or at a point
  }
  centroid[0] = cx / (3 * area);
  centroid[1] = cy / (3 * area);
  return true;
}

//------------------------------------------------------------------------------
bool SilhouettesOverlap(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b)
{
  double centroid[2];
  return OverlapCentroid(cells, view, a, b, centroid);
}

//------------------------------------------------------------------------------
bool HullsApart(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b)
{
  const double(*hullA)[2] = view.Hull(a);
  const double(*hullB)[2] = view.Hull(b);
  if (!hullA || !hullB)
  {
    return !SilhouettesOverlap(cells, view, a, b);
  }
  const int na = view.HullSize(a), nb = view.HullSize(b);
  if (na < 3 || nb < 3)
  {
    return true; // seen edge-on: the projection has no area
  }
  const double slack = 1e-13 * ProjectedSize(view, a, b);
  return OuterEdge(hullA, na, hullB, nb, slack) || OuterEdge(hullB, nb, hullA, na, slack);
}

}
