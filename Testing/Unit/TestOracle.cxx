// SPDX-License-Identifier: BSD-3-Clause
// The ray-casting ordering oracle (NNSRayOracle.h) and the test scenes (NNSTestScenes.h),
// checked against orders that are correct by construction, their reversals, and VTK's
// approximate vtkCellCenterDepthSort.  Nothing here uses NNSVolume.
#include "NNSRayOracle.h"
#include "NNSTestScenes.h"

#include "vtkCamera.h"
#include "vtkCell3D.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellValidator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace
{
using Grid = vtkSmartPointer<vtkUnstructuredGrid>;
using Order = std::vector<vtkIdType>;

constexpr int Rays = 40;

struct Scene
{
  std::string Name;
  Grid Data;
  bool Planar; // faces planar, so vtkCellValidator applies
};

std::vector<Scene> AllScenes()
{
  const int n = 4;
  return { { "Hexahedra", nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, n), true },
    { "Voxels", nnsscenes::FaceConnectedGrid(VTK_VOXEL, n), true },
    { "Tetrahedra", nnsscenes::FaceConnectedGrid(VTK_TETRA, n), true },
    { "Wedges", nnsscenes::FaceConnectedGrid(VTK_WEDGE, n), true },
    { "Pyramids", nnsscenes::FaceConnectedGrid(VTK_PYRAMID, n), true },
    { "PentagonalPrisms", nnsscenes::FaceConnectedGrid(VTK_PENTAGONAL_PRISM, n), true },
    { "HexagonalPrisms", nnsscenes::FaceConnectedGrid(VTK_HEXAGONAL_PRISM, n), true },
    { "Polyhedra", nnsscenes::FaceConnectedGrid(VTK_POLYHEDRON, n), true },
    { "Cavity", nnsscenes::CavityGrid(5), true }, { "Ring", nnsscenes::RingGrid(4), true },
    { "SlidingInterface", nnsscenes::SlidingInterface(4), true },
    { "RandomConvexCells", nnsscenes::RandomConvexCells(100, 3), true },
    { "NonPlanarHexahedra", nnsscenes::NonPlanarHexahedra(5, 0.02), false },
    { "InterlockingSticks", nnsscenes::InterlockingSticks(), true } };
}

// The cell's faces as VTK defines them (outward), as polygons of point ids.
std::vector<std::vector<vtkIdType>> CellFaces(vtkUnstructuredGrid* grid, vtkIdType cellId)
{
  std::vector<std::vector<vtkIdType>> faces;
  if (grid->GetCellType(cellId) == VTK_POLYHEDRON)
  {
    vtkNew<vtkIdList> streamIds;
    grid->GetFaceStream(cellId, streamIds);
    const vtkIdType* stream = streamIds->GetPointer(0);
    const vtkIdType numFaces = streamIds->GetNumberOfIds() > 0 ? *stream++ : 0;
    for (vtkIdType f = 0; f < numFaces; ++f)
    {
      const vtkIdType count = *stream++;
      faces.emplace_back(stream, stream + count);
      stream += count;
    }
    return faces;
  }
  vtkNew<vtkGenericCell> cell;
  grid->GetCell(cellId, cell);
  auto* cell3D = vtkCell3D::SafeDownCast(cell->GetRepresentativeCell());
  for (int f = 0; cell3D && f < cell3D->GetNumberOfFaces(); ++f)
  {
    const vtkIdType* local = nullptr;
    const vtkIdType count = cell3D->GetFacePoints(f, local);
    std::vector<vtkIdType> face;
    for (vtkIdType a = 0; a < count; ++a)
    {
      face.push_back(cell->GetPointId(static_cast<int>(local[a])));
    }
    if (grid->GetCellType(cellId) == VTK_VOXEL)
    {
      std::swap(face[2], face[3]); // pixel order to a polygon
    }
    faces.push_back(face);
  }
  return faces;
}

// The cell's volume from its faces, by fans from the face and cell centroids.
double SignedVolume(vtkUnstructuredGrid* grid, vtkIdType cellId)
{
  const auto faces = CellFaces(grid, cellId);
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(cellId, ids);
  double c[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType a = 0; a < ids->GetNumberOfIds(); ++a)
  {
    double p[3];
    grid->GetPoint(ids->GetId(a), p);
    vtkMath::Add(c, p, c);
  }
  vtkMath::MultiplyScalar(c, 1.0 / static_cast<double>(ids->GetNumberOfIds()));
  double volume = 0.0;
  for (const auto& face : faces)
  {
    double fc[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType id : face)
    {
      double p[3];
      grid->GetPoint(id, p);
      vtkMath::Add(fc, p, fc);
    }
    vtkMath::MultiplyScalar(fc, 1.0 / static_cast<double>(face.size()));
    for (std::size_t a = 0; a < face.size(); ++a)
    {
      double p[3], q[3], u[3], v[3], w[3], cross[3];
      grid->GetPoint(face[a], p);
      grid->GetPoint(face[(a + 1) % face.size()], q);
      vtkMath::Subtract(p, c, u);
      vtkMath::Subtract(q, c, v);
      vtkMath::Subtract(fc, c, w);
      vtkMath::Cross(v, w, cross);
      volume += vtkMath::Dot(u, cross) / 6.0;
    }
  }
  return volume;
}

std::array<double, 3> SweepAxis(vtkUnstructuredGrid* grid)
{
  std::array<double, 3> axis = { 0.0, 0.0, 1.0 };
  if (auto* array = grid->GetFieldData()->GetArray("SweepAxis"))
  {
    array->GetTuple(0, axis.data());
  }
  return axis;
}

// Cells by increasing SweepKey: correct back to front looking down the sweep axis.
Order SweepOrder(vtkUnstructuredGrid* grid, bool increasing)
{
  vtkDataArray* key = grid->GetCellData()->GetArray("SweepKey");
  Order order(static_cast<std::size_t>(grid->GetNumberOfCells()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [key, increasing](vtkIdType a, vtkIdType b)
    {
      const double ka = key->GetTuple1(a), kb = key->GetTuple1(b);
      return increasing ? ka < kb : ka > kb;
    });
  return order;
}

Order Reversed(Order order)
{
  std::reverse(order.begin(), order.end());
  return order;
}

vtkSmartPointer<vtkCamera> ParallelCamera(vtkUnstructuredGrid* grid, const double projection[3])
{
  double bounds[6], centre[3];
  grid->GetBounds(bounds);
  grid->GetCenter(centre);
  const double size = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  double d[3] = { projection[0], projection[1], projection[2] };
  vtkMath::Normalize(d);
  double up[3], other[3];
  vtkMath::Perpendiculars(d, up, other, 0.3);
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - size * d[0], centre[1] - size * d[1], centre[2] - size * d[2]);
  camera->SetViewUp(up);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(size / 2);
  camera->SetClippingRange(0.01 * size, 3 * size);
  return camera;
}

vtkSmartPointer<vtkCamera> PerspectiveCamera(const double eye[3], const double focal[3])
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(eye);
  camera->SetFocalPoint(focal);
  double d[3], up[3], other[3];
  vtkMath::Subtract(focal, eye, d);
  vtkMath::Normalize(d);
  vtkMath::Perpendiculars(d, up, other, 0.7);
  camera->SetViewUp(up);
  camera->SetViewAngle(60);
  return camera;
}

/**
 * For cells of an axis-aligned rectilinear lattice (voxels, the cavity, one block of the
 * sliding interface): the correct back-to-front order of `cells` for a perspective eye (or a
 * parallel direction of projection), lexicographic in the index distances from the eye.
 */
Order LatticeOrder(
  vtkUnstructuredGrid* grid, const Order& cells, const double* eye, const double* projection)
{
  vtkDataArray* ijk = grid->GetCellData()->GetArray("IJK");
  std::array<std::vector<double>, 3> lines;
  for (vtkIdType id : cells)
  {
    double b[6], index[3];
    grid->GetCell(id)->GetBounds(b);
    ijk->GetTuple(id, index);
    for (int a = 0; a < 3; ++a)
    {
      const auto i = static_cast<std::size_t>(index[a]);
      lines[a].resize(std::max(lines[a].size(), i + 2), 0.0);
      lines[a][i] = b[2 * a];
      lines[a][i + 1] = b[2 * a + 1];
    }
  }
  int eyeIndex[3] = { 0, 0, 0 };
  for (int a = 0; eye && a < 3; ++a)
  {
    const auto& l = lines[a];
    eyeIndex[a] = -1;
    for (std::size_t i = 0; i < l.size(); ++i)
    {
      if (eye[a] >= l[i])
      {
        eyeIndex[a] = static_cast<int>(i);
      }
    }
  }
  auto key = [&](vtkIdType id)
  {
    double index[3];
    ijk->GetTuple(id, index);
    std::array<double, 3> k;
    for (int a = 0; a < 3; ++a)
    {
      k[a] = eye ? std::fabs(index[a] - eyeIndex[a])
                 : (projection[a] > 0 ? index[a] : (projection[a] < 0 ? -index[a] : 0.0));
    }
    return k;
  };
  Order order = cells;
  std::stable_sort(
    order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return key(a) > key(b); });
  return order;
}

/**
 * RandomConvexCells' cells in k-d tree order: at every cut the side away from the eye (or,
 * for a parallel direction of projection, the side it points to) first.
 */
Order KdTreeOrder(vtkUnstructuredGrid* grid, const double* eye, const double* projection)
{
  vtkDataArray* tree = grid->GetFieldData()->GetArray("KdTree");
  Order order;
  std::function<void(double)> visit = [&](double child)
  {
    if (child < 0)
    {
      order.push_back(static_cast<vtkIdType>(-child - 1));
      return;
    }
    double node[4];
    tree->GetTuple(static_cast<vtkIdType>(child), node);
    const int axis = static_cast<int>(node[0]);
    const bool highIsFar = eye ? eye[axis] < node[1] : projection[axis] > 0.0;
    visit(highIsFar ? node[3] : node[2]);
    visit(highIsFar ? node[2] : node[3]);
  };
  visit(tree->GetNumberOfTuples() > 0 ? 0.0 : -1.0);
  return order;
}

Order AllCells(vtkUnstructuredGrid* grid)
{
  Order order(static_cast<std::size_t>(grid->GetNumberOfCells()));
  std::iota(order.begin(), order.end(), 0);
  return order;
}

Order CellCenterDepthOrder(vtkUnstructuredGrid* grid, vtkCamera* camera)
{
  vtkNew<vtkCellCenterDepthSort> sort;
  vtkNew<vtkMatrix4x4> identity;
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->SetModelTransform(identity);
  sort->SetDirectionToBackToFront();
  Order order;
  sort->InitTraversal();
  for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      order.push_back(ids->GetValue(i));
    }
  }
  return order;
}

// A correct order has no violations; its reverse breaks every pair the rays saw.
void ExpectCorrectAndReversed(
  vtkUnstructuredGrid* grid, vtkCamera* camera, const Order& order, const std::string& what)
{
  SCOPED_TRACE(what);
  const auto good = nnsoracle::CountViolations(grid, camera, nullptr, order, Rays, Rays);
  EXPECT_EQ(good.Violations, 0);
  EXPECT_GT(good.PairsChecked, 0);
  EXPECT_EQ(good.RaysCast, Rays * Rays);
  if (!good.Examples.empty())
  {
    std::cout << what << ": first violation " << good.Examples[0].first << " in front of "
              << good.Examples[0].second << "\n";
  }
  const auto bad = nnsoracle::CountViolations(grid, camera, nullptr, Reversed(order), Rays, Rays);
  EXPECT_EQ(bad.PairsChecked, good.PairsChecked);
  EXPECT_EQ(bad.Violations, bad.PairsChecked);
  EXPECT_FALSE(bad.Examples.empty());
}
} // namespace

TEST(Scenes, CellsHavePositiveVolume)
{
  for (const Scene& scene : AllScenes())
  {
    SCOPED_TRACE(scene.Name);
    vtkUnstructuredGrid* grid = scene.Data;
    std::cout << scene.Name << ": " << grid->GetNumberOfCells() << " cells, "
              << grid->GetNumberOfPoints() << " points\n";
    ASSERT_GT(grid->GetNumberOfCells(), 0);
    ASSERT_NE(grid->GetPointData()->GetArray("Scalar"), nullptr);
    EXPECT_EQ(
      grid->GetPointData()->GetArray("Scalar")->GetNumberOfTuples(), grid->GetNumberOfPoints());
    int negative = 0, invalid = 0;
    vtkNew<vtkGenericCell> cell;
    for (vtkIdType id = 0; id < grid->GetNumberOfCells(); ++id)
    {
      negative += SignedVolume(grid, id) > 1e-9 ? 0 : 1;
      grid->GetCell(id, cell);
      // vtkCellValidator reports intersecting edges for any voxel whose point ids are not
      // 0..7 (VTK 9.2), so voxels are left to the volume check.
      if (scene.Planar && grid->GetCellType(id) != VTK_VOXEL &&
        vtkCellValidator::Check(cell, 1e-6) != vtkCellValidator::State::Valid)
      {
        ++invalid;
      }
    }
    EXPECT_EQ(negative, 0);
    EXPECT_EQ(invalid, 0);
  }
}

// The signed volume check can fail: a hexahedron with its layers swapped is inside out.
TEST(Scenes, SignedVolumeSeesInsideOutCells)
{
  auto grid = nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, 1);
  EXPECT_GT(SignedVolume(grid, 0), 0.0);
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(0, ids);
  vtkIdType flipped[8];
  for (int a = 0; a < 8; ++a)
  {
    flipped[a] = ids->GetId((a + 4) % 8);
  }
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, flipped);
  EXPECT_LT(SignedVolume(grid, 1), 0.0);
}

// Neighbouring cells of the face-connected grids share whole faces: a face that only one cell
// has lies on the outside of the block.
TEST(Scenes, FaceConnectedGridsAreConforming)
{
  const int n = 3;
  for (int type : { VTK_HEXAHEDRON, VTK_VOXEL, VTK_POLYHEDRON, VTK_TETRA, VTK_WEDGE, VTK_PYRAMID,
         VTK_PENTAGONAL_PRISM, VTK_HEXAGONAL_PRISM })
  {
    SCOPED_TRACE(type);
    Grid grid = nnsscenes::FaceConnectedGrid(type, n);
    std::map<std::vector<vtkIdType>, int> uses;
    for (vtkIdType id = 0; id < grid->GetNumberOfCells(); ++id)
    {
      for (auto face : CellFaces(grid, id))
      {
        std::sort(face.begin(), face.end());
        ++uses[face];
      }
    }
    long long once = 0, more = 0;
    for (const auto& use : uses)
    {
      once += use.second == 1 ? 1 : 0;
      more += use.second > 2 ? 1 : 0;
    }
    EXPECT_EQ(more, 0);
    long long outside = 6 * n * n; // faces of the hexahedra on the outside
    if (type == VTK_TETRA)
    {
      outside *= 2;
    }
    else if (type == VTK_WEDGE)
    {
      outside = 8 * n * n; // top and bottom cut in two
    }
    else if (type == VTK_PENTAGONAL_PRISM || type == VTK_HEXAGONAL_PRISM)
    {
      // Top and bottom of every column, and the sides along the tiling's boundary edges.
      std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
      long long columns = 0;
      vtkDataArray* ijk = grid->GetCellData()->GetArray("IJK");
      for (vtkIdType id = 0; id < grid->GetNumberOfCells(); ++id)
      {
        if (ijk->GetComponent(id, 2) != 0)
        {
          continue;
        }
        ++columns;
        vtkNew<vtkIdList> ids;
        grid->GetCellPoints(id, ids);
        const vtkIdType half = ids->GetNumberOfIds() / 2;
        for (vtkIdType a = 0; a < half; ++a)
        {
          const vtkIdType p = ids->GetId(a), q = ids->GetId((a + 1) % half);
          ++edges[{ std::min(p, q), std::max(p, q) }];
        }
      }
      long long boundary = 0;
      for (const auto& edge : edges)
      {
        boundary += edge.second == 1 ? 1 : 0;
      }
      outside = 2 * columns + n * boundary;
    }
    EXPECT_EQ(once, outside);
  }
}

// Non-planarity of a face: the largest distance of its points from its Newell plane.
double LargestNonPlanarity(vtkUnstructuredGrid* grid)
{
  double largest = 0.0;
  for (vtkIdType id = 0; id < grid->GetNumberOfCells(); ++id)
  {
    for (const auto& face : CellFaces(grid, id))
    {
      double normal[3] = { 0.0, 0.0, 0.0 }, centre[3] = { 0.0, 0.0, 0.0 };
      for (std::size_t a = 0; a < face.size(); ++a)
      {
        double p[3], q[3];
        grid->GetPoint(face[a], p);
        grid->GetPoint(face[(a + 1) % face.size()], q);
        normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
        normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
        normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
        vtkMath::Add(centre, p, centre);
      }
      vtkMath::MultiplyScalar(centre, 1.0 / static_cast<double>(face.size()));
      vtkMath::Normalize(normal);
      for (vtkIdType point : face)
      {
        double p[3], v[3];
        grid->GetPoint(point, p);
        vtkMath::Subtract(p, centre, v);
        largest = std::max(largest, std::fabs(vtkMath::Dot(v, normal)));
      }
    }
  }
  return largest;
}

TEST(Scenes, NonPlanarHexahedraHaveNonPlanarFaces)
{
  EXPECT_GT(LargestNonPlanarity(nnsscenes::NonPlanarHexahedra(4, 0.02)), 0.005);
  EXPECT_LT(LargestNonPlanarity(nnsscenes::NonPlanarHexahedra(4, 0.0)), 1e-12);
  EXPECT_LT(LargestNonPlanarity(nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, 3)), 1e-9);
}

// Layered scenes seen along their sweep axis: the layers are a correct order both ways.
TEST(Oracle, SweepOrdersAreCorrect)
{
  for (const Scene& scene : AllScenes())
  {
    vtkUnstructuredGrid* grid = scene.Data;
    if (!grid->GetCellData()->GetArray("SweepKey"))
    {
      continue;
    }
    const std::array<double, 3> axis = SweepAxis(grid);
    const double down[3] = { -axis[0], -axis[1], -axis[2] };
    ExpectCorrectAndReversed(
      grid, ParallelCamera(grid, down), SweepOrder(grid, true), scene.Name + " looking down");
    ExpectCorrectAndReversed(
      grid, ParallelCamera(grid, axis.data()), SweepOrder(grid, false), scene.Name + " looking up");
  }
}

// Axis-aligned lattices from any direction, perspective (eye outside, above, and inside the
// cavity, where the window falls back to the view angle) and parallel.
TEST(Oracle, LatticeOrdersAreCorrect)
{
  const std::array<double, 3> eyes[] = { { 11.0, -7.0, 13.0 }, { 2.3, 1.9, 9.0 },
    { -6.0, 2.2, -3.0 }, { 2.4, 2.6, 2.3 } };
  const std::array<double, 3> directions[] = { { -0.3, 0.5, -1.0 }, { 1.0, 0.2, 0.1 } };
  for (const char* name : { "Voxels", "Cavity" })
  {
    Grid grid = std::string(name) == "Voxels" ? nnsscenes::FaceConnectedGrid(VTK_VOXEL, 4)
                                              : nnsscenes::CavityGrid(5);
    double centre[3];
    grid->GetCenter(centre);
    for (const auto& eye : eyes)
    {
      ExpectCorrectAndReversed(grid, PerspectiveCamera(eye.data(), centre),
        LatticeOrder(grid, AllCells(grid), eye.data(), nullptr),
        std::string(name) + " perspective from " + std::to_string(eye[0]));
    }
    for (const auto& d : directions)
    {
      ExpectCorrectAndReversed(grid, ParallelCamera(grid, d.data()),
        LatticeOrder(grid, AllCells(grid), nullptr, d.data()),
        std::string(name) + " parallel along " + std::to_string(d[0]));
    }
  }
}

// The sliding interface: the block beyond the plane z = 0 first, each block as a lattice.
TEST(Oracle, SlidingInterfaceOrdersAreCorrect)
{
  Grid grid = nnsscenes::SlidingInterface(4);
  vtkDataArray* block = grid->GetCellData()->GetArray("Block");
  Order lower, upper;
  for (vtkIdType id = 0; id < grid->GetNumberOfCells(); ++id)
  {
    (block->GetTuple1(id) == 0 ? lower : upper).push_back(id);
  }
  auto join = [](Order a, const Order& b)
  {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const double focal[3] = { 0.5, 0.5, 0.0 };
  const double above[3] = { 1.9, -0.7, 2.5 };
  const double below[3] = { 0.4, 0.45, -3.0 };
  ExpectCorrectAndReversed(grid, PerspectiveCamera(above, focal),
    join(LatticeOrder(grid, lower, above, nullptr), LatticeOrder(grid, upper, above, nullptr)),
    "from above");
  ExpectCorrectAndReversed(grid, PerspectiveCamera(below, focal),
    join(LatticeOrder(grid, upper, below, nullptr), LatticeOrder(grid, lower, below, nullptr)),
    "from below");
  const double oblique[3] = { 1.0, 0.6, -0.25 };
  ExpectCorrectAndReversed(grid, ParallelCamera(grid, oblique),
    join(LatticeOrder(grid, lower, nullptr, oblique), LatticeOrder(grid, upper, nullptr, oblique)),
    "parallel, oblique");
}

// Random cells in the boxes of a k-d tree: the far side of every cut first.
TEST(Oracle, RandomCellsOrdersAreCorrect)
{
  Grid grid = nnsscenes::RandomConvexCells(100, 3);
  ASSERT_EQ(grid->GetNumberOfCells(), 100);
  double bounds[6], centre[3];
  grid->GetBounds(bounds);
  grid->GetCenter(centre);
  const double directions[2][3] = { { 0.3, -0.4, -0.8 }, { -1.0, 0.6, 0.25 } };
  for (const auto& d : directions)
  {
    ExpectCorrectAndReversed(grid, ParallelCamera(grid, d), KdTreeOrder(grid, nullptr, d),
      "parallel along " + std::to_string(d[0]));
  }
  const double eyes[3][3] = { { bounds[1] + 3.0, bounds[2] - 4.0, bounds[5] + 2.0 },
    { bounds[0] - 1.0, centre[1], centre[2] + 0.5 }, { centre[0], centre[1], centre[2] } };
  for (const auto& eye : eyes)
  {
    const double focal[3] = { centre[0] + 1.0, centre[1] + 0.5, centre[2] - 0.3 };
    ExpectCorrectAndReversed(grid, PerspectiveCamera(eye, focal), KdTreeOrder(grid, eye, nullptr),
      "perspective from " + std::to_string(eye[0]));
  }
}

// The sticks of Figure 4 are a cycle: every order breaks at least one of the three pairs.
TEST(Oracle, InterlockingSticksHaveNoCorrectOrder)
{
  Grid grid = nnsscenes::InterlockingSticks();
  auto perspective = nnsscenes::InterlockingSticksCamera();
  const double down[3] = { 0.0, 0.0, -1.0 };
  auto parallel = ParallelCamera(grid, down);
  // Stick s lies over stick s + 1, so back to front wants 1 before 0, 2 before 1 and 0 before
  // 2: each rotation of (2, 1, 0) breaks only the pair that closes the cycle, each rotation of
  // (0, 1, 2) breaks the other two.
  Order order = { 0, 1, 2 };
  do
  {
    const bool once =
      order == Order{ 2, 1, 0 } || order == Order{ 0, 2, 1 } || order == Order{ 1, 0, 2 };
    for (vtkCamera* camera : { perspective.Get(), parallel.Get() })
    {
      const auto result = nnsoracle::CountViolations(grid, camera, nullptr, order, 64, 64);
      EXPECT_EQ(result.PairsChecked, 3);
      EXPECT_EQ(result.Violations, once ? 1 : 2);
    }
  } while (std::next_permutation(order.begin(), order.end()));
}

// A cell drawn too early, and cells left out, are caught one by one.
TEST(Oracle, FindsSingleMistakes)
{
  const int n = 4;
  Grid grid = nnsscenes::FaceConnectedGrid(VTK_VOXEL, n);
  const double down[3] = { 0.0, 0.0, -1.0 };
  auto camera = ParallelCamera(grid, down);
  Order order = SweepOrder(grid, true);
  // The top cell of column (0, 0) drawn first lies in front of the n - 1 cells below it.
  const vtkIdType top = n * n * (n - 1);
  Order early = order;
  early.erase(std::find(early.begin(), early.end(), top));
  early.insert(early.begin(), top);
  auto result = nnsoracle::CountViolations(grid, camera, nullptr, early, Rays, Rays);
  EXPECT_EQ(result.Violations, n - 1);
  ASSERT_FALSE(result.Examples.empty());
  EXPECT_EQ(result.Examples[0].first, top);

  Order missing = order;
  missing.erase(missing.begin() + 5, missing.begin() + 8);
  result = nnsoracle::CountViolations(grid, camera, nullptr, missing, Rays, Rays);
  EXPECT_EQ(result.Violations, 3);
  ASSERT_EQ(result.Examples.size(), 3u);
  EXPECT_EQ(result.Examples[0].second, -1);
}

// The model matrix moves the cells before the rays see them.
TEST(Oracle, AppliesTheModelMatrix)
{
  Grid grid = nnsscenes::FaceConnectedGrid(VTK_VOXEL, 4);
  const double down[3] = { 0.0, 0.0, -1.0 };
  auto camera = ParallelCamera(grid, down);
  const Order order = SweepOrder(grid, true);
  vtkNew<vtkTransform> shift;
  shift->Translate(3.0, -1.0, 2.0);
  auto result = nnsoracle::CountViolations(grid, camera, shift->GetMatrix(), order, Rays, Rays);
  EXPECT_EQ(result.Violations, 0);
  EXPECT_GT(result.PairsChecked, 0);
  vtkNew<vtkTransform> halfTurn;
  halfTurn->RotateX(180.0);
  result = nnsoracle::CountViolations(grid, camera, halfTurn->GetMatrix(), order, Rays, Rays);
  EXPECT_GT(result.PairsChecked, 0);
  EXPECT_EQ(result.Violations, result.PairsChecked);
}

// Cells with non-planar faces that share only an edge do not lie behind one another: from
// +x, hexahedron (4, 0, 1) is in front of (3, 0, 2) only along rays through the edge they share.
// (Planes through the non-planar faces would overlap there and relate them.)
TEST(Oracle, NonPlanarEdgeNeighboursAreUnrelated)
{
  const int n = 5;
  Grid grid = nnsscenes::NonPlanarHexahedra(n, 0.02);
  vtkNew<vtkUnstructuredGrid> pair;
  pair->SetPoints(grid->GetPoints());
  for (const vtkIdType id : { 4 + n * n * 1, 3 + n * n * 2 })
  {
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(id, ids);
    pair->InsertNextCell(VTK_HEXAHEDRON, ids);
  }
  const double eye[3] = { 15.5, 2.5, 2.5 };
  const double focal[3] = { 2.5, 2.5, 2.5 };
  auto camera = PerspectiveCamera(eye, focal);
  auto result = nnsoracle::CountViolations(pair, camera, nullptr, { 0, 1 }, 400, 400);
  EXPECT_EQ(result.PairsChecked, 0);
  // From below on the same side, rays do pass through the one and then the other.
  const double below[3] = { 14.0, -0.4, -2.4 };
  camera = PerspectiveCamera(below, focal);
  result = nnsoracle::CountViolations(pair, camera, nullptr, { 0, 1 }, 400, 400);
  EXPECT_EQ(result.PairsChecked, 1);
  EXPECT_EQ(result.Violations, 1);
}

// Interpenetrating cells have no order: the oracle checks neither way round.
TEST(Oracle, IgnoresOverlappingCells)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  const double corners[3][3] = { { 0.0, 0.0, 0.0 }, { 0.5, 0.5, 0.5 }, { 0.0, 0.0, -3.0 } };
  for (const auto& corner : corners)
  {
    vtkIdType ids[8];
    const int local[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    for (int a = 0; a < 8; ++a)
    {
      ids[a] = points->InsertNextPoint(
        corner[0] + local[a][0], corner[1] + local[a][1], corner[2] + local[a][2]);
    }
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  grid->SetPoints(points);
  const double down[3] = { 0.0, 0.0, -1.0 };
  auto camera = ParallelCamera(grid, down);
  for (const Order& order : { Order{ 2, 0, 1 }, Order{ 2, 1, 0 } })
  {
    const auto result = nnsoracle::CountViolations(grid, camera, nullptr, order, Rays, Rays);
    EXPECT_EQ(result.PairsChecked, 2); // (0, 2) and (1, 2), not (0, 1)
    EXPECT_EQ(result.Violations, 0);
  }
  const auto wrong = nnsoracle::CountViolations(grid, camera, nullptr, { 0, 1, 2 }, Rays, Rays);
  EXPECT_EQ(wrong.Violations, 2);
}

// Bad input gives empty or partial answers, never a crash.
TEST(Oracle, SurvivesBadInput)
{
  Grid grid = nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, 2);
  const std::array<double, 3> axis = SweepAxis(grid);
  const double down[3] = { -axis[0], -axis[1], -axis[2] };
  auto camera = ParallelCamera(grid, down);
  const Order order = SweepOrder(grid, true);
  EXPECT_EQ(nnsoracle::CountViolations(nullptr, camera, nullptr, order, 8, 8).RaysCast, 0);
  EXPECT_EQ(nnsoracle::CountViolations(grid, nullptr, nullptr, order, 8, 8).RaysCast, 0);
  EXPECT_EQ(nnsoracle::CountViolations(grid, camera, nullptr, order, 0, 8).RaysCast, 0);
  vtkNew<vtkUnstructuredGrid> empty;
  EXPECT_EQ(nnsoracle::CountViolations(empty, camera, nullptr, {}, 8, 8).Violations, 0);

  // A camera with no direction.
  vtkNew<vtkCamera> blind;
  blind->SetPosition(1, 1, 1);
  blind->SetFocalPoint(1, 1, 1);
  EXPECT_EQ(nnsoracle::CountViolations(grid, blind, nullptr, order, 8, 8).Violations, 0);

  // Degenerate and foreign cells are ignored; bad ids in the order are ignored.
  Grid junk = nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, 2);
  const vtkIdType flat[8] = { 0, 1, 4, 3, 0, 1, 4, 3 };
  junk->InsertNextCell(VTK_HEXAHEDRON, 8, flat);
  const vtkIdType collapsed[4] = { 0, 0, 0, 1 };
  junk->InsertNextCell(VTK_TETRA, 4, collapsed);
  const vtkIdType triangle[3] = { 0, 1, 4 };
  junk->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  const vtkIdType outOfRange[4] = { 0, 1, 4, 999 };
  junk->InsertNextCell(VTK_TETRA, 4, outOfRange);
  const vtkIdType shortHex[5] = { 0, 1, 4, 3, 9 };
  junk->InsertNextCell(VTK_HEXAHEDRON, 5, shortHex);
  Order withJunk = SweepOrder(grid, true);
  withJunk.push_back(-5);
  withJunk.push_back(1000);
  withJunk.push_back(0);
  const auto result = nnsoracle::CountViolations(junk, camera, nullptr, withJunk, 16, 16);
  EXPECT_EQ(result.Violations, 0);
  EXPECT_GT(result.PairsChecked, 0);

  // A model matrix that flattens everything.
  vtkNew<vtkMatrix4x4> flatten;
  flatten->SetElement(2, 2, 0.0);
  EXPECT_EQ(nnsoracle::CountViolations(grid, camera, flatten, order, 8, 8).PairsChecked, 0);
}

// VTK's cell-centre sort is only approximate: the oracle must catch it on the scenes built to
// break it.  The counts are printed for the record.
TEST(Oracle, CatchesCellCenterDepthSort)
{
  struct View
  {
    std::string Name;
    vtkSmartPointer<vtkCamera> Camera;
  };
  long long sliding = 0, random = 0, sticks = 0;
  for (const Scene& scene : AllScenes())
  {
    vtkUnstructuredGrid* grid = scene.Data;
    double bounds[6], centre[3];
    grid->GetBounds(bounds);
    grid->GetCenter(centre);
    const double size = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    const double oblique[3] = { 1.0, 0.6, -0.25 };
    const double steep[3] = { 0.3, -0.4, -0.8 };
    const double near[3] = { centre[0] + 0.6 * size, centre[1] - 0.5 * size,
      centre[2] + 0.7 * size };
    const double close[3] = { centre[0] + 0.5 * size, centre[1] - 0.4 * size,
      centre[2] + 0.3 * size };
    std::vector<View> views = { { "parallel oblique", ParallelCamera(grid, oblique) },
      { "parallel steep", ParallelCamera(grid, steep) },
      { "perspective near", PerspectiveCamera(near, centre) },
      { "perspective close", PerspectiveCamera(close, centre) } };
    if (scene.Name == "InterlockingSticks")
    {
      views.push_back({ "sticks camera", nnsscenes::InterlockingSticksCamera() });
    }
    for (const View& view : views)
    {
      const Order order = CellCenterDepthOrder(grid, view.Camera);
      ASSERT_EQ(order.size(), static_cast<std::size_t>(grid->GetNumberOfCells()));
      const auto result = nnsoracle::CountViolations(grid, view.Camera, nullptr, order, Rays, Rays);
      std::cout << "vtkCellCenterDepthSort on " << scene.Name << ", " << view.Name << ": "
                << result.Violations << " of " << result.PairsChecked << " pairs\n";
      if (scene.Name == "SlidingInterface")
      {
        sliding = std::max(sliding, result.Violations);
      }
      else if (scene.Name == "RandomConvexCells")
      {
        random = std::max(random, result.Violations);
      }
      else if (scene.Name == "InterlockingSticks")
      {
        sticks = std::max(sticks, result.Violations);
      }
    }
  }
  EXPECT_GT(sliding, 0);
  EXPECT_GT(random, 0);
  EXPECT_GT(sticks, 0);
}
