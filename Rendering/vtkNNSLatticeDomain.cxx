// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSLatticeDomain.h"

#include "vtkCellType.h"

#include <algorithm>
#include <numeric>

namespace nnsvolume
{
namespace lattice
{

Shape ShapeOf(int type)
{
  switch (type)
  {
    case VTK_QUADRATIC_TETRA:
    case VTK_LAGRANGE_TETRAHEDRON:
    case VTK_BEZIER_TETRAHEDRON:
      return Shape::Tetra;
    case VTK_QUADRATIC_HEXAHEDRON:
    case VTK_TRIQUADRATIC_HEXAHEDRON:
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
    case VTK_LAGRANGE_HEXAHEDRON:
    case VTK_BEZIER_HEXAHEDRON:
      return Shape::Hexahedron;
    case VTK_QUADRATIC_WEDGE:
    case VTK_QUADRATIC_LINEAR_WEDGE:
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
    case VTK_LAGRANGE_WEDGE:
    case VTK_BEZIER_WEDGE:
      return Shape::Wedge;
    case VTK_QUADRATIC_PYRAMID:
    case VTK_TRIQUADRATIC_PYRAMID:
    case VTK_LAGRANGE_PYRAMID:
    case VTK_BEZIER_PYRAMID:
      return Shape::Pyramid;
    default:
      return Shape::None;
  }
}

// The sub-domains of a cell with parametric corners `coords`: the domain itself; a pyramid
// whose apex is the top face of the unit cube (VTK's pyramid and quadratic pyramid) as that
// cube; a pyramid that is one in parametric space (the triquadratic) as two tetrahedra, cut
// along the base diagonal through its corner of smallest point id.
std::vector<Domain> DomainsOf(Shape shape, const vtkIdType* ids, const double* coords, bool cube)
{
  Domain d;
  d.Kind = shape;
  if (shape == Shape::Pyramid && cube)
  {
    static const int bits[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    d.Kind = Shape::Hexahedron;
    d.Corner = { 0, 1, 2, 3, 4, 4, 4, 4 };
    for (int c = 0; c < 8; ++c)
    {
      std::copy_n(bits[c], 3, d.Coords[c]);
    }
    return { d };
  }
  auto place = [coords](Domain& e)
  {
    for (int c = 0; c < e.Corners(); ++c)
    {
      std::copy_n(coords + 3 * e.Corner[c], 3, e.Coords[c]);
    }
  };
  if (shape != Shape::Pyramid)
  {
    std::iota(d.Corner.begin(), d.Corner.end(), 0);
    place(d);
    return { d };
  }
  d.Kind = Shape::Tetra;
  const vtkIdType* lowest = std::min_element(ids, ids + 4);
  const bool even = (lowest - ids) % 2 == 0;
  Domain e = d;
  d.Corner = even ? std::array<int, 8>{ 0, 1, 2, 4 } : std::array<int, 8>{ 0, 1, 3, 4 };
  e.Corner = even ? std::array<int, 8>{ 0, 2, 3, 4 } : std::array<int, 8>{ 1, 2, 3, 4 };
  place(d);
  place(e);
  return { d, e };
}

//------------------------------------------------------------------------------
// Lattice points around an odd point (i, j, k) of a lattice twice as fine as the pieces':
// the even points whose linear interpolation the odd one is compared with.
void Parents(const Domain& d, int i, int j, int k, std::vector<std::array<int, 3>>& parents)
{
  parents.clear();
  auto pairs = [](std::vector<int> b, std::vector<std::vector<int>>& out)
  {
    // Barycentric coordinates with 2 or 4 odd: the ends of an edge (or of a diagonal).
    std::vector<int> odd;
    for (int c = 0; c < static_cast<int>(b.size()); ++c)
    {
      if (b[c] % 2 != 0)
      {
        odd.push_back(c);
      }
    }
    if (odd.empty())
    {
      out.push_back(b);
      return;
    }
    std::vector<int> up = b, down = b;
    for (std::size_t q = 0; q < odd.size(); ++q)
    {
      const int sign = q < odd.size() / 2 ? 1 : -1;
      up[odd[q]] += sign;
      down[odd[q]] -= sign;
    }
    out.push_back(up);
    out.push_back(down);
  };
  if (d.Kind == Shape::Hexahedron)
  {
    for (int a = (i % 2 ? -1 : 0); a <= (i % 2 ? 1 : 0); a += 2)
      for (int b = (j % 2 ? -1 : 0); b <= (j % 2 ? 1 : 0); b += 2)
        for (int c = (k % 2 ? -1 : 0); c <= (k % 2 ? 1 : 0); c += 2)
          parents.push_back({ i + a, j + b, k + c });
    return;
  }
  std::vector<std::vector<int>> bary;
  if (d.Kind == Shape::Tetra)
  {
    pairs({ d.N - i - j - k, i, j, k }, bary);
    for (const auto& b : bary)
    {
      parents.push_back({ b[1], b[2], b[3] });
    }
    return;
  }
  pairs({ d.N - i - j, i, j }, bary);
  for (const auto& b : bary)
  {
    for (int c = (k % 2 ? -1 : 0); c <= (k % 2 ? 1 : 0); c += 2)
    {
      parents.push_back({ b[1], b[2], k + c });
    }
  }
}

// The pieces of a domain at `level` divisions per edge, as corner lists of lattice points of
// the lattice twice as fine (N = 2 level): VTK's corner order of a hexahedron, a wedge or a
// tetrahedron.
void LatticePieces(const Domain& d, int level, std::vector<std::vector<std::array<int, 3>>>& pieces)
{
  pieces.clear();
  const int n = level;
  if (d.Kind == Shape::Hexahedron)
  {
    static const int bits[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c)
        {
          std::vector<std::array<int, 3>> hex;
          for (const auto& q : bits)
          {
            hex.push_back({ 2 * (a + q[0]), 2 * (b + q[1]), 2 * (c + q[2]) });
          }
          pieces.push_back(hex);
        }
    return;
  }
  if (d.Kind == Shape::Wedge)
  {
    for (int c = 0; c < n; ++c)
      for (int a = 0; a < n; ++a)
        for (int b = 0; a + b < n; ++b)
        {
          const int tri[2][3][2] = { { { a, b }, { a + 1, b }, { a, b + 1 } },
            { { a + 1, b }, { a + 1, b + 1 }, { a, b + 1 } } };
          for (int t = 0; t < (a + b + 2 <= n ? 2 : 1); ++t)
          {
            std::vector<std::array<int, 3>> wedge;
            for (int layer = 0; layer < 2; ++layer)
              for (const auto& v : tri[t])
                wedge.push_back({ 2 * v[0], 2 * v[1], 2 * (c + layer) });
            pieces.push_back(wedge);
          }
        }
    return;
  }
  // Freudenthal's subdivision of the Kuhn simplex n >= x >= y >= z >= 0, the tetrahedron in
  // the coordinates x = i + j + k, y = j + k, z = k: the cube lattice's tetrahedra along each
  // permutation of the axes that lie inside it, n^3 of them.
  static const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int x = 0; x < n; ++x)
    for (int y = 0; y <= x; ++y)
      for (int z = 0; z <= y; ++z)
        for (const auto& p : perms)
        {
          std::array<int, 3> v = { x, y, z };
          std::vector<std::array<int, 3>> tet;
          bool inside = true;
          for (int m = 0; m < 4 && inside; ++m)
          {
            if (m > 0)
            {
              ++v[p[m - 1]];
            }
            inside = n >= v[0] && v[0] >= v[1] && v[1] >= v[2] && v[2] >= 0;
            tet.push_back({ 2 * (v[0] - v[1]), 2 * (v[1] - v[2]), 2 * v[2] });
          }
          if (inside)
          {
            pieces.push_back(tet);
          }
        }
}

// The name of lattice point (i, j, k) of d in `key`; returns the corner's point id when the
// point is one of the cell's corners, else -1.
vtkIdType Name(
  const Domain& d, int i, int j, int k, const vtkIdType* ids, std::vector<vtkIdType>& key)
{
  long long w[8];
  d.Weights(i, j, k, w);
  std::vector<std::pair<vtkIdType, long long>> terms;
  long long g = d.Denominator();
  for (int c = 0; c < d.Corners(); ++c)
  {
    if (w[c] > 0)
    {
      terms.emplace_back(ids[d.Corner[c]], w[c]);
      g = std::gcd(g, w[c]);
    }
  }
  std::sort(terms.begin(), terms.end());
  key.assign(1, static_cast<vtkIdType>(d.Denominator() / g));
  for (const auto& t : terms)
  {
    if (key.size() > 1 && key[key.size() - 2] == t.first)
    {
      key.back() += static_cast<vtkIdType>(t.second / g);
      continue;
    }
    key.push_back(t.first);
    key.push_back(static_cast<vtkIdType>(t.second / g));
  }
  return key.size() == 3 && key[0] == key[2] ? key[1] : -1;
}

}
}
