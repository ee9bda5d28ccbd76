// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSSharedFaces.h"

#include "vtkNNSConvexCells.h"

#include "vtkDataSet.h"
#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <utility>

namespace nnsvolume
{
namespace
{
using PointId = ConvexCells::PointId;

// The three smallest vertex ids and the count identify a face for matching; equal keys
// are then compared in full.  Ids are ConvexCells::PointId (32 bits: 20 bytes a key instead
// of 32; the keys are the largest transient of the preparation).
struct FaceKey
{
  PointId K[3];
  std::int32_t Cell;
  std::uint8_t Face;
  std::uint8_t Count;

  bool operator<(const FaceKey& o) const
  {
    if (this->K[0] != o.K[0])
      return this->K[0] < o.K[0];
    if (this->K[1] != o.K[1])
      return this->K[1] < o.K[1];
    if (this->K[2] != o.K[2])
      return this->K[2] < o.K[2];
    if (this->Count != o.Count)
      return this->Count < o.Count;
    if (this->Cell != o.Cell)
      return this->Cell < o.Cell;
    return this->Face < o.Face;
  }
  bool SameFace(const FaceKey& o) const
  {
    return this->K[0] == o.K[0] && this->K[1] == o.K[1] && this->K[2] == o.K[2] &&
      this->Count == o.Count;
  }
};

// Every face's key, sorted.
std::vector<FaceKey> SortedFaceKeys(const ConvexCells& cells)
{
  const vtkIdType numberOfCells = cells.GetNumberOfCells();
  std::vector<FaceKey> keys;
  keys.reserve(4 * numberOfCells);
  std::vector<vtkIdType> ids;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const PointId* points = cells.Points(c);
    const int faces = cells.NumberOfFaces(c);
    for (int f = 0; f < faces; ++f)
    {
      const int* local;
      const int n = cells.FaceVertices(c, f, local);
      ids.resize(n);
      for (int k = 0; k < n; ++k)
      {
        ids[k] = points[local[k]];
      }
      std::partial_sort(ids.begin(), ids.begin() + 3, ids.end());
      keys.push_back({ { static_cast<PointId>(ids[0]), static_cast<PointId>(ids[1]),
                         static_cast<PointId>(ids[2]) },
        static_cast<std::int32_t>(c), static_cast<std::uint8_t>(f),
        static_cast<std::uint8_t>(std::min(n, 255)) });
    }
  }
  vtkSMPTools::Sort(keys.begin(), keys.end());
  return keys;
}

// The point ids of the key's face, sorted: a face compared in full.
std::vector<vtkIdType> SortedFace(const ConvexCells& cells, const FaceKey& key)
{
  const int* local;
  const int n = cells.FaceVertices(key.Cell, key.Face, local);
  std::vector<vtkIdType> v(n);
  for (int k = 0; k < n; ++k)
  {
    v[k] = cells.Points(key.Cell)[local[k]];
  }
  std::sort(v.begin(), v.end());
  return v;
}

// A shared face's Sign: +1 when the Newell normal of A's vertex order points out of A (A's
// centre behind the face's plane, B's in front), -1 the other way, 0 when the plane does not
// separate the two centres (a cell folded over the other) or has no area.
std::int8_t OrientFace(const ConvexCells& cells, vtkDataSet* input, const SharedFace& face)
{
  const int* local;
  const int n = cells.FaceVertices(face.A, face.FaceOfA, local);
  std::vector<std::array<double, 3>> p(n);
  for (int k = 0; k < n; ++k)
  {
    input->GetPoint(cells.Points(face.A)[local[k]], p[k].data());
  }
  double normal[3], centroid[3];
  NewellNormal(reinterpret_cast<const double(*)[3]>(p.data()), n, normal, centroid);
  // Which side of the face's plane a cell's centre lies on.
  auto sideOf = [&](vtkIdType c)
  {
    double centre[3];
    cells.Centre(input, c, centre);
    vtkMath::Subtract(centre, centroid, centre);
    return vtkMath::Dot(normal, centre);
  };
  const double side = sideOf(face.A);
  // B's centre too: where both lie on one side (an inverted cell folded over its neighbour)
  // the face's plane does not separate them.
  const double otherSide = sideOf(face.B);
  if (!std::isfinite(side))
  {
    return 0;
  }
  return side < 0 && otherSide > 0 ? 1 : side > 0 && otherSide < 0 ? -1 : 0;
}
}

//------------------------------------------------------------------------------
void ConvexCells::FindSharedFaces(vtkDataSet* input)
{
  this->Boundary.assign(this->GetNumberOfCells(), 0);
  this->MatchFaces();
  std::vector<SharedFace> kept = this->OrientSharedFaces(input);
  this->MatchSplitQuadrilaterals(input, kept);
  // By their first cell, so that the sort's per-frame pass over them reads the cells' point
  // ids in order (and the points mostly near each other).
  std::sort(kept.begin(), kept.end(),
    [](const SharedFace& x, const SharedFace& y)
    { return x.A < y.A || (x.A == y.A && x.FaceOfA < y.FaceOfA); });
  this->SharedFaces.swap(kept);
}

//------------------------------------------------------------------------------
void ConvexCells::MatchFaces()
{
  // The keys are freed before the faces are oriented.
  const std::vector<FaceKey> keys = SortedFaceKeys(*this);
  for (size_t i = 0; i < keys.size();)
  {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].SameFace(keys[i]))
    {
      ++j;
    }
    // Exactly two cells on one face (triangles are identified by their key; larger faces
    // are compared in full) make a shared face.  Three or more cells on one triangle
    // (tetrahedra that overlap, as vtkDataSetTriangleFilter makes of concave polyhedra)
    // make a shared face of each pair: those on opposite sides are ordered by it, those on
    // one side are folded over each other (OrientSharedFaces).  Anything else is boundary.
    bool shared = j - i == 2 && keys[i].Cell != keys[i + 1].Cell;
    if (shared && keys[i].Count > 3)
    {
      shared = SortedFace(*this, keys[i]) == SortedFace(*this, keys[i + 1]);
    }
    if (shared)
    {
      this->SharedFaces.push_back(
        { keys[i].Cell, keys[i + 1].Cell, keys[i].Face, keys[i + 1].Face, 0 });
    }
    else if (j - i > 2 && keys[i].Count == 3)
    {
      for (size_t a = i; a < j; ++a)
      {
        for (size_t b = a + 1; b < j; ++b)
        {
          if (keys[a].Cell != keys[b].Cell)
          {
            this->SharedFaces.push_back(
              { keys[a].Cell, keys[b].Cell, keys[a].Face, keys[b].Face, 0 });
          }
        }
      }
    }
    else
    {
      for (size_t k = i; k < j; ++k)
      {
        this->Boundary[keys[k].Cell] |=
          static_cast<std::uint8_t>(1u << std::min<int>(keys[k].Face, 7));
      }
    }
    i = j;
  }
}

//------------------------------------------------------------------------------
std::vector<SharedFace> ConvexCells::OrientSharedFaces(vtkDataSet* input)
{
  // Orient each shared face once: does the Newell normal of A's vertex order point out of
  // A?  A face of no area, or one with both cells on the same side, cannot order its cells;
  // both become boundary cells instead.
  std::vector<SharedFace> kept, folded;
  kept.reserve(this->SharedFaces.size());
  // Per cell: face f ordered by a kept face.
  std::vector<std::uint8_t> covered(this->GetNumberOfCells(), 0);
  for (SharedFace& shared : this->SharedFaces)
  {
    shared.Sign = OrientFace(*this, input, shared);
    if (shared.Sign == 0)
    {
      this->FoldedPairs.emplace_back(std::min(shared.A, shared.B), std::max(shared.A, shared.B));
      folded.push_back(shared);
      continue;
    }
    kept.push_back(shared);
    covered[shared.A] |= static_cast<std::uint8_t>(1u << std::min<int>(shared.FaceOfA, 6));
    covered[shared.B] |= static_cast<std::uint8_t>(1u << std::min<int>(shared.FaceOfB, 6));
  }
  // A folded cell's copy of the face becomes a boundary face, unless a cell on its other side
  // orders it (a face of three or more cells).  (Faces from the seventh on are always.)
  for (const SharedFace& shared : folded)
  {
    for (int k = 0; k < 2; ++k)
    {
      const std::int32_t c = k ? shared.B : shared.A;
      const int f = k ? shared.FaceOfB : shared.FaceOfA;
      if (f >= 6 || !((covered[c] >> f) & 1))
      {
        this->Boundary[c] |= static_cast<std::uint8_t>(1u << std::min(f, 7));
      }
    }
  }
  return kept;
}

//------------------------------------------------------------------------------
namespace
{
// The triangles of one side within about 8 degrees of each other, the two sides' facing
// each other as closely: a mildly warped quadrilateral, whose triangles' planes order the
// cells nearly as its own plane would.  Polyhedron faces warped more are better left to the
// exterior space and the pair tests.
constexpr double QuadrilateralCosine = 0.99;

// A boundary triangle, with its outward unit normal (away from its cell's centre).
struct Triangle
{
  std::int32_t Cell;
  std::uint8_t Face;
  PointId Ids[3];
  double Normal[3];
};

// One side of a quadrilateral: two boundary triangles across their common edge (its
// diagonal), nearly coplanar, facing the same way, the other vertices on either side.
struct Side
{
  std::array<PointId, 4> Quad; // sorted
  PointId Diagonal[2];
  std::int32_t T[2];
};

// An edge of triangle T, and the index in T of the vertex opposite it.
struct TriangleEdge
{
  PointId Low, High;
  std::int32_t T;
  int Opposite;
  bool operator<(const TriangleEdge& o) const
  {
    return std::tie(this->Low, this->High, this->T) < std::tie(o.Low, o.High, o.T);
  }
};

// Two sides of one quadrilateral, split along different diagonals, facing each other.
struct Match
{
  std::int32_t T[4];
  double Fit; // how far the two sides are from facing each other exactly (0: exactly)
};

// The boundary faces that are triangles, with their outward unit normals (those of no area
// left out).
std::vector<Triangle> BoundaryTriangles(const ConvexCells& cells, vtkDataSet* input)
{
  std::vector<Triangle> triangles;
  const vtkIdType n = cells.GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (!cells.IsBoundary(c))
    {
      continue;
    }
    double centre[3];
    cells.Centre(input, c, centre);
    for (int f = 0; f < std::min(cells.NumberOfFaces(c), 7); ++f)
    {
      const int* local;
      if (!cells.IsBoundaryFace(c, f) || cells.FaceVertices(c, f, local) != 3)
      {
        continue;
      }
      Triangle t{ static_cast<std::int32_t>(c), static_cast<std::uint8_t>(f), {}, {} };
      double x[3][3];
      for (int k = 0; k < 3; ++k)
      {
        t.Ids[k] = cells.Points(c)[local[k]];
        input->GetPoint(t.Ids[k], x[k]);
      }
      double u[3], v[3], w[3];
      vtkMath::Subtract(x[1], x[0], u);
      vtkMath::Subtract(x[2], x[0], v);
      vtkMath::Cross(u, v, t.Normal);
      vtkMath::Subtract(centre, x[0], w);
      if (vtkMath::Normalize(t.Normal) == 0)
      {
        continue;
      }
      if (vtkMath::Dot(t.Normal, w) > 0)
      {
        vtkMath::MultiplyScalar(t.Normal, -1.0);
      }
      triangles.push_back(t);
    }
  }
  return triangles;
}

// The quadrilateral sides the triangles make, sorted by their quadrilateral.
std::vector<Side> QuadrilateralSides(const std::vector<Triangle>& triangles, vtkDataSet* input)
{
  std::vector<TriangleEdge> edges;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const PointId a = triangles[t].Ids[k], b = triangles[t].Ids[(k + 1) % 3];
      edges.push_back(
        { std::min(a, b), std::max(a, b), static_cast<std::int32_t>(t), (k + 2) % 3 });
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<Side> sides;
  ForEachPairOnAnEdge(edges,
    [&](size_t a, size_t b)
    {
      const Triangle& ta = triangles[edges[a].T];
      const Triangle& tb = triangles[edges[b].T];
      const PointId ra = ta.Ids[edges[a].Opposite], rb = tb.Ids[edges[b].Opposite];
      if (ra == rb || vtkMath::Dot(ta.Normal, tb.Normal) < QuadrilateralCosine)
      {
        return;
      }
      double p[3], q[3], x[3], y[3], e[3], u[3], v[3], cu[3], cv[3];
      input->GetPoint(edges[a].Low, p);
      input->GetPoint(edges[a].High, q);
      input->GetPoint(ra, x);
      input->GetPoint(rb, y);
      vtkMath::Subtract(q, p, e);
      vtkMath::Subtract(x, p, u);
      vtkMath::Subtract(y, p, v);
      vtkMath::Cross(e, u, cu);
      vtkMath::Cross(e, v, cv);
      if (vtkMath::Dot(cu, cv) >= 0)
      {
        return; // the triangles fold onto each other: not a quadrilateral
      }
      Side side{ { edges[a].Low, edges[a].High, ra, rb }, { edges[a].Low, edges[a].High },
        { edges[a].T, edges[b].T } };
      std::sort(side.Quad.begin(), side.Quad.end());
      sides.push_back(side);
    });
  std::sort(
    sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.Quad < y.Quad; });
  return sides;
}

// The two sides of each quadrilateral, split along its two different diagonals and facing
// each other, best fitting first.
std::vector<Match> SideMatches(
  const std::vector<Side>& sides, const std::vector<Triangle>& triangles)
{
  std::vector<Match> matches;
  for (size_t i = 0; i < sides.size();)
  {
    size_t j = i + 1;
    while (j < sides.size() && sides[j].Quad == sides[i].Quad)
    {
      ++j;
    }
    for (size_t a = i; a < j; ++a)
    {
      for (size_t b = a + 1; b < j; ++b)
      {
        if (!(sides[a].Diagonal[0] == sides[b].Diagonal[0] &&
              sides[a].Diagonal[1] == sides[b].Diagonal[1]) &&
          vtkMath::Dot(triangles[sides[a].T[0]].Normal, triangles[sides[b].T[0]].Normal) <
            -QuadrilateralCosine)
        {
          double fit = 0;
          for (int x = 0; x < 2; ++x)
          {
            for (int y = 0; y < 2; ++y)
            {
              fit = std::max(fit,
                1 + vtkMath::Dot(triangles[sides[a].T[x]].Normal, triangles[sides[b].T[y]].Normal));
            }
          }
          matches.push_back(
            { { sides[a].T[0], sides[a].T[1], sides[b].T[0], sides[b].T[1] }, fit });
        }
      }
    }
    i = j;
  }
  std::stable_sort(
    matches.begin(), matches.end(), [](const Match& x, const Match& y) { return x.Fit < y.Fit; });
  return matches;
}
}

//------------------------------------------------------------------------------
void ConvexCells::MatchSplitQuadrilaterals(vtkDataSet* input, std::vector<SharedFace>& shared)
{
  const std::vector<Triangle> triangles = BoundaryTriangles(*this, input);
  const std::vector<Side> sides = QuadrilateralSides(triangles, input);
  const std::vector<Match> matches = SideMatches(sides, triangles);
  // A triangle goes to one quadrilateral only, the best fitting.
  std::vector<std::uint8_t> used(triangles.size(), 0);
  for (const Match& match : matches)
  {
    if (std::any_of(match.T, match.T + 4, [&](std::int32_t t) { return used[t] != 0; }))
    {
      continue;
    }
    // Each cell of one side with each of the other, ordered by the first one's triangle, as
    // a shared face would be: only when the plane separates their centres.
    std::vector<SharedFace> faces;
    for (int a = 0; a < 2; ++a)
    {
      for (int b = 2; b < 4; ++b)
      {
        const Triangle* x = &triangles[match.T[a]];
        const Triangle* y = &triangles[match.T[b]];
        if (x->Cell == y->Cell)
        {
          continue;
        }
        if (x->Cell > y->Cell)
        {
          std::swap(x, y);
        }
        faces.push_back({ x->Cell, y->Cell, x->Face, y->Face, 0 });
      }
    }
    bool separated = !faces.empty();
    for (SharedFace& face : faces)
    {
      face.Sign = OrientFace(*this, input, face);
      separated = separated && face.Sign != 0;
    }
    if (!separated)
    {
      continue;
    }
    shared.insert(shared.end(), faces.begin(), faces.end());
    for (std::int32_t t : match.T)
    {
      used[t] = 1;
      this->Boundary[triangles[t].Cell] &= static_cast<std::uint8_t>(~(1u << triangles[t].Face));
    }
    ++this->NumberOfSplitQuadrilaterals;
  }
}

//------------------------------------------------------------------------------
bool ConvexCells::AreFaceNeighbours(std::int32_t a, std::int32_t b) const
{
  const std::int32_t low = std::min(a, b), high = std::max(a, b);
  auto face = std::lower_bound(this->SharedFaces.begin(), this->SharedFaces.end(), low,
    [](const SharedFace& s, std::int32_t c) { return s.A < c; });
  for (; face != this->SharedFaces.end() && face->A == low; ++face)
  {
    if (face->B == high)
    {
      return true;
    }
  }
  return false;
}

}
