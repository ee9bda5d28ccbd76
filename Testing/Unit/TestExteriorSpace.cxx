// SPDX-License-Identifier: BSD-3-Clause
// The exterior space (vtkNNSExteriorSpace.h) against brute force (NNSExteriorSelfCheck.h):
// random points of the box must lie in a solid leaf exactly when some cell holds them, and
// along random segments every change of region -- a cell or an empty leaf, one of them a leaf
// -- must cross a piece of plane the exterior space lists between the two, each on its side.  That
// is what makes the exact sort's topological order of cells and leaves correct on every ray; the
// orders themselves are checked by the ray oracle in TestExactSort.cxx.
#include "NNSExteriorSelfCheck.h"
#include "NNSTestScenes.h"

#include "vtkNNSConvexCells.h"
#include "vtkNNSExteriorSpace.h"
#include "vtkNNSPairTests.h"
#include "vtkNNSPistonSource.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
nnsexterior::SelfCheck CheckScene(const std::string& name, vtkUnstructuredGrid* grid)
{
  nnsvolume::ConvexCells cells;
  cells.Build(grid);
  cells.ComputePlanes(grid, true, 1e-9); // every cell's planes, for the brute force
  nnsvolume::ModelPoints points;
  nnsvolume::ExteriorSpace exterior;
  nnsexterior::SelfCheck check;
  const bool built = exterior.Build(cells, points.Read(grid), true);
  EXPECT_TRUE(built) << name << ": " << exterior.GetReason();
  if (built)
  {
    nnsexterior::RunSelfCheck(cells, exterior, check);
  }
  // | scene | cells | leaves | empty | pieces of plane | region changes | wrong leaves | missing |
  // wrong side |
  std::printf("| %s | %lld | %lld | %d | %zu | %lld | %lld | %lld | %lld |\n", name.c_str(),
    static_cast<long long>(cells.GetNumberOfCells()), exterior.AllLeaves,
    exterior.GetNumberOfLeaves(), exterior.GetAdjacencies().size(), check.Changes,
    check.WrongLeaves, check.Missing, check.WrongSides);
  std::fflush(stdout);
  EXPECT_GT(check.Changes, 0) << name;
  EXPECT_EQ(check.WrongLeaves, 0) << name;
  EXPECT_EQ(check.Missing, 0) << name;
  EXPECT_EQ(check.WrongSides, 0) << name;
  return check;
}

// A mesh of Testing/Data (tetrahedralised by vtkDataSetTriangleFilter on request), its cells
// with the sort's planes, and its exterior space.
struct MeshExterior
{
  MeshExterior(const std::string& file, bool tetrahedralise)
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((std::string(NNSVOLUME_TEST_DATA) + "/" + file).c_str());
    reader->Update();
    this->Grid = reader->GetOutput();
    if (tetrahedralise)
    {
      vtkNew<vtkDataSetTriangleFilter> triangulate;
      triangulate->SetInputData(this->Grid);
      triangulate->Update();
      this->Grid = triangulate->GetOutput();
    }
    this->Cells.Build(this->Grid);
    this->Cells.ComputePlanes(this->Grid, false, 1e-6);
    this->Points = this->Model.Read(this->Grid);
    this->Built = this->Exterior.Build(this->Cells, this->Points);
  }

  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  nnsvolume::ConvexCells Cells;
  nnsvolume::ModelPoints Model;
  const double* Points = nullptr;
  nnsvolume::ExteriorSpace Exterior;
  bool Built = false;
};
}

TEST(ExteriorSpace, AgreesWithBruteForceOnNonConvexScenes)
{
  CheckScene("cavity", nnsscenes::CavityGrid(5));
  CheckScene("ring", nnsscenes::RingGrid(6));
  CheckScene("sliding interface", nnsscenes::SlidingInterface(4));
  vtkNew<vtkNNSPistonSource> piston;
  piston->SetResolution(2);
  piston->Update();
  CheckScene("piston", piston->GetOutput());
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    CheckScene(
      "random convex cells, seed " + std::to_string(seed), nnsscenes::RandomConvexCells(60, seed));
  }
  CheckScene("non-planar hexahedra", nnsscenes::NonPlanarHexahedra(5, 0.15));
  CheckScene("face-connected wedges", nnsscenes::FaceConnectedGrid(VTK_WEDGE, 4));
}

// A real mesh nobody here wrote (gmsh's example part, Testing/Data/gmsh): curved faces,
// holes, cells of very different sizes.
TEST(ExteriorSpace, AgreesWithBruteForceOnARealMesh)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((std::string(NNSVOLUME_TEST_DATA) + "/gmsh/part-tetra.vtu").c_str());
  reader->Update();
  ASSERT_GT(reader->GetOutput()->GetNumberOfCells(), 1000);
  CheckScene("gmsh part, tetrahedra", reader->GetOutput());
}

// A warped quadrilateral that the cells on its two sides split along different diagonals
// (as vtkDataSetTriangleFilter can split the face two cells share): two tetrahedra above it
// cut it along v0-v2, two below along v1-v3.  With v2 pushed down, the cells above reach
// below the cells' surface underneath: the sliver tetrahedron v0 v1 v2 v3 lies inside a cell
// on each side.  No leaf sees that overlap from outside, so the exterior space must give
// each pair across the quadrilateral to the paper's tests.  (Warped this much, some 17
// degrees, ConvexCells does not match the triangles as shared faces; a mild warp it does,
// TestPairTests.cxx.)
TEST(ExteriorSpace, TestsTheCellsOnTheTwoSidesOfAQuadrilateralSplitTwoWays)
{
  vtkNew<vtkPoints> points;
  const double x[6][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, -0.3 }, { 0, 1, 0 }, { 0.5, 0.5, 1 },
    { 0.5, 0.5, -1 } };
  for (const auto& p : x)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  // Above (apex 4): v0-v2 cut; below (apex 5): v1-v3 cut.  Each in VTK's positive order.
  const vtkIdType tetrahedra[4][4] = { { 0, 2, 1, 4 }, { 0, 3, 2, 4 }, { 0, 1, 3, 5 },
    { 1, 2, 3, 5 } };
  for (const auto& t : tetrahedra)
  {
    grid->InsertNextCell(VTK_TETRA, 4, t);
  }
  nnsvolume::ConvexCells cells;
  ASSERT_EQ(cells.Build(grid), 4);
  ASSERT_EQ(cells.GetSharedFaces().size(), 2u); // within each side, none across
  cells.ComputePlanes(grid, false, 1e-9);
  nnsvolume::ModelPoints model;
  nnsvolume::ExteriorSpace exterior;
  ASSERT_TRUE(exterior.Build(cells, model.Read(grid))) << exterior.GetReason();
  // Each cell above against each below, in the sort's cell indices.
  auto index = [&cells](vtkIdType id)
  {
    for (std::int32_t c = 0; c < 4; ++c)
    {
      if (cells.InputId(c) == id)
      {
        return c;
      }
    }
    return -1;
  };
  const auto& pairs = exterior.GetTestedPairs();
  for (vtkIdType above : { 0, 1 })
  {
    for (vtkIdType below : { 2, 3 })
    {
      const std::pair<std::int32_t, std::int32_t> pair(
        std::min(index(above), index(below)), std::max(index(above), index(below)));
      EXPECT_TRUE(std::binary_search(pairs.begin(), pairs.end(), pair))
        << "cells " << above << " and " << below << " are not tested";
    }
  }
  EXPECT_EQ(exterior.FacingPairs, 4);
  // Each tested pair's plane, found once: separating where the two are apart, else the plane
  // of their least overlap (the two triangulations of the quadrilateral overlap).
  // Whether a pair overlaps for certain, and the cells of the pairs that may not: those
  // whose screen data a view needs.
  const auto& planes = exterior.GetSeparatingPlanes();
  const auto& overlap = exterior.GetPairsOverlap();
  ASSERT_EQ(planes.size(), pairs.size());
  ASSERT_EQ(overlap.size(), pairs.size());
  int overlapping = 0, certain = 0;
  std::vector<std::int32_t> screenTested;
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    double plane[4], least[4];
    bool overlaps = false;
    const bool apart = nnsvolume::FindSeparatingPlane(
      cells, model.Read(grid), pairs[k].first, pairs[k].second, plane, least, &overlaps);
    overlapping += !apart;
    certain += overlaps;
    EXPECT_EQ(overlap[k] != 0, overlaps) << "pair " << k;
    if (!overlaps)
    {
      screenTested.push_back(pairs[k].first);
      screenTested.push_back(pairs[k].second);
    }
    for (int i = 0; i < 4; ++i)
    {
      EXPECT_TRUE(std::isfinite(planes[k][i])) << "pair " << k;
      EXPECT_EQ(planes[k][i], apart ? plane[i] : least[i]) << "pair " << k;
    }
  }
  EXPECT_GT(overlapping, 0);
  EXPECT_GT(certain, 0);
  std::sort(screenTested.begin(), screenTested.end());
  screenTested.erase(std::unique(screenTested.begin(), screenTested.end()), screenTested.end());
  EXPECT_EQ(exterior.GetScreenTestedCells(), screenTested);
}

// The pairs whose cells overlap for certain (ExteriorSpace::GetPairsOverlap()) need no screen
// test: their overlap has volume, so their projections overlap from every eye.  On a real
// mesh with both kinds of tested pairs -- OpenFOAM's flange with its polyhedra decomposed,
// tetrahedralised: inverted and overlapping tetrahedra -- the flags are FindSeparatingPlane's,
// only the other pairs' cells get screen data (GetScreenTestedCells()), and from a few eyes
// the full screen tests find every certain pair's projections overlapping.
TEST(ExteriorSpace, PairsThatOverlapForCertainNeedNoScreenTest)
{
  MeshExterior mesh("openfoam/flange-decomposed.vtu", true);
  ASSERT_TRUE(mesh.Built) << mesh.Exterior.GetReason();
  vtkUnstructuredGrid* grid = mesh.Grid;
  const nnsvolume::ConvexCells& cells = mesh.Cells;
  const nnsvolume::ExteriorSpace& exterior = mesh.Exterior;
  const auto& pairs = exterior.GetTestedPairs();
  const auto& overlap = exterior.GetPairsOverlap();
  const auto& planes = exterior.GetSeparatingPlanes();
  ASSERT_EQ(overlap.size(), pairs.size());
  std::vector<std::int32_t> screenTested;
  size_t certain = 0;
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    double plane[4], least[4];
    bool overlapping = false;
    nnsvolume::FindSeparatingPlane(
      cells, mesh.Points, pairs[k].first, pairs[k].second, plane, least, &overlapping);
    ASSERT_EQ(overlap[k] != 0, overlapping) << "pair " << k;
    certain += overlapping;
    if (!overlapping)
    {
      for (std::int32_t c : { pairs[k].first, pairs[k].second })
      {
        if (cells.HasPlanes(c))
        {
          screenTested.push_back(c);
        }
      }
    }
  }
  std::sort(screenTested.begin(), screenTested.end());
  screenTested.erase(std::unique(screenTested.begin(), screenTested.end()), screenTested.end());
  EXPECT_EQ(exterior.GetScreenTestedCells(), screenTested);
  // Both kinds, many of each.
  EXPECT_GT(certain, pairs.size() / 5);
  EXPECT_LT(certain, pairs.size());
  EXPECT_LT(screenTested.size(), exterior.GetTestedCells().size());

  double bounds[6];
  grid->GetBounds(bounds);
  const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
    (bounds[4] + bounds[5]) / 2 };
  const double size = bounds[1] - bounds[0];
  const double directions[4][3] = { { 0, 0, 1 }, { 1, 0.3, 0.2 }, { -0.4, 1, -0.6 },
    { 0.2, -0.7, -1 } };
  for (const auto& d : directions)
  {
    vtkNew<vtkCamera> camera;
    camera->SetFocalPoint(centre);
    camera->SetPosition(
      centre[0] + 3 * size * d[0], centre[1] + 3 * size * d[1], centre[2] + 3 * size * d[2]);
    camera->SetViewUp(d[1] - d[2], d[2] - d[0], d[0] - d[1]);
    camera->SetClippingRange(0.1 * size, 10 * size);
    nnsvolume::ScreenView view;
    vtkNew<vtkMatrix4x4> identity;
    view.Transform(grid, camera, identity);
    view.ComputeExtents(cells, nullptr);
    size_t decided = 0;
    for (size_t k = 0; k < pairs.size(); ++k)
    {
      if (!overlap[k])
      {
        continue;
      }
      // The screen tests and the plane; only where the eye lies in the plane the full tests.
      const nnsvolume::Order full = nnsvolume::CompareSeparated(
        cells, view, pairs[k].first, pairs[k].second, planes[k].data(), nullptr);
      const nnsvolume::Order alone = nnsvolume::CompareOverlapping(view, planes[k].data(), nullptr);
      if (alone != nnsvolume::Order::None)
      {
        ASSERT_EQ(full, alone) << "pair " << k;
        ++decided;
      }
    }
    EXPECT_GT(decided, certain * 9 / 10);
  }
}

// Cells that overlap another for certain have no relations through leaves in the order
// (their pieces of plane with leaves come last, past GetNumberOfOrderingAdjacencies(): such a
// leaf may lie partly inside the other cell, and those relations tied most of this mesh into
// one strongly connected component); they keep their centres for the order's depth roots.  A
// mesh without such cells, or with fewer than one in 200, keeps every piece and no centres.
TEST(ExteriorSpace, LeavesOfOverlappingCellsAreLeftOutOfTheOrder)
{
  MeshExterior mesh("openfoam/flange-decomposed.vtu", true);
  ASSERT_TRUE(mesh.Built) << mesh.Exterior.GetReason();
  vtkUnstructuredGrid* grid = mesh.Grid;
  const nnsvolume::ConvexCells& cells = mesh.Cells;
  const double* points = mesh.Points;
  const nnsvolume::ExteriorSpace& exterior = mesh.Exterior;
  const vtkIdType n = cells.GetNumberOfCells();

  // The overlapping cells: those of the pairs that overlap for certain.
  std::vector<std::int32_t> overlapping;
  for (size_t k = 0; k < exterior.GetTestedPairs().size(); ++k)
  {
    if (exterior.GetPairsOverlap()[k])
    {
      overlapping.push_back(exterior.GetTestedPairs()[k].first);
      overlapping.push_back(exterior.GetTestedPairs()[k].second);
    }
  }
  std::sort(overlapping.begin(), overlapping.end());
  overlapping.erase(std::unique(overlapping.begin(), overlapping.end()), overlapping.end());
  EXPECT_EQ(exterior.GetOverlappingCells(), overlapping);
  ASSERT_FALSE(overlapping.empty());

  // The order's pieces first, then exactly those between a leaf and an overlapping cell.
  const auto& adjacencies = exterior.GetAdjacencies();
  const size_t ordering = exterior.GetNumberOfOrderingAdjacencies();
  auto overlaps = [&](std::int32_t node)
  { return node < n && std::binary_search(overlapping.begin(), overlapping.end(), node); };
  size_t left = 0;
  for (size_t k = 0; k < adjacencies.size(); ++k)
  {
    const auto& a = adjacencies[k];
    const bool leaf = a.Back >= n || a.Front >= n;
    const bool out = leaf && (overlaps(a.Back) || overlaps(a.Front));
    ASSERT_EQ(out, k >= ordering) << "piece " << k;
    left += out;
  }
  EXPECT_GT(left, 0u);
  EXPECT_LT(left, adjacencies.size() / 2);

  // Each cell's centre: the mean of its points, from the origin given.
  const auto& centres = exterior.GetCellCentres();
  ASSERT_EQ(centres.size(), static_cast<size_t>(n));
  double bounds[6];
  grid->GetBounds(bounds);
  const double size = bounds[1] - bounds[0];
  const double* origin = exterior.GetCentreOrigin();
  for (vtkIdType c = 0; c < n; c += 7)
  {
    double mean[3] = { 0, 0, 0 };
    for (int i = 0; i < cells.NumberOfPoints(c); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        mean[k] += points[3 * cells.Points(c)[i] + k] / cells.NumberOfPoints(c);
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_NEAR(origin[k] + centres[c][k], mean[k], 1e-6 * size) << "cell " << c;
    }
  }

  // The view's depth of a point: 0 at the eye, the distance along the view direction.
  const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
    (bounds[4] + bounds[5]) / 2 };
  for (bool parallel : { false, true })
  {
    vtkNew<vtkCamera> camera;
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + 2 * size, centre[1] - size, centre[2] + 0.5 * size);
    camera->SetParallelProjection(parallel);
    nnsvolume::ScreenView view;
    vtkNew<vtkMatrix4x4> identity;
    view.Transform(grid, camera, identity);
    const double* d = view.Depth;
    const double* eye = camera->GetPosition();
    EXPECT_NEAR(d[0] * eye[0] + d[1] * eye[1] + d[2] * eye[2] + d[3], 0, 1e-9 * size);
    EXPECT_NEAR(d[0] * centre[0] + d[1] * centre[1] + d[2] * centre[2] + d[3],
      camera->GetDistance(), 1e-9 * size);
  }

  // A mesh of cells that do not overlap: every piece ordered, no centres kept.
  MeshExterior valid("gmsh/part-tetra.vtu", false);
  ASSERT_TRUE(valid.Built);
  const nnsvolume::ExteriorSpace& validExterior = valid.Exterior;
  EXPECT_TRUE(validExterior.GetOverlappingCells().empty());
  EXPECT_EQ(validExterior.GetNumberOfOrderingAdjacencies(), validExterior.GetAdjacencies().size());
  EXPECT_TRUE(validExterior.GetCellCentres().empty());

  // A mesh with a few overlapping cells (the whole flange: 82 of 19,314, under one in 200)
  // keeps their pieces too: they tie no large component, and the order keeps its walk.
  MeshExterior whole("openfoam/flange-whole.vtu", false);
  ASSERT_TRUE(whole.Built);
  const nnsvolume::ExteriorSpace& fewExterior = whole.Exterior;
  EXPECT_FALSE(fewExterior.GetOverlappingCells().empty());
  EXPECT_LT(200 * fewExterior.GetOverlappingCells().size(),
    static_cast<size_t>(whole.Cells.GetNumberOfCells()));
  EXPECT_FALSE(fewExterior.LeavesLeftOut());
  EXPECT_EQ(fewExterior.GetNumberOfOrderingAdjacencies(), fewExterior.GetAdjacencies().size());
  EXPECT_TRUE(fewExterior.GetCellCentres().empty());
  EXPECT_TRUE(exterior.LeavesLeftOut());
}
