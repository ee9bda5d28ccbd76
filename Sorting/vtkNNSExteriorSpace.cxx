// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSExteriorSpace.h"

#include "vtkMath.h"
#include "vtkNNSBoundaryFaces.h"
#include "vtkNNSPairTests.h"
#include "vtkNNSTreeLeaves.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <tuple>
#include <utility>

namespace nnsvolume
{
namespace
{
using Point = ConvexPolygon::Point;

/// The length of the diagonal of box (xmin, xmax, ymin, ...).
double Diagonal(const double bounds[6])
{
  const double low[3] = { bounds[0], bounds[2], bounds[4] };
  const double high[3] = { bounds[1], bounds[3], bounds[5] };
  return std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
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
    this->CellCentres.capacity() * sizeof(this->CellCentres[0]) +
    this->RegionTree.Nodes.capacity() * sizeof(BoundaryTree::Node) +
    this->RegionTree.Planes.capacity() * sizeof(Plane) +
    this->LeafRegions.capacity() * sizeof(std::int32_t);
}

//------------------------------------------------------------------------------
std::int32_t ExteriorSpace::FindRegion(const Point& x) const
{
  if (this->LeafRegions.empty())
  {
    return -1;
  }
  return this->LeafRegions[this->RegionTree.LeafOf(x)];
}

//------------------------------------------------------------------------------
bool ExteriorSpace::Build(const ConvexCells& cells, const double* model, bool keepRegions)
{
  this->Clear();
  const vtkIdType n = cells.GetNumberOfCells();
  this->CellCount = static_cast<size_t>(n);
  // The empty space is bounded by the boundary faces alone: cells that share a face order
  // each other by it.
  const BoundaryFaces faces(cells);
  BoundaryTree tree;
  double diagonal = 0;
  if (!this->BuildTree(faces, model, tree, diagonal))
  {
    return false;
  }
  // The empty leaves are the regions of the order besides the cells; what they touch gives
  // the pieces of plane between regions.
  TreeLeaves leaves;
  leaves.Find(tree, this->Bounds, diagonal);
  this->Conflicts = leaves.Conflicts;
  this->NumberOfLeaves = leaves.NumberRegions(static_cast<std::int32_t>(n));
  // What the leaves cannot order goes to the paper's tests, with a plane per pair found once
  // so that the pairs need no tests 3 to 5 in a view.
  this->FindTestedPairs(cells, faces, leaves);
  this->FindPairPlanes(cells, model);
  this->ListCellsOfPairs(cells, model);
  // The pieces of plane, with those the order does without last.
  this->FindAdjacencies(tree, leaves);
  this->PutLeftOutLast();
  if (keepRegions)
  {
    this->RegionTree = tree.Skeleton();
    this->LeafRegions = leaves.Regions;
  }
  this->Planes = std::move(tree.Planes);
  this->Built = true;
  return true;
}

//------------------------------------------------------------------------------
bool ExteriorSpace::MeasureBox(
  const BoundaryFaces& faces, const double* model, double& diagonal, double& scale)
{
  double* bounds = this->Bounds;
  faces.ComputeBounds(model, bounds);
  if (!(bounds[0] <= bounds[1]))
  {
    this->Reason = "no boundary face";
    return false;
  }
  scale = 0;
  for (int i = 0; i < 6; ++i)
  {
    scale = std::max(scale, std::abs(bounds[i]));
  }
  diagonal = Diagonal(bounds);
  return true;
}

//------------------------------------------------------------------------------
bool ExteriorSpace::BuildTree(
  const BoundaryFaces& faces, const double* model, BoundaryTree& tree, double& diagonal)
{
  // The tree's tolerance is a relative 1e-11 of the coordinates, so that it is scale-free: a
  // mesh scaled by a power of two gives the same tree.
  double scale = 0;
  if (!this->MeasureBox(faces, model, diagonal, scale))
  {
    return false;
  }
  const double eps = 1e-11 * (scale + diagonal);
  double smallest = Infinity;
  std::vector<BoundaryFaces::Fragment> fragments = faces.MakeFragments(model, eps, smallest);
  if (fragments.empty())
  {
    this->Reason = "no boundary face";
    return false;
  }
  tree.Eps = eps;
  if (!(smallest > 1e4 * tree.Eps) || !std::isfinite(scale))
  {
    this->Reason = "faces too small for the tree's tolerance";
    return false;
  }
  // The box, a little larger than the mesh's, that the leaves fill.
  double* bounds = this->Bounds;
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
  return true;
}

//------------------------------------------------------------------------------
void ExteriorSpace::FindTestedPairs(
  const ConvexCells& cells, const BoundaryFaces& faces, const TreeLeaves& leaves)
{
  // Pairs the tree cannot order: the cells around a leaf found both inside and outside
  // (cells that overlap there), those on the two sides of a surface the mesh does not close,
  // and those ConvexCells could not orient a common face of.
  this->AddPairsAroundConflicts(leaves);
  this->AddFacingPairs(cells, faces);
  this->FinishTestedPairs(cells);
}

//------------------------------------------------------------------------------
void ExteriorSpace::AddPairsAroundConflicts(const TreeLeaves& leaves)
{
  // (leaf, 1 when the leaf is outside the cell's face, cell): a cell a leaf is outside of
  // overlaps each cell the same leaf is inside of.
  std::vector<std::tuple<std::int32_t, std::int32_t, std::int32_t>> around;
  for (const std::vector<TreeLeaves::Touch>* touches : { &leaves.Outer, &leaves.Inner })
  {
    for (const TreeLeaves::Touch& t : *touches)
    {
      if (leaves.States[t.Leaf] == TreeLeaves::Solid && leaves.OutVotes[t.Leaf] > 0)
      {
        around.emplace_back(t.Leaf, touches == &leaves.Outer ? 1 : 0, t.Cell);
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

//------------------------------------------------------------------------------
void ExteriorSpace::AddFacingPairs(const ConvexCells& cells, const BoundaryFaces& faces)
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
  faces.ForEach(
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

//------------------------------------------------------------------------------
void ExteriorSpace::FinishTestedPairs(const ConvexCells& cells)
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
  const auto& folded = cells.GetFoldedPairs();
  this->TestedPairs.insert(this->TestedPairs.end(), folded.begin(), folded.end());
  std::sort(this->TestedPairs.begin(), this->TestedPairs.end());
  this->TestedPairs.erase(
    std::unique(this->TestedPairs.begin(), this->TestedPairs.end()), this->TestedPairs.end());
  std::vector<std::uint8_t> tested(this->CellCount, 0);
  for (const auto& pair : this->TestedPairs)
  {
    tested[pair.first] = tested[pair.second] = 1;
  }
  for (size_t c = 0; c < this->CellCount; ++c)
  {
    if (tested[c])
    {
      this->TestedCells.push_back(static_cast<std::int32_t>(c));
    }
  }
}

//------------------------------------------------------------------------------
void ExteriorSpace::FindPairPlanes(const ConvexCells& cells, const double* model)
{
  // Separating where the two are apart, else the plane of their least overlap.  An
  // overlapping pair has no order right along every ray; one plane for all views gives the
  // same answer from every eye on one side of it, where the tests' answer (the first
  // projected edges found to cross) can change from view to view and close cycles with the
  // pair's neighbours.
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
}

//------------------------------------------------------------------------------
void ExteriorSpace::ListCellsOfPairs(const ConvexCells& cells, const double* model)
{
  // A view needs screen data only for the cells of pairs that may not overlap, and the order
  // treats the cells that overlap for certain apart.
  this->ScreenTestedCells = this->CellsOfPairs(0);
  this->ScreenTestedCells.erase(
    std::remove_if(this->ScreenTestedCells.begin(), this->ScreenTestedCells.end(),
      [&cells](std::int32_t c) { return !cells.HasPlanes(c); }),
    this->ScreenTestedCells.end());
  this->OverlappingCells = this->CellsOfPairs(1);
  if (this->LeavesLeftOut())
  {
    this->ComputeCellCentres(cells, model);
  }
}

//------------------------------------------------------------------------------
std::vector<std::int32_t> ExteriorSpace::CellsOfPairs(std::uint8_t overlapping) const
{
  // The cells of the pairs whose PairsOverlap flag is `overlapping`, ascending.
  std::vector<std::uint8_t> tested(this->CellCount, 0);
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
}

//------------------------------------------------------------------------------
void ExteriorSpace::ComputeCellCentres(const ConvexCells& cells, const double* model)
{
  // From the middle of the box, so that floats keep a small cell's centre far from the
  // origin apart from its neighbours'.
  for (int k = 0; k < 3; ++k)
  {
    this->CentreOrigin[k] = (this->Bounds[2 * k] + this->Bounds[2 * k + 1]) / 2;
  }
  const auto n = static_cast<vtkIdType>(this->CellCount);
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

//------------------------------------------------------------------------------
void ExteriorSpace::FindAdjacencies(const BoundaryTree& tree, const TreeLeaves& leaves)
{
  // The pieces of plane, in region ids (cells, then the empty leaves): between a cell and a
  // leaf, two leaves, and two cells of a sliding interface; each once.
  const std::vector<std::int32_t>& region = leaves.Regions;
  for (const TreeLeaves::Touch& t : leaves.Outer)
  {
    const std::int32_t leaf = region[t.Leaf];
    if (leaf >= 0)
    {
      this->Adjacencies.push_back(
        t.Outward > 0 ? Adjacency{ t.Cell, leaf, t.Node } : Adjacency{ leaf, t.Cell, t.Node });
    }
  }
  for (const TreeLeaves::LeafPair& p : leaves.Pairs)
  {
    const std::int32_t back = region[p.BackLeaf], front = region[p.FrontLeaf];
    if (back >= 0 && front >= 0)
    {
      this->Adjacencies.push_back({ back, front, p.Node });
    }
  }
  const auto nodeCount = static_cast<std::int32_t>(tree.Nodes.size());
  for (std::int32_t k = 0; k < nodeCount; ++k)
  {
    this->AddSlidingInterfaces(tree, k);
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
}

//------------------------------------------------------------------------------
void ExteriorSpace::AddSlidingInterfaces(const BoundaryTree& tree, std::int32_t k)
{
  // Sliding interfaces: a cell's boundary face lying on another's, facing it.  The faces of
  // each orientation in node k's plane, by their extent along one axis of the plane.
  const BoundaryTree::Node& node = tree.Nodes[k];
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
    return;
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
      if (ConvexPolygon::Overlap(
            tree.Coplanar[s.Index].Points, tree.Coplanar[j->Index].Points, plane.N, tree.Eps))
      {
        this->Adjacencies.push_back({ a, b, k });
      }
    }
  }
}

//------------------------------------------------------------------------------
void ExteriorSpace::PutLeftOutLast()
{
  // The pieces of plane between a leaf and a cell that overlaps another for certain go last,
  // past GetNumberOfOrderingAdjacencies(): the order does without them.  Such a leaf is
  // empty only as far as the faces around it say: part of it may lie inside the other cell.
  // Their relations contradict the overlap and tie the cells around into one large strongly
  // connected component, which would then have to be ordered as the overlapping cells are,
  // by the cells' own relations and depth alone.  Without them the leaves order every other
  // cell exactly, and the overlapping ones take their place by their shared faces, their
  // pairs' planes and depth (the order's walk then starts from the cells nearest first,
  // which costs it locality).  Only where at least one cell in 200 overlaps another
  // (LeavesLeftOut()): fewer, scattered ones tie no large component, and the walk keeps its
  // locality.
  this->OrderingAdjacencies = this->Adjacencies.size();
  if (!this->LeavesLeftOut())
  {
    return;
  }
  const auto n = static_cast<std::int32_t>(this->CellCount);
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

}
