// SPDX-License-Identifier: BSD-3-Clause
// The sort against the independent ray-casting oracle (NNSRayOracle.h): on every scene
// and every view, the EXACT and NNS_LIST orders must draw no pair of cells the wrong way.
// The same oracle finds VTK's vtkCellCenterDepthSort wrong on these scenes, which shows the
// oracle can fail; the counts are printed as a table (docs/correctness.md).
#include "NNSRayOracle.h"
#include "NNSTestScenes.h"

#include "vtkNNSPistonSource.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkCellType.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace
{
// Views around a scene: the six axis-aligned ones, then oblique ones.
std::vector<vtkSmartPointer<vtkCamera>> Views(vtkUnstructuredGrid* grid, bool parallel, int oblique)
{
  double bounds[6];
  grid->GetBounds(bounds);
  const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
    (bounds[4] + bounds[5]) / 2 };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  std::vector<vtkSmartPointer<vtkCamera>> views;
  auto add = [&](double dx, double dy, double dz, double ux, double uy, double uz)
  {
    auto camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetFocalPoint(centre);
    camera->SetPosition(
      centre[0] + 3 * radius * dx, centre[1] + 3 * radius * dy, centre[2] + 3 * radius * dz);
    camera->SetViewUp(ux, uy, uz);
    camera->SetViewAngle(40);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(1.05 * radius);
    camera->SetClippingRange(0.5 * radius, 6 * radius);
    views.push_back(camera);
  };
  add(1, 0, 0, 0, 0, 1);
  add(-1, 0, 0, 0, 0, 1);
  add(0, 1, 0, 0, 0, 1);
  add(0, -1, 0, 0, 0, 1);
  add(0, 0, 1, 0, 1, 0);
  add(0, 0, -1, 0, 1, 0);
  for (int k = 0; k < oblique; ++k)
  {
    // Golden-angle spiral of directions.
    const double z = 1 - 2 * (k + 0.5) / oblique;
    const double r = std::sqrt(1 - z * z);
    const double phi = 2.399963229728653 * k + 0.3;
    const double dx = r * std::cos(phi), dy = r * std::sin(phi);
    add(dx, dy, z, std::abs(z) > 0.9 ? 1 : 0, 0, std::abs(z) > 0.9 ? 0 : 1);
  }
  return views;
}

std::vector<vtkIdType> Traverse(
  vtkVisibilitySort* sort, vtkUnstructuredGrid* grid, vtkCamera* camera)
{
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->SetDirectionToBackToFront();
  sort->SetMaxCellsReturned(97);
  std::vector<vtkIdType> order;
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

// The oracle's violations of the sort's order (64x64 rays) summed over `views` views, the
// camera turned by `azimuth` and `elevation` degrees before each; `model` moves the cells.
long long OrbitViolations(vtkVisibilitySort* sort, vtkUnstructuredGrid* grid, vtkCamera* camera,
  vtkMatrix4x4* model, int views, double azimuth, double elevation = 0)
{
  long long violations = 0;
  for (int k = 0; k < views; ++k)
  {
    camera->Azimuth(azimuth);
    if (elevation != 0)
    {
      camera->Elevation(elevation);
      camera->OrthogonalizeViewUp();
    }
    violations +=
      nnsoracle::CountViolations(grid, camera, model, Traverse(sort, grid, camera), 64, 64)
        .Violations;
  }
  return violations;
}

struct Counts
{
  long long Exact = 0, List = 0, Centre = 0, Pairs = 0;
  int Views = 0;
};

// Runs the three sorts over the views and returns the violation counts.
Counts Check(const std::string& name, vtkUnstructuredGrid* grid, int oblique, bool withList,
  int rays = 48, bool skipParallelSideViews = false, bool useExteriorSpace = true)
{
  Counts counts;
  vtkNew<vtkNNSVisibilitySort> exact;
  exact->SetUseExteriorSpace(useExteriorSpace);
  vtkNew<vtkNNSVisibilitySort> list;
  list->SetMethodToNNSList();
  vtkNew<vtkCellCenterDepthSort> centre;
  for (int parallel = 0; parallel < 2; ++parallel)
  {
    const auto views = Views(grid, parallel != 0, oblique);
    for (size_t v = 0; v < views.size(); ++v)
    {
      // Views 0-3 look along x and y.
      if (skipParallelSideViews && parallel && v < 4)
      {
        continue;
      }
      const auto& camera = views[v];
      const auto e = nnsoracle::CountViolations(
        grid, camera, nullptr, Traverse(exact, grid, camera), rays, rays);
      counts.Exact += e.Violations;
      counts.Pairs += e.PairsChecked;
      for (const auto& example : e.Examples)
      {
        ADD_FAILURE() << name << ": EXACT draws cell " << example.first << " (in front) before "
                      << example.second << (parallel ? " (parallel)" : " (perspective)");
      }
      if (withList)
      {
        counts.List += nnsoracle::CountViolations(
          grid, camera, nullptr, Traverse(list, grid, camera), rays, rays)
                         .Violations;
      }
      counts.Centre += nnsoracle::CountViolations(
        grid, camera, nullptr, Traverse(centre, grid, camera), rays, rays)
                         .Violations;
      ++counts.Views;
    }
  }
  // | scene | cells | views | EXACT | NNS_LIST | vtkCellCenterDepthSort | (violations)
  std::printf("| %s | %lld | %d | %lld | %s | %lld |\n", name.c_str(),
    static_cast<long long>(grid->GetNumberOfCells()), counts.Views, counts.Exact,
    withList ? std::to_string(counts.List).c_str() : "-", counts.Centre);
  std::fflush(stdout);
  return counts;
}

vtkSmartPointer<vtkUnstructuredGrid> ReadData(const char* name)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((std::string(NNSVOLUME_TEST_DATA) + "/" + name).c_str());
  reader->Update();
  return reader->GetOutput();
}
}

TEST(ExactSort, FaceConnectedGridsOfEveryCellType)
{
  const std::pair<int, const char*> types[] = { { VTK_TETRA, "tetrahedra" },
    { VTK_HEXAHEDRON, "hexahedra (sheared)" }, { VTK_VOXEL, "voxels" }, { VTK_WEDGE, "wedges" },
    { VTK_PYRAMID, "pyramids" }, { VTK_PENTAGONAL_PRISM, "pentagonal prisms" },
    { VTK_HEXAGONAL_PRISM, "hexagonal prisms" }, { VTK_POLYHEDRON, "convex polyhedra" } };
  for (const auto& entry : types)
  {
    const int type = entry.first;
    auto grid = nnsscenes::FaceConnectedGrid(type, 4);
    const Counts c = Check(std::string("face-connected ") + entry.second, grid, 6, true);
    EXPECT_EQ(c.Exact, 0) << "cell type " << type;
    EXPECT_EQ(c.List, 0) << "cell type " << type;
    EXPECT_GT(c.Pairs, 0);
  }
}

TEST(ExactSort, NonConvexCavityRingAndSlidingInterface)
{
  const Counts cavity = Check("cavity", nnsscenes::CavityGrid(5), 8, true);
  EXPECT_EQ(cavity.Exact, 0);
  EXPECT_EQ(cavity.List, 0);
  const Counts ring = Check("ring", nnsscenes::RingGrid(6), 8, true);
  EXPECT_EQ(ring.Exact, 0);
  EXPECT_EQ(ring.List, 0);
  const Counts sliding = Check("sliding interface", nnsscenes::SlidingInterface(4), 8, true);
  EXPECT_EQ(sliding.Exact, 0);
  EXPECT_EQ(sliding.List, 0);
  EXPECT_GT(sliding.Centre, 0);
  vtkNew<vtkNNSPistonSource> piston;
  piston->SetResolution(2);
  piston->Update();
  const Counts p = Check("piston (Figure 3)", piston->GetOutput(), 8, true);
  EXPECT_EQ(p.Exact, 0);
  EXPECT_EQ(p.List, 0);
}

TEST(ExactSort, RandomCellsOfMixedSizesWithoutAdjacency)
{
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    const Counts c = Check("random convex cells, seed " + std::to_string(seed),
      nnsscenes::RandomConvexCells(60, seed), 10, true, 64);
    EXPECT_EQ(c.Exact, 0);
    EXPECT_EQ(c.List, 0);
  }
}

// Slightly non-planar faces (vertices moved by 2% of the spacing): no false cycles (delta)
// and no wrong pairs.  Parallel views along x and y are left out: they see the bent
// faces across z exactly edge-on on average, where each is crossed upwards by some rays
// and downwards by others -- a true cycle of the two cells, which no order satisfies and
// which the paper's delta is there to tolerate.
TEST(ExactSort, SlightlyNonPlanarHexahedra)
{
  auto grid = nnsscenes::NonPlanarHexahedra(5, 0.02);
  const Counts c = Check("non-planar hexahedra", grid, 8, true, 48, true);
  EXPECT_EQ(c.Exact, 0);
  EXPECT_EQ(c.List, 0);
  EXPECT_GT(c.Centre, 0);
  vtkNew<vtkNNSVisibilitySort> exact, list;
  list->SetMethodToNNSList();
  for (const auto& camera : Views(grid, false, 8))
  {
    Traverse(exact, grid, camera);
    Traverse(list, grid, camera);
    EXPECT_EQ(exact->GetNumberOfCyclesBroken(), 0);
    EXPECT_EQ(list->GetNumberOfCyclesBroken(), 0);
  }
}

// Real meshes nobody here wrote: gmsh's examples (Testing/Data/gmsh).
TEST(ExactSort, RealMeshesFromGmsh)
{
  auto tetra = ReadData("gmsh/part-tetra.vtu");
  ASSERT_GT(tetra->GetNumberOfCells(), 1000);
  const Counts t = Check("gmsh part, tetrahedra", tetra, 4, false, 40);
  EXPECT_EQ(t.Exact, 0);
  EXPECT_GT(t.Centre, 0);
  auto mixed = ReadData("gmsh/part-mixed.vtu");
  ASSERT_GT(mixed->GetNumberOfCells(), 1000);
  const Counts m = Check("gmsh part, mixed cells", mixed, 4, false, 40);
  EXPECT_EQ(m.Exact, 0);
}

// Polyhedra of 144 points with faces of 72 vertices (more than any fixed scratch array of
// 64 held): sorted whole, none skipped, in order by the ray oracle.
TEST(ExactSort, PolyhedraOfAnySize)
{
  auto grid = nnsscenes::LargePolyhedra(72, 2);
  ASSERT_EQ(grid->GetNumberOfCells(), 8);
  ASSERT_EQ(grid->GetCell(0)->GetNumberOfPoints(), 144);
  const Counts c = Check("polyhedra of 144 points, faces of 72", grid, 8, true, 64);
  EXPECT_EQ(c.Exact, 0);
  EXPECT_EQ(c.List, 0);
  EXPECT_GT(c.Pairs, 0);
  vtkNew<vtkNNSVisibilitySort> exact;
  for (const auto& camera : Views(grid, false, 4))
  {
    EXPECT_EQ(Traverse(exact, grid, camera).size(), 8u);
    EXPECT_EQ(exact->GetNumberOfSkippedCells(), 0);
  }
}

// The model transform moves the cells before viewing; the oracle sees it too.
TEST(ExactSort, HonoursTheModelTransform)
{
  auto grid = nnsscenes::RandomConvexCells(40, 7);
  vtkNew<vtkTransform> model;
  model->RotateX(40);
  model->RotateZ(25);
  model->Scale(1, 2, 0.5);
  model->Translate(3, 0, 1);
  vtkNew<vtkNNSVisibilitySort> exact;
  exact->SetModelTransform(model->GetMatrix());
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, -40, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(1, 100);
  EXPECT_EQ(OrbitViolations(exact, grid, camera, model->GetMatrix(), 8, 45), 0);
}

// A mirroring model transform turns every projected face the other way round on screen: the
// shared faces, oriented by that turn, must still order their cells (ScreenView::ScreenTurn).
TEST(ExactSort, HonoursAMirroringModelTransform)
{
  auto grid = nnsscenes::FaceConnectedGrid(VTK_TETRA, 5);
  for (bool parallel : { false, true })
  {
    vtkNew<vtkTransform> model;
    model->Scale(-1, 1, 1);
    model->RotateY(30);
    vtkNew<vtkNNSVisibilitySort> exact;
    exact->SetModelTransform(model->GetMatrix());
    vtkNew<vtkCamera> camera;
    camera->SetPosition(2, -30, 12);
    camera->SetFocalPoint(0.5, 0.5, 0.5);
    camera->SetViewUp(0, 0, 1);
    camera->SetParallelProjection(parallel);
    camera->SetClippingRange(1, 100);
    EXPECT_EQ(OrbitViolations(exact, grid, camera, model->GetMatrix(), 6, 60, 10), 0)
      << (parallel ? "parallel" : "perspective");
  }
}

// The shared faces' float planes (ConvexCells::GetSharedPlanes()) decide a face where the
// eye is clearly off its plane, the points elsewhere.  Blocks of tetrahedra and of hexahedra
// centred on the origin (faces whose planes pass through it: the points decide) and the same
// far from it (floats hold its planes' offsets to a few units in the seventh digit), each
// orbited closely, perspective and parallel: no violation.
TEST(ExactSort, SharedFacesNearAndFarFromTheOrigin)
{
  for (const auto& block : { std::make_pair(VTK_TETRA, -2.5), std::make_pair(VTK_TETRA, 1.0e5),
         std::make_pair(VTK_HEXAHEDRON, -2.0), std::make_pair(VTK_HEXAHEDRON, 1.0e5) })
  {
    auto grid = nnsscenes::FaceConnectedGrid(block.first, block.first == VTK_TETRA ? 5 : 4);
    const double offset = block.second;
    vtkNew<vtkPoints> moved;
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    {
      double p[3];
      grid->GetPoint(i, p);
      moved->InsertNextPoint(p[0] + offset, p[1] - 2 * offset, p[2] + 3 * offset);
    }
    grid->SetPoints(moved);
    double centre[3];
    grid->GetCenter(centre);
    for (bool parallel : { false, true })
    {
      vtkNew<vtkNNSVisibilitySort> exact;
      vtkNew<vtkCamera> camera;
      camera->SetFocalPoint(centre);
      camera->SetPosition(centre[0] + 3, centre[1] - 14, centre[2] + 6);
      camera->SetViewUp(0, 0, 1);
      camera->SetParallelProjection(parallel);
      camera->SetClippingRange(1, 100);
      EXPECT_EQ(OrbitViolations(exact, grid, camera, nullptr, 6, 60, 10), 0)
        << "cell type " << block.first << ", offset " << offset
        << (parallel ? ", parallel" : ", perspective");
    }
  }
}

// The paper's Figure 4: three sticks, each over one and under the other.  No order is right;
// the sort ends, reports one cycle of the three sticks, and draws exactly one pair wrong.
TEST(ExactSort, Figure4CycleOfThreeSticks)
{
  auto sticks = nnsscenes::InterlockingSticks();
  auto camera = nnsscenes::InterlockingSticksCamera();
  for (int method : { vtkNNSVisibilitySort::EXACT, vtkNNSVisibilitySort::NNS_LIST })
  {
    vtkNew<vtkNNSVisibilitySort> sort;
    sort->SetMethod(method);
    const auto order = Traverse(sort, sticks, camera);
    EXPECT_EQ(order.size(), 3u);
    EXPECT_EQ(sort->GetNumberOfCyclesBroken(), 1) << sort->GetMethodAsString();
    vtkNew<vtkIdTypeArray> cycle;
    sort->GetCycleCellIds(cycle);
    EXPECT_EQ(cycle->GetNumberOfTuples(), 3) << sort->GetMethodAsString();
    const auto result = nnsoracle::CountViolations(sticks, camera, nullptr, order, 96, 96);
    EXPECT_EQ(result.PairsChecked, 3);
    EXPECT_EQ(result.Violations, 1) << sort->GetMethodAsString();
  }
}

// EXACT without its exterior space (UseExteriorSpace off, as for a perspective eye inside
// the grid's box): the paper's tests on every pair of boundary cells whose projections
// overlap, still exact.
TEST(ExactSort, WithoutTheExteriorSpace)
{
  const Counts cavity =
    Check("cavity, pair tests only", nnsscenes::CavityGrid(5), 8, false, 48, false, false);
  EXPECT_EQ(cavity.Exact, 0);
  const Counts sliding = Check("sliding interface, pair tests only", nnsscenes::SlidingInterface(4),
    8, false, 48, false, false);
  EXPECT_EQ(sliding.Exact, 0);
  const Counts random = Check("random convex cells, pair tests only",
    nnsscenes::RandomConvexCells(60, 3), 8, false, 48, false, false);
  EXPECT_EQ(random.Exact, 0);
  const Counts mixed = Check("gmsh part, mixed cells, pair tests only",
    ReadData("gmsh/part-mixed.vtu"), 4, false, 40, false, false);
  EXPECT_EQ(mixed.Exact, 0);
}

// UseExteriorSpace switches how EXACT orders the boundary cells, and the profile says which
// ordering ran: its phases (timed, within the fine sort's time) and its counters.
TEST(ExactSort, ExteriorSpaceSwitchAndProfile)
{
  auto grid = nnsscenes::CavityGrid(5);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(7, -9, 5);
  camera->SetFocalPoint(0, 0, 0);
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetInput(grid);
  sort->SetCamera(camera);
  auto counter = [&sort](const std::string& name) -> vtkIdType
  {
    for (int c = 0; c < sort->GetNumberOfCounters(); ++c)
    {
      if (name == sort->GetCounterName(c))
      {
        return sort->GetCounterValue(c);
      }
    }
    return -1;
  };
  auto phases = [&sort]()
  {
    std::string names;
    double seconds = 0;
    for (int p = 0; p < sort->GetNumberOfPhases(); ++p)
    {
      names += std::string(sort->GetPhaseName(p)) + " ";
      seconds += sort->GetPhaseTime(p);
    }
    EXPECT_LE(seconds, sort->GetFineSortTime() + 1e-6);
    return names;
  };
  for (bool exterior : { true, false, true })
  {
    sort->SetUseExteriorSpace(exterior);
    sort->InitTraversal();
    EXPECT_EQ(sort->GetNumberOfSortedEntries(), grid->GetNumberOfCells());
    EXPECT_EQ(counter("exterior leaves") > 0, exterior);
    EXPECT_EQ(counter("boundary face pairs") > 0, !exterior);
    EXPECT_EQ(phases().find("exterior-space") != std::string::npos, exterior) << phases();
    EXPECT_NE(phases().find("components"), std::string::npos) << phases();
  }
  EXPECT_EQ(sort->GetPhaseName(sort->GetNumberOfPhases()), nullptr);
  EXPECT_EQ(sort->GetCounterValue(-1), 0);
  sort->SetMethodToRough();
  sort->InitTraversal();
  EXPECT_EQ(sort->GetNumberOfPhases(), 0);
  EXPECT_EQ(sort->GetNumberOfCounters(), 0);
}
