// SPDX-License-Identifier: BSD-3-Clause
// The same input and camera give the same order: on every run, with any number of threads
// and with every SMP backend this VTK has.  (Verdicts gathered from per-thread lists would
// make the order follow the threads' split of the work, as TBB, VTK 9.1's default backend,
// splits it differently from run to run.)  With NNSVOLUME_ORDER_FINGERPRINTS set, the test also
// writes one line per case, a hash of its order, to that file: ctest runs the suite under
// VTK_SMP_MAX_THREADS=1 and =2 and compares the two files (Testing/CMakeLists.txt).
#include "NNSTestGeometry.h"
#include "NNSTestScenes.h"

#include "vtkNNSPistonSource.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const int Methods[] = { vtkNNSVisibilitySort::EXACT, vtkNNSVisibilitySort::NNS_LIST,
  vtkNNSVisibilitySort::ROUGH };

std::vector<vtkIdType> Sort(vtkUnstructuredGrid* grid, vtkCamera* camera, int method)
{
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethod(method);
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->SetDirectionToBackToFront();
  sort->InitTraversal();
  std::vector<vtkIdType> order;
  for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      order.push_back(ids->GetValue(i));
    }
  }
  return order;
}

// FNV-1a over the ids.
std::uint64_t Hash(const std::vector<vtkIdType>& order)
{
  std::uint64_t h = 1469598103934665603ull;
  for (vtkIdType id : order)
  {
    h = (h ^ static_cast<std::uint64_t>(id)) * 1099511628211ull;
  }
  return h;
}

vtkSmartPointer<vtkCamera> Camera(const double position[3], const double focal[3], bool parallel)
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(50);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(3);
  return camera;
}

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  vtkSmartPointer<vtkCamera> Camera;
};

// Disjoint random cells (every pair a boundary pair: thousands of pair verdicts), the same
// scaled by 2^100 as in TestBadInput, and the piston (shared faces, a cavity, sliding walls).
std::vector<Case> Cases()
{
  std::vector<Case> cases;
  auto random = nnsscenes::RandomConvexCells(400, 3);
  double b[6];
  random->GetBounds(b);
  const double centre[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  const double eye[3] = { centre[0] + 13, centre[1] - 17, centre[2] + 9 };
  const double scale = std::ldexp(1.0, 100);
  for (bool parallel : { false, true })
  {
    const std::string projection = parallel ? "parallel" : "perspective";
    auto camera = Camera(eye, centre, parallel);
    cases.push_back({ "random-" + projection, random, camera });
    cases.push_back({ "random-2^100-" + projection, nnstest::ScaledGrid(random, scale),
      nnstest::ScaledCamera(camera, scale) });
  }
  vtkNew<vtkNNSPistonSource> piston;
  piston->Update();
  auto pistonGrid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  pistonGrid->ShallowCopy(piston->GetOutput());
  const double pistonEye[3] = { 4, -6, 5 }, pistonFocal[3] = { 0, 0, 1.7 };
  cases.push_back({ "piston", pistonGrid, Camera(pistonEye, pistonFocal, false) });
  return cases;
}

std::string Label(const Case& c, int method)
{
  return c.Name + " method " + std::to_string(method);
}
}

TEST(Determinism, RepeatedSortsGiveTheSameOrder)
{
  for (const Case& c : Cases())
  {
    for (int method : Methods)
    {
      const auto first = Sort(c.Grid, c.Camera, method);
      ASSERT_EQ(static_cast<vtkIdType>(first.size()), c.Grid->GetNumberOfCells())
        << Label(c, method);
      for (int run = 1; run < 4; ++run)
      {
        EXPECT_EQ(Sort(c.Grid, c.Camera, method), first) << Label(c, method) << ", run " << run;
      }
    }
  }
}

// In one process: 1, 2 and 4 threads, with the default backend and with STDThread (both
// builds have it; the default is Sequential in ParaView's VTK 9.2 and TBB in Debian's 9.1).
TEST(Determinism, ThreadCountAndBackendDoNotChangeTheOrder)
{
  const std::string backends[] = { vtkSMPTools::GetBackend(), "STDThread" };
  for (const Case& c : Cases())
  {
    for (int method : Methods)
    {
      std::vector<vtkIdType> expected;
      vtkSMPTools::LocalScope(vtkSMPTools::Config(1, "Sequential", false),
        [&]() { expected = Sort(c.Grid, c.Camera, method); });
      for (const std::string& backend : backends)
      {
        for (int threads : { 1, 2, 4 })
        {
          std::vector<vtkIdType> order;
          vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, backend, false),
            [&]() { order = Sort(c.Grid, c.Camera, method); });
          EXPECT_EQ(order, expected)
            << Label(c, method) << ", " << backend << " with " << threads << " threads";
        }
      }
    }
  }
}

// The orders as this process's backend and VTK_SMP_MAX_THREADS make them, for ctest to
// compare between processes.  Without NNSVOLUME_ORDER_FINGERPRINTS it only checks that
// every case sorts.
TEST(Determinism, WriteOrderFingerprints)
{
  const char* path = std::getenv("NNSVOLUME_ORDER_FINGERPRINTS");
  if (path)
  {
    std::remove(path); // a failed run leaves no file behind for the comparison
  }
  std::ostringstream lines;
  for (const Case& c : Cases())
  {
    for (int method : Methods)
    {
      const auto order = Sort(c.Grid, c.Camera, method);
      ASSERT_EQ(static_cast<vtkIdType>(order.size()), c.Grid->GetNumberOfCells())
        << Label(c, method);
      lines << Label(c, method) << ' ' << std::hex << Hash(order) << std::dec << '\n';
    }
  }
  if (path)
  {
    std::ofstream out(path);
    out << lines.str();
    ASSERT_TRUE(out.good()) << path;
  }
}
