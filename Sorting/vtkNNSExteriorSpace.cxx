// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSExteriorSpace.h"

#include "vtkMath.h"
#include "vtkNNSPairTests.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>

namespace nnsvolume
{
namespace
{
using Point = std::array<double, 3>;
/**
 * A convex polygon's points: up to 4 (the faces of the common cells, and most of their
 * pieces) in place, more on the heap -- building the tree splits and clips polygons by the
 * hundred thousand, and an allocation each was most of its time.
 */
class Polygon
{
public:
  Polygon() = default;
  explicit Polygon(size_t n) { this->resize(n); }
  Polygon(std::initializer_list<Point> points)
  {
    for (const Point& p : points)
    {
      this->push_back(p);
    }
  }
  size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  Point* data() { return this->Heap.empty() ? this->Inline.data() : this->Heap.data(); }
  const Point* data() const { return this->Heap.empty() ? this->Inline.data() : this->Heap.data(); }
  Point& operator[](size_t i) { return this->data()[i]; }
  const Point& operator[](size_t i) const { return this->data()[i]; }
  const Point* begin() const { return this->data(); }
  const Point* end() const { return this->data() + this->Size; }
  Point* begin() { return this->data(); }
  Point* end() { return this->data() + this->Size; }
  void clear()
  {
    this->Size = 0;
    this->Heap.clear();
  }
  void resize(size_t n)
  {
    if (n > this->Inline.size() && this->Heap.empty())
    {
      this->Heap.assign(this->Inline.begin(), this->Inline.begin() + this->Size);
    }
    if (!this->Heap.empty() || n > this->Inline.size())
    {
      this->Heap.resize(n);
    }
    this->Size = n;
  }
  void push_back(const Point& p)
  {
    this->resize(this->Size + 1);
    (*this)[this->Size - 1] = p;
  }

private:
  std::array<Point, 4> Inline;
  std::vector<Point> Heap; // all the points, once there are more than 4
  size_t Size = 0;
};

double Evaluate(const ExteriorSpace::Plane& plane, const Point& p)
{
  return plane.N[0] * p[0] + plane.N[1] * p[1] + plane.N[2] * p[2] + plane.D;
}

/// What a leaf of the tree is: not yet known, empty space, or inside the mesh.
enum LeafState : std::int8_t
{
  Unknown,
  Empty,
  Solid
};

enum Side
{
  Back = 0,
  Front = 1,
  On = 2,
  Both = 3
};

/// Where polygon p lies with respect to the plane, within eps.
Side Classify(const Polygon& p, const ExteriorSpace::Plane& plane, double eps)
{
  bool front = false, back = false;
  for (const Point& x : p)
  {
    const double s = Evaluate(plane, x);
    front = front || s > eps;
    back = back || s < -eps;
  }
  return front && back ? Both : front ? Front : back ? Back : On;
}

/// The part of convex polygon p on `side` of the plane (vertices within eps kept on both).
Polygon Clip(const Polygon& p, const ExteriorSpace::Plane& plane, double eps, int side)
{
  Polygon out;
  const double sign = side == Front ? 1.0 : -1.0;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
  {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % n];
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
  return out.size() >= 3 ? out : Polygon();
}

/// The length of the diagonal of box (xmin, xmax, ymin, ...).
double Diagonal(const double bounds[6])
{
  const double low[3] = { bounds[0], bounds[2], bounds[4] };
  const double high[3] = { bounds[1], bounds[3], bounds[5] };
  return std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
}

/// Twice the area of a planar polygon.
double Area(const Polygon& p)
{
  double normal[3] = { 0, 0, 0 };
  for (size_t i = 0; i < p.size(); ++i)
  {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % p.size()];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return vtkMath::Norm(normal);
}

/// A boundary face, or a piece of one, with its cell and outward plane.
struct Fragment
{
  Polygon Points;
  std::int32_t Cell;
  ExteriorSpace::Plane Plane;
};

/// The BSP tree of the fragments: node k splits by Planes[k]; a child >= 0 is a node,
/// < 0 the leaf ~child.
struct Tree
{
  struct Node
  {
    std::int32_t Child[2]; // [Back], [Front]
    std::int32_t Parent;
    std::int8_t Side; // which child of Parent this node is
    std::int32_t FirstCoplanar, NumberOfCoplanar;
  };
  std::vector<Node> Nodes;
  std::vector<ExteriorSpace::Plane> Planes;
  // The fragments lying in each node's plane, and +1 when a fragment's outward normal is
  // the node's normal, -1 when opposite.
  std::vector<Fragment> Coplanar;
  std::vector<std::int8_t> Orientation;
  std::int32_t Leaves = 0;
  double Eps = 0;

  /// The splitting fragment among a few of `list`: fewest splits, then balance.
  static size_t ChooseSplitter(const std::vector<Fragment>& list, double eps)
  {
    const size_t candidates = std::min<size_t>(list.size(), 5);
    const size_t samples = std::min<size_t>(list.size(), 40);
    size_t best = 0;
    double bestScore = Infinity;
    for (size_t c = 0; c < candidates; ++c)
    {
      const size_t index = c * list.size() / candidates;
      const ExteriorSpace::Plane& plane = list[index].Plane;
      double splits = 0, front = 0, back = 0;
      for (size_t s = 0; s < samples; ++s)
      {
        switch (Classify(list[s * list.size() / samples].Points, plane, eps))
        {
          case Both:
            ++splits;
            break;
          case Front:
            ++front;
            break;
          case Back:
            ++back;
            break;
          default:
            break;
        }
      }
      const double score = 8 * splits + std::abs(front - back);
      if (score < bestScore)
      {
        bestScore = score;
        best = index;
      }
    }
    return best;
  }

  /// Build; false when the fragments grow past `limit`.
  bool Build(std::vector<Fragment> fragments, size_t limit, const double bounds[6])
  {
    struct Task
    {
      std::vector<Fragment> List;
      std::int32_t Parent;
      std::int8_t Side;
      std::array<double, 6> Box;
      int Halvings;
    };
    std::vector<Task> tasks;
    std::array<double, 6> box;
    std::copy(bounds, bounds + 6, box.begin());
    tasks.push_back({ std::move(fragments), -1, Front, box, 0 });
    size_t count = tasks.back().List.size();
    while (!tasks.empty())
    {
      Task task = std::move(tasks.back());
      tasks.pop_back();
      std::int32_t id;
      if (task.List.empty())
      {
        id = ~this->Leaves++;
      }
      else
      {
        id = static_cast<std::int32_t>(this->Nodes.size());
        ExteriorSpace::Plane plane;
        Task sides[2] = { { {}, id, Back, task.Box, task.Halvings },
          { {}, id, Front, task.Box, task.Halvings } };
        if (task.List.size() > 32 && task.Halvings < 24)
        {
          // Many faces: halve the region across its longest side first, so that no leaf
          // spans far (a large leaf touching faces far apart closes cycles with the cells
          // between them).
          int axis = 0;
          for (int i = 1; i < 3; ++i)
          {
            if (task.Box[2 * i + 1] - task.Box[2 * i] > task.Box[2 * axis + 1] - task.Box[2 * axis])
            {
              axis = i;
            }
          }
          const double middle = (task.Box[2 * axis] + task.Box[2 * axis + 1]) / 2;
          plane = { { 0, 0, 0 }, -middle };
          plane.N[axis] = 1;
          sides[Back].Box[2 * axis + 1] = middle;
          sides[Front].Box[2 * axis] = middle;
          ++sides[Back].Halvings;
          ++sides[Front].Halvings;
        }
        else
        {
          plane = task.List[ChooseSplitter(task.List, this->Eps)].Plane;
        }
        Node node{ { 0, 0 }, task.Parent, task.Side,
          static_cast<std::int32_t>(this->Coplanar.size()), 0 };
        for (Fragment& f : task.List)
        {
          const Side side = Classify(f.Points, plane, this->Eps);
          if (side == On)
          {
            this->Orientation.push_back(vtkMath::Dot(f.Plane.N, plane.N) > 0 ? 1 : -1);
            this->Coplanar.push_back(std::move(f));
            ++node.NumberOfCoplanar;
          }
          else if (side == Both)
          {
            for (int s = Back; s <= Front; ++s)
            {
              Polygon piece = Clip(f.Points, plane, this->Eps, s);
              if (!piece.empty())
              {
                sides[s].List.push_back({ std::move(piece), f.Cell, f.Plane });
              }
            }
            ++count;
          }
          else
          {
            sides[side].List.push_back(std::move(f));
          }
        }
        if (count > limit)
        {
          return false;
        }
        this->Nodes.push_back(node);
        this->Planes.push_back(plane);
        tasks.push_back(std::move(sides[Back]));
        tasks.push_back(std::move(sides[Front]));
      }
      if (task.Parent >= 0)
      {
        this->Nodes[task.Parent].Child[task.Side] = id;
      }
    }
    return true;
  }

  /// The leaf holding point x.
  std::int32_t LeafOf(const Point& x) const
  {
    std::int32_t child = 0;
    while (child >= 0)
    {
      child = this->Nodes[child].Child[Evaluate(this->Planes[child], x) > 0 ? Front : Back];
    }
    return ~child;
  }

  /// Send polygon p down from `child`; visit(leaf, piece) for each leaf it reaches.  A
  /// piece lying in a node's plane goes to both sides.
  template <typename Visit>
  void Push(Polygon p, std::int32_t child, Visit&& visit) const
  {
    std::vector<std::pair<Polygon, std::int32_t>> stack;
    stack.emplace_back(std::move(p), child);
    while (!stack.empty())
    {
      std::pair<Polygon, std::int32_t> top = std::move(stack.back());
      stack.pop_back();
      if (top.second < 0)
      {
        visit(~top.second, top.first);
        continue;
      }
      const Node& node = this->Nodes[top.second];
      const ExteriorSpace::Plane& plane = this->Planes[top.second];
      switch (Classify(top.first, plane, this->Eps))
      {
        case Back:
          stack.emplace_back(std::move(top.first), node.Child[Back]);
          break;
        case Front:
          stack.emplace_back(std::move(top.first), node.Child[Front]);
          break;
        case On:
          stack.emplace_back(top.first, node.Child[Back]);
          stack.emplace_back(std::move(top.first), node.Child[Front]);
          break;
        default:
          for (int s = Back; s <= Front; ++s)
          {
            Polygon piece = Clip(top.first, plane, this->Eps, s);
            if (!piece.empty())
            {
              stack.emplace_back(std::move(piece), node.Child[s]);
            }
          }
          break;
      }
    }
  }
};

/// Do convex polygons a and b, in one plane of normal n, overlap by more than eps?
bool Overlap(const Polygon& a, const Polygon& b, const double n[3], double eps)
{
  // Separating axes: the in-plane normals of both polygons' edges.
  for (const Polygon* p : { &a, &b })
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
      for (const Polygon* q : { &a, &b })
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

//------------------------------------------------------------------------------
void ExteriorSpace::RunSelfCheck(const ConvexCells& cells, const void* treePointer,
  const std::vector<std::int8_t>& state, const std::vector<std::int32_t>& nodeOfLeaf,
  SelfCheck& check) const
{
  const Tree& tree = *static_cast<const Tree*>(treePointer);
  const vtkIdType n = cells.GetNumberOfCells();
  const double* bounds = this->Bounds;
  std::uint32_t seed = 12345;
  auto next = [&seed]()
  {
    seed = seed * 1103515245u + 12345u;
    return (seed >> 8) / 16777216.0;
  };
  auto randomPoint = [&]()
  {
    return Point{ bounds[0] + next() * (bounds[1] - bounds[0]),
      bounds[2] + next() * (bounds[3] - bounds[2]), bounds[4] + next() * (bounds[5] - bounds[4]) };
  };
  // The cell holding x (every cell must have planes), or -1.
  auto cellOf = [&](const Point& x) -> std::int32_t
  {
    for (vtkIdType c = 0; c < n; ++c)
    {
      bool in = cells.HasPlanes(c);
      for (int f = 0; in && f < cells.NumberOfFaces(c); ++f)
      {
        const FacePlane& p = cells.Planes(c)[f];
        in = vtkMath::Dot(p.N, x.data()) + p.D < 0;
      }
      if (in)
      {
        return static_cast<std::int32_t>(c);
      }
    }
    return -1;
  };
  // Random points: a leaf's state is that of the space around the point.
  for (int i = 0; i < check.Points; ++i)
  {
    const Point x = randomPoint();
    const bool solid = state[tree.LeafOf(x)] == Solid;
    const bool inCell = cellOf(x) >= 0;
    check.WrongLeaves += solid != inCell;
    check.SolidButEmpty += solid && !inCell;
  }
  // Random segments: where the region changes (a cell or an empty leaf, one of them a
  // leaf), the two must share a piece of plane, with each on its side.
  auto region = [&](const Point& x)
  {
    const std::int32_t leaf = nodeOfLeaf[tree.LeafOf(x)];
    return leaf >= 0 ? leaf : cellOf(x);
  };
  const double diagonal = Diagonal(bounds);
  // A crossing from region `from` to `to` between the close points p and q: the two must
  // share a piece of plane; and where points a little way either side of the crossing lie
  // in the two regions and clear of the plane, `from` must be on its listed side.
  auto checkChange = [&](const Point& p, std::int32_t from, const Point& q, std::int32_t to)
  {
    ++check.Changes;
    double direction[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
    vtkMath::Normalize(direction);
    const double step = 1e-6 * diagonal;
    const Point before{ p[0] - step * direction[0], p[1] - step * direction[1],
      p[2] - step * direction[2] };
    const Point after{ q[0] + step * direction[0], q[1] + step * direction[1],
      q[2] + step * direction[2] };
    const bool clear = region(before) == from && region(after) == to;
    bool found = false, rightSide = false, judged = false;
    for (const Adjacency& adjacency : this->Adjacencies)
    {
      if ((adjacency.Back == from && adjacency.Front == to) ||
        (adjacency.Back == to && adjacency.Front == from))
      {
        found = true;
        const Plane& plane = tree.Planes[adjacency.Plane];
        const double s = Evaluate(plane, before), t = Evaluate(plane, after);
        if (clear && std::abs(s) > 1e-3 * step && std::abs(t) > 1e-3 * step)
        {
          judged = true;
          rightSide = rightSide || (adjacency.Back == from ? s < 0 && t > 0 : s > 0 && t < 0);
        }
      }
    }
    check.Missing += !found;
    check.WrongSides += judged && !rightSide;
  };
  // Between p (in region `from`) and q (in `to`), halved until each change is a single
  // crossing (a step may jump over a thin leaf).
  struct Span
  {
    Point P, Q;
    std::int32_t From, To;
    int Depth;
  };
  std::vector<Span> spans;
  for (int r = 0; r < check.Segments; ++r)
  {
    const Point a = randomPoint(), b = randomPoint();
    Point previous = a;
    std::int32_t last = region(a);
    for (int k = 1; k <= check.Steps; ++k)
    {
      const double t = static_cast<double>(k) / check.Steps;
      const Point x{ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
      const std::int32_t here = region(x);
      spans.push_back({ previous, x, last, here, 0 });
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
          checkChange(span.P, span.From, span.Q, span.To);
          continue;
        }
        const Point m{ (span.P[0] + span.Q[0]) / 2, (span.P[1] + span.Q[1]) / 2,
          (span.P[2] + span.Q[2]) / 2 };
        const std::int32_t middle = region(m);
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
      last = here;
      previous = x;
    }
  }
}

//------------------------------------------------------------------------------
void ExteriorSpace::Clear()
{
  *this = ExteriorSpace();
}

//------------------------------------------------------------------------------
size_t ExteriorSpace::GetMemorySize() const
{
  return this->Adjacencies.capacity() * sizeof(Adjacency) +
    this->Planes.capacity() * sizeof(Plane) +
    this->TestedPairs.capacity() * sizeof(this->TestedPairs[0]) +
    this->TestedCells.capacity() * sizeof(std::int32_t) +
    this->SeparatingPlanes.capacity() * sizeof(this->SeparatingPlanes[0]) +
    this->PairsOverlap.capacity() + this->ScreenTestedCells.capacity() * sizeof(std::int32_t) +
    this->OverlappingCells.capacity() * sizeof(std::int32_t) +
    this->CellCentres.capacity() * sizeof(this->CellCentres[0]);
}

//------------------------------------------------------------------------------
bool ExteriorSpace::Build(const ConvexCells& cells, const double* model, SelfCheck* check)
{
  this->Clear();
  const vtkIdType n = cells.GetNumberOfCells();
  this->CellCount = static_cast<size_t>(n);

  // The bounding box of the boundary faces, and the tree's tolerance: a relative 1e-11 of
  // the coordinates (scale-free: a mesh scaled by a power of two gives the same tree).
  double* bounds = this->Bounds;
  bounds[0] = bounds[2] = bounds[4] = Infinity;
  bounds[1] = bounds[3] = bounds[5] = -Infinity;
  // A polyhedron's faces from the eighth on share one boundary bit (IsBoundaryFace): those
  // another cell has too are not boundary faces.
  std::vector<std::int64_t> sharedLate;
  for (const SharedFace& shared : cells.GetSharedFaces())
  {
    if (shared.FaceOfA >= 7)
    {
      sharedLate.push_back(256 * static_cast<std::int64_t>(shared.A) + shared.FaceOfA);
    }
    if (shared.FaceOfB >= 7)
    {
      sharedLate.push_back(256 * static_cast<std::int64_t>(shared.B) + shared.FaceOfB);
    }
  }
  std::sort(sharedLate.begin(), sharedLate.end());
  auto isBoundaryFace = [&](vtkIdType c, int f)
  {
    return cells.IsBoundaryFace(c, f) &&
      (f < 7 ||
        !std::binary_search(
          sharedLate.begin(), sharedLate.end(), 256 * static_cast<std::int64_t>(c) + f));
  };
  auto forBoundaryFaces = [&](auto&& visit)
  {
    for (vtkIdType c = 0; c < n; ++c)
    {
      if (!cells.IsBoundary(c) || !cells.HasPlanes(c))
      {
        continue;
      }
      const FacePlane* planes = cells.Planes(c);
      for (int f = 0; f < cells.NumberOfFaces(c); ++f)
      {
        if (isBoundaryFace(c, f) && planes[f].Delta >= 0)
        {
          visit(c, f, planes[f]);
        }
      }
    }
  };
  forBoundaryFaces(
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
  if (!(bounds[0] <= bounds[1]))
  {
    this->Reason = "no boundary face";
    return false;
  }
  double scale = 0;
  for (int i = 0; i < 6; ++i)
  {
    scale = std::max(scale, std::abs(bounds[i]));
  }
  const double diagonal = Diagonal(bounds);
  const double eps = 1e-11 * (scale + diagonal);

  // The faces: a flat one as it is, a warped one as the fan of triangles from its
  // smallest-id vertex, each on its own plane, so that the faces still close the mesh's
  // boundary without cracks (a warped face pressed onto one plane would open them).
  std::vector<Fragment> fragments;
  double smallest = Infinity;
  forBoundaryFaces(
    [&](vtkIdType c, int f, const FacePlane& facePlane)
    {
      const int* local;
      const int nv = cells.FaceVertices(c, f, local);
      const ConvexCells::PointId* ids = cells.Points(c);
      Polygon raw(nv);
      int first = 0;
      bool flat = true;
      Plane plane{ { facePlane.N[0], facePlane.N[1], facePlane.N[2] }, facePlane.D };
      for (int k = 0; k < nv; ++k)
      {
        const double* x = model + 3 * static_cast<vtkIdType>(ids[local[k]]);
        raw[k] = { x[0], x[1], x[2] };
        flat = flat && std::abs(Evaluate(plane, raw[k])) <= 100 * eps;
        if (ids[local[k]] < ids[local[first]])
        {
          first = k;
        }
      }
      auto add = [&](Polygon polygon, const Plane& p)
      {
        double size = 0;
        for (const Point& x : polygon)
        {
          size =
            std::max(size, std::sqrt(vtkMath::Distance2BetweenPoints(x.data(), polygon[0].data())));
        }
        smallest = std::min(smallest, size);
        fragments.push_back({ std::move(polygon), static_cast<std::int32_t>(c), p });
      };
      if (flat || nv == 3)
      {
        for (Point& x : raw)
        {
          const double s = Evaluate(plane, x);
          for (int i = 0; i < 3; ++i)
          {
            x[i] -= s * plane.N[i];
          }
        }
        add(std::move(raw), plane);
        return;
      }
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
        add({ a, b, d }, triangle);
      }
    });
  if (fragments.empty())
  {
    this->Reason = "no boundary face";
    return false;
  }
  Tree tree;
  tree.Eps = eps;
  if (!(smallest > 1e4 * tree.Eps) || !std::isfinite(scale))
  {
    this->Reason = "faces too small for the tree's tolerance";
    return false;
  }
  // The box, a little larger than the mesh's, that the leaves fill.
  for (int i = 0; i < 3; ++i)
  {
    bounds[2 * i] -= 1e-3 * diagonal;
    bounds[2 * i + 1] += 1e-3 * diagonal;
  }
  const size_t input = fragments.size();
  this->Fragments = static_cast<long long>(input);
  if (!tree.Build(std::move(fragments), 30 * input + 1000, bounds))
  {
    this->Reason = "the tree grew too large";
    return false;
  }
  this->Nodes = static_cast<long long>(tree.Nodes.size());
  this->AllLeaves = tree.Leaves;

  // Each fragment sent down both sides of its node: a leaf outside a face is empty space
  // (a vote out), a leaf inside one is in the mesh (a vote in).
  const std::int32_t leaves = tree.Leaves;
  std::vector<std::int32_t> outVotes(leaves, 0), inVotes(leaves, 0);
  struct Touch
  {
    std::int32_t Cell, Leaf, Node;
    std::int8_t Outward; // +1: the leaf is on the node's front side
  };
  std::vector<Touch> outer, inner;
  const auto nodeCount = static_cast<std::int32_t>(tree.Nodes.size());
  for (std::int32_t k = 0; k < nodeCount; ++k)
  {
    const Tree::Node& node = tree.Nodes[k];
    for (std::int32_t i = node.FirstCoplanar; i < node.FirstCoplanar + node.NumberOfCoplanar; ++i)
    {
      const Fragment& f = tree.Coplanar[i];
      const int o = tree.Orientation[i];
      const std::int32_t outside = node.Child[o > 0 ? Front : Back];
      const std::int32_t inside = node.Child[o > 0 ? Back : Front];
      tree.Push(f.Points, outside,
        [&](std::int32_t leaf, const Polygon& piece)
        {
          if (Area(piece) > tree.Eps * tree.Eps)
          {
            ++outVotes[leaf];
            outer.push_back({ f.Cell, leaf, k, static_cast<std::int8_t>(o) });
          }
        });
      tree.Push(f.Points, inside,
        [&](std::int32_t leaf, const Polygon& piece)
        {
          if (Area(piece) > tree.Eps * tree.Eps)
          {
            ++inVotes[leaf];
            inner.push_back({ f.Cell, leaf, k, static_cast<std::int8_t>(o) });
          }
        });
    }
  }

  // Each node's plane within its region (the box cut by its ancestors' planes), sent down
  // both sides: the pieces between two leaves.
  struct LeafPair
  {
    std::int32_t BackLeaf, FrontLeaf, Node;
  };
  std::vector<LeafPair> pairs;
  for (std::int32_t k = 0; k < nodeCount; ++k)
  {
    const Plane& plane = tree.Planes[k];
    double u[3], v[3];
    vtkMath::Perpendiculars(plane.N, u, v, 0);
    const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    const double s = vtkMath::Dot(plane.N, centre) + plane.D;
    Point c{ centre[0] - s * plane.N[0], centre[1] - s * plane.N[1], centre[2] - s * plane.N[2] };
    const double r = 2 * diagonal;
    Polygon cap;
    const double corners[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
    for (const auto& corner : corners)
    {
      cap.push_back({ c[0] + r * (corner[0] * u[0] + corner[1] * v[0]),
        c[1] + r * (corner[0] * u[1] + corner[1] * v[1]),
        c[2] + r * (corner[0] * u[2] + corner[1] * v[2]) });
    }
    for (int i = 0; i < 6 && !cap.empty(); ++i)
    {
      Plane wall{ { 0, 0, 0 }, 0 };
      wall.N[i / 2] = i % 2 ? -1.0 : 1.0;
      wall.D = i % 2 ? bounds[i] : -bounds[i];
      cap = Clip(cap, wall, 0, Front);
    }
    for (std::int32_t child = k; child >= 0 && !cap.empty();)
    {
      const Tree::Node& node = tree.Nodes[child];
      if (node.Parent >= 0)
      {
        cap = Clip(cap, tree.Planes[node.Parent], 0, node.Side);
      }
      child = node.Parent;
    }
    if (cap.empty())
    {
      continue;
    }
    tree.Push(cap, tree.Nodes[k].Child[Front],
      [&](std::int32_t frontLeaf, const Polygon& piece)
      {
        tree.Push(piece, tree.Nodes[k].Child[Back],
          [&](std::int32_t backLeaf, const Polygon& last)
          {
            if (Area(last) > tree.Eps * tree.Eps)
            {
              pairs.push_back({ backLeaf, frontLeaf, k });
            }
          });
      });
  }

  // Which leaves are empty space: voted out and never in; a leaf no face touches takes
  // the state of a neighbour across a piece of splitting plane (no face lies there).
  std::vector<std::int8_t> state(leaves, Unknown);
  for (std::int32_t l = 0; l < leaves; ++l)
  {
    if (inVotes[l] > 0)
    {
      state[l] = Solid;
      this->Conflicts += outVotes[l] > 0;
    }
    else if (outVotes[l] > 0)
    {
      state[l] = Empty;
    }
  }
  {
    std::vector<std::int32_t> offsets(leaves + 1, 0), neighbours(2 * pairs.size());
    for (const LeafPair& p : pairs)
    {
      ++offsets[p.BackLeaf + 1];
      ++offsets[p.FrontLeaf + 1];
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (const LeafPair& p : pairs)
    {
      neighbours[fill[p.BackLeaf]++] = p.FrontLeaf;
      neighbours[fill[p.FrontLeaf]++] = p.BackLeaf;
    }
    std::vector<std::int32_t> queue;
    for (std::int32_t l = 0; l < leaves; ++l)
    {
      if (state[l] != Unknown)
      {
        queue.push_back(l);
      }
    }
    for (size_t q = 0; q < queue.size(); ++q)
    {
      const std::int32_t l = queue[q];
      for (std::int32_t i = offsets[l]; i < offsets[l + 1]; ++i)
      {
        if (state[neighbours[i]] == Unknown)
        {
          state[neighbours[i]] = state[l];
          queue.push_back(neighbours[i]);
        }
      }
    }
  }
  std::vector<std::int32_t> nodeOfLeaf(leaves, -1);
  for (std::int32_t l = 0; l < leaves; ++l)
  {
    if (state[l] != Solid)
    {
      nodeOfLeaf[l] = static_cast<std::int32_t>(n) + this->NumberOfLeaves++;
    }
  }

  // Pairs the tree cannot order: the cells around a leaf found both inside and outside
  // (cells that overlap there), and those ConvexCells could not orient a common face of.
  std::vector<std::uint8_t> tested(n, 0);
  {
    // (leaf, 1 when the leaf is outside the cell's face, cell): a cell a leaf is outside
    // of overlaps each cell the same leaf is inside of.
    std::vector<std::tuple<std::int32_t, std::int32_t, std::int32_t>> around;
    for (const std::vector<Touch>* touches : { &outer, &inner })
    {
      for (const Touch& t : *touches)
      {
        if (state[t.Leaf] == Solid && outVotes[t.Leaf] > 0)
        {
          around.emplace_back(t.Leaf, touches == &outer ? 1 : 0, t.Cell);
        }
      }
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for (size_t i = 0; i < around.size();)
    {
      size_t j = i, split = i;
      while (j < around.size() && std::get<0>(around[j]) == std::get<0>(around[i]))
      {
        split += std::get<1>(around[j]) == 0;
        ++j;
      }
      for (size_t a = i; a < split; ++a)
      {
        for (size_t b = split; b < j; ++b)
        {
          if (std::get<2>(around[a]) != std::get<2>(around[b]))
          {
            this->TestedPairs.emplace_back(std::get<2>(around[a]), std::get<2>(around[b]));
          }
        }
      }
      i = j;
    }
  }
  {
    // Boundary faces of two cells that share an edge and face each other (outward normals
    // more than 120 degrees apart): the two sides of a surface the mesh does not close, such
    // as a quadrilateral its two cells split along different diagonals (what
    // vtkDataSetTriangleFilter does to neighbouring hexahedra).  The cells may overlap there
    // in a sliver inside both, which no leaf sees from outside: their relation is left to
    // the paper's tests.
    struct EdgeOfFace
    {
      ConvexCells::PointId Low, High;
      std::int32_t Cell, Face;
      bool operator<(const EdgeOfFace& o) const
      {
        return std::tie(this->Low, this->High, this->Cell, this->Face) <
          std::tie(o.Low, o.High, o.Cell, o.Face);
      }
    };
    std::vector<EdgeOfFace> edges;
    forBoundaryFaces(
      [&](vtkIdType c, int f, const FacePlane&)
      {
        const int* local;
        const int nv = cells.FaceVertices(c, f, local);
        const ConvexCells::PointId* ids = cells.Points(c);
        for (int k = 0; k < nv; ++k)
        {
          const ConvexCells::PointId a = ids[local[k]], b = ids[local[(k + 1) % nv]];
          edges.push_back({ std::min(a, b), std::max(a, b), static_cast<std::int32_t>(c), f });
        }
      });
    std::sort(edges.begin(), edges.end());
    ForEachPairOnAnEdge(edges,
      [&](size_t a, size_t b)
      {
        if (edges[a].Cell != edges[b].Cell &&
          vtkMath::Dot(cells.Planes(edges[a].Cell)[edges[a].Face].N,
            cells.Planes(edges[b].Cell)[edges[b].Face].N) < -0.5)
        {
          this->TestedPairs.emplace_back(edges[a].Cell, edges[b].Cell);
          ++this->FacingPairs;
        }
      });
  }
  {
    // Face neighbours are ordered by their shared face already.
    auto isNeighbour = [&cells](const std::pair<std::int32_t, std::int32_t>& pair)
    { return cells.AreFaceNeighbours(pair.first, pair.second); };
    this->TestedPairs.erase(
      std::remove_if(this->TestedPairs.begin(), this->TestedPairs.end(), isNeighbour),
      this->TestedPairs.end());
    for (auto& pair : this->TestedPairs)
    {
      pair = { std::min(pair.first, pair.second), std::max(pair.first, pair.second) };
    }
  }
  const auto& folded = cells.GetFoldedPairs();
  this->TestedPairs.insert(this->TestedPairs.end(), folded.begin(), folded.end());
  std::sort(this->TestedPairs.begin(), this->TestedPairs.end());
  this->TestedPairs.erase(
    std::unique(this->TestedPairs.begin(), this->TestedPairs.end()), this->TestedPairs.end());
  for (const auto& pair : this->TestedPairs)
  {
    tested[pair.first] = tested[pair.second] = 1;
  }
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (tested[c])
    {
      this->TestedCells.push_back(static_cast<std::int32_t>(c));
    }
  }
  // Their planes, once (the pair tests in each view then need no tests 3 to 5): separating
  // where the two are apart, else the plane of their least overlap.  An overlapping pair has
  // no order right along every ray; one plane for all views gives the same answer from
  // every eye on one side of it, where the tests' answer (the first projected edges found
  // to cross) jumped between views and closed cycles with the pair's neighbours: on the
  // decomposed flange tetrahedralised, 335 and 465 cycles became 8 and 34, and the ray
  // oracle's violations 196 and 215 became 60 and 40 (TestNNSRealMeshes).
  const double none = std::numeric_limits<double>::quiet_NaN();
  this->SeparatingPlanes.assign(this->TestedPairs.size(), { none, none, none, none });
  this->PairsOverlap.assign(this->TestedPairs.size(), 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->TestedPairs.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType k = begin; k < end; ++k)
      {
        std::array<double, 4> plane, least;
        bool overlapping = false;
        const bool apart = FindSeparatingPlane(cells, model, this->TestedPairs[k].first,
          this->TestedPairs[k].second, plane.data(), least.data(), &overlapping);
        this->SeparatingPlanes[k] = apart ? plane : least;
        this->PairsOverlap[k] = overlapping;
      }
    });
  // The cells of the pairs whose PairsOverlap flag is `overlapping`, ascending.
  auto cellsOfPairs = [&](std::uint8_t overlapping)
  {
    std::fill(tested.begin(), tested.end(), 0);
    for (size_t k = 0; k < this->TestedPairs.size(); ++k)
    {
      if (this->PairsOverlap[k] == overlapping)
      {
        tested[this->TestedPairs[k].first] = tested[this->TestedPairs[k].second] = 1;
      }
    }
    std::vector<std::int32_t> marked;
    std::copy_if(this->TestedCells.begin(), this->TestedCells.end(), std::back_inserter(marked),
      [&tested](std::int32_t c) { return tested[c] != 0; });
    return marked;
  };
  this->ScreenTestedCells = cellsOfPairs(0);
  this->ScreenTestedCells.erase(
    std::remove_if(this->ScreenTestedCells.begin(), this->ScreenTestedCells.end(),
      [&cells](std::int32_t c) { return !cells.HasPlanes(c); }),
    this->ScreenTestedCells.end());
  this->OverlappingCells = cellsOfPairs(1);
  if (this->LeavesLeftOut())
  {
    // (From the middle of the box, so that floats keep a small cell's centre far from the
    // origin apart from its neighbours'.)
    for (int k = 0; k < 3; ++k)
    {
      this->CentreOrigin[k] = (this->Bounds[2 * k] + this->Bounds[2 * k + 1]) / 2;
    }
    this->CellCentres.resize(n);
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType c = begin; c < end; ++c)
        {
          double centre[3];
          cells.Centre(model, c, centre);
          for (int k = 0; k < 3; ++k)
          {
            this->CellCentres[c][k] = static_cast<float>(centre[k] - this->CentreOrigin[k]);
          }
        }
      });
  }

  // The pieces of plane, in node ids (cells, then the empty leaves).
  for (const Touch& t : outer)
  {
    const std::int32_t leaf = nodeOfLeaf[t.Leaf];
    if (leaf >= 0)
    {
      this->Adjacencies.push_back(
        t.Outward > 0 ? Adjacency{ t.Cell, leaf, t.Node } : Adjacency{ leaf, t.Cell, t.Node });
    }
  }
  for (const LeafPair& p : pairs)
  {
    const std::int32_t back = nodeOfLeaf[p.BackLeaf], front = nodeOfLeaf[p.FrontLeaf];
    if (back >= 0 && front >= 0)
    {
      this->Adjacencies.push_back({ back, front, p.Node });
    }
  }
  // Sliding interfaces: a cell's boundary face lying on another's, facing it.  The faces of
  // each orientation in a node's plane, by their extent along one axis of the plane.
  for (std::int32_t k = 0; k < nodeCount; ++k)
  {
    const Tree::Node& node = tree.Nodes[k];
    const Plane& plane = tree.Planes[k];
    struct Span
    {
      double Low, High;
      std::int32_t Index;
    };
    std::vector<Span> outward, inward;
    double u[3], v[3];
    vtkMath::Perpendiculars(plane.N, u, v, 0);
    for (std::int32_t i = node.FirstCoplanar; i < node.FirstCoplanar + node.NumberOfCoplanar; ++i)
    {
      Span span{ Infinity, -Infinity, i };
      for (const Point& p : tree.Coplanar[i].Points)
      {
        span.Low = std::min(span.Low, vtkMath::Dot(u, p.data()));
        span.High = std::max(span.High, vtkMath::Dot(u, p.data()));
      }
      (tree.Orientation[i] > 0 ? outward : inward).push_back(span);
    }
    if (outward.empty() || inward.empty())
    {
      continue;
    }
    std::sort(
      inward.begin(), inward.end(), [](const Span& x, const Span& y) { return x.Low < y.Low; });
    double widest = 0;
    for (const Span& s : inward)
    {
      widest = std::max(widest, s.High - s.Low);
    }
    for (const Span& s : outward)
    {
      auto j = std::lower_bound(inward.begin(), inward.end(), s.Low - widest - tree.Eps,
        [](const Span& x, double low) { return x.Low < low; });
      for (; j != inward.end() && j->Low <= s.High + tree.Eps; ++j)
      {
        const std::int32_t a = tree.Coplanar[s.Index].Cell, b = tree.Coplanar[j->Index].Cell;
        if (j->High < s.Low - tree.Eps || a == b ||
          std::binary_search(this->TestedPairs.begin(), this->TestedPairs.end(),
            std::make_pair(std::min(a, b), std::max(a, b))))
        {
          continue;
        }
        if (Overlap(
              tree.Coplanar[s.Index].Points, tree.Coplanar[j->Index].Points, plane.N, tree.Eps))
        {
          this->Adjacencies.push_back({ a, b, k });
        }
      }
    }
  }
  std::sort(this->Adjacencies.begin(), this->Adjacencies.end(),
    [](const Adjacency& x, const Adjacency& y)
    { return std::tie(x.Back, x.Front, x.Plane) < std::tie(y.Back, y.Front, y.Plane); });
  this->Adjacencies.erase(std::unique(this->Adjacencies.begin(), this->Adjacencies.end(),
                            [](const Adjacency& x, const Adjacency& y) {
                              return x.Back == y.Back && x.Front == y.Front && x.Plane == y.Plane;
                            }),
    this->Adjacencies.end());
  this->Adjacencies.shrink_to_fit();
  if (check)
  {
    this->RunSelfCheck(cells, &tree, state, nodeOfLeaf, *check);
  }
  // The pieces of plane between a leaf and a cell that overlaps another for certain go last,
  // past GetNumberOfOrderingAdjacencies(): the order does without them.  Such a leaf is
  // empty only as far as the faces around it say: part of it may lie inside the other cell.
  // Their relations contradict the overlap and tied the cells around into one strongly
  // connected component (on the decomposed flange-xl tetrahedralised, 305,008 of its 549,356
  // cells and leaves), which had then to be ordered as the overlapping cells are, by the
  // cells' own relations and depth alone.  Without them the leaves order every other cell
  // exactly, and the overlapping ones take their place by their shared faces, their pairs'
  // planes and depth (the order's walk then starts from the cells nearest first, which costs
  // it locality).  Only where at least one cell in 200 overlaps another (LeavesLeftOut()):
  // fewer, scattered, tie no large component (the whole flange-xl, 149 of 60,018 cells: 22
  // violations of the ray oracle over 8 views either way, and a frame 10-40 % dearer with
  // them left out).
  this->OrderingAdjacencies = this->Adjacencies.size();
  if (this->LeavesLeftOut())
  {
    auto overlaps = [this, n](std::int32_t node)
    {
      return node < n &&
        std::binary_search(this->OverlappingCells.begin(), this->OverlappingCells.end(), node);
    };
    const auto kept = std::stable_partition(this->Adjacencies.begin(), this->Adjacencies.end(),
      [&](const Adjacency& a)
      {
        const bool leaf = a.Back >= n || a.Front >= n;
        return !(leaf && (overlaps(a.Back) || overlaps(a.Front)));
      });
    this->OrderingAdjacencies = static_cast<size_t>(kept - this->Adjacencies.begin());
  }
  this->Planes = std::move(tree.Planes);
  this->Built = true;
  return true;
}

}
