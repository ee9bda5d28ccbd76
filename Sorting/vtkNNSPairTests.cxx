// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPairTests.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace nnsvolume
{
namespace
{

// Copies the input's points as doubles (model coordinates) for the plane tests.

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

// Room for Hull's output for a cell of n points.  Finite points give at most n + 1 (the
// first point repeated); with NaN or infinite screen coordinates (a degenerate camera, a
// point on the eye plane) no comparison pops a point and both chains keep every point:
// 2n - 1.  The hull is then meaningless but must stay inside its buffer (fuzzer finding:
// a heap-buffer-overflow with a NaN camera once the hulls were made once per view).
int HullRoom(int n)
{
  return 2 * n + 1;
}

// 2-D convex hull (monotone chain), counterclockwise, of the projected vertices of cell c;
// hull has room for HullRoom(NumberOfPoints(c)) points.
int Hull(const ConvexCells& cells, const ScreenView& view, vtkIdType c, double (*hull)[2])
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

// Clip convex polygon `subject` (counterclockwise) by convex polygon `clip`
// (counterclockwise), Sutherland-Hodgman; returns the vertex count of the intersection.
// Each clip edge adds at most one vertex to a convex polygon, so the result has at most
// ns + nc; IntersectionRoom(ns, nc) leaves twice that, for round-off, and out must hold it.
int IntersectionRoom(int ns, int nc)
{
  return 2 * (ns + nc) + 2;
}

int Intersect(const double (*subject)[2], int ns, const double (*clip)[2], int nc, double (*out)[2])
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

// The centroid of the overlap of the projections of cells a and b, when the overlap has
// an area (relative to the cells' projected size); false when they do not overlap.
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
  const int na = hullA ? view.HullSize(a) : Hull(cells, view, a, ha);
  const int nb = hullB ? view.HullSize(b) : Hull(cells, view, b, hb);
  if (na < 3 || nb < 3)
  {
    return false; // seen edge-on: the projection has no area
  }
  const int n = Intersect(hullA ? hullA : ha, na, hullB ? hullB : hb, nb, overlap);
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
  const ScreenView::Extent& ea = view.GetExtent(a);
  const ScreenView::Extent& eb = view.GetExtent(b);
  const double size =
    std::max({ ea.X[1] - ea.X[0], ea.Y[1] - ea.Y[0], eb.X[1] - eb.X[0], eb.Y[1] - eb.Y[0] });
  if (!(area > 1e-12 * size * size))
  {
    return false; // apart, or touching along an edge or at a point
  }
  centroid[0] = cx / (3 * area);
  centroid[1] = cy / (3 * area);
  return true;
}
}

//------------------------------------------------------------------------------
void ScreenView::Transform(vtkDataSet* input, vtkCamera* camera, vtkMatrix4x4* model)
{
  // Stage 1 of the paper: all viewing transformations, then a perspective-corrected Z.
  // The aspect ratio only scales screen X, which changes no visibility relation.
  vtkNew<vtkMatrix4x4> toClip, toEye, fromEye;
  vtkMatrix4x4::Multiply4x4(
    camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0), model, toClip);
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), model, toEye);
  vtkMatrix4x4::Invert(toEye, fromEye);
  this->Parallel = camera->GetParallelProjection() != 0;
  const double origin[4] = { 0, 0, 0, 1 };
  const double forward[4] = { 0, 0, -1, 0 };
  double eye[4], direction[4];
  fromEye->MultiplyPoint(origin, eye);
  fromEye->MultiplyPoint(forward, direction);
  for (int k = 0; k < 3; ++k)
  {
    this->Eye[k] = eye[3] != 0 ? eye[k] / eye[3] : eye[k];
    this->Direction[k] = direction[k];
  }

  this->ForgetCaches();
  const vtkIdType n = input->GetNumberOfPoints();
  this->Model = this->Points.Read(input);

  this->Screen.resize(3 * static_cast<size_t>(n));
  const double* m = toClip->GetData();
  const double* e = toEye->GetData();
  for (int k = 0; k < 4; ++k)
  {
    this->Depth[k] = -e[8 + k]; // (eye space looks down -z)
  }
  const bool parallel = this->Parallel;
  // Row r of a 4x4 matrix (row-major) applied to the point p.
  auto row = [](const double* matrix, int r, const double* p)
  {
    const double* a = matrix + 4 * r;
    return a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + a[3];
  };
  std::atomic<bool> behind(false);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double* p = this->Model + 3 * i;
        double* out = this->Screen.data() + 3 * i;
        const double x = row(m, 0, p);
        const double y = row(m, 1, p);
        if (parallel)
        {
          out[0] = x;
          out[1] = y;
          out[2] = -row(e, 2, p);
          continue;
        }
        const double w = row(m, 3, p);
        if (w > 0)
        {
          out[0] = x / w;
          out[1] = y / w;
          out[2] = -1.0 / w; // affine along projected lines; grows away from the eye
        }
        else
        {
          out[0] = x;
          out[1] = y;
          out[2] = -Infinity; // on or behind the eye plane: nearer than anything in front
          behind.store(true, std::memory_order_relaxed);
        }
      }
    });
  this->AnyBehindEye = behind.load();

  // How a triangle's turn on screen tells the side of its plane the eye is on: project one
  // triangle in front of the eye, whose side is known, as the points were.
  double a[3], u[3], v[3], d[3] = { this->Direction[0], this->Direction[1], this->Direction[2] };
  vtkMath::Normalize(d);
  vtkMath::Perpendiculars(d, u, v, 0);
  const double scale = std::max(1.0, vtkMath::Norm(this->Eye));
  double probe[3][3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = this->Eye[k] + scale * d[k];
    probe[0][k] = a[k];
    probe[1][k] = a[k] + scale * u[k];
    probe[2][k] = a[k] + scale * v[k];
  }
  double screen[3][2];
  for (int i = 0; i < 3; ++i)
  {
    const double w = parallel ? 1.0 : row(m, 3, probe[i]);
    screen[i][0] = row(m, 0, probe[i]) / w;
    screen[i][1] = row(m, 1, probe[i]) / w;
  }
  const double turn = (screen[1][0] - screen[0][0]) * (screen[2][1] - screen[0][1]) -
    (screen[1][1] - screen[0][1]) * (screen[2][0] - screen[0][0]);
  double normal[3];
  vtkMath::Cross(u, v, normal); // the probe's normal; the eye is on the side -d of it
  const double facing = -vtkMath::Dot(normal, d);
  this->ScreenTurn = (turn > 0) == (facing > 0) ? 1 : -1;
}

//------------------------------------------------------------------------------
void ScreenView::ComputeExtents(const ConvexCells& cells, const std::vector<std::int32_t>* list,
  bool forPairTests, bool facingSigns)
{
  this->ForgetCaches();
  const vtkIdType n = cells.GetNumberOfCells();
  if (!list)
  {
    this->Slots.clear();
    this->Listed.clear();
  }
  else
  {
    if (static_cast<vtkIdType>(this->Slots.size()) != n)
    {
      this->Slots.assign(n, -1);
    }
    else
    {
      for (std::int32_t c : this->Listed)
      {
        this->Slots[c] = -1;
      }
    }
    this->Listed = *list;
    for (size_t i = 0; i < this->Listed.size(); ++i)
    {
      this->Slots[this->Listed[i]] = static_cast<std::int32_t>(i);
    }
  }
  const vtkIdType slots = list ? static_cast<vtkIdType>(list->size()) : n;
  this->Extents.resize(slots);
  if (forPairTests)
  {
    // Each slot's room for its hull and its facing signs.
    this->HullSizes.resize(slots);
    this->HullOffsets.resize(slots);
    this->SignOffsets.resize(slots);
    vtkIdType hullTotal = 0;
    std::int32_t signTotal = 0;
    for (vtkIdType slot = 0; slot < slots; ++slot)
    {
      const vtkIdType c = list ? (*list)[slot] : slot;
      this->HullOffsets[slot] = hullTotal;
      hullTotal += 2 * HullRoom(cells.NumberOfPoints(c));
      const bool signs = facingSigns && cells.HasPlanes(c);
      this->SignOffsets[slot] = signs ? signTotal : -1;
      signTotal += signs ? cells.NumberOfFaces(c) : 0;
    }
    this->HullPoints.resize(hullTotal);
    this->SignStore.resize(signTotal);
  }
  // One pass over the cells' points and planes for all three (three passes each missed the
  // cache on the same scattered cells).
  vtkSMPTools::For(0, slots,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType slot = begin; slot < end; ++slot)
      {
        const vtkIdType c = list ? (*list)[slot] : slot;
        Extent& e = this->Extents[slot];
        e = Extent();
        const ConvexCells::PointId* ids = cells.Points(c);
        for (int i = 0; i < cells.NumberOfPoints(c); ++i)
        {
          e.Add(this->Point(ids[i]));
        }
        if (!forPairTests)
        {
          continue;
        }
        this->HullSizes[slot] = nnsvolume::Hull(cells, *this, c,
          reinterpret_cast<double(*)[2]>(this->HullPoints.data() + this->HullOffsets[slot]));
        if (this->SignOffsets[slot] >= 0)
        {
          const FacePlane* planes = cells.Planes(c);
          std::int8_t* signs = this->SignStore.data() + this->SignOffsets[slot];
          for (int f = 0; f < cells.NumberOfFaces(c); ++f)
          {
            const double facing = this->Facing(planes[f]);
            signs[f] = facing > 0 ? 1 : (facing < 0 ? -1 : 0);
          }
        }
      }
    });
}

//------------------------------------------------------------------------------
void ScreenView::ForgetCaches()
{
  this->HullSizes.clear();
  this->HullOffsets.clear();
  this->SignOffsets.clear();
}

//------------------------------------------------------------------------------
void ScreenView::ClearCaches()
{
  this->ForgetCaches();
  this->HullSizes.shrink_to_fit();
  this->HullOffsets.shrink_to_fit();
  this->HullPoints.clear();
  this->HullPoints.shrink_to_fit();
  this->SignOffsets.shrink_to_fit();
  this->SignStore.clear();
  this->SignStore.shrink_to_fit();
}

//------------------------------------------------------------------------------
size_t ScreenView::GetMemorySize() const
{
  return this->Screen.capacity() * sizeof(double) + this->Points.GetCopySize() +
    this->Extents.capacity() * sizeof(Extent) +
    (this->Slots.capacity() + this->Listed.capacity()) * sizeof(std::int32_t);
}

//------------------------------------------------------------------------------
double ScreenView::Facing(const FacePlane& plane) const
{
  if (this->Parallel)
  {
    return -vtkMath::Dot(plane.N, this->Direction);
  }
  return Evaluate(plane, this->Eye);
}

//------------------------------------------------------------------------------
namespace
{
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
bool SilhouettesOverlap(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b)
{
  double centroid[2];
  return OverlapCentroid(cells, view, a, b, centroid);
}

//------------------------------------------------------------------------------
namespace
{
// Where no projected edges cross with different Z (the projections are apart, nested, or
// meet only along shared edges and vertices), one viewing ray through the middle of the
// projections' overlap settles the order: two disjoint convex cells are met in the same
// order by every ray that meets both.  +1 when Q is in front of P, -1 when P is in front
// of Q, 0 when the projections do not overlap or the ray finds no order (the cells
// intersect).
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

// Are the projections of cells a and b apart or touching only -- a line parallel to an edge
// of one hull with the other hull on its outer side, within `slack` of it?  Two convex
// polygons that meet with no area always have one (the edges of their Minkowski difference
// are theirs).  Within slack 1e-13 of the cells' projected size, an overlap there has
// less area than OverlapCentroid's least (1e-12 of the size squared): where this says
// apart, OverlapCentroid says so too.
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
  const ScreenView::Extent& ea = view.GetExtent(a);
  const ScreenView::Extent& eb = view.GetExtent(b);
  const double size =
    std::max({ ea.X[1] - ea.X[0], ea.Y[1] - ea.Y[0], eb.X[1] - eb.X[0], eb.Y[1] - eb.Y[0] });
  const double slack = 1e-13 * size;
  // An edge of `hull` (counterclockwise: its inside on the left) with all of `other` on its
  // right, within the slack?
  auto apart = [slack](const double(*hull)[2], int n, const double(*other)[2], int m)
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
  };
  return apart(hullA, na, hullB, nb) || apart(hullB, nb, hullA, na);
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

// The graph sort's screen tests, counted as tests 1, 2 and 7 (PairStatistics): are the
// projections of a and b apart -- X extents, Y extents, then the hulls (HullsApart; with
// `exactArea`, also an overlap of too little area, !SilhouettesOverlap)?  Without `screen`
// (a vertex behind the eye) they do not apply: tests 1 and 2 are counted as reached only.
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

//------------------------------------------------------------------------------
bool FindSeparatingPlane(const ConvexCells& cells, const double* model, vtkIdType p, vtkIdType q,
  double plane[4], double* least, bool* overlapping)
{
  if (least)
  {
    std::fill(least, least + 4, std::numeric_limits<double>::quiet_NaN());
  }
  if (overlapping)
  {
    *overlapping = false;
  }
  if (!cells.HasPlanes(p) || !cells.HasPlanes(q))
  {
    return false;
  }
  const int np = cells.NumberOfPoints(p), nq = cells.NumberOfPoints(q);
  const ConvexCells::PointId* pIds = cells.Points(p);
  const ConvexCells::PointId* qIds = cells.Points(q);
  auto point = [model](ConvexCells::PointId id) { return model + 3 * id; };
  // The tolerance: the smaller of the two cells' smallest face delta (on a cell with a
  // planar face, the tolerance floor; section "Non-planar Faces").
  double tolerance = Infinity;
  for (vtkIdType c : { p, q })
  {
    for (int f = 0; f < cells.NumberOfFaces(c); ++f)
    {
      if (cells.Planes(c)[f].Delta >= 0)
      {
        tolerance = std::min(tolerance, cells.Planes(c)[f].Delta);
      }
    }
  }
  if (!(tolerance < Infinity))
  {
    return false;
  }
  // Along unit normal n: the span of each cell's vertices.  Apart (within the tolerance)
  // when one ends where the other begins; the plane then lies halfway between, oriented
  // towards q.  Each cell's own vertices are measured, not its faces' planes assumed, so a
  // non-planar face's deviation cannot hide an overlap.
  double bestOverlap = Infinity;
  auto separates = [&](const double n[3])
  {
    double pLow = Infinity, pHigh = -Infinity, qLow = Infinity, qHigh = -Infinity;
    for (int k = 0; k < np; ++k)
    {
      const double s = vtkMath::Dot(n, point(pIds[k]));
      pLow = std::min(pLow, s);
      pHigh = std::max(pHigh, s);
    }
    for (int k = 0; k < nq; ++k)
    {
      const double s = vtkMath::Dot(n, point(qIds[k]));
      qLow = std::min(qLow, s);
      qHigh = std::max(qHigh, s);
    }
    if (least) // (the least overlap so far: how far q would have to move up, or down)
    {
      const double forward = pHigh - qLow, backward = qHigh - pLow;
      const double overlap = std::min(forward, backward);
      if (overlap < bestOverlap)
      {
        bestOverlap = overlap;
        const double sign = forward <= backward ? 1 : -1;
        const double middle = forward <= backward ? 0.5 * (pHigh + qLow) : 0.5 * (qHigh + pLow);
        for (int k = 0; k < 3; ++k)
        {
          least[k] = sign * n[k];
        }
        least[3] = -sign * middle;
      }
    }
    double sign = 0, middle = 0;
    if (pHigh <= qLow + tolerance && !(qHigh <= pLow + tolerance))
    {
      sign = 1, middle = 0.5 * (pHigh + qLow);
    }
    else if (qHigh <= pLow + tolerance && !(pHigh <= qLow + tolerance))
    {
      sign = -1, middle = 0.5 * (qHigh + pLow);
    }
    else
    {
      return false; // overlapping spans (or both flat across n, or not numbers)
    }
    for (int k = 0; k < 3; ++k)
    {
      plane[k] = sign * n[k];
    }
    plane[3] = -sign * middle;
    return true;
  };
  auto apart = [plane, least]()
  {
    if (least)
    {
      std::copy(plane, plane + 4, least);
    }
    return true;
  };
  // The face normals of either cell (the planes of tests 3 and 4) ...
  for (vtkIdType c : { p, q })
  {
    for (int f = 0; f < cells.NumberOfFaces(c); ++f)
    {
      const FacePlane& face = cells.Planes(c)[f];
      if (face.Delta >= 0 && separates(face.N))
      {
        return apart();
      }
    }
  }
  // ... then an edge of each (where test 5 decides): normal e_p x e_q.
  const int pEdges = cells.NumberOfEdges(p), qEdges = cells.NumberOfEdges(q);
  if (pEdges * qEdges > 4096)
  {
    return false;
  }
  for (int i = 0; i < pEdges; ++i)
  {
    const int* pe = cells.Edge(p, i);
    double u[3];
    vtkMath::Subtract(point(pIds[pe[1]]), point(pIds[pe[0]]), u);
    for (int j = 0; j < qEdges; ++j)
    {
      const int* qe = cells.Edge(q, j);
      double v[3], n[3];
      vtkMath::Subtract(point(qIds[qe[1]]), point(qIds[qe[0]]), v);
      vtkMath::Cross(u, v, n);
      const double length = vtkMath::Norm(n);
      // (Nearly) parallel edges: the plane through them is not defined well enough.
      if (!(length > 1e-9 * vtkMath::Norm(u) * vtkMath::Norm(v)))
      {
        continue;
      }
      for (double& x : n)
      {
        x /= length;
      }
      if (separates(n))
      {
        return apart();
      }
    }
  }
  if (overlapping)
  {
    // Every direction tried, and along each the spans overlap by more than the tolerance.
    *overlapping = least && bestOverlap > tolerance && !std::isnan(least[0]);
  }
  return false;
}

namespace
{
// The eye's side of a plane: (eye, 1) or, under parallel projection, the direction towards
// the eye (-Direction, 0); 0 within round-off.
int EyeSide(const ScreenView& view, const double plane[4])
{
  const double facing =
    view.Parallel ? -vtkMath::Dot(plane, view.Direction) : vtkMath::Dot(plane, view.Eye) + plane[3];
  const double roundOff = 1e-12 *
    (view.Parallel ? 1.0
                   : std::abs(plane[0] * view.Eye[0]) + std::abs(plane[1] * view.Eye[1]) +
          std::abs(plane[2] * view.Eye[2]) + std::abs(plane[3]));
  return facing > roundOff ? 1 : (facing < -roundOff ? -1 : 0);
}

// The order the eye's side of a pair's plane gives (not 0), counted as test 8: the eye on
// b's side, b is in front and a is drawn first.
Order PlaneOrder(int side, PairStatistics* statistics)
{
  if (statistics)
  {
    ++statistics->Reached[7];
    ++statistics->Decided[7];
  }
  return side > 0 ? Order::FirstBehind : Order::SecondBehind;
}
}

//------------------------------------------------------------------------------
Order CompareSeparated(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  const double plane[4], PairStatistics* statistics)
{
  const ScreenView::Extent& ea = view.GetExtent(a);
  const ScreenView::Extent& eb = view.GetExtent(b);
  // In the plane within round-off, CompareCells.
  const int side = EyeSide(view, plane);
  if (ea.BehindEye || eb.BehindEye || side == 0)
  {
    return CompareCells(cells, view, a, b, statistics);
  }
  PairStatistics local;
  PairStatistics& s = statistics ? *statistics : local;
  // (Without the exact area: where the hulls are not apart they overlap, or touch within
  // the slack, a sliver the plane orders rightly where OverlapCentroid might find too little
  // area to order.)
  if (ProjectionsApart(cells, view, a, b, true, false, s))
  {
    return Order::None;
  }
  return PlaneOrder(side, &s);
}

//------------------------------------------------------------------------------
Order CompareOverlapping(const ScreenView& view, const double plane[4], PairStatistics* statistics)
{
  const int side = EyeSide(view, plane);
  return side == 0 ? Order::None : PlaneOrder(side, statistics);
}

}
