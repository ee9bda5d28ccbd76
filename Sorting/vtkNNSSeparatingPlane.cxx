// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSSeparatingPlane.h"

#include "vtkNNSPairTests.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nnsvolume
{
namespace
{

// The tolerance of a separation: the smaller of the two cells' smallest face delta (on a
// cell with a planar face, the tolerance floor; section "Non-planar Faces").  Infinity
// where neither cell has a face with a delta.
double SeparationTolerance(const ConvexCells& cells, vtkIdType p, vtkIdType q)
{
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
  return tolerance;
}

// Along unit normal n: the span of each cell's vertices.  Apart (within the tolerance)
// when one ends where the other begins; the plane then lies halfway between, oriented
// towards q.  Each cell's own vertices are measured, not its faces' planes assumed, so a
// non-planar face's deviation cannot hide an overlap.  With `least`, also keeps the plane
// of least overlap of the directions tried so far.
class SpanSeparation
{
public:
  SpanSeparation(const ConvexCells& cells, const double* model, vtkIdType p, vtkIdType q,
    double tolerance, double plane[4], double* least)
    : Model(model)
    , PIds(cells.Points(p))
    , QIds(cells.Points(q))
    , NP(cells.NumberOfPoints(p))
    , NQ(cells.NumberOfPoints(q))
    , Tolerance(tolerance)
    , Plane(plane)
    , Least(least)
  {
  }

  // Are the spans apart along n?  Then `plane` is the plane halfway between them.
  bool Separates(const double n[3])
  {
    double pLow, pHigh, qLow, qHigh;
    this->Span(this->PIds, this->NP, n, pLow, pHigh);
    this->Span(this->QIds, this->NQ, n, qLow, qHigh);
    if (this->Least)
    {
      this->KeepLeastOverlap(n, pLow, pHigh, qLow, qHigh);
    }
    double sign = 0, middle = 0;
    if (pHigh <= qLow + this->Tolerance && !(qHigh <= pLow + this->Tolerance))
    {
      sign = 1, middle = 0.5 * (pHigh + qLow);
    }
    else if (qHigh <= pLow + this->Tolerance && !(pHigh <= qLow + this->Tolerance))
    {
      sign = -1, middle = 0.5 * (qHigh + pLow);
    }
    else
    {
      return false; // overlapping spans (or both flat across n, or not numbers)
    }
    for (int k = 0; k < 3; ++k)
    {
      this->Plane[k] = sign * n[k];
    }
    this->Plane[3] = -sign * middle;
    return true;
  }

  // The answer once a direction separates: the separating plane is also the plane of
  // least overlap.
  bool Apart() const
  {
    if (this->Least)
    {
      std::copy(this->Plane, this->Plane + 4, this->Least);
    }
    return true;
  }

  // The least overlap of the directions tried (Infinity before any).
  double GetBestOverlap() const { return this->BestOverlap; }

private:
  void Span(
    const ConvexCells::PointId* ids, int count, const double n[3], double& low, double& high) const
  {
    low = Infinity;
    high = -Infinity;
    for (int k = 0; k < count; ++k)
    {
      const double s = vtkMath::Dot(n, this->Model + 3 * ids[k]);
      low = std::min(low, s);
      high = std::max(high, s);
    }
  }

  // The least overlap so far: how far q would have to move up, or down, along n.
  void KeepLeastOverlap(const double n[3], double pLow, double pHigh, double qLow, double qHigh)
  {
    const double forward = pHigh - qLow, backward = qHigh - pLow;
    const double overlap = std::min(forward, backward);
    if (overlap < this->BestOverlap)
    {
      this->BestOverlap = overlap;
      const double sign = forward <= backward ? 1 : -1;
      const double middle = forward <= backward ? 0.5 * (pHigh + qLow) : 0.5 * (qHigh + pLow);
      for (int k = 0; k < 3; ++k)
      {
        this->Least[k] = sign * n[k];
      }
      this->Least[3] = -sign * middle;
    }
  }

  const double* Model;
  const ConvexCells::PointId* PIds;
  const ConvexCells::PointId* QIds;
  int NP, NQ;
  double Tolerance;
  double* Plane;
  double* Least;
  double BestOverlap = Infinity;
};

// The face normals of either cell (the planes of tests 3 and 4): does one separate them?
bool SeparatedAlongFaceNormals(
  const ConvexCells& cells, vtkIdType p, vtkIdType q, SpanSeparation& spans)
{
  for (vtkIdType c : { p, q })
  {
    for (int f = 0; f < cells.NumberOfFaces(c); ++f)
    {
      const FacePlane& face = cells.Planes(c)[f];
      if (face.Delta >= 0 && spans.Separates(face.N))
      {
        return true;
      }
    }
  }
  return false;
}

// The unit normal n of edge directions u and v, u x v; false for (nearly) parallel edges,
// whose plane is not defined well enough.
bool EdgePairNormal(const double u[3], const double v[3], double n[3])
{
  vtkMath::Cross(u, v, n);
  const double length = vtkMath::Norm(n);
  if (!(length > 1e-9 * vtkMath::Norm(u) * vtkMath::Norm(v)))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    n[k] /= length;
  }
  return true;
}

enum class EdgeSearch
{
  Separated,    // a pair of edges gives a separating direction
  NotSeparated, // every pair tried, none separates
  TooMany       // more than 4,096 edge pairs: not tried
};

// An edge of each cell (where test 5 decides): does a normal e_p x e_q separate them?
EdgeSearch SeparatedAlongEdgePairs(
  const ConvexCells& cells, const double* model, vtkIdType p, vtkIdType q, SpanSeparation& spans)
{
  const int pEdges = cells.NumberOfEdges(p), qEdges = cells.NumberOfEdges(q);
  if (pEdges * qEdges > 4096)
  {
    return EdgeSearch::TooMany;
  }
  const ConvexCells::PointId* pIds = cells.Points(p);
  const ConvexCells::PointId* qIds = cells.Points(q);
  auto point = [model](ConvexCells::PointId id) { return model + 3 * id; };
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
      if (EdgePairNormal(u, v, n) && spans.Separates(n))
      {
        return EdgeSearch::Separated;
      }
    }
  }
  return EdgeSearch::NotSeparated;
}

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
  const double tolerance = SeparationTolerance(cells, p, q);
  if (!(tolerance < Infinity))
  {
    return false;
  }
  SpanSeparation spans(cells, model, p, q, tolerance, plane, least);
  if (SeparatedAlongFaceNormals(cells, p, q, spans))
  {
    return spans.Apart();
  }
  const EdgeSearch edges = SeparatedAlongEdgePairs(cells, model, p, q, spans);
  if (edges == EdgeSearch::Separated)
  {
    return spans.Apart();
  }
  if (edges == EdgeSearch::NotSeparated && overlapping)
  {
    // Every direction tried, and along each the spans overlap by more than the tolerance.
    *overlapping = least && spans.GetBestOverlap() > tolerance && !std::isnan(least[0]);
  }
  return false;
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
