// SPDX-License-Identifier: BSD-3-Clause
#include "NNSExteriorSelfCheck.h"

#include "vtkMath.h"
#include "vtkNNSConvexPolygon.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace nnsexterior
{
namespace
{
using nnsvolume::ConvexCells;
using nnsvolume::ExteriorSpace;
using Point = nnsvolume::ConvexPolygon::Point;

/// The check's regions: a cell found by brute force, or the exterior space's empty leaf.
class Regions
{
public:
  Regions(const ConvexCells& cells, const ExteriorSpace& exterior)
    : Cells(cells)
    , Exterior(exterior)
  {
  }

  /// The cell holding x (every cell must have planes), or -1.
  std::int32_t CellOf(const Point& x) const
  {
    const vtkIdType n = this->Cells.GetNumberOfCells();
    for (vtkIdType c = 0; c < n; ++c)
    {
      bool in = this->Cells.HasPlanes(c);
      for (int f = 0; in && f < this->Cells.NumberOfFaces(c); ++f)
      {
        const nnsvolume::FacePlane& p = this->Cells.Planes(c)[f];
        in = vtkMath::Dot(p.N, x.data()) + p.D < 0;
      }
      if (in)
      {
        return static_cast<std::int32_t>(c);
      }
    }
    return -1;
  }

  /// The region holding x: its empty leaf, else the cell holding it, else -1.
  std::int32_t RegionOf(const Point& x) const
  {
    const std::int32_t leaf = this->Exterior.FindRegion(x);
    return leaf >= 0 ? leaf : this->CellOf(x);
  }

  const ConvexCells& Cells;
  const ExteriorSpace& Exterior;
};

/// A deterministic sequence of numbers in [0, 1), and of points in a box.
class Random
{
public:
  double Next()
  {
    this->Seed = this->Seed * 1103515245u + 12345u;
    return (this->Seed >> 8) / 16777216.0;
  }
  Point InBox(const double* bounds)
  {
    return Point{ bounds[0] + this->Next() * (bounds[1] - bounds[0]),
      bounds[2] + this->Next() * (bounds[3] - bounds[2]),
      bounds[4] + this->Next() * (bounds[5] - bounds[4]) };
  }

private:
  std::uint32_t Seed = 12345;
};

/// A crossing from region `from` to `to` between the close points p and q: the two must
/// share a piece of plane; and where points a little way either side of the crossing lie in
/// the two regions and clear of the plane, `from` must be on its listed side.
void CheckChange(const Regions& regions, double diagonal, const Point& p, std::int32_t from,
  const Point& q, std::int32_t to, SelfCheck& check)
{
  ++check.Changes;
  double direction[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
  vtkMath::Normalize(direction);
  const double step = 1e-6 * diagonal;
  const Point before{ p[0] - step * direction[0], p[1] - step * direction[1],
    p[2] - step * direction[2] };
  const Point after{ q[0] + step * direction[0], q[1] + step * direction[1],
    q[2] + step * direction[2] };
  const bool clear = regions.RegionOf(before) == from && regions.RegionOf(after) == to;
  bool found = false, rightSide = false, judged = false;
  const ExteriorSpace& exterior = regions.Exterior;
  for (const ExteriorSpace::Adjacency& adjacency : exterior.GetAdjacencies())
  {
    if ((adjacency.Back == from && adjacency.Front == to) ||
      (adjacency.Back == to && adjacency.Front == from))
    {
      found = true;
      const ExteriorSpace::Plane& plane = exterior.GetPlanes()[adjacency.Plane];
      const double s = nnsvolume::ConvexPolygon::Evaluate(plane, before),
                   t = nnsvolume::ConvexPolygon::Evaluate(plane, after);
      if (clear && std::abs(s) > 1e-3 * step && std::abs(t) > 1e-3 * step)
      {
        judged = true;
        rightSide = rightSide || (adjacency.Back == from ? s < 0 && t > 0 : s > 0 && t < 0);
      }
    }
  }
  check.Missing += !found;
  check.WrongSides += judged && !rightSide;
}

/// Between p (in region `from`) and q (in `to`), halved until each change is a single
/// crossing (a step may jump over a thin leaf); each crossing checked.
void CheckSpan(const Regions& regions, double diagonal, const Point& p, std::int32_t from,
  const Point& q, std::int32_t to, SelfCheck& check)
{
  struct Span
  {
    Point P, Q;
    std::int32_t From, To;
    int Depth;
  };
  const vtkIdType n = regions.Cells.GetNumberOfCells();
  std::vector<Span> spans;
  spans.push_back({ p, q, from, to, 0 });
  while (!spans.empty())
  {
    const Span span = spans.back();
    spans.pop_back();
    if (span.From == span.To || span.From < 0 || span.To < 0 || (span.From < n && span.To < n))
    {
      continue;
    }
    if (span.Depth >= 30)
    {
      CheckChange(regions, diagonal, span.P, span.From, span.Q, span.To, check);
      continue;
    }
    const Point m{ (span.P[0] + span.Q[0]) / 2, (span.P[1] + span.Q[1]) / 2,
      (span.P[2] + span.Q[2]) / 2 };
    const std::int32_t middle = regions.RegionOf(m);
    if (middle != span.From && middle != span.To)
    {
      spans.push_back({ span.P, m, span.From, middle, span.Depth + 1 });
      spans.push_back({ m, span.Q, middle, span.To, span.Depth + 1 });
    }
    else if (middle == span.From)
    {
      spans.push_back({ m, span.Q, span.From, span.To, span.Depth + 1 });
    }
    else
    {
      spans.push_back({ span.P, m, span.From, span.To, span.Depth + 1 });
    }
  }
}
}

//------------------------------------------------------------------------------
void RunSelfCheck(const ConvexCells& cells, const ExteriorSpace& exterior, SelfCheck& check)
{
  const Regions regions(cells, exterior);
  const double* bounds = exterior.GetBounds();
  Random random;
  // Random points: a leaf's state is that of the space around the point.
  for (int i = 0; i < check.Points; ++i)
  {
    const Point x = random.InBox(bounds);
    const bool solid = exterior.FindRegion(x) < 0;
    const bool inCell = regions.CellOf(x) >= 0;
    check.WrongLeaves += solid != inCell;
    check.SolidButEmpty += solid && !inCell;
  }
  // Random segments: where the region changes (a cell or an empty leaf, one of them a
  // leaf), the two must share a piece of plane, with each on its side.
  const double low[3] = { bounds[0], bounds[2], bounds[4] };
  const double high[3] = { bounds[1], bounds[3], bounds[5] };
  const double diagonal = std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
  for (int r = 0; r < check.Segments; ++r)
  {
    const Point a = random.InBox(bounds), b = random.InBox(bounds);
    Point previous = a;
    std::int32_t last = regions.RegionOf(a);
    for (int k = 1; k <= check.Steps; ++k)
    {
      const double t = static_cast<double>(k) / check.Steps;
      const Point x{ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
      const std::int32_t here = regions.RegionOf(x);
      CheckSpan(regions, diagonal, previous, last, x, here, check);
      last = here;
      previous = x;
    }
  }
}

}
