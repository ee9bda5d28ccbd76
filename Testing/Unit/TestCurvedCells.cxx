// SPDX-License-Identifier: BSD-3-Clause
// Curved cells subdivided into linear ones (Rendering/vtkNNSCurvedCells.h), without a window:
// every family keeps its volume, straight cells with a linear field stay whole, bent cells
// converge to their isoparametric volume, neighbours share the points of their faces, folded
// cells are counted, bad cells are named and left out.
#include "vtkNNSCurvedCells.h"

#include "NNSCurvedGrids.h"

#include "vtkCellData.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace
{
// Every non-linear 3-D type this VTK can make (Lagrange and Bézier at order 3).
const int CurvedTypes[] = { VTK_QUADRATIC_TETRA, VTK_QUADRATIC_HEXAHEDRON, VTK_QUADRATIC_WEDGE,
  VTK_QUADRATIC_PYRAMID, VTK_TRIQUADRATIC_HEXAHEDRON, VTK_QUADRATIC_LINEAR_WEDGE,
  VTK_BIQUADRATIC_QUADRATIC_WEDGE, VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON, VTK_TRIQUADRATIC_PYRAMID,
  VTK_LAGRANGE_TETRAHEDRON, VTK_LAGRANGE_HEXAHEDRON, VTK_LAGRANGE_WEDGE, VTK_BEZIER_TETRAHEDRON,
  VTK_BEZIER_HEXAHEDRON, VTK_BEZIER_WEDGE };

// The volume of a linear grid's cells and the smallest of its tetrahedra (split as
// vtkDataSetTriangleFilter splits them).
void Volumes(vtkUnstructuredGrid* grid, double& total, double& smallest)
{
  vtkNew<vtkDataSetTriangleFilter> split;
  split->SetInputData(grid);
  split->Update();
  vtkUnstructuredGrid* tets = split->GetOutput();
  total = 0.0;
  smallest = std::numeric_limits<double>::max();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    tets->GetCellPoints(c, ids);
    double p[4][3], a[3], b[3], d[3];
    for (int v = 0; v < 4; ++v)
    {
      tets->GetPoint(ids->GetId(v), p[v]);
    }
    vtkMath::Subtract(p[1], p[0], a);
    vtkMath::Subtract(p[2], p[0], b);
    vtkMath::Subtract(p[3], p[0], d);
    const double volume = std::abs(vtkMath::Determinant3x3(a, b, d)) / 6.0;
    total += volume;
    smallest = std::min(smallest, volume);
  }
}

// The points that some cell uses (the input's mid-edge nodes are carried but unused).
std::vector<char> UsedPointMask(vtkUnstructuredGrid* grid)
{
  std::vector<char> used(grid->GetNumberOfPoints(), 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      used[ids->GetId(i)] = 1;
    }
  }
  return used;
}

// Used points of grid closer than `distance` to another one.
vtkIdType CoincidentPoints(vtkUnstructuredGrid* grid, double distance)
{
  const std::vector<char> used = UsedPointMask(grid);
  std::vector<std::array<double, 3>> points;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    if (used[i])
    {
      points.emplace_back();
      grid->GetPoint(i, points.back().data());
    }
  }
  std::sort(points.begin(), points.end());
  vtkIdType count = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    for (std::size_t j = i + 1; j < points.size() && points[j][0] - points[i][0] < distance; ++j)
    {
      count +=
        vtkMath::Distance2BetweenPoints(points[i].data(), points[j].data()) < distance * distance;
    }
  }
  return count;
}
}

TEST(CurvedCells, StraightCellsStayWholeAndKeepTheirVolume)
{
  for (const int type : CurvedTypes)
  {
    SCOPED_TRACE(type);
    vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(type, 2, 3, 0.0);
    nnsvolume::CurvedCells curved;
    curved.Build(grid, nullptr, 0, 0.01);
    EXPECT_EQ(curved.GetNumberOfCurvedCells(), grid->GetNumberOfCells());
    EXPECT_EQ(curved.GetSkipReason(), "");
    EXPECT_EQ(curved.GetNumberOfFoldedCells(), 0);
    double volume = 0, smallest = 0;
    Volumes(curved.GetOutput(), volume, smallest);
    EXPECT_NEAR(volume, 1.0, 1e-9);
    EXPECT_GT(smallest, 1e-6);
    // An affine map needs no subdivision (the triquadratic pyramid's map of a straight
    // pyramid is not affine along its axis).
    if (type != VTK_TRIQUADRATIC_PYRAMID)
    {
      EXPECT_EQ(curved.GetNumberOfPieces(), grid->GetNumberOfCells());
    }
  }
}

TEST(CurvedCells, BentCellsConvergeToTheirVolume)
{
  for (const int type : CurvedTypes)
  {
    SCOPED_TRACE(type);
    vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(type, 2);
    double coarse = 0, fine = 0, smallest = 0;
    nnsvolume::CurvedCells curved;
    curved.Build(grid, grid->GetPointData()->GetScalars(), 0, 1e-4);
    Volumes(curved.GetOutput(), fine, smallest);
    EXPECT_GT(smallest, 0.0);
    const vtkIdType finest = curved.GetNumberOfPieces();
    EXPECT_EQ(curved.GetLevel(), nnsvolume::CurvedCells::MaximumLevel);
    curved.Build(grid, grid->GetPointData()->GetScalars(), 0, 0.05);
    Volumes(curved.GetOutput(), coarse, smallest);
    EXPECT_GT(finest, curved.GetNumberOfPieces());
    EXPECT_GT(curved.GetNumberOfPieces(), grid->GetNumberOfCells());
    // One level for every cell: n^3 pieces of each (a wedge's pieces, a pyramid's 2 n^3
    // tetrahedra (the triquadratic) or n^3 hexahedra and pyramids).
    const vtkIdType cube = curved.GetLevel() * curved.GetLevel() * curved.GetLevel();
    const vtkIdType perCell = type == VTK_TRIQUADRATIC_PYRAMID ? 2 * cube : cube;
    EXPECT_EQ(curved.GetNumberOfPieces(), perCell * grid->GetNumberOfCells());
    // The quarter annulus of radii 1 and 2 under a height of 1 + 0.2 u, 3 pi / 4 (1 + 0.2 * 5 /
    // 9), within the polynomial maps' own error.
    // (A Bézier cell's nodes are control points, off the annulus.)
    if (type < VTK_BEZIER_CURVE)
    {
      EXPECT_NEAR(fine, 0.75 * vtkMath::Pi() * (1.0 + 0.2 * 5.0 / 9.0), 0.02);
    }
    EXPECT_NEAR(coarse, fine, 0.03 * fine);
  }
}

TEST(CurvedCells, NeighboursShareTheirFacesPoints)
{
  for (const int type : { VTK_QUADRATIC_HEXAHEDRON, VTK_QUADRATIC_TETRA, VTK_LAGRANGE_WEDGE,
         VTK_QUADRATIC_PYRAMID, VTK_TRIQUADRATIC_PYRAMID })
  {
    SCOPED_TRACE(type);
    vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(type, 2);
    nnsvolume::CurvedCells curved;
    curved.Build(grid, grid->GetPointData()->GetScalars(), 0, 0.002);
    EXPECT_GT(curved.GetNumberOfPieces(), 8 * grid->GetNumberOfCells());
    EXPECT_EQ(CoincidentPoints(curved.GetOutput(), 1e-9), 0);
  }
}

TEST(CurvedCells, PointDataAndCellDataFollow)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(VTK_LAGRANGE_HEXAHEDRON, 1, 3);
  vtkNew<vtkIntArray> part;
  part->SetName("part");
  part->InsertNextValue(7);
  grid->GetCellData()->AddArray(part);
  nnsvolume::CurvedCells curved;
  curved.Build(grid, grid->GetPointData()->GetScalars(), 0, 0.001);
  vtkUnstructuredGrid* out = curved.GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 1);
  auto* parts = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("part"));
  ASSERT_NE(parts, nullptr);
  EXPECT_EQ(parts->GetValueRange()[0], 7);
  EXPECT_EQ(parts->GetValueRange()[1], 7);
  // The interpolated scalar is the cubic field's: within the tolerance of the function the
  // nodes sample, at every lattice point.
  vtkDataArray* field = out->GetPointData()->GetScalars();
  ASSERT_NE(field, nullptr);
  EXPECT_STREQ(field->GetName(), "field");
  double worst = 0;
  for (vtkIdType i = grid->GetNumberOfPoints(); i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const double radius = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    const double u = radius - 1.0, v = std::atan2(p[1], p[0]) / (vtkMath::Pi() / 2);
    const double w = p[2] / (1.0 + 0.2 * u);
    worst = std::max(worst, std::abs(field->GetComponent(i, 0) - nnstest::CurvedField(u, v, w)));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(CurvedCells, FoldedCellsAreCountedAndDrawn)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid =
    nnstest::CurvedGrid(VTK_QUADRATIC_HEXAHEDRON, 1, 2, 0);
  // Node 8, the middle of edge 0-1, pulled far across the cell: the map folds near it.
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(0, ids);
  grid->GetPoints()->SetPoint(ids->GetId(8), 0.5, 1.6, 0.0);
  nnsvolume::CurvedCells curved;
  curved.Build(grid, nullptr, 0, 0.01);
  EXPECT_EQ(curved.GetNumberOfFoldedCells(), 1);
  EXPECT_GT(curved.GetNumberOfPieces(), 1);
  EXPECT_EQ(curved.GetSkipReason(), "");
}

TEST(CurvedCells, BadCellsAreNamedAndLeftOut)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(VTK_QUADRATIC_TETRA, 1, 2, 0);
  const vtkIdType good = grid->GetNumberOfCells();
  std::vector<vtkIdType> ids(64);
  std::iota(ids.begin(), ids.end(), 0);
  grid->InsertNextCell(VTK_QUADRATIC_TETRA, 9, ids.data());      // 9 of 10 points
  grid->InsertNextCell(VTK_LAGRANGE_HEXAHEDRON, 18, ids.data()); // not n^3, no degrees
  grid->InsertNextCell(VTK_LAGRANGE_PYRAMID, 14, ids.data());    // no such class here
  ids[3] = grid->GetNumberOfPoints() + 5;
  grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids.data()); // an id out of range
  const vtkIdType nanPoint = grid->GetPoints()->InsertNextPoint(std::nan(""), 0, 0);
  grid->GetPointData()->GetScalars()->InsertNextTuple1(0);
  ids[3] = nanPoint;
  grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids.data()); // a NaN node
  nnsvolume::CurvedCells curved;
  curved.Build(grid, grid->GetPointData()->GetScalars(), 0, 0.05);
  const bool pyramids = vtkSmartPointer<vtkCell>::Take(
                          vtkGenericCell::InstantiateCell(VTK_LAGRANGE_PYRAMID)) != nullptr;
  EXPECT_EQ(curved.GetNumberOfSkippedCells(), pyramids ? 4 : 5);
  EXPECT_EQ(curved.GetNumberOfCurvedCells(), good + 5);
  const std::string& reason = curved.GetSkipReason();
  EXPECT_NE(reason.find("1 with the wrong number of points"), std::string::npos) << reason;
  EXPECT_NE(reason.find("1 with no HigherOrderDegrees"), std::string::npos) << reason;
  EXPECT_NE(reason.find("1 with point ids out of range"), std::string::npos) << reason;
  EXPECT_NE(reason.find("1 with NaN or infinite points"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("1 of a type this VTK cannot evaluate") == std::string::npos, pyramids)
    << reason;
  EXPECT_GE(curved.GetNumberOfPieces(), good);
}

TEST(CurvedCells, HigherOrderDegreesGiveTheOrder)
{
  // A Lagrange hexahedron of order 2 (27 points): with HigherOrderDegrees 2, 2, 3 (36 points)
  // it is left out; with 2, 2, 2 it is read.
  vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(VTK_LAGRANGE_HEXAHEDRON, 1, 2);
  vtkNew<vtkUnstructuredGrid> wrong;
  wrong->DeepCopy(grid);
  vtkNew<vtkDoubleArray> degrees;
  degrees->SetNumberOfComponents(3);
  degrees->InsertNextTuple3(2, 2, 3);
  wrong->GetCellData()->SetHigherOrderDegrees(degrees);
  nnsvolume::CurvedCells curved;
  curved.Build(wrong, nullptr, 0, 0.01);
  EXPECT_EQ(curved.GetNumberOfSkippedCells(), 1);
  degrees->SetTuple3(0, 2, 2, 2);
  curved.Build(wrong, nullptr, 0, 0.01);
  EXPECT_EQ(curved.GetNumberOfSkippedCells(), 0);
  EXPECT_GT(curved.GetNumberOfPieces(), 1);
  // A second cell, past the end of the array: left out (VTK would read beyond it).
  vtkNew<vtkIdList> ids;
  wrong->GetCellPoints(0, ids);
  wrong->InsertNextCell(VTK_LAGRANGE_HEXAHEDRON, ids);
  curved.Build(wrong, nullptr, 0, 0.01);
  EXPECT_EQ(curved.GetNumberOfSkippedCells(), 1);
  EXPECT_NE(curved.GetSkipReason().find("1 with no entry (of 3 degrees) in HigherOrderDegrees"),
    std::string::npos)
    << curved.GetSkipReason();
}

TEST(CurvedCells, LinearCellsAndPolyhedraPassThrough)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(VTK_QUADRATIC_HEXAHEDRON, 1, 2);
  const vtkIdType first = grid->GetNumberOfPoints();
  for (int i = 0; i < 4; ++i)
  {
    grid->GetPoints()->InsertNextPoint(3 + (i == 1), 3 + (i == 2), 3 + (i == 3));
    grid->GetPointData()->GetScalars()->InsertNextTuple1(i);
  }
  const vtkIdType tet[4] = { first, first + 1, first + 2, first + 3 };
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  // The same tetrahedron as a polyhedron: its face stream.
  const vtkIdType faces[] = { 4, 3, tet[0], tet[2], tet[1], 3, tet[0], tet[1], tet[3], 3, tet[1],
    tet[2], tet[3], 3, tet[2], tet[0], tet[3] };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, tet, 4, faces + 1);
  EXPECT_TRUE(nnsvolume::CurvedCells::HasCurvedCells(grid));
  nnsvolume::CurvedCells curved;
  curved.Build(grid, grid->GetPointData()->GetScalars(), 0, 0.01);
  vtkUnstructuredGrid* out = curved.GetOutput();
  const vtkIdType last = out->GetNumberOfCells() - 1;
  EXPECT_EQ(out->GetCellType(last - 1), VTK_TETRA);
  EXPECT_EQ(out->GetCellType(last), VTK_POLYHEDRON);
  vtkNew<vtkIdList> ids;
  out->GetCellPoints(last - 1, ids);
  for (int v = 0; v < 4; ++v)
  {
    EXPECT_EQ(ids->GetId(v), tet[v]);
  }
  out->GetFaceStream(last, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 17);
  for (vtkIdType i = 0; i < 17; ++i)
  {
    EXPECT_EQ(ids->GetId(i), faces[i]);
  }
  EXPECT_FALSE(nnsvolume::CurvedCells::HasCurvedCells(out));
}

TEST(CurvedCells, UpdateBuildsOnlyWhenSomethingChanged)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = nnstest::CurvedGrid(VTK_QUADRATIC_TETRA, 1, 2);
  vtkDataArray* field = grid->GetPointData()->GetScalars();
  nnsvolume::CurvedCells curved;
  EXPECT_TRUE(curved.Update(grid, field, 0, 0.01));
  vtkUnstructuredGrid* first = curved.GetOutput();
  EXPECT_FALSE(curved.Update(grid, field, 0, 0.01)); // a render with nothing changed
  EXPECT_EQ(curved.GetOutput(), first);
  EXPECT_TRUE(curved.Update(grid, field, 0, 0.05));   // the tolerance
  EXPECT_TRUE(curved.Update(grid, nullptr, 0, 0.05)); // the scalars
  grid->Modified();
  EXPECT_TRUE(curved.Update(grid, nullptr, 0, 0.05)); // the input
  EXPECT_FALSE(curved.Update(grid, nullptr, 0, 0.05));
  // A grid without curved cells: looked at once, no output.
  vtkNew<vtkUnstructuredGrid> linear;
  linear->DeepCopy(curved.GetOutput());
  EXPECT_TRUE(curved.Update(linear, nullptr, 0, 0.05));
  EXPECT_EQ(curved.GetNumberOfCurvedCells(), 0);
  EXPECT_FALSE(curved.Update(linear, nullptr, 0, 0.01));
}
