// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSTestScenes.h
 * @brief Unstructured grids that exercise a visibility sort of convex cells.
 *
 * Every grid carries a point scalar "Scalar", and what a test needs to write down a correct
 * order without sorting:
 *
 * - cell data "SweepKey" (double) and field data "SweepAxis" (3 doubles, a unit vector): for a
 *   parallel projection whose direction of projection is -SweepAxis (looking down the axis),
 *   the cells by increasing key are a correct back-to-front order, and by decreasing key a
 *   correct one for +SweepAxis.  Cells with equal keys never lie on one such ray.  Every scene
 *   but RandomConvexCells and InterlockingSticks has these;
 * - cell data "IJK" (3 ints), the structured index of the cell (of its parent hexahedron where
 *   a hexahedron is split), where the grid is a lattice;
 * - cell data "Block" (SlidingInterface) and field data "KdTree" (RandomConvexCells), described
 *   there.  InterlockingSticks has no correct order.
 *
 * All cells have positive volume in VTK's point ordering: hexahedra, pyramids and prisms have
 * their first polygon counterclockwise seen from the opposite end; wedges have it clockwise
 * (VTK's wedge faces point the other way); tetrahedra have (p1-p0) x (p2-p0) . (p3-p0) > 0.
 */
#ifndef NNSTestScenes_h
#define NNSTestScenes_h

#include "NNSTestGeometry.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

// VTK 9.7 turned its wedge round: the first triangle (0, 1, 2) is counterclockwise seen from
// the second (vtkWedge.h; 9.1 to 9.6: clockwise).  The scenes give their wedges positive
// volume in the VTK they are built with.
constexpr bool WedgeCounterclockwise = VTK_MAJOR_VERSION > 9 ||
  (VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION >= 7);

namespace nnsscenes
{
namespace detail
{
/**
 * A grid under construction, with the optional per-cell annotations.
 */
struct Builder
{
  vtkNew<vtkPoints> Points;
  vtkSmartPointer<vtkUnstructuredGrid> Grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  std::vector<double> SweepKey;
  std::vector<int> IJK;
  bool HasSweep = false;
  bool HasIJK = false;
  double SweepAxis[3] = { 0.0, 0.0, 1.0 };

  Builder() { this->Points->SetDataTypeToDouble(); }

  vtkIdType AddPoint(double x, double y, double z)
  {
    return this->Points->InsertNextPoint(x, y, z);
  }

  vtkIdType AddPoint(const std::array<double, 3>& p)
  {
    return this->Points->InsertNextPoint(p[0], p[1], p[2]);
  }

  void AddCell(int type, vtkIdType npts, const vtkIdType* pts, double key = 0.0, int i = 0,
    int j = 0, int k = 0)
  {
    this->Grid->InsertNextCell(type, npts, pts);
    this->Annotate(key, i, j, k);
  }

  void AddPolyhedron(vtkIdType npts, const vtkIdType* pts, vtkIdType nfaces, const vtkIdType* faces,
    double key = 0.0, int i = 0, int j = 0, int k = 0)
  {
    this->Grid->InsertNextCell(VTK_POLYHEDRON, npts, pts, nfaces, faces);
    this->Annotate(key, i, j, k);
  }

  void Annotate(double key, int i, int j, int k)
  {
    this->SweepKey.push_back(key);
    this->IJK.push_back(i);
    this->IJK.push_back(j);
    this->IJK.push_back(k);
  }

  double Volume(const vtkIdType* pts) const { return nnstest::TetraVolume(this->Points, pts); }

  /**
   * A tetrahedron, its first two base points swapped where needed for positive volume.
   */
  void AddTetra(vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d, double key = 0.0, int i = 0,
    int j = 0, int k = 0)
  {
    vtkIdType pts[4] = { a, b, c, d };
    if (this->Volume(pts) < 0.0)
    {
      std::swap(pts[1], pts[2]);
    }
    this->AddCell(VTK_TETRA, 4, pts, key, i, j, k);
  }

  vtkSmartPointer<vtkUnstructuredGrid> Finish()
  {
    this->Grid->SetPoints(this->Points);
    // A smooth scalar so that renderings show something.
    vtkNew<vtkFloatArray> scalar;
    scalar->SetName("Scalar");
    scalar->SetNumberOfTuples(this->Points->GetNumberOfPoints());
    for (vtkIdType id = 0; id < this->Points->GetNumberOfPoints(); ++id)
    {
      double p[3];
      this->Points->GetPoint(id, p);
      scalar->SetValue(id,
        static_cast<float>(
          0.5 + 0.25 * std::sin(1.3 * p[0]) + 0.25 * std::cos(0.9 * p[1] + 0.7 * p[2])));
    }
    this->Grid->GetPointData()->SetScalars(scalar);
    if (this->HasSweep)
    {
      vtkNew<vtkDoubleArray> key;
      key->SetName("SweepKey");
      key->SetNumberOfTuples(static_cast<vtkIdType>(this->SweepKey.size()));
      for (std::size_t c = 0; c < this->SweepKey.size(); ++c)
      {
        key->SetValue(static_cast<vtkIdType>(c), this->SweepKey[c]);
      }
      this->Grid->GetCellData()->AddArray(key);
      vtkNew<vtkDoubleArray> axis;
      axis->SetName("SweepAxis");
      axis->SetNumberOfComponents(3);
      double unit[3] = { this->SweepAxis[0], this->SweepAxis[1], this->SweepAxis[2] };
      vtkMath::Normalize(unit);
      axis->InsertNextTuple(unit);
      this->Grid->GetFieldData()->AddArray(axis);
    }
    if (this->HasIJK)
    {
      vtkNew<vtkIntArray> ijk;
      ijk->SetName("IJK");
      ijk->SetNumberOfComponents(3);
      ijk->SetNumberOfTuples(static_cast<vtkIdType>(this->IJK.size() / 3));
      for (std::size_t c = 0; c < this->IJK.size(); ++c)
      {
        ijk->SetValue(static_cast<vtkIdType>(c), this->IJK[c]);
      }
      this->Grid->GetCellData()->AddArray(ijk);
    }
    return this->Grid;
  }
};

/**
 * The lattice coordinate of line `i` with non-uniform spacing between 0.75 and 1.25.
 */
inline double Lattice(int i, double phase)
{
  double x = 0.0;
  for (int a = 0; a < i; ++a)
  {
    x += 1.0 + 0.25 * std::sin(1.7 * a + phase);
  }
  return x;
}

/**
 * The shear that FaceConnectedGrid applies (determinant 1, so it keeps orientation and keeps
 * planar faces planar).  Its image of the z axis is the sweep axis.
 */
inline std::array<double, 3> Shear(double x, double y, double z)
{
  return { x + 0.2 * z, y + 0.05 * x + 0.1 * z, z };
}

// Hexahedron faces in VTK's point order, outward.
constexpr int HexFaces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 },
  { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };

inline void HexFaceStream(const vtkIdType corners[8], vtkIdType stream[30])
{
  for (int f = 0; f < 6; ++f)
  {
    stream[5 * f] = 4;
    for (int a = 0; a < 4; ++a)
    {
      stream[5 * f + 1 + a] = corners[HexFaces[f][a]];
    }
  }
}

/**
 * Prisms over a hexagonal tiling (pointy-top hexagons of circumradius 1), optionally with each
 * hexagon cut into two convex pentagons through the midpoints of two opposite edges.  All
 * hexagons are cut the same way, so the cut points are shared with the neighbours.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> PrismGrid(bool pentagons, int n)
{
  Builder builder;
  builder.HasSweep = true;
  builder.HasIJK = true;
  const std::array<double, 3> axis = Shear(0.0, 0.0, 1.0);
  std::copy(axis.begin(), axis.end(), builder.SweepAxis);
  const int columns = n;
  const int rows = pentagons ? std::max(1, (n + 1) / 2) : n;
  const int layers = n;
  // Exact integer keys: x in units of sqrt(3)/4, y in units of 1/4.
  std::map<std::pair<int, int>, vtkIdType> index;
  std::vector<std::pair<int, int>> plane;
  auto planePoint = [&](int x, int y)
  {
    auto inserted = index.emplace(std::make_pair(x, y), static_cast<vtkIdType>(plane.size()));
    if (inserted.second)
    {
      plane.emplace_back(x, y);
    }
    return inserted.first->second;
  };
  // Vertex m of a hexagon sits at angle 30 + 60 m degrees.
  const int vx[6] = { 2, 0, -2, -2, 0, 2 };
  const int vy[6] = { 2, 4, 2, -2, -4, -2 };
  struct Polygon
  {
    std::vector<vtkIdType> Ids;
    int I, J;
  };
  std::vector<Polygon> polygons;
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      const int cx = 4 * c + 2 * (r & 1);
      const int cy = 6 * r;
      vtkIdType v[6];
      for (int m = 0; m < 6; ++m)
      {
        v[m] = planePoint(cx + vx[m], cy + vy[m]);
      }
      if (!pentagons)
      {
        polygons.push_back({ { v[0], v[1], v[2], v[3], v[4], v[5] }, c, r });
        continue;
      }
      const vtkIdType m01 = planePoint(cx + (vx[0] + vx[1]) / 2, cy + (vy[0] + vy[1]) / 2);
      const vtkIdType m34 = planePoint(cx + (vx[3] + vx[4]) / 2, cy + (vy[3] + vy[4]) / 2);
      polygons.push_back({ { m01, v[1], v[2], v[3], m34 }, c, r });
      polygons.push_back({ { m34, v[4], v[5], v[0], m01 }, c, r });
    }
  }
  const vtkIdType perLayer = static_cast<vtkIdType>(plane.size());
  for (int k = 0; k <= layers; ++k)
  {
    const double z = Lattice(k, 2.1);
    for (const auto& p : plane)
    {
      builder.AddPoint(Shear(p.first * std::sqrt(3.0) / 4.0, p.second / 4.0, z));
    }
  }
  const int type = pentagons ? VTK_PENTAGONAL_PRISM : VTK_HEXAGONAL_PRISM;
  for (int k = 0; k < layers; ++k)
  {
    for (const Polygon& polygon : polygons)
    {
      std::vector<vtkIdType> pts;
      for (vtkIdType id : polygon.Ids)
      {
        pts.push_back(id + k * perLayer);
      }
      for (vtkIdType id : polygon.Ids)
      {
        pts.push_back(id + (k + 1) * perLayer);
      }
      builder.AddCell(
        type, static_cast<vtkIdType>(pts.size()), pts.data(), k + 0.5, polygon.I, polygon.J, k);
    }
  }
  return builder.Finish();
}

/**
 * A uniformly distributed random rotation (Shoemake's method), as a row-major 3x3 matrix.
 */
inline std::array<double, 9> RandomRotation(std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u1 = unit(random), u2 = unit(random), u3 = unit(random);
  const double pi2 = 2.0 * vtkMath::Pi();
  const double w = std::sqrt(1.0 - u1) * std::sin(pi2 * u2);
  const double x = std::sqrt(1.0 - u1) * std::cos(pi2 * u2);
  const double y = std::sqrt(u1) * std::sin(pi2 * u3);
  const double z = std::sqrt(u1) * std::cos(pi2 * u3);
  return { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
    1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
    1 - 2 * (x * x + y * y) };
}
} // namespace detail

/**
 * A face-connected block of about n^3 cells of one type over a lattice with non-uniform
 * spacing: VTK_HEXAHEDRON, VTK_POLYHEDRON (hexahedra as face streams), VTK_TETRA (each
 * hexahedron cut into the 6 tetrahedra around its main diagonal, the same way everywhere),
 * VTK_WEDGE (each hexahedron cut in 2 by a diagonal plane along the third axis), VTK_PYRAMID
 * (6 per hexahedron around an added centre point), all sheared by detail::Shear; VTK_VOXEL
 * (not sheared); VTK_HEXAGONAL_PRISM and VTK_PENTAGONAL_PRISM (prisms over a hexagonal tiling,
 * each hexagon cut in two pentagons for the latter: n x ceil(n/2) hexagons x n layers).
 * Any other type gives an empty grid.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> FaceConnectedGrid(int cellType, int n)
{
  n = std::max(1, n);
  if (cellType == VTK_PENTAGONAL_PRISM || cellType == VTK_HEXAGONAL_PRISM)
  {
    return detail::PrismGrid(cellType == VTK_PENTAGONAL_PRISM, n);
  }
  detail::Builder builder;
  const bool supported = cellType == VTK_HEXAHEDRON || cellType == VTK_VOXEL ||
    cellType == VTK_TETRA || cellType == VTK_WEDGE || cellType == VTK_PYRAMID ||
    cellType == VTK_POLYHEDRON;
  if (!supported)
  {
    return builder.Finish();
  }
  builder.HasSweep = true;
  builder.HasIJK = true;
  const bool shear = cellType != VTK_VOXEL;
  if (shear)
  {
    const std::array<double, 3> axis = detail::Shear(0.0, 0.0, 1.0);
    std::copy(axis.begin(), axis.end(), builder.SweepAxis);
  }
  const int m = n + 1;
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        const double x = detail::Lattice(i, 0.3);
        const double y = detail::Lattice(j, 1.1);
        const double z = detail::Lattice(k, 2.1);
        builder.AddPoint(shear ? detail::Shear(x, y, z) : std::array<double, 3>{ x, y, z });
      }
    }
  }
  auto lattice = [m](int i, int j, int k) { return static_cast<vtkIdType>(i + m * (j + m * k)); };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        // Corners in VTK hexahedron order; local corner (dx, dy, dz) is corner[Local(...)].
        const vtkIdType c[8] = { lattice(i, j, k), lattice(i + 1, j, k), lattice(i + 1, j + 1, k),
          lattice(i, j + 1, k), lattice(i, j, k + 1), lattice(i + 1, j, k + 1),
          lattice(i + 1, j + 1, k + 1), lattice(i, j + 1, k + 1) };
        switch (cellType)
        {
          case VTK_HEXAHEDRON:
            builder.AddCell(VTK_HEXAHEDRON, 8, c, k + 0.5, i, j, k);
            break;
          case VTK_VOXEL:
          {
            const vtkIdType v[8] = { c[0], c[1], c[3], c[2], c[4], c[5], c[7], c[6] };
            builder.AddCell(VTK_VOXEL, 8, v, k + 0.5, i, j, k);
            break;
          }
          case VTK_POLYHEDRON:
          {
            vtkIdType stream[30];
            detail::HexFaceStream(c, stream);
            builder.AddPolyhedron(8, c, 6, stream, k + 0.5, i, j, k);
            break;
          }
          case VTK_TETRA:
          {
            // Tetrahedron (a, b, d) walks from corner 000 along axis a, then b, then d to 111;
            // it is the region x_a >= x_b >= x_d, so seen along z it is the rank of z that
            // says where it lies within the hexahedron.
            auto corner = [&c](int dx, int dy, int dz)
            { return c[(dz ? 4 : 0) + (dy ? (dx ? 2 : 3) : (dx ? 1 : 0))]; };
            const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
              { 2, 0, 1 }, { 2, 1, 0 } };
            for (const auto& p : permutations)
            {
              int d[3] = { 0, 0, 0 };
              vtkIdType v[4];
              v[0] = corner(0, 0, 0);
              for (int s = 0; s < 3; ++s)
              {
                d[p[s]] = 1;
                v[s + 1] = corner(d[0], d[1], d[2]);
              }
              const int zRank = p[0] == 2 ? 2 : (p[1] == 2 ? 1 : 0);
              builder.AddTetra(v[0], v[1], v[2], v[3], k + (zRank + 0.5) / 3.0, i, j, k);
            }
            break;
          }
          case VTK_WEDGE:
          {
            // VTK's wedge wants its first triangle clockwise seen from the second (VTK 9.7
            // and later: counterclockwise, WedgeCounterclockwise).
            const vtkIdType a[6] = { c[0], c[2], c[1], c[4], c[6], c[5] };
            const vtkIdType b[6] = { c[0], c[3], c[2], c[4], c[7], c[6] };
            const vtkIdType ra[6] = { a[0], a[2], a[1], a[3], a[5], a[4] };
            const vtkIdType rb[6] = { b[0], b[2], b[1], b[3], b[5], b[4] };
            if (WedgeCounterclockwise)
            {
              builder.AddCell(VTK_WEDGE, 6, ra, k + 0.5, i, j, k);
              builder.AddCell(VTK_WEDGE, 6, rb, k + 0.5, i, j, k);
              break;
            }
            builder.AddCell(VTK_WEDGE, 6, a, k + 0.5, i, j, k);
            builder.AddCell(VTK_WEDGE, 6, b, k + 0.5, i, j, k);
            break;
          }
          case VTK_PYRAMID:
          {
            double centre[3] = { 0.0, 0.0, 0.0 };
            for (int a = 0; a < 8; ++a)
            {
              double p[3];
              builder.Points->GetPoint(c[a], p);
              for (int q = 0; q < 3; ++q)
              {
                centre[q] += p[q] / 8.0;
              }
            }
            const vtkIdType apex = builder.AddPoint(centre[0], centre[1], centre[2]);
            for (int f = 0; f < 6; ++f)
            {
              // The base is counterclockwise seen from the apex: the outward face reversed.
              const vtkIdType v[5] = { c[detail::HexFaces[f][3]], c[detail::HexFaces[f][2]],
                c[detail::HexFaces[f][1]], c[detail::HexFaces[f][0]], apex };
              const double key = f == 0 ? k + 1.0 / 6.0 : (f == 1 ? k + 5.0 / 6.0 : k + 0.5);
              builder.AddCell(VTK_PYRAMID, 5, v, key, i, j, k);
            }
            break;
          }
          default:
            break;
        }
      }
    }
  }
  return builder.Finish();
}

/**
 * An n^3 block of unit hexahedra with the (n-2)^3 interior ones removed: a hollow box.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> CavityGrid(int n)
{
  n = std::max(1, n);
  detail::Builder builder;
  builder.HasSweep = true;
  builder.HasIJK = true;
  const int m = n + 1;
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        builder.AddPoint(i, j, k);
      }
    }
  }
  auto lattice = [m](int i, int j, int k) { return static_cast<vtkIdType>(i + m * (j + m * k)); };
  auto inside = [n](int i) { return i > 0 && i < n - 1; };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        if (inside(i) && inside(j) && inside(k))
        {
          continue;
        }
        const vtkIdType c[8] = { lattice(i, j, k), lattice(i + 1, j, k), lattice(i + 1, j + 1, k),
          lattice(i, j + 1, k), lattice(i, j, k + 1), lattice(i + 1, j, k + 1),
          lattice(i + 1, j + 1, k + 1), lattice(i, j + 1, k + 1) };
        builder.AddCell(VTK_HEXAHEDRON, 8, c, k + 0.5, i, j, k);
      }
    }
  }
  return builder.Finish();
}

/**
 * A ring: an annulus (radii 1.5 to 2.5, n cells across, 4n around, chords for arcs) extruded
 * over height 1 in n layers.  IJK is (radial, around, layer).
 */
inline vtkSmartPointer<vtkUnstructuredGrid> RingGrid(int n)
{
  n = std::max(1, n);
  const int around = std::max(8, 4 * n);
  detail::Builder builder;
  builder.HasSweep = true;
  builder.HasIJK = true;
  for (int k = 0; k <= n; ++k)
  {
    for (int a = 0; a < around; ++a)
    {
      const double angle = 2.0 * vtkMath::Pi() * a / around;
      for (int r = 0; r <= n; ++r)
      {
        const double radius = 1.5 + static_cast<double>(r) / n;
        builder.AddPoint(
          radius * std::cos(angle), radius * std::sin(angle), static_cast<double>(k) / n);
      }
    }
  }
  auto id = [n, around](int r, int a, int k)
  { return static_cast<vtkIdType>(r + (n + 1) * ((a % around) + around * k)); };
  for (int k = 0; k < n; ++k)
  {
    for (int a = 0; a < around; ++a)
    {
      for (int r = 0; r < n; ++r)
      {
        const vtkIdType c[8] = { id(r, a, k), id(r + 1, a, k), id(r + 1, a + 1, k), id(r, a + 1, k),
          id(r, a, k + 1), id(r + 1, a, k + 1), id(r + 1, a + 1, k + 1), id(r, a + 1, k + 1) };
        builder.AddCell(VTK_HEXAHEDRON, 8, c, k + 0.5, r, a, k);
      }
    }
  }
  return builder.Finish();
}

/**
 * Two blocks of hexahedra meeting on z = 0: below, n x n x n cells over [0,1]^2 x [-1,0];
 * above, (n+1) x (n+1) x n cells of side 1/(n+1) shifted by a fraction of a cell in x and y,
 * over z in [0,1].  Faces on z = 0 match only partially and share no points.  Cell data
 * "Block" is 0 below, 1 above; IJK is within the block.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> SlidingInterface(int n)
{
  n = std::max(1, n);
  detail::Builder builder;
  builder.HasSweep = true;
  builder.HasIJK = true;
  std::vector<int> block;
  for (int b = 0; b < 2; ++b)
  {
    const int cells = n + b;
    const double h = 1.0 / cells;
    const double shiftX = b ? 0.31 * h : 0.0;
    const double shiftY = b ? 0.17 * h : 0.0;
    const int m = cells + 1;
    const vtkIdType base = builder.Points->GetNumberOfPoints();
    for (int k = 0; k <= n; ++k)
    {
      for (int j = 0; j < m; ++j)
      {
        for (int i = 0; i < m; ++i)
        {
          builder.AddPoint(shiftX + i * h, shiftY + j * h,
            b ? static_cast<double>(k) / n : -1.0 + static_cast<double>(k) / n);
        }
      }
    }
    auto lattice = [m, base](int i, int j, int k)
    { return base + static_cast<vtkIdType>(i + m * (j + m * k)); };
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < cells; ++j)
      {
        for (int i = 0; i < cells; ++i)
        {
          const vtkIdType c[8] = { lattice(i, j, k), lattice(i + 1, j, k), lattice(i + 1, j + 1, k),
            lattice(i, j + 1, k), lattice(i, j, k + 1), lattice(i + 1, j, k + 1),
            lattice(i + 1, j + 1, k + 1), lattice(i, j + 1, k + 1) };
          builder.AddCell(VTK_HEXAHEDRON, 8, c, b * n + k + 0.5, i, j, k);
          block.push_back(b);
        }
      }
    }
  }
  auto grid = builder.Finish();
  vtkNew<vtkIntArray> blockArray;
  blockArray->SetName("Block");
  for (int b : block)
  {
    blockArray->InsertNextValue(b);
  }
  grid->GetCellData()->AddArray(blockArray);
  return grid;
}

/**
 * `count` convex cells (tetrahedra, hexahedra, wedges, pyramids in random turn) of mixed sizes
 * and shapes, none touching.  A random k-d tree cuts a box into `count` boxes of mixed sizes
 * and proportions; each holds one cell, a randomly rotated unit shape stretched along the axes
 * to fill 60 to 95% of its box and moved to a random place inside it.  The tree is kept as
 * field data "KdTree", 4 doubles per node (axis, cut value, low child, high child; a child
 * c >= 0 is a node, c < 0 is cell -c - 1; node 0 is the root): visiting the far side of every
 * cut first gives a correct back-to-front order from any eye or direction.  (Cells in disjoint
 * balls, the obvious construction, order almost exactly by their centres, so no test could show
 * that a centre sort is wrong on them.)
 */
inline vtkSmartPointer<vtkUnstructuredGrid> RandomConvexCells(int count, unsigned seed)
{
  count = std::max(0, count);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  struct Leaf
  {
    double Bounds[6];
    int Parent; // node whose child this leaf is, -1 for the root
    int Side;   // 0 low, 1 high
  };
  std::vector<std::array<double, 4>> nodes;
  const double side = 1.3 * std::cbrt(std::max(1, count));
  std::vector<Leaf> leaves;
  if (count > 0)
  {
    leaves.push_back({ { 0.0, side, 0.0, side, 0.0, side }, -1, 0 });
  }
  while (static_cast<int>(leaves.size()) < count)
  {
    const std::size_t which =
      static_cast<std::size_t>(unit(random) * static_cast<double>(leaves.size())) % leaves.size();
    const Leaf leaf = leaves[which];
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      if (leaf.Bounds[2 * a + 1] - leaf.Bounds[2 * a] >
        leaf.Bounds[2 * axis + 1] - leaf.Bounds[2 * axis])
      {
        axis = a;
      }
    }
    if (unit(random) < 0.3)
    {
      axis = static_cast<int>(unit(random) * 3.0) % 3; // now and then a long thin box
    }
    const double cut = leaf.Bounds[2 * axis] +
      (0.2 + 0.6 * unit(random)) * (leaf.Bounds[2 * axis + 1] - leaf.Bounds[2 * axis]);
    const int node = static_cast<int>(nodes.size());
    nodes.push_back({ static_cast<double>(axis), cut, 0.0, 0.0 });
    if (leaf.Parent >= 0)
    {
      nodes[leaf.Parent][2 + leaf.Side] = node;
    }
    Leaf low = { { leaf.Bounds[0], leaf.Bounds[1], leaf.Bounds[2], leaf.Bounds[3], leaf.Bounds[4],
                   leaf.Bounds[5] },
      node, 0 };
    Leaf high = low;
    high.Side = 1;
    low.Bounds[2 * axis + 1] = cut;
    high.Bounds[2 * axis] = cut;
    leaves[which] = low;
    leaves.push_back(high);
  }

  // Unit shapes in VTK order with positive volume.
  const std::vector<std::array<double, 3>> tetra = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 },
    { -1, -1, 1 } };
  const std::vector<std::array<double, 3>> hexahedron = { { -1, -1, -1 }, { 1, -1, -1 },
    { 1, 1, -1 }, { -1, 1, -1 }, { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 } };
  std::vector<std::array<double, 3>> wedge;
  for (int layer = 0; layer < 2; ++layer)
  {
    for (int a = 0; a < 3; ++a)
    {
      // Clockwise seen from +z: VTK's wedge ordering (counterclockwise from VTK 9.7).
      const double angle = (WedgeCounterclockwise ? 2.0 : -2.0) * vtkMath::Pi() * a / 3.0;
      wedge.push_back({ std::cos(angle), std::sin(angle), layer ? 1.0 : -1.0 });
    }
  }
  const std::vector<std::array<double, 3>> pyramid = { { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 },
    { -1, 1, -1 }, { 0, 0, 1 } };
  const int types[4] = { VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID };
  const std::vector<std::array<double, 3>>* shapes[4] = { &tetra, &hexahedron, &wedge, &pyramid };

  detail::Builder builder;
  for (std::size_t id = 0; id < leaves.size(); ++id)
  {
    const Leaf& leaf = leaves[id];
    if (leaf.Parent >= 0)
    {
      nodes[leaf.Parent][2 + leaf.Side] = -static_cast<double>(id) - 1.0;
    }
    const int which = static_cast<int>(unit(random) * 4.0) % 4;
    const std::array<double, 9> rotation = detail::RandomRotation(random);
    std::vector<std::array<double, 3>> turned;
    double extent[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (const auto& p : *shapes[which])
    {
      std::array<double, 3> q;
      for (int r = 0; r < 3; ++r)
      {
        q[r] = rotation[3 * r] * p[0] + rotation[3 * r + 1] * p[1] + rotation[3 * r + 2] * p[2];
        extent[2 * r] = std::min(extent[2 * r], q[r]);
        extent[2 * r + 1] = std::max(extent[2 * r + 1], q[r]);
      }
      turned.push_back(q);
    }
    // Positive scales along the axes keep the cell convex and its orientation.
    double scale[3], start[3];
    for (int r = 0; r < 3; ++r)
    {
      const double room = leaf.Bounds[2 * r + 1] - leaf.Bounds[2 * r];
      const double size = (0.6 + 0.35 * unit(random)) * room;
      scale[r] = size / (extent[2 * r + 1] - extent[2 * r]);
      start[r] = leaf.Bounds[2 * r] + (room - size) * (0.05 + 0.9 * unit(random));
    }
    std::vector<vtkIdType> pts;
    for (const auto& q : turned)
    {
      pts.push_back(builder.AddPoint(start[0] + (q[0] - extent[0]) * scale[0],
        start[1] + (q[1] - extent[2]) * scale[1], start[2] + (q[2] - extent[4]) * scale[2]));
    }
    if (types[which] == VTK_TETRA)
    {
      builder.AddTetra(pts[0], pts[1], pts[2], pts[3]);
    }
    else
    {
      builder.AddCell(types[which], static_cast<vtkIdType>(pts.size()), pts.data());
    }
  }
  auto grid = builder.Finish();
  vtkNew<vtkDoubleArray> tree;
  tree->SetName("KdTree");
  tree->SetNumberOfComponents(4);
  for (const auto& node : nodes)
  {
    tree->InsertNextTuple(node.data());
  }
  grid->GetFieldData()->AddArray(tree);
  return grid;
}

/**
 * An n^3 block of unit hexahedra whose faces are slightly non-planar: the interior lattice
 * lines are moved in x and y by up to `amplitude` (per line along z, so that the sides of the
 * cells stay planar and parallel to z) and every point off the top and bottom is moved in z by
 * up to `amplitude`.  The faces across z are therefore non-planar; the block's outside stays a
 * box.  Seen along z the layers are still a correct order (SweepKey).
 */
inline vtkSmartPointer<vtkUnstructuredGrid> NonPlanarHexahedra(int n, double amplitude)
{
  n = std::max(1, n);
  std::mt19937 random(20240611u);
  std::uniform_real_distribution<double> shake(-amplitude, amplitude);
  const int m = n + 1;
  std::vector<double> lineX(static_cast<std::size_t>(m * m));
  std::vector<double> lineY(static_cast<std::size_t>(m * m));
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < m; ++i)
    {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      lineX[i + m * j] = i + (interior ? shake(random) : 0.0);
      lineY[i + m * j] = j + (interior ? shake(random) : 0.0);
    }
  }
  detail::Builder builder;
  builder.HasSweep = true;
  builder.HasIJK = true;
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        const double z = k + (k > 0 && k < n ? shake(random) : 0.0);
        builder.AddPoint(lineX[i + m * j], lineY[i + m * j], z);
      }
    }
  }
  auto lattice = [m](int i, int j, int k) { return static_cast<vtkIdType>(i + m * (j + m * k)); };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType c[8] = { lattice(i, j, k), lattice(i + 1, j, k), lattice(i + 1, j + 1, k),
          lattice(i, j + 1, k), lattice(i, j, k + 1), lattice(i + 1, j, k + 1),
          lattice(i + 1, j + 1, k + 1), lattice(i, j + 1, k + 1) };
        builder.AddCell(VTK_HEXAHEDRON, 8, c, k + 0.5, i, j, k);
      }
    }
  }
  return builder.Finish();
}

/**
 * The paper's Figure 4: three long thin boxes, each along one side of a triangle (circumradius
 * 1, in the plane z = 0) and extended past both corners, rising along its length so that near
 * every corner the end of one stick lies above the start of the next.  Seen from +z each stick
 * is over one and under the other: a cycle, so no order is correct.  With `sticks` > 3 the
 * same around a regular polygon (rise and width in proportion to the side): one cycle of
 * `sticks` cells.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> InterlockingSticks(int sticks = 3)
{
  detail::Builder builder;
  sticks = std::max(3, sticks);
  const double side = 2.0 * std::sin(vtkMath::Pi() / sticks);
  const double extension = 0.25;                     // past each corner, as a fraction of the side
  const double rise = 0.6 / std::sqrt(3.0) * side;   // height gained over one side
  const double width = 0.12 / std::sqrt(3.0) * side; // square cross-section
  std::vector<std::array<double, 2>> corners(sticks);
  for (int c = 0; c < sticks; ++c)
  {
    const double angle = vtkMath::RadiansFromDegrees(90.0 + 360.0 / sticks * c);
    corners[c][0] = std::cos(angle);
    corners[c][1] = std::sin(angle);
  }
  for (int s = 0; s < sticks; ++s)
  {
    const double* from = corners[s].data();
    const double* to = corners[(s + 1) % sticks].data();
    // Edge vectors of the box: along the stick (rising), across it, and up.
    double along[3] = { to[0] - from[0], to[1] - from[1], rise };
    double across[3] = { -(to[1] - from[1]), to[0] - from[0], 0.0 };
    vtkMath::Normalize(across);
    vtkMath::MultiplyScalar(across, width);
    double up[3] = { 0.0, 0.0, width };
    double crossed[3];
    vtkMath::Cross(along, across, crossed);
    if (vtkMath::Dot(crossed, up) < 0.0)
    {
      vtkMath::MultiplyScalar(across, -1.0);
    }
    const double start[3] = { from[0] - extension * along[0], from[1] - extension * along[1],
      -extension * along[2] };
    const double length = 1.0 + 2.0 * extension;
    vtkIdType pts[8];
    const int local[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    for (int c = 0; c < 8; ++c)
    {
      double p[3];
      for (int q = 0; q < 3; ++q)
      {
        p[q] = start[q] + local[c][0] * length * along[q] + (local[c][1] - 0.5) * across[q] +
          (local[c][2] - 0.5) * up[q];
      }
      pts[c] = builder.AddPoint(p[0], p[1], p[2]);
    }
    builder.AddCell(VTK_HEXAHEDRON, 8, pts);
  }
  return builder.Finish();
}

/**
 * Columns of convex polyhedra far larger than the common cells, for cells of any size: each a
 * prism over a regular `sides`-gon (2 sides points, two caps of `sides` vertices, `sides`
 * quadrilaterals), stacked `height` high in each of four columns that share their caps within
 * a column, the columns side by side at different heights so that cells of different columns
 * overlap on screen.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> LargePolyhedra(int sides = 72, int height = 2)
{
  detail::Builder builder;
  const double columns[4][3] = { { 0.0, 0.0, 0.0 }, { 2.3, 0.4, 0.35 }, { 0.5, 2.2, -0.3 },
    { 2.6, 2.5, 0.6 } };
  for (const auto& column : columns)
  {
    std::vector<std::vector<vtkIdType>> rings(height + 1);
    for (int level = 0; level <= height; ++level)
    {
      for (int k = 0; k < sides; ++k)
      {
        const double angle = 2.0 * vtkMath::Pi() * (k) / sides;
        rings[level].push_back(builder.AddPoint(
          column[0] + std::cos(angle), column[1] + std::sin(angle), column[2] + 0.8 * level));
      }
    }
    for (int level = 0; level < height; ++level)
    {
      const std::vector<vtkIdType>& bottom = rings[level];
      const std::vector<vtkIdType>& top = rings[level + 1];
      std::vector<vtkIdType> points(bottom);
      points.insert(points.end(), top.begin(), top.end());
      // Faces outward: the bottom cap clockwise seen from above, the top counterclockwise.
      std::vector<vtkIdType> stream;
      stream.push_back(sides);
      stream.insert(stream.end(), bottom.rbegin(), bottom.rend());
      stream.push_back(sides);
      stream.insert(stream.end(), top.begin(), top.end());
      for (int k = 0; k < sides; ++k)
      {
        const int next = (k + 1) % sides;
        stream.insert(stream.end(), { 4, bottom[k], bottom[next], top[next], top[k] });
      }
      builder.AddPolyhedron(
        static_cast<vtkIdType>(points.size()), points.data(), sides + 2, stream.data());
    }
  }
  return builder.Finish();
}

/**
 * A perspective camera on the +z axis looking down -z at InterlockingSticks().
 */
inline vtkSmartPointer<vtkCamera> InterlockingSticksCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(0.0, 0.0, 6.0);
  camera->SetFocalPoint(0.0, 0.0, 0.3);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(3.0, 9.0);
  return camera;
}
} // namespace nnsscenes

#endif
