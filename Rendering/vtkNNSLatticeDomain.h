// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSLatticeDomain.h
 * @brief  Regular lattices on the parametric domains of curved cells: their points, the
 * linear pieces between them and the points' names (private).
 *
 * CurvedCells (vtkNNSCurvedCells.h) places these lattices in a cell by its isoparametric
 * map.  A domain is a tetrahedron, a hexahedron or a wedge; a pyramid is a cube whose top face
 * is the apex, or two tetrahedra.  The pieces at n divisions per edge are given as points of
 * the lattice twice as fine (N = 2 n), whose other points are where the pieces' linear
 * interpolation is checked (Parents).  Tetrahedra are cut by Freudenthal's subdivision, n^3
 * of them, all of one shape.
 *
 * Not part of the public API.
 */

#ifndef vtkNNSLatticeDomain_h
#define vtkNNSLatticeDomain_h

#include "vtkType.h" // For vtkIdType

#include <array>
#include <cstddef>
#include <functional>
#include <unordered_map>
#include <vector>

namespace nnsvolume
{
namespace lattice
{

// The parametric domain of a cell type's family.
enum class Shape
{
  None,
  Tetra,
  Hexahedron,
  Wedge,
  Pyramid
};

/// The domain of a non-linear 3-D cell type (None: not one).
Shape ShapeOf(int type);

// One linear sub-domain of a cell's parametric domain: a tetrahedron, hexahedron or wedge
// whose corners are the cell's corners Corner[0..] (a pyramid's apex four times over, where
// it is the top of a collapsed cube), at parametric coordinates Coords, on a lattice of N
// divisions per edge.
// Lattice points are (i, j, k): a hexahedron's 0 <= i, j, k <= N; a tetrahedron's
// barycentric (N - i - j - k, i, j, k); a wedge's triangle (N - i - j, i, j) times k.
struct Domain
{
  Shape Kind = Shape::Hexahedron;
  std::array<int, 8> Corner{};
  double Coords[8][3] = {};
  int N = 2;

  int Corners() const
  {
    return this->Kind == Shape::Tetra ? 4 : this->Kind == Shape::Wedge ? 6 : 8;
  }
  bool Inside(int i, int j, int k) const
  {
    return this->Kind == Shape::Hexahedron ||
      (this->Kind == Shape::Tetra ? i + j + k <= this->N : i + j <= this->N);
  }
  int Index(int i, int j, int k) const { return i + (this->N + 1) * (j + (this->N + 1) * k); }
  int Size() const { return (this->N + 1) * (this->N + 1) * (this->N + 1); }

  // The corners' weights at (i, j, k), times Denominator().
  void Weights(int i, int j, int k, long long w[8]) const
  {
    const long long n = this->N;
    if (this->Kind == Shape::Tetra)
    {
      w[0] = n - i - j - k, w[1] = i, w[2] = j, w[3] = k;
      return;
    }
    if (this->Kind == Shape::Wedge)
    {
      const long long t[3] = { n - i - j, i, j };
      for (int c = 0; c < 3; ++c)
      {
        w[c] = t[c] * (n - k), w[c + 3] = t[c] * k;
      }
      return;
    }
    const long long a[2] = { n - i, i }, b[2] = { n - j, j }, c[2] = { n - k, k };
    static const int bits[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    for (int q = 0; q < 8; ++q)
    {
      w[q] = a[bits[q][0]] * b[bits[q][1]] * c[bits[q][2]];
    }
  }
  long long Denominator() const
  {
    const long long n = this->N;
    return this->Kind == Shape::Tetra ? n : this->Kind == Shape::Wedge ? n * n : n * n * n;
  }
};

/**
 * The sub-domains of a cell with parametric corners `coords` (3 per corner) and corner point
 * ids `ids`: the domain itself; a pyramid whose apex is the top face of the unit cube (VTK's
 * pyramid and quadratic pyramid: `cube`) as that cube; a pyramid that is one in parametric
 * space (the triquadratic) as two tetrahedra, cut along the base diagonal through its corner
 * of smallest point id.
 */
std::vector<Domain> DomainsOf(Shape shape, const vtkIdType* ids, const double* coords, bool cube);

/// The even lattice points around odd point (i, j, k) whose linear interpolation it is
/// compared with: the ends of the edge (or of a diagonal) it is the middle of.
void Parents(const Domain& d, int i, int j, int k, std::vector<std::array<int, 3>>& parents);

/// The pieces of d at `level` divisions per edge (d.N = 2 level), each as its corners in
/// VTK's order of a hexahedron, a wedge or a tetrahedron.
void LatticePieces(
  const Domain& d, int level, std::vector<std::vector<std::array<int, 3>>>& pieces);

//------------------------------------------------------------------------------
// A lattice point's name: its corners' point ids and weights, reduced (see the header).
struct KeyHash
{
  std::size_t operator()(const std::vector<vtkIdType>& key) const
  {
    std::size_t h = key.size();
    for (const vtkIdType v : key)
    {
      h ^= std::hash<vtkIdType>()(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};
using PointNames = std::unordered_map<std::vector<vtkIdType>, vtkIdType, KeyHash>;

/// The name of lattice point (i, j, k) of d in `key`: its corners' point ids and weights,
/// reduced, which depend on the edge or face it lies on alone.  Returns the corner's point id
/// when the point is one of the cell's corners, else -1.
vtkIdType Name(
  const Domain& d, int i, int j, int k, const vtkIdType* ids, std::vector<vtkIdType>& key);

}
}

#endif
