// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPairTests.h"

#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace nnsvolume
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// Copies the input's points as doubles (model coordinates) for the plane tests.
struct CopyPoints
{
  double* Out;
  template <typename ArrayT>
  void operator()(ArrayT* points)
  {
    const auto range = vtk::DataArrayTupleRange<3>(points);
    vtkSMPTools::For(0, range.size(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto p = range[i];
        this->Out[3 * i] = static_cast<double>(p[0]);
        this->Out[3 * i + 1] = static_cast<double>(p[1]);
        this->Out[3 * i + 2] = static_cast<double>(p[2]);
      }
    });
  }
};

double Evaluate(const FacePlane& plane, const double* x)
{
  return plane.N[0] * x[0] + plane.N[1] * x[1] + plane.N[2] * x[2] + plane.D;
}

// Ray probe of section "The Sorting Algorithm"'s Figure 5(b): the screen-space depth
// interval of convex cell `q` along the viewing ray through screen point (x, y).  In this
// screen space viewing rays are lines of constant (x, y) and faces stay planes.
bool DepthInterval(const ConvexCells& cells, const ScreenView& view, vtkIdType q, double x,
  double y, double& zmin, double& zmax)
{
  const int n = cells.NumberOfPoints(q);
  const vtkIdType* ids = cells.Points(q);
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
  double face[64][3];
  const int faces = cells.NumberOfFaces(q);
  for (int f = 0; f < faces; ++f)
  {
    const int* local;
    const int nv = std::min(cells.FaceVertices(q, f, local), 64);
    for (int k = 0; k < nv; ++k)
    {
      const double* s = view.Point(ids[local[k]]);
      face[k][0] = s[0];
      face[k][1] = s[1];
      face[k][2] = s[2];
    }
    double normal[3], centroid[3];
    NewellNormal(face, nv, normal, centroid);
    double d = -(normal[0] * centroid[0] + normal[1] * centroid[1] + normal[2] * centroid[2]);
    if (normal[0] * centre[0] + normal[1] * centre[1] + normal[2] * centre[2] + d > 0)
    {
      normal[0] = -normal[0];
      normal[1] = -normal[1];
      normal[2] = -normal[2];
      d = -d;
    }
    // Inside: a x + b y + c z + d <= 0.
    const double rest = normal[0] * x + normal[1] * y + d;
    const double scale = std::abs(normal[0]) + std::abs(normal[1]) + std::abs(normal[2]);
    if (std::abs(normal[2]) <= 1e-12 * scale)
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

// Is screen point (x, y) strictly inside the projection of cell q, and if so is depth z
// behind (+1) or in front of (-1) the cell along that ray (0: within it)?
int Probe(const ConvexCells& cells, const ScreenView& view, vtkIdType q, const double* point)
{
  double zmin, zmax;
  if (!DepthInterval(cells, view, q, point[0], point[1], zmin, zmax))
  {
    return 0;
  }
  if (NearerThan(zmax, point[2]))
  {
    return 1;
  }
  if (NearerThan(point[2], zmin))
  {
    return -1;
  }
  return 0;
}

// 2-D convex hull (monotone chain), counterclockwise, of the projected vertices of cell c.
int Hull(const ConvexCells& cells, const ScreenView& view, vtkIdType c, double (*hull)[2])
{
  const int n = std::min(cells.NumberOfPoints(c), 64);
  std::array<double, 2> p[64];
  for (int i = 0; i < n; ++i)
  {
    const double* s = view.Point(cells.Points(c)[i]);
    p[i] = { s[0], s[1] };
  }
  std::sort(p, p + n);
  auto cross = [](const double* o, const double* a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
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

// Does an edge of hull `a` separate it from hull `b` (separating axis theorem)?
bool Separates(const double (*a)[2], int na, const double (*b)[2], int nb, double tolerance)
{
  for (int i = 0; i < na; ++i)
  {
    const double* p = a[i];
    const double* q = a[(i + 1) % na];
    // Outward normal of a counterclockwise edge.
    const double nx = q[1] - p[1], ny = p[0] - q[0];
    const double length = std::sqrt(nx * nx + ny * ny);
    if (!(length > 0))
    {
      continue;
    }
    double minimum = Infinity;
    for (int j = 0; j < nb; ++j)
    {
      minimum = std::min(minimum, (nx * (b[j][0] - p[0]) + ny * (b[j][1] - p[1])) / length);
    }
    if (minimum >= -tolerance)
    {
      return true;
    }
  }
  return false;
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

  const vtkIdType n = input->GetNumberOfPoints();
  this->Model.resize(3 * static_cast<size_t>(n));
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points =
    pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  CopyPoints copy{ this->Model.data() };
  if (!points || !vtkArrayDispatch::Dispatch::Execute(points, copy))
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      input->GetPoint(i, this->Model.data() + 3 * i);
    }
  }

  this->Screen.resize(3 * static_cast<size_t>(n));
  const double* m = toClip->GetData();
  const double* e = toEye->GetData();
  const bool parallel = this->Parallel;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double* p = this->Model.data() + 3 * i;
      double* out = this->Screen.data() + 3 * i;
      const double x = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
      const double y = m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7];
      if (parallel)
      {
        out[0] = x;
        out[1] = y;
        out[2] = -(e[8] * p[0] + e[9] * p[1] + e[10] * p[2] + e[11]);
        continue;
      }
      const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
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
      }
    }
  });
}

//------------------------------------------------------------------------------
void ScreenView::ComputeExtents(const ConvexCells& cells, const std::vector<std::uint8_t>* needed)
{
  const vtkIdType n = cells.GetNumberOfCells();
  this->Extents.resize(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      if (needed && !(*needed)[c])
      {
        continue;
      }
      Extent& e = this->Extents[c];
      e.X[0] = e.Y[0] = e.Z[0] = Infinity;
      e.X[1] = e.Y[1] = e.Z[1] = -Infinity;
      e.BehindEye = false;
      const vtkIdType* ids = cells.Points(c);
      for (int i = 0; i < cells.NumberOfPoints(c); ++i)
      {
        const double* s = this->Point(ids[i]);
        if (!(s[2] > -Infinity) || !std::isfinite(s[0]) || !std::isfinite(s[1]) ||
          std::isnan(s[2]))
        {
          e.BehindEye = true;
        }
        e.X[0] = std::min(e.X[0], s[0]);
        e.X[1] = std::max(e.X[1], s[0]);
        e.Y[0] = std::min(e.Y[0], s[1]);
        e.Y[1] = std::max(e.Y[1], s[1]);
        e.Z[0] = std::min(e.Z[0], s[2]);
        e.Z[1] = std::max(e.Z[1], s[2]);
      }
    }
  });
}

//------------------------------------------------------------------------------
double ScreenView::Facing(const FacePlane& plane) const
{
  if (this->Parallel)
  {
    return -(plane.N[0] * this->Direction[0] + plane.N[1] * this->Direction[1] +
      plane.N[2] * this->Direction[2]);
  }
  return Evaluate(plane, this->Eye);
}

//------------------------------------------------------------------------------
bool BehindBackPlane(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  // Test 3: all of P's vertices on the outer side (within delta) of one back-facing face
  // plane of Q.  The eye and Q are then on one side of that plane and P on the other.
  const FacePlane* planes = cells.Planes(q);
  const int faces = cells.NumberOfFaces(q);
  const vtkIdType* ids = cells.Points(p);
  const int n = cells.NumberOfPoints(p);
  for (int f = 0; f < faces; ++f)
  {
    const FacePlane& plane = planes[f];
    if (plane.Delta < 0 || view.Facing(plane) > 0)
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

//------------------------------------------------------------------------------
bool InFrontOfFrontPlane(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  // Test 4: all of Q's vertices on the outer side (within delta) of one front-facing face
  // plane of P.
  const FacePlane* planes = cells.Planes(p);
  const int faces = cells.NumberOfFaces(p);
  const vtkIdType* ids = cells.Points(q);
  const int n = cells.NumberOfPoints(q);
  for (int f = 0; f < faces; ++f)
  {
    const FacePlane& plane = planes[f];
    if (plane.Delta < 0 || view.Facing(plane) < 0)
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

//------------------------------------------------------------------------------
int EdgeIntersection(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  // Test 5: intersect the projected edges of P with those of Q; at a crossing the
  // polyhedron whose Z there is nearer the eye is in front.  Equal Z (a shared edge or
  // vertex) says nothing: keep looking for an inequality.
  const vtkIdType* pIds = cells.Points(p);
  const vtkIdType* qIds = cells.Points(q);
  const int pEdges = cells.NumberOfEdges(p);
  const int qEdges = cells.NumberOfEdges(q);
  for (int i = 0; i < pEdges; ++i)
  {
    const int* pe = cells.Edge(p, i);
    const double* a = view.Point(pIds[pe[0]]);
    const double* b = view.Point(pIds[pe[1]]);
    const double rx = b[0] - a[0], ry = b[1] - a[1];
    for (int j = 0; j < qEdges; ++j)
    {
      const int* qe = cells.Edge(q, j);
      const double* c = view.Point(qIds[qe[0]]);
      const double* d = view.Point(qIds[qe[1]]);
      const double sx = d[0] - c[0], sy = d[1] - c[1];
      const double denominator = rx * sy - ry * sx;
      if (std::abs(denominator) <= 1e-300)
      {
        continue; // parallel edges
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
  double ha[65][2], hb[65][2];
  const int na = Hull(cells, view, a, ha);
  const int nb = Hull(cells, view, b, hb);
  if (na < 3 || nb < 3)
  {
    return false; // seen edge-on: the projection has no area
  }
  const ScreenView::Extent& ea = view.Extents[a];
  const ScreenView::Extent& eb = view.Extents[b];
  const double scale = std::max({ ea.X[1] - ea.X[0], ea.Y[1] - ea.Y[0], eb.X[1] - eb.X[0],
    eb.Y[1] - eb.Y[0] });
  const double tolerance = 1e-12 * scale;
  return !Separates(ha, na, hb, nb, tolerance) && !Separates(hb, nb, ha, na, tolerance);
}

//------------------------------------------------------------------------------
namespace
{
// The probe of nested projections: +1 when Q is in front of P along a ray through a
// vertex of one inside the other, -1 when P is, 0 when no ray tells.
int ProbeNested(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q)
{
  for (int i = 0; i < cells.NumberOfPoints(p); ++i)
  {
    const int side = Probe(cells, view, q, view.Point(cells.Points(p)[i]));
    if (side != 0)
    {
      return side; // P's vertex behind Q: Q in front
    }
  }
  for (int i = 0; i < cells.NumberOfPoints(q); ++i)
  {
    const int side = Probe(cells, view, p, view.Point(cells.Points(q)[i]));
    if (side != 0)
    {
      return -side; // Q's vertex behind P: P in front
    }
  }
  return 0;
}

bool Disjoint(const double* a, const double* b)
{
  return a[1] < b[0] || b[1] < a[0];
}
}

//------------------------------------------------------------------------------
bool TestPolyhedra(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q,
  PairStatistics* statistics)
{
  PairStatistics local;
  PairStatistics& s = statistics ? *statistics : local;
  const ScreenView::Extent& ep = view.Extents[p];
  const ScreenView::Extent& eq = view.Extents[q];
  const bool screen = !ep.BehindEye && !eq.BehindEye;
  ++s.Reached[0];
  if (screen && Disjoint(ep.X, eq.X))
  {
    ++s.Decided[0];
    return true;
  }
  ++s.Reached[1];
  if (screen && Disjoint(ep.Y, eq.Y))
  {
    ++s.Decided[1];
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
    return true; // the paper's "error" of test 5: no projected edges to intersect
  }
  ++s.Reached[4];
  const int edge = EdgeIntersection(cells, view, p, q);
  if (edge != 0)
  {
    ++s.Decided[4];
    return edge > 0;
  }
  ++s.Reached[5];
  const int probe = ProbeNested(cells, view, p, q);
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
  const ScreenView::Extent& ea = view.Extents[a];
  const ScreenView::Extent& eb = view.Extents[b];
  const bool screen = !ea.BehindEye && !eb.BehindEye;
  ++s.Reached[0];
  if (screen && Disjoint(ea.X, eb.X))
  {
    ++s.Decided[0];
    return Order::None;
  }
  ++s.Reached[1];
  if (screen && Disjoint(ea.Y, eb.Y))
  {
    ++s.Decided[1];
    return Order::None;
  }
  if (screen)
  {
    ++s.Reached[6];
    if (!SilhouettesOverlap(cells, view, a, b))
    {
      ++s.Decided[6];
      return Order::None;
    }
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
  const int probe = ProbeNested(cells, view, a, b);
  if (probe != 0)
  {
    ++s.Decided[5];
    return probe > 0 ? Order::FirstBehind : Order::SecondBehind;
  }
  return Order::None;
}

}
