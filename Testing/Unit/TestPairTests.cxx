// SPDX-License-Identifier: BSD-3-Clause
// The paper's five tests ("The Sorting Algorithm") and the tolerance delta ("Non-planar
// Faces") on hand-made pairs of cells whose answer is known.
#include "NNSTestScenes.h"

#include "vtkNNSConvexCells.h"
#include "vtkNNSOrderings.h"
#include "vtkNNSPairTests.h"

#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace nnsvolume;

namespace
{
using Box = std::array<double, 6>; // xmin, xmax, ymin, ymax, zmin, zmax

// Hexahedra from boxes; each nudge moves corner Point of cell Cell by D.
struct Nudge
{
  int Cell = -1, Point = -1;
  double D[3] = { 0, 0, 0 };
};

vtkSmartPointer<vtkUnstructuredGrid> Hexahedra(
  const std::vector<Box>& boxes, const std::vector<Nudge>& nudges = {})
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (size_t c = 0; c < boxes.size(); ++c)
  {
    const Box& b = boxes[c];
    const double corners[8][3] = { { b[0], b[2], b[4] }, { b[1], b[2], b[4] }, { b[1], b[3], b[4] },
      { b[0], b[3], b[4] }, { b[0], b[2], b[5] }, { b[1], b[2], b[5] }, { b[1], b[3], b[5] },
      { b[0], b[3], b[5] } };
    vtkIdType ids[8];
    for (int i = 0; i < 8; ++i)
    {
      double p[3] = { corners[i][0], corners[i][1], corners[i][2] };
      for (const Nudge& nudge : nudges)
      {
        if (nudge.Cell == static_cast<int>(c) && nudge.Point == i)
        {
          p[0] += nudge.D[0];
          p[1] += nudge.D[1];
          p[2] += nudge.D[2];
        }
      }
      ids[i] = points->InsertNextPoint(p);
    }
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  grid->SetPoints(points);
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> Tetrahedra(const std::vector<std::array<double, 12>>& tets)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (const auto& t : tets)
  {
    vtkIdType ids[4];
    for (int i = 0; i < 4; ++i)
    {
      ids[i] = points->InsertNextPoint(t[3 * i], t[3 * i + 1], t[3 * i + 2]);
    }
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  grid->SetPoints(points);
  return grid;
}

// A camera at `eye` looking at `focus`.
vtkSmartPointer<vtkCamera> Camera(std::array<double, 3> eye, std::array<double, 3> focus,
  bool parallel, std::array<double, 3> up = { 0, 1, 0 })
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(eye.data());
  camera->SetFocalPoint(focus.data());
  camera->SetViewUp(up.data());
  camera->SetParallelProjection(parallel);
  camera->SetClippingRange(0.1, 100);
  return camera;
}

struct Scene
{
  ConvexCells Cells;
  ScreenView View;
  Scene(vtkUnstructuredGrid* grid, vtkCamera* camera, double floor = 1e-6)
  {
    this->Cells.Build(grid);
    this->Cells.ComputePlanes(grid, true, floor);
    vtkNew<vtkMatrix4x4> identity;
    this->View.Transform(grid, camera, identity);
    this->View.ComputeExtents(this->Cells, nullptr);
  }
  /// The sort's index of input cell `id` (ConvexCells numbers the cells in its own order).
  vtkIdType Cell(vtkIdType id) const
  {
    for (vtkIdType c = 0; c < this->Cells.GetNumberOfCells(); ++c)
    {
      if (this->Cells.InputId(c) == id)
      {
        return c;
      }
    }
    ADD_FAILURE() << "input cell " << id << " is not among the sorted cells";
    return 0;
  }
  bool Test(vtkIdType p, vtkIdType q, PairStatistics* s = nullptr)
  {
    return TestPolyhedra(this->Cells, this->View, this->Cell(p), this->Cell(q), s);
  }
  Order Compare(vtkIdType a, vtkIdType b, PairStatistics* s = nullptr)
  {
    return CompareCells(this->Cells, this->View, this->Cell(a), this->Cell(b), s);
  }
};

class PairTests : public ::testing::TestWithParam<bool>
{
};
}

// Cell 0 lies behind cell 1 (camera on +z).  Test 3 finds 1's back face; test 4 finds 0's
// front face; the reverse question fails every test.
TEST_P(PairTests, SeparatedAlongTheView)
{
  auto grid = Hexahedra({ { 0, 1, 0, 1, -3, -2 }, { 0.2, 1.2, 0.3, 1.3, 0, 1 } });
  Scene scene(grid, Camera({ 0.5, 0.5, 10 }, { 0.5, 0.5, 0 }, GetParam()));
  EXPECT_TRUE(BehindBackPlane(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)));
  EXPECT_TRUE(InFrontOfFrontPlane(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)));
  EXPECT_FALSE(BehindBackPlane(scene.Cells, scene.View, scene.Cell(1), scene.Cell(0)));
  EXPECT_FALSE(InFrontOfFrontPlane(scene.Cells, scene.View, scene.Cell(1), scene.Cell(0)));
  PairStatistics s;
  EXPECT_TRUE(scene.Test(0, 1, &s));
  EXPECT_EQ(s.Decided[2], 1); // by test 3
  EXPECT_FALSE(scene.Test(1, 0));
  EXPECT_EQ(scene.Compare(0, 1), Order::FirstBehind);
  EXPECT_EQ(scene.Compare(1, 0), Order::SecondBehind);
}

// Side by side in x or in y: the extents tests decide, and no order is needed.
TEST_P(PairTests, SeparatedInXOrY)
{
  auto grid = Hexahedra({ { 0, 1, 0, 1, -3, -2 }, { 2, 3, 0, 1, 0, 1 }, { 0, 1, 2, 3, 0, 1 } });
  Scene scene(grid, Camera({ 1, 1, 10 }, { 1, 1, 0 }, GetParam()));
  PairStatistics x, y;
  EXPECT_TRUE(scene.Test(0, 1, &x));
  EXPECT_TRUE(scene.Test(1, 0));
  EXPECT_EQ(x.Decided[0], 1);
  EXPECT_TRUE(scene.Test(0, 2, &y));
  EXPECT_EQ(y.Decided[0], 0);
  EXPECT_EQ(y.Decided[1], 1);
  EXPECT_EQ(scene.Compare(0, 1), Order::None);
  EXPECT_EQ(scene.Compare(0, 2), Order::None);
}

// Cells that touch on a face (a sliding interface: the faces only partly coincide) are
// separated by the touching plane within delta, whichever side the eye is on.
TEST_P(PairTests, TouchingFaces)
{
  auto grid = Hexahedra({ { 0, 1, 0, 1, -1, 0 }, { 0.5, 1.5, 0.25, 1.25, 0, 1 } });
  Scene above(grid, Camera({ 0.7, 0.6, 10 }, { 0.7, 0.6, 0 }, GetParam()));
  EXPECT_TRUE(BehindBackPlane(above.Cells, above.View, above.Cell(0), above.Cell(1)));
  EXPECT_TRUE(InFrontOfFrontPlane(above.Cells, above.View, above.Cell(0), above.Cell(1)));
  EXPECT_TRUE(above.Test(0, 1));
  EXPECT_FALSE(above.Test(1, 0));
  EXPECT_EQ(above.Compare(0, 1), Order::FirstBehind);
  Scene below(grid, Camera({ 0.7, 0.6, -10 }, { 0.7, 0.6, 0 }, GetParam()));
  EXPECT_TRUE(below.Test(1, 0));
  EXPECT_FALSE(below.Test(0, 1));
  EXPECT_EQ(below.Compare(0, 1), Order::SecondBehind);
}

// Touching on an edge or a vertex only: seen along the diagonal, the cells overlap in
// projection and the touching point's plane does not separate; the nearer one is still
// found in front.
TEST_P(PairTests, SharedEdgeAndVertex)
{
  auto grid = Hexahedra({ { 0, 1, 0, 1, 0, 1 }, { 1, 2, 1, 2, 1, 2 }, { 1, 2, 0, 1, 1, 2 } });
  Scene scene(grid, Camera({ 10, 10, 10 }, { 1, 1, 1 }, GetParam(), { 0, 0, 1 }));
  EXPECT_TRUE(scene.Test(0, 1)); // 0 shares only a vertex with 1, and is farther
  EXPECT_FALSE(scene.Test(1, 0));
  EXPECT_TRUE(scene.Test(0, 2)); // 0 shares only an edge with 2
  EXPECT_FALSE(scene.Test(2, 0));
}

// Section "Non-planar Faces": two cells meet on a face bent by 0.02 (corner (0, 0, 0)
// lowered), each with its own copy of the bent face.  Against the face's average plane
// some vertices of the back cell lie on the wrong side, so with no tolerance the cells
// would seem to intersect; the face's delta (its own deviation) separates them.
TEST_P(PairTests, DeltaAbsorbsNonPlanarFaces)
{
  std::vector<Nudge> nudges(2);
  nudges[0].Cell = 1;
  nudges[0].Point = 0; // the front cell's bottom corner
  nudges[0].D[2] = -0.02;
  nudges[1].Cell = 0;
  nudges[1].Point = 4; // the same corner as the back cell's top corner
  nudges[1].D[2] = -0.02;
  auto grid = Hexahedra({ { 0, 1, 0, 1, -1, 0 }, { 0, 1, 0, 1, 0, 1 } }, nudges);
  Scene scene(grid, Camera({ 0.5, 0.5, 10 }, { 0.5, 0.5, 0 }, GetParam()));

  // Cell 1's bottom face: the back-facing face whose plane must separate.
  const FacePlane* planes = scene.Cells.Planes(scene.Cell(1));
  const FacePlane* bottom = nullptr;
  for (int f = 0; f < scene.Cells.NumberOfFaces(scene.Cell(1)); ++f)
  {
    if (planes[f].N[2] < -0.9)
    {
      bottom = &planes[f];
    }
  }
  ASSERT_NE(bottom, nullptr);
  double lowest = 1;
  for (int i = 0; i < scene.Cells.NumberOfPoints(scene.Cell(0)); ++i)
  {
    const double* x = scene.View.ModelPoint(scene.Cells.Points(scene.Cell(0))[i]);
    lowest =
      std::min(lowest, bottom->N[0] * x[0] + bottom->N[1] * x[1] + bottom->N[2] * x[2] + bottom->D);
  }
  EXPECT_LT(lowest, -1e-4);          // on the wrong side of the average plane...
  EXPECT_GE(lowest, -bottom->Delta); // ...by no more than the face's delta
  EXPECT_LT(bottom->Delta, 0.02);

  // The separating-plane tests themselves succeed (not only test 5 behind them).
  EXPECT_TRUE(BehindBackPlane(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)));
  EXPECT_TRUE(InFrontOfFrontPlane(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)));
  EXPECT_TRUE(scene.Test(0, 1));
  EXPECT_FALSE(scene.Test(1, 0));
  EXPECT_EQ(scene.Compare(0, 1), Order::FirstBehind);
}

// A vertex pushed 0.06 into the other cell is well beyond delta (a quarter of that): the
// separating-plane tests must not accept it.  (Pushed further, the cell's faces would be
// more than 5% of its size off their planes and it would be sorted by its tetrahedra.)
TEST_P(PairTests, DeltaDoesNotHidePenetration)
{
  Nudge nudge;
  nudge.Cell = 0;
  nudge.Point = 6; // the back cell's top corner rises into the front cell
  nudge.D[2] = 0.06;
  auto grid = Hexahedra({ { 0, 1, 0, 1, -1, 0 }, { 0, 1, 0, 1, 0, 1 } }, { nudge });
  Scene scene(grid, Camera({ 0.5, 0.5, 10 }, { 0.5, 0.5, 0 }, GetParam()));
  ASSERT_EQ(scene.Cells.GetNumberOfCells(), 2);
  ASSERT_EQ(scene.Cells.Piece(scene.Cell(0)), -1);
  EXPECT_FALSE(BehindBackPlane(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)));
}

// Projected edges that cross: the nearer edge says which cell is in front.
TEST_P(PairTests, EdgeIntersectionFindsTheNearerCell)
{
  // Two thin crossing tetrahedra: 0 along x at z = 0, 1 along y at z = 1.
  auto grid = Tetrahedra({ { -2, 0, 0, 2, -0.1, 0, 2, 0.1, 0, 0, 0, 0.2 },
    { 0, -2, 1, -0.1, 2, 1, 0.1, 2, 1, 0, 0, 1.2 } });
  Scene scene(grid, Camera({ 0, 0, 10 }, { 0, 0, 0 }, GetParam()));
  // Q = 1 nearer, then P = 1 nearer.
  EXPECT_EQ(EdgeIntersection(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)), 1);
  EXPECT_EQ(EdgeIntersection(scene.Cells, scene.View, scene.Cell(1), scene.Cell(0)), -1);
}

// Figure 5(a): projections apart, no edges cross; any order will do.  Figure 5(b): a small
// tetrahedron whose projection lies inside a brick's: no edges cross either, and the
// brick in front is found (the paper by the brick's back face, test 3).
TEST_P(PairTests, NoEdgeIntersection)
{
  auto grid = Tetrahedra(
    { { 0, 0, -5, 1, 0, -5, 0, 1, -5, 0, 0, -4 }, { 3, 0, 0, 4, 0, 0, 3, 1, 0, 3, 0, 1 } });
  Scene apart(grid, Camera({ 2, 0.5, 10 }, { 2, 0.5, 0 }, GetParam()));
  EXPECT_EQ(EdgeIntersection(apart.Cells, apart.View, apart.Cell(0), apart.Cell(1)), 0);
  EXPECT_EQ(apart.Compare(0, 1), Order::None);

  auto nested = Hexahedra({ { -2, 2, -2, 2, 0, 1 } });
  vtkNew<vtkPoints> points;
  points->DeepCopy(nested->GetPoints());
  const vtkIdType ids[4] = { points->InsertNextPoint(0, 0, -3), points->InsertNextPoint(0.5, 0, -3),
    points->InsertNextPoint(0, 0.5, -3), points->InsertNextPoint(0, 0, -2.5) };
  nested->SetPoints(points);
  nested->InsertNextCell(VTK_TETRA, 4, ids);
  Scene inside(nested, Camera({ 0.1, 0.1, 10 }, { 0.1, 0.1, 0 }, GetParam()));
  EXPECT_EQ(EdgeIntersection(inside.Cells, inside.View, inside.Cell(1), inside.Cell(0)), 0);
  EXPECT_TRUE(inside.Test(1, 0));
  EXPECT_FALSE(inside.Test(0, 1));
  EXPECT_EQ(inside.Compare(1, 0), Order::FirstBehind);
}

// Screen boxes that overlap around projections that do not: the exact silhouette test
// gives no order, so no false "drawn before" relation is made.
TEST_P(PairTests, OverlappingBoxesDisjointSilhouettes)
{
  // Two right tetrahedra facing each other across the diagonal x + y = 1.
  auto grid = Tetrahedra({ { 0, 0, 0, 0.9, 0, 0, 0, 0.9, 0, 0, 0, -0.5 },
    { 1, 1, -2, 0.1, 1, -2, 1, 0.1, -2, 1, 1, -1.5 } });
  Scene scene(grid, Camera({ 0.5, 0.5, 10 }, { 0.5, 0.5, 0 }, GetParam()));
  EXPECT_FALSE(SilhouettesOverlap(scene.Cells, scene.View, scene.Cell(0), scene.Cell(1)));
  PairStatistics s;
  EXPECT_EQ(scene.Compare(0, 1, &s), Order::None);
  EXPECT_EQ(s.Decided[6], 1);
}

// Edge-on views: looking along x at two cubes stacked in z, every side face is seen
// edge-on; the order is still found from the faces that are not.
TEST_P(PairTests, EdgeOnView)
{
  auto grid = Hexahedra({ { 0, 1, 0, 1, 0, 1 }, { 0, 1, 0, 1, 1.5, 2.5 } });
  Scene scene(grid, Camera({ 0.5, 0.5, 20 }, { 0.5, 0.5, 0 }, GetParam()));
  EXPECT_TRUE(scene.Test(0, 1));
  EXPECT_FALSE(scene.Test(1, 0));
  Scene side(grid, Camera({ 20, 0.5, 1.25 }, { 0.5, 0.5, 1.25 }, GetParam(), { 0, 0, 1 }));
  // Seen from the side they do not overlap at all.
  EXPECT_TRUE(side.Test(0, 1));
  EXPECT_TRUE(side.Test(1, 0));
  EXPECT_EQ(side.Compare(0, 1), Order::None);
}

// A separating plane found once per mesh (FindSeparatingPlane) exists for every disjoint
// pair -- also where only an edge of each separates -- and never for cells that share an
// interior point; where it exists, the eye's side of it (CompareSeparated) gives the answer
// of the five tests in every view.
TEST_P(PairTests, SeparatingPlaneOncePerMesh)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1, 1), gap(0.02, 0.6);
  auto direction = [&]()
  {
    std::array<double, 3> d;
    do
    {
      d = { unit(random), unit(random), unit(random) };
    } while (vtkMath::Norm(d.data()) < 0.2 || vtkMath::Norm(d.data()) > 1);
    vtkMath::Normalize(d.data());
    return d;
  };
  std::vector<std::array<double, 12>> tets;
  // Pair 0: two wedges whose ridges cross, apart in z; no face plane of either separates them,
  // only the plane through the two ridges' directions (z = 0).
  tets.push_back({ -1, 0, 0.1, 1, 0, 0.1, 0, -1, 1, 0, 1, 1 });
  tets.push_back({ 0, -1, -0.1, 0, 1, -0.1, -1, 0, -1, 1, 0, -1 });
  const int disjoint = 60, intersecting = 60;
  // Disjoint pairs: four random points on each side of a random plane through a random centre.
  for (int k = 1; k < disjoint; ++k)
  {
    const std::array<double, 3> m = direction();
    const double c[3] = { unit(random), unit(random), unit(random) };
    for (double side : { -1.0, 1.0 })
    {
      std::array<double, 12> t;
      for (int i = 0; i < 4; ++i)
      {
        std::array<double, 3> r = direction();
        const double along = vtkMath::Dot(r.data(), m.data());
        const double h = side * gap(random);
        for (int j = 0; j < 3; ++j)
        {
          // (r moved into the plane, then h off it)
          t[3 * i + j] = c[j] + 0.8 * (r[j] - along * m[j]) + h * m[j];
        }
      }
      tets.push_back(t);
    }
  }
  // Intersecting pairs: two random tetrahedra around one centre.
  for (int k = 0; k < intersecting; ++k)
  {
    const double c[3] = { unit(random), unit(random), unit(random) };
    for (int cell = 0; cell < 2; ++cell)
    {
      // A regular tetrahedron's corners, turned at random: the centre is inside.
      const std::array<double, 3> a = direction();
      std::array<double, 3> b = direction(), n;
      vtkMath::Cross(a.data(), b.data(), n.data());
      vtkMath::Normalize(n.data());
      vtkMath::Cross(n.data(), a.data(), b.data());
      const double corners[4][3] = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
      std::array<double, 12> t;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          t[3 * i + j] =
            c[j] + 0.4 * (corners[i][0] * a[j] + corners[i][1] * b[j] + corners[i][2] * n[j]);
        }
      }
      tets.push_back(t);
    }
  }
  auto grid = Tetrahedra(tets);
  const std::array<std::array<double, 3>, 6> eyes = { { { 0, 0, 12 }, { 12, 1, 0 }, { -3, 11, 2 },
    { 2, -4, -11 }, { -8, -8, 5 }, { 7, 6, 7 } } };
  int found = 0, agreed = 0, ordered = 0;
  for (size_t e = 0; e < eyes.size(); ++e)
  {
    Scene scene(grid, Camera(eyes[e], { 0, 0, 0 }, GetParam(), { 0.3, 0.1, 0.9 }));
    for (int k = 0; k < disjoint + intersecting; ++k)
    {
      const vtkIdType a = scene.Cell(2 * k), b = scene.Cell(2 * k + 1);
      double plane[4];
      const bool has = FindSeparatingPlane(scene.Cells, scene.View.Model, a, b, plane);
      if (k >= disjoint)
      {
        EXPECT_FALSE(has) << "intersecting pair " << k;
        continue;
      }
      EXPECT_TRUE(has) << "disjoint pair " << k;
      if (!has)
      {
        continue;
      }
      ++found;
      if (k == 0)
      {
        EXPECT_NEAR(std::abs(plane[2]), 1, 1e-12); // the ridges' plane
      }
      // a on the negative side, b on the positive.
      for (int i = 0; i < 4; ++i)
      {
        EXPECT_LE(
          vtkMath::Dot(plane, scene.View.ModelPoint(scene.Cells.Points(a)[i])) + plane[3], 1e-9);
        EXPECT_GE(
          vtkMath::Dot(plane, scene.View.ModelPoint(scene.Cells.Points(b)[i])) + plane[3], -1e-9);
      }
      const Order expected = CompareCells(scene.Cells, scene.View, a, b, nullptr);
      PairStatistics s;
      const Order order = CompareSeparated(scene.Cells, scene.View, a, b, plane, &s);
      EXPECT_EQ(order, expected) << "pair " << k << " eye " << e;
      agreed += order == expected;
      ordered += order != Order::None;
    }
  }
  EXPECT_EQ(found, disjoint * static_cast<int>(eyes.size()));
  EXPECT_EQ(agreed, found);
  EXPECT_GT(ordered, found / 4); // (many pairs overlap on screen: the plane decides them)
}

// Two cells that overlap in a thin slab (one pushed 0.02 into the other across its slanted
// face): no separating plane, and the plane of least overlap is that face's, through the
// middle of the slab; the eye's side of it orders the pair the same way from every eye on
// one side -- the order of every ray that misses the slab.
TEST_P(PairTests, LeastOverlapPlaneOfOverlappingCells)
{
  const double push = 0.02, root3 = std::sqrt(3.0);
  const double in = push / root3; // along each axis, for a push along (1, 1, 1) / sqrt(3)
  auto grid = Tetrahedra({ { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 },
    { 1 - in, -in, -in, -in, 1 - in, -in, -in, -in, 1 - in, 1, 1, 1 } });
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int decided = 0;
  for (int e = 0; e < 40; ++e)
  {
    std::array<double, 3> d;
    do
    {
      d = { unit(random), unit(random), unit(random) };
    } while (vtkMath::Norm(d.data()) < 0.2 || vtkMath::Norm(d.data()) > 1 ||
      std::abs(d[0] + d[1] + d[2]) < 0.3 * root3 * vtkMath::Norm(d.data()));
    vtkMath::Normalize(d.data());
    const std::array<double, 3> eye = { 0.4 + 15 * d[0], 0.4 + 15 * d[1], 0.4 + 15 * d[2] };
    const std::array<double, 3> up = { d[1] - d[2], d[2] - d[0], d[0] - d[1] };
    Scene scene(grid, Camera(eye, { 0.4, 0.4, 0.4 }, GetParam(), up));
    const vtkIdType a = scene.Cell(0), b = scene.Cell(1);
    double plane[4], least[4];
    bool overlapping = false;
    EXPECT_FALSE(
      FindSeparatingPlane(scene.Cells, scene.View.Model, a, b, plane, least, &overlapping));
    EXPECT_TRUE(overlapping); // the overlap has volume: its projection overlaps in every view
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(least[k], 1 / root3, 1e-6); // the face's normal, from a towards b
    }
    EXPECT_NEAR(least[3], -(1 / root3 - push / 2), 1e-6); // the middle of the slab (float points)
    const bool onB = d[0] + d[1] + d[2] > 0;
    const Order expected = onB ? Order::FirstBehind : Order::SecondBehind;
    // Without the screen tests, the same order in every view.
    EXPECT_EQ(CompareOverlapping(scene.View, least, nullptr), expected) << "eye " << e;
    const Order order = CompareSeparated(scene.Cells, scene.View, a, b, least, nullptr);
    if (order == Order::None)
    {
      continue; // (projections apart)
    }
    ++decided;
    EXPECT_EQ(order, expected) << "eye " << e;
  }
  EXPECT_GT(decided, 20);
}

// Cells larger than any fixed buffer (prisms over a 70-gon: 140 points, caps of 70 vertices,
// 44,100 edge pairs, more than FindSeparatingPlane tries): planes from their faces alone.
TEST(PairTests, SeparatingPlaneOfLargePolyhedra)
{
  const int sides = 70;
  auto grid = nnsscenes::LargePolyhedra(sides, 2); // 4 columns of 2, input cells 0-1, 2-3, ...
  auto camera = Camera({ 1, 1, 12 }, { 1, 1, 0 }, false);
  {
    Scene scene(grid, camera);
    double plane[4], least[4];
    // Two columns apart (centres 2.33 apart, radius 1): a side face's normal separates them.
    const vtkIdType a = scene.Cell(0), b = scene.Cell(2);
    ASSERT_TRUE(FindSeparatingPlane(scene.Cells, scene.View.Model, a, b, plane, least));
    for (int i = 0; i < scene.Cells.NumberOfPoints(a); ++i)
    {
      EXPECT_LE(
        vtkMath::Dot(plane, scene.View.ModelPoint(scene.Cells.Points(a)[i])) + plane[3], 1e-9);
    }
    for (int i = 0; i < scene.Cells.NumberOfPoints(b); ++i)
    {
      EXPECT_GE(
        vtkMath::Dot(plane, scene.View.ModelPoint(scene.Cells.Points(b)[i])) + plane[3], -1e-9);
    }
    // One on the other in a column, touching across the 70-gon: the cap's plane z = 0.8.
    bool overlapping = true;
    ASSERT_TRUE(FindSeparatingPlane(
      scene.Cells, scene.View.Model, scene.Cell(0), scene.Cell(1), plane, least, &overlapping));
    EXPECT_FALSE(overlapping);
    EXPECT_NEAR(plane[2], 1, 1e-6);
    EXPECT_NEAR(plane[3], -0.8, 1e-6);
  }
  // The second column moved 1 towards the first: they overlap, least (0.45) along z, where the
  // second column (raised 0.35) lies above: the plane z = (0.35 + 0.8) / 2.
  vtkPoints* points = grid->GetPoints();
  const vtkIdType first = 3 * sides, last = 6 * sides; // the second column's three rings
  for (vtkIdType i = first; i < last; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] - 1, p[1], p[2]);
  }
  Scene scene(grid, camera);
  double plane[4], least[4];
  bool overlapping = true;
  EXPECT_FALSE(FindSeparatingPlane(
    scene.Cells, scene.View.Model, scene.Cell(0), scene.Cell(2), plane, least, &overlapping));
  // (Not for certain: their edge pairs were not tried.)
  EXPECT_FALSE(overlapping);
  EXPECT_NEAR(least[0], 0, 1e-6);
  EXPECT_NEAR(least[1], 0, 1e-6);
  EXPECT_NEAR(least[2], 1, 1e-6);
  EXPECT_NEAR(least[3], -(0.35 + 0.8) / 2, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Projections, PairTests, ::testing::Values(false, true),
  [](const ::testing::TestParamInfo<bool>& info)
  { return info.param ? "Parallel" : "Perspective"; });

// The convex-cell preparation: faces two cells share are found, the rest are boundary.
TEST(ConvexCells, SharedAndBoundaryFaces)
{
  auto grid = Hexahedra({ { 0, 1, 0, 1, 0, 1 }, { 1, 2, 0, 1, 0, 1 } });
  // Make the second cell use the first cell's points on x = 1 so the face is shared.
  vtkNew<vtkUnstructuredGrid> joined;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 12; ++i)
  {
    const double x = i % 3, y = (i / 3) % 2, z = i / 6;
    points->InsertNextPoint(x, y, z);
  }
  auto id = [](int x, int y, int z) { return static_cast<vtkIdType>(z * 6 + y * 3 + x); };
  const vtkIdType a[8] = { id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0), id(0, 0, 1),
    id(1, 0, 1), id(1, 1, 1), id(0, 1, 1) };
  const vtkIdType b[8] = { id(1, 0, 0), id(2, 0, 0), id(2, 1, 0), id(1, 1, 0), id(1, 0, 1),
    id(2, 0, 1), id(2, 1, 1), id(1, 1, 1) };
  joined->SetPoints(points);
  joined->InsertNextCell(VTK_HEXAHEDRON, 8, a);
  joined->InsertNextCell(VTK_HEXAHEDRON, 8, b);
  ConvexCells cells;
  EXPECT_EQ(cells.Build(joined), 2);
  ASSERT_EQ(cells.GetSharedFaces().size(), 1u);
  const SharedFace& shared = cells.GetSharedFaces()[0];
  EXPECT_EQ(shared.A + shared.B, 1);
  EXPECT_TRUE(cells.IsBoundary(0));
  int boundaryFaces = 0;
  for (int f = 0; f < 6; ++f)
  {
    boundaryFaces += cells.IsBoundaryFace(0, f) ? 1 : 0;
  }
  EXPECT_EQ(boundaryFaces, 5);
  // Separate points: nothing is shared.
  ConvexCells apart;
  apart.Build(grid);
  EXPECT_TRUE(apart.GetSharedFaces().empty());
}

namespace
{
// Tetrahedra on shared points: `points`, then each cell's four point ids.
vtkSmartPointer<vtkUnstructuredGrid> SharedPointTetrahedra(
  const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<vtkIdType, 4>>& cells)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> store;
  for (const auto& p : points)
  {
    store->InsertNextPoint(p.data());
  }
  grid->SetPoints(store);
  for (const auto& c : cells)
  {
    grid->InsertNextCell(VTK_TETRA, 4, c.data());
  }
  return grid;
}

// The sort's index of input cell `id`.
std::int32_t IndexOf(const ConvexCells& cells, vtkIdType id)
{
  for (std::int32_t c = 0; c < cells.GetNumberOfCells(); ++c)
  {
    if (cells.InputId(c) == id)
    {
      return c;
    }
  }
  return -1;
}
}

// A mildly warped quadrilateral that the cells on its two sides split along different
// diagonals (vtkDataSetTriangleFilter does this to neighbouring hexahedra): its four
// triangles are matched as shared faces -- each cell above against each below -- and stop
// being boundary faces; the only boundary faces left are the outer ones.
TEST(ConvexCells, QuadrilateralSplitTwoWaysIsShared)
{
  const std::vector<std::array<double, 3>> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.02 },
    { 0, 1, 0 }, { 0.5, 0.5, 1 }, { 0.5, 0.5, -1 } };
  // Above (apex 4) cut along 0-2; below (apex 5) along 1-3.
  auto grid = SharedPointTetrahedra(
    points, { { 0, 2, 1, 4 }, { 0, 3, 2, 4 }, { 0, 1, 3, 5 }, { 1, 2, 3, 5 } });
  ConvexCells cells;
  ASSERT_EQ(cells.Build(grid), 4);
  EXPECT_EQ(cells.GetNumberOfSplitQuadrilaterals(), 1);
  for (vtkIdType above : { 0, 1 })
  {
    for (vtkIdType below : { 2, 3 })
    {
      EXPECT_TRUE(cells.AreFaceNeighbours(IndexOf(cells, above), IndexOf(cells, below)))
        << above << " and " << below;
    }
  }
  // Each tetrahedron keeps two outer faces; the one against its side's neighbour is shared.
  for (std::int32_t c = 0; c < 4; ++c)
  {
    int boundary = 0;
    for (int f = 0; f < 4; ++f)
    {
      boundary += cells.IsBoundaryFace(c, f) ? 1 : 0;
    }
    EXPECT_EQ(boundary, 2) << "cell " << cells.InputId(c);
  }
  EXPECT_TRUE(cells.GetFoldedPairs().empty());

  // Warped by far more than a few degrees: left to the exterior space and the pair tests.
  auto warped = SharedPointTetrahedra(
    { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.4 }, { 0, 1, 0 }, { 0.5, 0.5, 1 }, { 0.5, 0.5, -1 } },
    { { 0, 2, 1, 4 }, { 0, 3, 2, 4 }, { 0, 1, 3, 5 }, { 1, 2, 3, 5 } });
  ConvexCells apart;
  ASSERT_EQ(apart.Build(warped), 4);
  EXPECT_EQ(apart.GetNumberOfSplitQuadrilaterals(), 0);
  EXPECT_EQ(apart.GetSharedFaces().size(), 2u); // within each side only
}

// Three tetrahedra on one triangle (two of them overlap, on the same side): each pair is a
// shared face; the two across the triangle are ordered by it, the two on one side are
// folded over each other and left to the pair tests, and the triangle is no boundary face.
TEST(ConvexCells, TriangleOfThreeCells)
{
  const std::vector<std::array<double, 3>> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { 0.3, 0.3, 1 }, { 0.3, 0.3, -1 }, { 0.2, 0.4, -0.8 } };
  auto grid = SharedPointTetrahedra(points, { { 0, 1, 2, 3 }, { 0, 2, 1, 4 }, { 0, 2, 1, 5 } });
  ConvexCells cells;
  ASSERT_EQ(cells.Build(grid), 3);
  const std::int32_t above = IndexOf(cells, 0), below = IndexOf(cells, 1), also = IndexOf(cells, 2);
  EXPECT_TRUE(cells.AreFaceNeighbours(above, below));
  EXPECT_TRUE(cells.AreFaceNeighbours(above, also));
  EXPECT_FALSE(cells.AreFaceNeighbours(below, also));
  ASSERT_EQ(cells.GetFoldedPairs().size(), 1u);
  EXPECT_EQ(
    cells.GetFoldedPairs()[0], std::make_pair(std::min(below, also), std::max(below, also)));
  for (std::int32_t c = 0; c < 3; ++c)
  {
    int boundary = 0;
    for (int f = 0; f < 4; ++f)
    {
      boundary += cells.IsBoundaryFace(c, f) ? 1 : 0;
    }
    EXPECT_EQ(boundary, 3) << "cell " << cells.InputId(c);
  }
}

// The convexity check needs consistently oriented face tables: every edge of every
// fixed-topology cell is walked once in each direction, and the edge table lists the same
// edges.
TEST(ConvexCells, FaceTablesAreConsistentlyOriented)
{
  for (int type : { VTK_TETRA, VTK_HEXAHEDRON, VTK_VOXEL, VTK_WEDGE, VTK_PYRAMID,
         VTK_PENTAGONAL_PRISM, VTK_HEXAGONAL_PRISM })
  {
    const nnsvolume::CellShape* shape = nnsvolume::CellShape::ForType(type);
    ASSERT_NE(shape, nullptr) << type;
    std::map<std::pair<int, int>, int> walked;
    for (int f = 0; f < shape->NumberOfFaces; ++f)
    {
      const int begin = shape->FaceOffsets[f], n = shape->FaceOffsets[f + 1] - begin;
      for (int k = 0; k < n; ++k)
      {
        ++walked[{ shape->FaceVertices[begin + k], shape->FaceVertices[begin + (k + 1) % n] }];
      }
    }
    std::set<std::pair<int, int>> edges;
    for (const auto& w : walked)
    {
      EXPECT_EQ(w.second, 1) << "type " << type << ": edge walked twice the same way";
      EXPECT_EQ(walked.count({ w.first.second, w.first.first }), 1u)
        << "type " << type << ": edge " << w.first.first << "-" << w.first.second
        << " not walked back";
      edges.insert(std::minmax(w.first.first, w.first.second));
    }
    std::set<std::pair<int, int>> listed;
    for (int e = 0; e < shape->NumberOfEdges; ++e)
    {
      listed.insert(std::minmax(shape->Edges[2 * e], shape->Edges[2 * e + 1]));
    }
    EXPECT_EQ(edges, listed) << type;
  }
}

// The order of a large component of overlapping cells (OrderByRelationThenDepth): the
// relation first, depth where it says nothing, cycles broken by the paper's rule.  Five
// boxes one behind the other along the view (camera on +z), apart in x so that nothing
// else relates them.
TEST(Orderings, RelationThenDepth)
{
  std::vector<Box> boxes;
  for (int i = 0; i < 5; ++i)
  {
    boxes.push_back({ 3.0 * i, 3.0 * i + 1, 0, 1, 2.0 * i, 2.0 * i + 1 }); // farthest first
  }
  auto grid = Hexahedra(boxes);
  auto camera = Camera({ 6, 0.5, 60 }, { 6, 0.5, 0 }, false);
  Scene scene(grid, camera);
  std::vector<std::int32_t> kept;
  for (vtkIdType id = 0; id < 5; ++id)
  {
    kept.push_back(static_cast<std::int32_t>(scene.Cell(id)));
  }
  // In local indices (into kept): input cell i is kept[i].
  auto order = [&](const std::vector<std::pair<std::int32_t, std::int32_t>>& edges,
                 OrderingStatistics& statistics)
  {
    std::vector<vtkIdType> out;
    OrderByRelationThenDepth(scene.Cells, scene.View, kept, edges, out, statistics);
    std::vector<vtkIdType> inputs;
    for (vtkIdType c : out)
    {
      inputs.push_back(scene.Cells.InputId(c));
    }
    return inputs;
  };
  OrderingStatistics none, forced, cycle;
  EXPECT_EQ(order({}, none), (std::vector<vtkIdType>{ 0, 1, 2, 3, 4 })) << "by depth";
  // The nearest box must be drawn before the farthest: the relation wins, depth orders the rest.
  EXPECT_EQ(order({ { 4, 0 } }, forced), (std::vector<vtkIdType>{ 1, 2, 3, 4, 0 }));
  // A cycle of the two nearest boxes and a relation out of it: the cycle is broken (the
  // one whose nearest vertex is farthest first) and drawn where its farthest cell would be.
  EXPECT_EQ(
    order({ { 3, 4 }, { 4, 3 }, { 3, 0 } }, cycle), (std::vector<vtkIdType>{ 1, 2, 3, 4, 0 }));
  EXPECT_EQ(none.CyclesBroken + forced.CyclesBroken, 0);
  EXPECT_EQ(cycle.CyclesBroken, 1);
}

// Many unrelated parts (OrderByRelationThenDepth's depth order in its largest form:
// 16,384 buckets): 4,000 thin boxes side by side, in a random order of depths a
// 4,000th of the range apart, come out farthest first.
TEST(Orderings, RelationThenDepthManyParts)
{
  constexpr int Count = 4000;
  std::vector<int> depth(Count);
  for (int i = 0; i < Count; ++i)
  {
    depth[i] = (i * 1237) % Count; // a permutation (1237 and 4000 are coprime)
  }
  std::vector<Box> boxes;
  for (int i = 0; i < Count; ++i)
  {
    const double x = 2.0 * (i % 64), y = 2.0 * (i / 64), z = 0.01 * depth[i];
    boxes.push_back({ x, x + 1, y, y + 1, z, z + 0.005 });
  }
  auto grid = Hexahedra(boxes);
  Scene scene(grid, Camera({ 64, 64, 60 }, { 64, 64, 0 }, true));
  std::vector<std::int32_t> kept(Count);
  for (vtkIdType c = 0; c < scene.Cells.GetNumberOfCells(); ++c)
  {
    kept[scene.Cells.InputId(c)] = static_cast<std::int32_t>(c);
  }
  OrderingStatistics statistics;
  std::vector<vtkIdType> out;
  OrderByRelationThenDepth(scene.Cells, scene.View, kept, {}, out, statistics);
  ASSERT_EQ(out.size(), static_cast<size_t>(Count));
  int wrong = 0;
  for (int i = 0; i < Count; ++i)
  {
    // Farthest first: the camera is on +z, so depth rank i is the i-th drawn.
    wrong += depth[scene.Cells.InputId(out[i])] != i;
  }
  EXPECT_EQ(wrong, 0) << "cells out of depth order";
}
