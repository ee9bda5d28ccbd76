// SPDX-License-Identifier: BSD-3-Clause
// Inputs that must end well in vtkNNSVisibilitySort, with every method: bad cells are left
// out with one warning naming them and the rest is ordered (a permutation of the good cells,
// correct by the ray oracle where an order exists); hostile geometry (intersecting cells,
// long cycles, everything overlapping on screen, the eye inside the grid or on a face's
// plane, huge and tiny coordinates) terminates within the O(n^2) pair bound.
#include "NNSRayOracle.h"
#include "NNSSortedPieces.h"
#include "NNSTestGeometry.h"
#include "NNSTestScenes.h"

#include "vtkNNSVisibilitySort.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
const int Methods[] = { vtkNNSVisibilitySort::EXACT, vtkNNSVisibilitySort::NNS_LIST,
  vtkNNSVisibilitySort::ROUGH };

struct Sorted
{
  std::vector<vtkIdType> Order;
  std::vector<std::string> Warnings, Errors;
  long long PairsTested = 0; // pairs given to the paper's tests (test 1 reached)
  long long Moves = 0;
  long long Cycles = 0;
  long long CycleCells = 0;
  long long Skipped = 0;
  long long Split = 0;                                  // cells sorted by their tetrahedra
  long long Sorted = 0;                                 // GetNumberOfSortedCells()
  std::vector<std::pair<vtkIdType, vtkIdType>> Entries; // (cell, piece) as returned
};

Sorted Sort(vtkUnstructuredGrid* grid, vtkCamera* camera, int method)
{
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethod(method);
  Sorted result;
  vtkNew<vtkCallbackCommand> catcher;
  catcher->SetClientData(&result);
  catcher->SetCallback(
    [](vtkObject*, unsigned long event, void* data, void* text)
    {
      auto* r = static_cast<Sorted*>(data);
      (event == vtkCommand::ErrorEvent ? r->Errors : r->Warnings)
        .emplace_back(text ? static_cast<const char*>(text) : "");
    });
  sort->AddObserver(vtkCommand::WarningEvent, catcher);
  sort->AddObserver(vtkCommand::ErrorEvent, catcher);
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->SetDirectionToBackToFront();
  sort->InitTraversal();
  std::set<vtkIdType> returned;
  for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
  {
    vtkIdTypeArray* pieces = sort->GetLastCellPieces();
    EXPECT_EQ(pieces->GetNumberOfTuples(), ids->GetNumberOfTuples());
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      // A split cell comes back once per piece: its first place counts.
      const vtkIdType id = ids->GetValue(i);
      result.Entries.emplace_back(id, pieces->GetValue(i));
      if (returned.insert(id).second)
      {
        result.Order.push_back(id);
      }
      else
      {
        EXPECT_GE(pieces->GetValue(i), 0) << "cell " << id << " returned twice whole";
      }
    }
  }
  result.Split = sort->GetNumberOfSplitCells();
  result.Sorted = sort->GetNumberOfSortedCells();
  result.PairsTested = sort->GetNumberOfPairsTested(1);
  result.Moves = sort->GetNumberOfMoves();
  result.Cycles = sort->GetNumberOfCyclesBroken();
  vtkNew<vtkIdTypeArray> cycle;
  sort->GetCycleCellIds(cycle);
  result.CycleCells = cycle->GetNumberOfTuples();
  result.Skipped = sort->GetNumberOfSkippedCells();
  return result;
}

// Is order a permutation of `expected` (in any order)?
bool SameCells(std::vector<vtkIdType> order, std::vector<vtkIdType> expected)
{
  std::sort(order.begin(), order.end());
  std::sort(expected.begin(), expected.end());
  return order == expected;
}

std::vector<vtkIdType> Range(vtkIdType first, vtkIdType last)
{
  std::vector<vtkIdType> ids(last - first);
  std::iota(ids.begin(), ids.end(), first);
  return ids;
}

bool Mentions(const std::vector<std::string>& messages, const std::string& text)
{
  return std::any_of(messages.begin(), messages.end(),
    [&](const std::string& m) { return m.find(text) != std::string::npos; });
}

vtkSmartPointer<vtkCamera> Camera(const std::array<double, 3>& position,
  const std::array<double, 3>& focal, bool parallel, const std::array<double, 3>& up = { 0, 0, 1 })
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(50);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(3);
  camera->SetClippingRange(0.01, 100);
  return camera;
}

// The pair bound of the fine tuning.  EXACT compares each unordered pair at most once.
// NNS_LIST tests each ordered pair at most once passing, and each failure leads to a move
// or a broken cycle (P fails at Q, Q at P, P at Q again is a cycle of two): at most
// n (n - 1) + moves + cycles, with at most n (n + 1) / 2 moves (each move tags a new cell,
// and tags are cleared only when a cell is drawn).  Both O(n^2).
long long PairBound(vtkIdType n)
{
  return static_cast<long long>(n) * (n - 1);
}
void ExpectWithinBound(const Sorted& s, vtkIdType n, int method)
{
  if (method == vtkNNSVisibilitySort::EXACT)
  {
    EXPECT_LE(s.PairsTested, PairBound(n) / 2);
  }
  else if (method == vtkNNSVisibilitySort::NNS_LIST)
  {
    EXPECT_LE(s.Moves, static_cast<long long>(n) * (n + 1) / 2);
    EXPECT_LE(s.PairsTested, PairBound(n) + s.Moves + s.Cycles);
  }
  else
  {
    EXPECT_EQ(s.PairsTested, 0);
  }
}

// Violations summed over a few views (perspective and parallel), with `method`.
long long Violations(
  vtkUnstructuredGrid* grid, int method, const std::vector<vtkSmartPointer<vtkCamera>>& cameras)
{
  long long violations = 0;
  for (const auto& camera : cameras)
  {
    const Sorted s = Sort(grid, camera, method);
    EXPECT_TRUE(SameCells(s.Order, Range(0, grid->GetNumberOfCells())));
    violations += nnsoracle::CountViolations(grid, camera, nullptr, s.Order, 40, 40).Violations;
  }
  return violations;
}
}

// Every kind of bad cell, appended to a good grid: one warning names each kind with its
// count, the good cells are all ordered, the bad ones not at all, with every method.
TEST(BadInput, BadCellsAreSkippedWithTheirReason)
{
  auto grid = nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, 3);
  const vtkIdType good = grid->GetNumberOfCells();
  vtkPoints* points = grid->GetPoints();
  auto add = [&](double x, double y, double z) { return points->InsertNextPoint(x, y, z); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const vtkIdType o = add(0.2, 0.2, 0.2), a = add(0.8, 0.2, 0.2), b = add(0.2, 0.8, 0.2),
                  c = add(0.2, 0.2, 0.8), d = add(0.8, 0.8, 0.2);
  auto tetra = [&](vtkIdType p0, vtkIdType p1, vtkIdType p2, vtkIdType p3)
  {
    const vtkIdType ids[4] = { p0, p1, p2, p3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  };
  // Not 3-D: a triangle, a quad, a line, a polyline, a vertex, a polyvertex.
  const vtkIdType flat[4] = { o, a, d, b };
  grid->InsertNextCell(VTK_TRIANGLE, 3, flat);
  grid->InsertNextCell(VTK_QUAD, 4, flat);
  grid->InsertNextCell(VTK_LINE, 2, flat);
  grid->InsertNextCell(VTK_POLY_LINE, 3, flat);
  grid->InsertNextCell(VTK_VERTEX, 1, flat);
  grid->InsertNextCell(VTK_POLY_VERTEX, 4, flat);
  // Point ids out of range, and too few ids for the type.
  tetra(o, a, b, 1 << 30);
  tetra(o, a, -1, c);
  grid->InsertNextCell(VTK_HEXAHEDRON, 4, flat);
  // Zero volume: a repeated point, four coplanar points, all points the same.
  tetra(o, a, a, c);
  tetra(o, a, d, b);
  tetra(o, o, o, o);
  // NaN and infinite coordinates; coordinates beyond 1e100.
  tetra(o, a, b, add(nan, 0.5, 0.5));
  tetra(o, a, b, add(0.5, -inf, 0.5));
  tetra(o, a, b, add(0.5, 0.5, 1e120));
  // Not convex: a bow-tie hexahedron (two points swapped) and a twisted one (top turned
  // half round).  These are sorted (by their tetrahedra), not skipped.
  const vtkIdType e = add(0.2, 0.2, 0.8), f = add(0.8, 0.2, 0.8), g = add(0.8, 0.8, 0.8),
                  h = add(0.2, 0.8, 0.8);
  const vtkIdType bowTie[8] = { o, a, b, d, e, f, g, h };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, bowTie);
  const vtkIdType twisted[8] = { o, a, d, b, g, h, e, f };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, twisted);
  // Polyhedra with bad face lists: a face with a point not of the cell, an open surface, an
  // edge on three faces, a face of two points, a face using an edge twice, too few faces.
  const vtkIdType cellPoints[4] = { o, a, b, c };
  const vtkIdType foreign[] = { 3, o, a, b, 3, o, a, c, 3, a, b, c, 3, o, b, d };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, cellPoints, 4, foreign);
  const vtkIdType open[] = { 3, o, a, b, 3, o, a, c, 3, a, b, c };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, cellPoints, 3, open);
  const vtkIdType threeFaces[] = { 3, o, a, b, 3, o, a, c, 3, a, b, c, 3, o, b, c, 3, o, a, c };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, cellPoints, 5, threeFaces);
  const vtkIdType twoPoints[] = { 3, o, a, b, 3, o, a, c, 3, a, b, c, 2, o, b, 3, o, b, c };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, cellPoints, 5, twoPoints);
  const vtkIdType edgeTwice[] = { 3, o, a, b, 3, o, a, c, 3, a, b, c, 5, o, b, c, b, c };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, cellPoints, 4, edgeTwice);
  const vtkIdType fewFaces[] = { 3, o, a, b, 3, o, a, c };
  grid->InsertNextCell(VTK_POLYHEDRON, 4, cellPoints, 2, fewFaces);
  const vtkIdType bad = grid->GetNumberOfCells() - good;
  ASSERT_EQ(bad, 23);
  const vtkIdType bowTieId = good + 15, twistedId = good + 16;
  ASSERT_EQ(grid->GetCellType(bowTieId), VTK_HEXAHEDRON);
  ASSERT_EQ(grid->GetCellType(twistedId), VTK_HEXAHEDRON);
  std::vector<vtkIdType> kept = Range(0, good);
  kept.push_back(bowTieId);
  kept.push_back(twistedId);

  const auto camera = Camera({ 7, -9, 6 }, { 1.5, 1.5, 1.5 }, false);
  for (int method : Methods)
  {
    const Sorted s = Sort(grid, camera, method);
    EXPECT_TRUE(SameCells(s.Order, kept)) << method;
    EXPECT_EQ(s.Skipped, bad - 2);
    EXPECT_EQ(s.Sorted, good + 2);
    EXPECT_EQ(s.Split, 2);
    EXPECT_TRUE(s.Errors.empty());
    ASSERT_EQ(s.Warnings.size(), 2u);
    const std::string& w = s.Warnings[0];
    const std::string skipped = "Skipped 21 of " + std::to_string(good + bad) + " cells: ";
    for (const std::string& reason : { skipped, std::string("6 not linear 3-D cells"),
           std::string("3 with point ids out of range"),
           std::string("6 polyhedra with a bad face list"),
           std::string("2 with NaN or infinite coordinates"),
           std::string("1 with coordinates beyond 1e100"), std::string("3 of zero volume") })
    {
      EXPECT_NE(w.find(reason), std::string::npos) << "'" << reason << "' not in: " << w;
    }
    EXPECT_EQ(w.find("not convex"), std::string::npos) << w;
    EXPECT_NE(s.Warnings[1].find("2 of " + std::to_string(good + bad) +
                " cells are not convex (faces fold over): they are sorted and drawn by their "
                "tetrahedra"),
      std::string::npos)
      << s.Warnings[1];
  }
}

// A polyhedron larger than the sort's 8-bit face indices and sizes hold (a prism over a
// 260-gon: 262 faces, two of 260 vertices) is refused with that reason, the rest sorted.
TEST(BadInput, PolyhedraTooLargeAreSkippedWithTheirReason)
{
  auto grid = nnsscenes::FaceConnectedGrid(VTK_HEXAHEDRON, 2);
  const vtkIdType good = grid->GetNumberOfCells();
  auto huge = nnsscenes::LargePolyhedra(260, 1);
  vtkPoints* points = grid->GetPoints();
  const vtkIdType offset = points->GetNumberOfPoints();
  for (vtkIdType i = 0; i < huge->GetNumberOfPoints(); ++i)
  {
    double p[3];
    huge->GetPoint(i, p);
    points->InsertNextPoint(p[0] + 5, p[1], p[2]);
  }
  vtkNew<vtkIdList> ids;
  huge->GetFaceStream(0, ids);
  std::vector<vtkIdType> stream(ids->begin(), ids->end());
  for (size_t k = 1, f = 0; f < static_cast<size_t>(stream[0]); ++f)
  {
    for (vtkIdType v = 0; v < stream[k]; ++v)
    {
      stream[k + 1 + v] += offset;
    }
    k += 1 + stream[k];
  }
  vtkIdType npts;
  const vtkIdType* pts;
  huge->GetCellPoints(0, npts, pts);
  std::vector<vtkIdType> cellPoints(pts, pts + npts);
  for (vtkIdType& id : cellPoints)
  {
    id += offset;
  }
  grid->InsertNextCell(VTK_POLYHEDRON, npts, cellPoints.data(), stream[0], stream.data() + 1);
  const auto camera = Camera({ 7, -9, 6 }, { 1.5, 1.5, 1.5 }, false);
  for (int method : Methods)
  {
    const Sorted s = Sort(grid, camera, method);
    EXPECT_TRUE(SameCells(s.Order, Range(0, good))) << method;
    EXPECT_EQ(s.Skipped, 1);
    ASSERT_EQ(s.Warnings.size(), 1u);
    EXPECT_NE(s.Warnings[0].find(
                "1 polyhedra of more than 254 faces or with a face of more than 255 vertices"),
      std::string::npos)
      << s.Warnings[0];
  }
}

// Cells that are degenerate in their ids but not in volume (a hexahedron collapsed to a
// wedge, one collapsed to a pyramid), cells of negative orientation, and a polyhedron whose
// faces are listed with mixed orientations: all kept and ordered correctly.
TEST(BadInput, CollapsedInvertedAndMixedOrientationCellsAreKept)
{
  nnsscenes::detail::Builder builder;
  // A column of cells along z: each a unit cell at height k.
  auto corner = [&](int k)
  {
    std::array<vtkIdType, 8> ids;
    for (int c = 0; c < 8; ++c)
    {
      const int x = (c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0;
      const int y = (c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0;
      ids[c] = builder.AddPoint(x + 0.1 * k, y, k + (c >= 4 ? 0.9 : 0.0));
    }
    return ids;
  };
  auto h0 = corner(0);
  const vtkIdType wedge[8] = { h0[0], h0[1], h0[2], h0[3], h0[4], h0[5], h0[5], h0[4] };
  builder.AddCell(VTK_HEXAHEDRON, 8, wedge);
  auto h1 = corner(1);
  const vtkIdType pyramid[8] = { h1[0], h1[1], h1[2], h1[3], h1[4], h1[4], h1[4], h1[4] };
  builder.AddCell(VTK_HEXAHEDRON, 8, pyramid);
  auto h2 = corner(2);
  const vtkIdType inverted[8] = { h2[4], h2[5], h2[6], h2[7], h2[0], h2[1], h2[2], h2[3] };
  builder.AddCell(VTK_HEXAHEDRON, 8, inverted);
  auto h3 = corner(3);
  const vtkIdType invertedTetra[4] = { h3[0], h3[2], h3[1], h3[4] };
  builder.AddCell(VTK_TETRA, 4, invertedTetra);
  auto h4 = corner(4);
  vtkIdType stream[30];
  nnsscenes::detail::HexFaceStream(h4.data(), stream);
  // Turn two of the six faces round.
  std::reverse(stream + 1, stream + 5);
  std::reverse(stream + 11, stream + 15);
  builder.AddPolyhedron(8, h4.data(), 6, stream);
  auto grid = builder.Finish();

  std::vector<vtkSmartPointer<vtkCamera>> cameras;
  for (bool parallel : { false, true })
  {
    cameras.push_back(Camera({ 4, -5, 7 }, { 0.5, 0.5, 2.5 }, parallel));
    cameras.push_back(Camera({ -3, 4, -2 }, { 0.5, 0.5, 2.5 }, parallel));
    cameras.push_back(Camera({ 0.5, 0.5, 12 }, { 0.5, 0.5, 2.5 }, parallel, { 0, 1, 0 }));
  }
  for (int method : { vtkNNSVisibilitySort::EXACT, vtkNNSVisibilitySort::NNS_LIST })
  {
    for (const auto& camera : cameras)
    {
      const Sorted s = Sort(grid, camera, method);
      EXPECT_TRUE(s.Warnings.empty()) << s.Warnings[0];
      EXPECT_EQ(s.Skipped, 0);
    }
    EXPECT_EQ(Violations(grid, method, cameras), 0) << method;
  }
}

// Faces far from planar (beyond any tolerance): sorted all the same, with a warning.
TEST(BadInput, FacesFarFromPlanarAreSortedWithAWarning)
{
  auto grid = nnsscenes::NonPlanarHexahedra(3, 0.3);
  const auto camera = Camera({ 8, -7, 5 }, { 1.5, 1.5, 1.5 }, false);
  for (int method : Methods)
  {
    const Sorted s = Sort(grid, camera, method);
    EXPECT_TRUE(SameCells(s.Order, Range(0, grid->GetNumberOfCells())));
    ASSERT_EQ(s.Warnings.size(), 1u);
    EXPECT_NE(s.Warnings[0].find("faces far from planar"), std::string::npos) << s.Warnings[0];
    EXPECT_EQ(s.Split, 0);
    ExpectWithinBound(s, grid->GetNumberOfCells(), method);
  }
  // Slightly non-planar faces (within 5% of the cell's size) raise no warning.
  const Sorted mild =
    Sort(nnsscenes::NonPlanarHexahedra(3, 0.02), camera, vtkNNSVisibilitySort::EXACT);
  EXPECT_TRUE(mild.Warnings.empty());
}

// Cells that are not convex (a corner pushed past the cell's centre: faces that fold over):
// sorted by their tetrahedra, the pieces in order for the ray oracle from every side, with
// EXACT and NNS_LIST; ROUGH's order of the same pieces shows that the oracle sees mistakes.
TEST(BadInput, NonConvexCellsArePiecesInOrder)
{
  auto dented = nnsscenes::NonPlanarHexahedra(3, 0.0);
  {
    // Each corner of the block belongs to one cell: push it 20% past that cell's centre,
    // into the cell, whose faces then fold over (the split's apex is a vertex the cell is
    // star-shaped from).
    double bounds[6];
    dented->GetBounds(bounds);
    for (vtkIdType p = 0; p < dented->GetNumberOfPoints(); ++p)
    {
      double x[3];
      dented->GetPoint(p, x);
      const bool corner = (x[0] == bounds[0] || x[0] == bounds[1]) &&
        (x[1] == bounds[2] || x[1] == bounds[3]) && (x[2] == bounds[4] || x[2] == bounds[5]);
      for (vtkIdType c = 0; corner && c < dented->GetNumberOfCells(); ++c)
      {
        vtkIdType npts;
        const vtkIdType* pts;
        dented->GetCellPoints(c, npts, pts);
        if (std::find(pts, pts + npts, p) == pts + npts)
        {
          continue;
        }
        double centre[3] = { 0, 0, 0 };
        for (vtkIdType k = 0; k < npts; ++k)
        {
          double y[3];
          dented->GetPoint(pts[k], y);
          for (int j = 0; j < 3; ++j)
          {
            centre[j] += y[j] / npts;
          }
        }
        for (int j = 0; j < 3; ++j)
        {
          x[j] += 1.2 * (centre[j] - x[j]);
        }
        dented->GetPoints()->SetPoint(p, x);
        break;
      }
    }
    dented->GetPoints()->Modified();
  }
  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkUnstructuredGrid> Grid;
    vtkIdType NonConvex;
  };
  const Case cases[] = { { "dented corners", dented, 8 } };
  for (const Case& test : cases)
  {
    const vtkIdType n = test.Grid->GetNumberOfCells();
    double bounds[6];
    test.Grid->GetBounds(bounds);
    const std::array<double, 3> centre = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    const std::array<double, 3> eyes[] = { { 8, -7, 5 }, { -6, 5, 9 }, { 1.4, 1.6, -9 },
      { 9, 9, 1.4 } };
    long long roughViolations = 0;
    for (int method : Methods)
    {
      for (const auto& eye : eyes)
      {
        for (bool parallel : { false, true })
        {
          const auto camera = Camera(eye, centre, parallel);
          vtkNew<vtkNNSVisibilitySort> sort;
          sort->SetMethod(method);
          sort->SetInput(test.Grid);
          sort->SetCamera(camera);
          sort->SetDirectionToBackToFront();
          // The split warning is expected: an observer keeps it off the terminal without
          // GlobalWarningDisplayOff(), which would silence every later test in this process.
          vtkNew<vtkCallbackCommand> quiet;
          sort->AddObserver(vtkCommand::WarningEvent, quiet);
          sort->InitTraversal();
          EXPECT_EQ(sort->GetNumberOfSkippedCells(), 0) << test.Name;
          EXPECT_EQ(sort->GetNumberOfSortedCells(), n) << test.Name;
          EXPECT_GE(sort->GetNumberOfSplitCells(), test.NonConvex) << test.Name;
          EXPECT_GT(sort->GetNumberOfSplitCells(), 0) << test.Name;
          vtkIdType pieces = 0;
          const auto result = nnspieces::CountViolations(test.Grid, sort, camera, 48, &pieces);
          EXPECT_GT(pieces, sort->GetNumberOfSplitCells()) << test.Name;
          EXPECT_GT(result.PairsChecked, 0) << test.Name;
          if (method == vtkNNSVisibilitySort::ROUGH)
          {
            roughViolations += result.Violations;
            continue;
          }
          EXPECT_EQ(result.Violations, 0)
            << test.Name << ", " << sort->GetMethodAsString() << (parallel ? " parallel" : "");
        }
      }
    }
    EXPECT_GT(roughViolations, 0) << test.Name << ": the oracle sees no mistake at all";
  }
}

// Cells that intersect each other, all in one small region (every pair overlapping on
// screen): no correct order exists; every method terminates with a permutation, within
// the pair bound.
TEST(BadInput, IntersectingCellsAllOverlappingTerminateWithinTheBound)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  nnsscenes::detail::Builder builder;
  const int n = 60;
  for (int c = 0; c < n; ++c)
  {
    // A tetrahedron through the origin's neighbourhood, random orientation.
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k)
    {
      ids[k] = builder.AddPoint(jitter(random), jitter(random), jitter(random));
    }
    if (builder.Volume(ids) < 0)
    {
      std::swap(ids[1], ids[2]);
    }
    builder.AddCell(VTK_TETRA, 4, ids);
  }
  auto grid = builder.Finish();
  for (bool parallel : { false, true })
  {
    const auto camera = Camera({ 3, -4, 2 }, { 0, 0, 0 }, parallel);
    for (int method : Methods)
    {
      const Sorted s = Sort(grid, camera, method);
      EXPECT_TRUE(SameCells(s.Order, Range(0, n)));
      ExpectWithinBound(s, n, method);
      std::printf("intersecting, method %d, %s: %lld pairs tested (bound %lld), %lld moves, "
                  "%lld cycles broken\n",
        method, parallel ? "parallel" : "perspective", s.PairsTested, PairBound(n), s.Moves,
        s.Cycles);
    }
  }
}

// Plates stacked along the view direction, tilted alternately, all overlapping on screen:
// every pair is a candidate; within the bound, and ordered correctly.
TEST(BadInput, StackedOverlappingPlatesStayWithinTheBound)
{
  nnsscenes::detail::Builder builder;
  const int n = 80;
  for (int k = 0; k < n; ++k)
  {
    // Plate k at height n - k (cell 0 nearest a camera above), tilted a little.
    const double z = n - k;
    const double t = 0.2 * ((k % 2) ? 1 : -1);
    vtkIdType ids[8];
    const double xy[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
    for (int c = 0; c < 8; ++c)
    {
      const double* p = xy[c % 4];
      ids[c] = builder.AddPoint(p[0], p[1], z + t * p[0] + (c >= 4 ? 0.3 : 0.0));
    }
    builder.AddCell(VTK_HEXAHEDRON, 8, ids);
  }
  auto grid = builder.Finish();
  const auto camera = Camera({ 0.1, 0.2, 3.0 * n }, { 0, 0, 0 }, false, { 0, 1, 0 });
  for (int method : Methods)
  {
    const Sorted s = Sort(grid, camera, method);
    EXPECT_TRUE(SameCells(s.Order, Range(0, n)));
    ExpectWithinBound(s, n, method);
    std::printf("stacked plates, method %d: %lld pairs tested (bound %lld), %lld moves\n", method,
      s.PairsTested, PairBound(n), s.Moves);
  }
  EXPECT_EQ(Violations(grid, vtkNNSVisibilitySort::EXACT, { camera }), 0);
  EXPECT_EQ(Violations(grid, vtkNNSVisibilitySort::NNS_LIST, { camera }), 0);
}

// A cycle of many cells: Figure 4 around a 40-gon.  One cycle of all 40 sticks is found and
// broken; the order is a permutation; the bound holds.  (Without the list algorithm's
// memory of the pairs a head passed before it failed, NNS_LIST tests 1599 pairs here
// instead of 858.)
TEST(BadInput, LongCycleIsBrokenWithinTheBound)
{
  const int n = 40;
  auto grid = nnsscenes::InterlockingSticks(n);
  const auto camera = Camera({ 0, 0, 6 }, { 0, 0, 0.1 }, false, { 0, 1, 0 });
  for (int method : { vtkNNSVisibilitySort::EXACT, vtkNNSVisibilitySort::NNS_LIST })
  {
    const Sorted s = Sort(grid, camera, method);
    EXPECT_TRUE(SameCells(s.Order, Range(0, n)));
    EXPECT_GE(s.Cycles, 1) << method;
    EXPECT_EQ(s.CycleCells, n) << method;
    ExpectWithinBound(s, n, method);
    std::printf("cycle of %d sticks, method %d: %lld cycles broken, %lld cells in cycles, %lld "
                "pairs tested (bound %lld)\n",
      n, method, s.Cycles, s.CycleCells, s.PairsTested, PairBound(n));
    // Breaking one cycle leaves one pair of the ring drawn the wrong way, no more.
    EXPECT_LE(nnsoracle::CountViolations(grid, camera, nullptr, s.Order, 80, 80).Violations, 1);
  }
}

// The eye inside the grid, and the eye exactly on the plane of a layer of shared faces
// (looking along it: those faces are seen edge-on), in perspective; and parallel views
// along the axes, where every face of the structured grid is edge-on or facing the viewer.
// EXACT orders all of them correctly.  NNS_LIST, the paper's list algorithm, assumes the
// eye outside the cells: inside, its order is only close (the count is printed); EXACT,
// the default, is the one to fly through a grid with.
TEST(BadInput, EyeInsideOnAFacePlaneAndEdgeOnViews)
{
  for (int type : { VTK_HEXAHEDRON, VTK_TETRA, VTK_WEDGE })
  {
    auto grid = nnsscenes::FaceConnectedGrid(type, 4);
    const vtkIdType n = grid->GetNumberOfCells();
    double bounds[6];
    grid->GetBounds(bounds);
    const std::array<double, 3> centre = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    const double size = bounds[1] - bounds[0];
    // Inside, off every face plane, looking two ways.
    std::vector<vtkSmartPointer<vtkCamera>> inside;
    const std::array<double, 3> eye = { centre[0] + 0.13, centre[1] - 0.07, centre[2] + 0.11 };
    inside.push_back(Camera(eye, { bounds[1], bounds[3], bounds[5] }, false));
    inside.push_back(Camera(eye, { bounds[0], centre[1], bounds[4] }, false));
    std::vector<vtkSmartPointer<vtkCamera>> outside;
    // On the plane z = bounds[4] + size / 4 of a layer of faces, outside, looking along it.
    const double layer = bounds[4] + (bounds[5] - bounds[4]) / 4;
    outside.push_back(Camera({ centre[0] - 2 * size, centre[1] - 1.5 * size, layer },
      { centre[0], centre[1], layer }, false));
    // Parallel views along the axes.
    for (int axis = 0; axis < 3; ++axis)
    {
      std::array<double, 3> position = centre;
      position[axis] += 3 * size;
      outside.push_back(Camera(position, centre, true,
        axis == 2 ? std::array<double, 3>{ 0, 1, 0 } : std::array<double, 3>{ 0, 0, 1 }));
    }
    for (int method : { vtkNNSVisibilitySort::EXACT, vtkNNSVisibilitySort::NNS_LIST })
    {
      EXPECT_EQ(Violations(grid, method, outside), 0) << "type " << type << ", method " << method;
      const long long insideViolations = Violations(grid, method, inside);
      std::printf("eye inside a grid of %lld cells of type %d, method %d: %lld violations\n",
        static_cast<long long>(n), type, method, insideViolations);
      if (method == vtkNNSVisibilitySort::EXACT)
      {
        EXPECT_EQ(insideViolations, 0) << "type " << type;
      }
      for (const auto* cameras : { &inside, &outside })
      {
        for (const auto& camera : *cameras)
        {
          ExpectWithinBound(Sort(grid, camera, method), n, method);
        }
      }
    }
  }
}

// Huge and tiny coordinates: the scene and the camera scaled by 2^100 (1.3e30) and 2^-100
// (7.9e-31) -- powers of two, so that every coordinate scales exactly -- give the same
// order with every method: no absolute tolerance anywhere.
TEST(BadInput, HugeAndTinyCoordinatesGiveTheSameOrder)
{
  auto grid = nnsscenes::RandomConvexCells(120, 3);
  double bounds[6];
  grid->GetBounds(bounds);
  const std::array<double, 3> centre = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
    (bounds[4] + bounds[5]) / 2 };
  for (bool parallel : { false, true })
  {
    const auto camera = Camera({ centre[0] + 13, centre[1] - 17, centre[2] + 9 }, centre, parallel);
    for (double scale : { std::ldexp(1.0, 100), std::ldexp(1.0, -100) })
    {
      auto scaled = nnstest::ScaledGrid(grid, scale);
      auto far = nnstest::ScaledCamera(camera, scale);
      for (int method : Methods)
      {
        const Sorted expected = Sort(grid, camera, method);
        const Sorted s = Sort(scaled, far, method);
        EXPECT_TRUE(s.Warnings.empty() && s.Errors.empty());
        EXPECT_EQ(s.Order, expected.Order)
          << "scale " << scale << ", method " << method << (parallel ? ", parallel" : "");
      }
    }
  }
}
