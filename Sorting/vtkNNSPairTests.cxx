// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPairTests.h"

#include "vtkMath.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace nnsvolume
{
namespace
{

double Evaluate(const FacePlane& plane, const double* x)
{
  return vtkMath::Dot(plane.N, x) + plane.D;
}

// Ray probe of section "The Sorting Algorithm"'s Figure 5(b): the screen-space depth
// interval of convex cell `q` along the viewing ray through screen point (x, y).  In this
// screen space viewing rays are lines of constant (x, y) and faces stay planes.
bool DepthInterval(const ConvexCells& cells, const ScreenView& view, vtkIdType q, double x,
  double y, double& zmin, double& zmax)
{
  const int n = cells.NumberOfPoints(q);
  const ConvexCells::PointId* ids = cells.Points(q);
  double centre[3] = { 0, 0, 0 };
  for (int i = 0; i < n; ++i)
  {
    const double* s = view.Point(ids[i]);
    centre[0] += s[0] / n;
    centre[1] += s[1] / n;
    centre[2] += s[2] / n;
  }
  zmin = -Infinity;
  zmax = Infinity;
  const int faces = cells.NumberOfFaces(q);
  for (int f = 0; f < faces; ++f)
  {
    const int* local;
    const int nv = cells.FaceVertices(q, f, local);
    ScratchArray<std::array<double, 3>, 64> face(nv);
    double lo[2] = { Infinity, Infinity }, hi[2] = { -Infinity, -Infinity };
    for (int k = 0; k < nv; ++k)
    {
      const double* s = view.Point(ids[local[k]]);
      face[k] = { s[0], s[1], s[2] };
      for (int j = 0; j < 2; ++j)
      {
        lo[j] = std::min(lo[j], s[j]);
        hi[j] = std::max(hi[j], s[j]);
      }
    }
    double normal[3], centroid[3];
    NewellNormal(reinterpret_cast<const double(*)[3]>(face.data()), nv, normal, centroid);
    double d = -vtkMath::Dot(normal, centroid);
    if (vtkMath::Dot(normal, centre) + d > 0)
    {
      normal[0] = -normal[0];
      normal[1] = -normal[1];
      normal[2] = -normal[2];
      d = -d;
    }
    // Inside: a x + b y + c z + d <= 0.
    const double rest = normal[0] * x + normal[1] * y + d;
    // Edge-on: the face's projected area (normal[2] / 2) is nothing against the square of
    // its projected size.  (Not against |normal|: its x and y components carry the unit of
    // Z, which is not that of x and y, and the test would change with the grid's scale.)
    const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    if (std::abs(normal[2]) <= 1e-12 * extent * extent)
    {
      if (rest > 0)
      {
        return false; // outside an edge-on face: the ray misses the cell
      }
      continue;
    }
    const double z = -rest / normal[2];
    if (normal[2] > 0)
    {
      zmax = std::min(zmax, z);
    }
    else
    {
      zmin = std::max(zmin, z);
    }
  }
  return NearerThan(zmin, zmax);
}

// Test 6.  Where no projected edges cross with different Z (the projections are apart,
// nested, or meet only along shared edges and vertices), one viewing ray through the
// middle of the projections' overlap settles the order: two disjoint convex cells are met
// in the same order by every ray that meets both.  +1 when Q is in front of P, -1 when P
// is in front of Q, 0 when the projections do not overlap or the ray finds no order (the
// cells intersect).
int ProbeOverlap(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  double centroid[2];
  if (!OverlapCentroid(cells, view, p, q, centroid))
  {
    return 0;
  }
  double pmin, pmax, qmin, qmax;
  if (!DepthInterval(cells, view, p, centroid[0], centroid[1], pmin, pmax) ||
    !DepthInterval(cells, view, q, centroid[0], centroid[1], qmin, qmax))
  {
    return 0;
  }
  if (!NearerThan(pmin, qmax))
  {
    return 1; // all of Q along the ray is at or before the start of P
  }
  if (!NearerThan(qmin, pmax))
  {
    return -1;
  }
  return 0;
}

// Is there a face of `owner`, back-facing (or edge-on) when `backFacing`, front-facing (or
// edge-on) otherwise, with every vertex of `other` on its outer side within its delta?
bool SeparatedByFace(const ConvexCells& cells, const ScreenView& view, vtkIdType owner,
  vtkIdType other, bool backFacing)
{
  const FacePlane* planes = cells.Planes(owner);
  const int faces = cells.NumberOfFaces(owner);
  const ConvexCells::PointId* ids = cells.Points(other);
  const int n = cells.NumberOfPoints(other);
  const std::int8_t* signs = view.FacingSigns(owner);
  for (int f = 0; f < faces; ++f)
  {
    const FacePlane& plane = planes[f];
    if (plane.Delta < 0)
    {
      continue;
    }
    const double facing = signs ? signs[f] : view.Facing(plane);
    if (backFacing ? facing > 0 : facing < 0)
    {
      continue;
    }
    int i = 0;
    while (i < n && Evaluate(plane, view.ModelPoint(ids[i])) >= -plane.Delta)
    {
      ++i;
    }
    if (i == n)
    {
      return true;
    }
  }
  return false;
}

bool Disjoint(const double* a, const double* b)
{
  return a[1] < b[0] || b[1] < a[0];
}

// The paper's tests 1 and 2, counted (PairStatistics): are the X extents, then the Y
// extents, of a's and b's projections apart?  Without `screen` (a vertex behind the eye)
// they do not apply and are counted as reached only.
bool ExtentsApart(const ScreenView& view, vtkIdType a, vtkIdType b, bool screen, PairStatistics& s)
{
  const ScreenView::Extent& ea = view.GetExtent(a);
  const ScreenView::Extent& eb = view.GetExtent(b);
  ++s.Reached[0];
  if (screen && Disjoint(ea.X, eb.X))
  {
    ++s.Decided[0];
    return true;
  }
  ++s.Reached[1];
  if (screen && Disjoint(ea.Y, eb.Y))
  {
    ++s.Decided[1];
    return true;
  }
  return false;
}
}

//------------------------------------------------------------------------------
bool BehindBackPlane(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  // Test 3: all of P's vertices on the outer side (within delta) of one back-facing face
  // plane of Q.  The eye and Q are then on one side of that plane and P on the other.
  return SeparatedByFace(cells, view, q, p, true);
}

//------------------------------------------------------------------------------
bool InFrontOfFrontPlane(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  // Test 4: all of Q's vertices on the outer side (within delta) of one front-facing face
  // plane of P.
  return SeparatedByFace(cells, view, p, q, false);
}

//------------------------------------------------------------------------------
int EdgeIntersection(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  // Test 5: intersect the projected edges of P with those of Q; at a crossing the
  // polyhedron whose Z there is nearer the eye is in front.  Equal Z (a shared edge or
  // vertex) says nothing: keep looking for an inequality.
  const ConvexCells::PointId* pIds = cells.Points(p);
  const ConvexCells::PointId* qIds = cells.Points(q);
  const int pEdges = cells.NumberOfEdges(p);
  const int qEdges = cells.NumberOfEdges(q);
  for (int i = 0; i < pEdges; ++i)
  {
    const int* pe = cells.Edge(p, i);
    const vtkIdType p0 = pIds[pe[0]], p1 = pIds[pe[1]];
    const double* a = view.Point(p0);
    const double* b = view.Point(p1);
    const double rx = b[0] - a[0], ry = b[1] - a[1];
    for (int j = 0; j < qEdges; ++j)
    {
      const int* qe = cells.Edge(q, j);
      const vtkIdType q0 = qIds[qe[0]], q1 = qIds[qe[1]];
      if (q0 == p0 || q0 == p1 || q1 == p0 || q1 == p1)
      {
        continue; // edges meeting at a shared vertex cross there, at equal Z
      }
      const double* c = view.Point(q0);
      const double* d = view.Point(q1);
      const double sx = d[0] - c[0], sy = d[1] - c[1];
      const double denominator = rx * sy - ry * sx;
      // (Nearly) parallel edges have no crossing worth its round-off.
      if (!(std::abs(denominator) > 1e-12 * std::sqrt((rx * rx + ry * ry) * (sx * sx + sy * sy))))
      {
        continue;
      }
      const double cx = c[0] - a[0], cy = c[1] - a[1];
      const double t = (cx * sy - cy * sx) / denominator; // along P's edge
      const double u = (cx * ry - cy * rx) / denominator; // along Q's edge
      if (!(t >= 0 && t <= 1 && u >= 0 && u <= 1))
      {
        continue;
      }
      const double zp = a[2] + t * (b[2] - a[2]);
      const double zq = c[2] + u * (d[2] - c[2]);
      if (NearerThan(zq, zp))
      {
        return 1;
      }
      if (NearerThan(zp, zq))
      {
        return -1;
      }
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
bool ProjectionsApart(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  bool screen, bool exactArea, PairStatistics& s)
{
  if (ExtentsApart(view, a, b, screen, s))
  {
    return true;
  }
  if (!screen)
  {
    return false;
  }
  ++s.Reached[6];
  if (HullsApart(cells, view, a, b) || (exactArea && !SilhouettesOverlap(cells, view, a, b)))
  {
    ++s.Decided[6];
    return true;
  }
  return false;
}

//------------------------------------------------------------------------------
bool TestPolyhedra(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q,
  PairStatistics* statistics)
{
  PairStatistics local;
  PairStatistics& s = statistics ? *statistics : local;
  const ScreenView::Extent& ep = view.GetExtent(p);
  const ScreenView::Extent& eq = view.GetExtent(q);
  const bool screen = !ep.BehindEye && !eq.BehindEye;
  if (ExtentsApart(view, p, q, screen, s))
  {
    return true;
  }
  ++s.Reached[2];
  if (BehindBackPlane(cells, view, p, q))
  {
    ++s.Decided[2];
    return true;
  }
  ++s.Reached[3];
  if (InFrontOfFrontPlane(cells, view, p, q))
  {
    ++s.Decided[3];
    return true;
  }
  if (!screen)
  {
    // A vertex on or behind the eye plane (the eye inside the grid): the screen tests do
    // not apply.  The paper's answer is "true" (its "error" of test 5: no projected edges
    // to intersect); "false" where tests 3 and 4 prove the pair the other way round --
    // unless one of the cells is wholly behind the eye, and so not seen at all.
    const bool unseen = !(ep.Z[1] > -Infinity) || !(eq.Z[1] > -Infinity);
    return unseen ||
      (!BehindBackPlane(cells, view, q, p) && !InFrontOfFrontPlane(cells, view, q, p));
  }
  ++s.Reached[4];
  const int edge = EdgeIntersection(cells, view, p, q);
  if (edge != 0)
  {
    ++s.Decided[4];
    return edge > 0;
  }
  ++s.Reached[5];
  const int probe = ProbeOverlap(cells, view, p, q);
  if (probe != 0)
  {
    ++s.Decided[5];
  }
  return probe >= 0;
}

//------------------------------------------------------------------------------
Order CompareCells(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  PairStatistics* statistics)
{
  PairStatistics local;
  PairStatistics& s = statistics ? *statistics : local;
  const ScreenView::Extent& ea = view.GetExtent(a);
  const ScreenView::Extent& eb = view.GetExtent(b);
  const bool screen = !ea.BehindEye && !eb.BehindEye;
  if (ProjectionsApart(cells, view, a, b, screen, true, s))
  {
    return Order::None;
  }
  ++s.Reached[2];
  if (BehindBackPlane(cells, view, a, b))
  {
    ++s.Decided[2];
    return Order::FirstBehind;
  }
  if (BehindBackPlane(cells, view, b, a))
  {
    ++s.Decided[2];
    return Order::SecondBehind;
  }
  ++s.Reached[3];
  if (InFrontOfFrontPlane(cells, view, a, b))
  {
    ++s.Decided[3];
    return Order::FirstBehind;
  }
  if (InFrontOfFrontPlane(cells, view, b, a))
  {
    ++s.Decided[3];
    return Order::SecondBehind;
  }
  if (!screen)
  {
    return Order::None;
  }
  ++s.Reached[4];
  const int edge = EdgeIntersection(cells, view, a, b);
  if (edge != 0)
  {
    ++s.Decided[4];
    return edge > 0 ? Order::FirstBehind : Order::SecondBehind;
  }
  ++s.Reached[5];
  const int probe = ProbeOverlap(cells, view, a, b);
  if (probe != 0)
  {
    ++s.Decided[5];
    return probe > 0 ? Order::FirstBehind : Order::SecondBehind;
  }
  return Order::None;
}

}
