// SPDX-License-Identifier: BSD-3-Clause
// Times full InitTraversal/GetNextCells traversals of vtkNNSVisibilitySort against VTK's
// vtkCellCenterDepthSort on tetrahedralised wavelets of growing size, side by side in one
// run, and prints a table of median seconds over several views (after a warm-up view); then
// the same on the real meshes in Testing/Data (OpenFOAM's flange, gmsh's parts), whole and
// tetrahedralised by vtkDataSetTriangleFilter, and any more named in NNSVOLUME_BENCHMARK_MESHES.
//
//   NNSVolumeBenchmarkSort [max-cells] [views] [NNS_LIST seconds limit]
#include "vtkNNSVisibilitySort.h"

#include "NNSBenchmarkData.h"

#include "vtkCamera.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace
{
// A tetrahedralised wavelet of m^3 voxels: 5 m^3 tetrahedra.

// Median seconds of one full traversal, over `views` camera positions after a warm-up.
double TimeSort(vtkVisibilitySort* sort, vtkUnstructuredGrid* grid, int views)
{
  vtkNew<vtkCamera> camera;
  nnsbenchmark::AimCamera(camera, grid);
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->SetMaxCellsReturned(1000);
  std::vector<double> seconds;
  for (int v = 0; v <= views; ++v)
  {
    camera->Azimuth(37);
    camera->Elevation(11);
    camera->OrthogonalizeViewUp();
    const double start = vtkTimerLog::GetUniversalTime();
    vtkIdType count = 0;
    sort->InitTraversal();
    for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
    {
      count += ids->GetNumberOfTuples();
    }
    const double elapsed = vtkTimerLog::GetUniversalTime() - start;
    // The NNS sort returns a cell it orders by its tetrahedra once per piece.
    auto nns = vtkNNSVisibilitySort::SafeDownCast(sort);
    const vtkIdType expected = nns
      ? nns->GetNumberOfSortedEntries() + nns->GetNumberOfSkippedCells()
      : grid->GetNumberOfCells();
    if (count + (nns ? nns->GetNumberOfSkippedCells() : 0) != expected)
    {
      std::fprintf(stderr, "%s returned %lld of %lld cells\n", sort->GetClassName(),
        static_cast<long long>(count), static_cast<long long>(grid->GetNumberOfCells()));
    }
    if (v > 0)
    {
      seconds.push_back(elapsed);
    }
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}
}

int main(int argc, char* argv[])
{
  const double maxCells = argc > 1 ? std::atof(argv[1]) : 1.0e6;
  const int views = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  // NNS_LIST is timed while one traversal of it stays under this many seconds.
  const double listLimit = argc > 3 ? std::atof(argv[3]) : 60.0;

  std::printf("| cells | method | median s | ratio to vtkCellCenterDepthSort |\n");
  std::printf("|---:|---|---:|---:|\n");
  bool timeList = true;
  // 29, 37, 46, 58 double the cell count from about 125,000 to 1,000,000; 27 gives about
  // 100,000 and 55 about 830,000.
  const int sizes[] = { 13, 22, 27, 29, 37, 46, 55, 58 };
  std::vector<std::pair<long long, double>> exactTimes, centreTimes;
  for (int m : sizes)
  {
    if (5.0 * m * m * m > maxCells * 1.01)
    {
      break;
    }
    auto grid = nnsbenchmark::MakeWavelet(m);
    const long long cells = grid->GetNumberOfCells();
    vtkNew<vtkCellCenterDepthSort> centre;
    const double reference = TimeSort(centre, grid, views);
    std::printf("| %lld | vtkCellCenterDepthSort | %.4f | 1.00 |\n", cells, reference);
    centreTimes.emplace_back(cells, reference);
    const int methods[] = { vtkNNSVisibilitySort::ROUGH, vtkNNSVisibilitySort::EXACT,
      vtkNNSVisibilitySort::NNS_LIST };
    for (int method : methods)
    {
      if (method == vtkNNSVisibilitySort::NNS_LIST && !timeList)
      {
        continue;
      }
      vtkNew<vtkNNSVisibilitySort> nns;
      nns->SetMethod(method);
      const double seconds =
        TimeSort(nns, grid, method == vtkNNSVisibilitySort::NNS_LIST ? 1 : views);
      std::printf("| %lld | vtkNNSVisibilitySort %s | %.4f | %.2f |\n", cells,
        nns->GetMethodAsString(), seconds, seconds / reference);
      if (method == vtkNNSVisibilitySort::EXACT)
      {
        exactTimes.emplace_back(cells, seconds);
      }
      if (method == vtkNNSVisibilitySort::NNS_LIST && seconds * 2.5 > listLimit)
      {
        timeList = false;
      }
    }
    std::fflush(stdout);
  }

  // Cost of each doubling of n from about 125,000 cells on.
  std::printf("\n| cells | doubled to | EXACT time ratio | vtkCellCenterDepthSort time ratio |\n");
  std::printf("|---:|---:|---:|---:|\n");
  for (size_t i = 0; i < exactTimes.size(); ++i)
  {
    for (size_t j = i + 1; j < exactTimes.size(); ++j)
    {
      const long long from = exactTimes[i].first, to = exactTimes[j].first;
      if (from < 120000 || to < 1.8 * from || to > 2.2 * from)
      {
        continue;
      }
      std::printf("| %lld | %lld | %.2f | %.2f |\n", from, to,
        exactTimes[j].second / exactTimes[i].second, centreTimes[j].second / centreTimes[i].second);
      break;
    }
  }

  // Real meshes, whole and tetrahedralised.
  std::printf("\n| mesh | cells | vtkCellCenterDepthSort s | EXACT s | EXACT ratio | ROUGH "
              "ratio | EXACT cycles | split | skipped |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  // flange-xl-whole: 60,018 cells, 423,727 tetrahedra once tetrahedralised (the size issue 10
  // measured).
  std::vector<std::string> meshes = { "openfoam/flange-whole.vtu", "openfoam/flange-decomposed.vtu",
    "gmsh/part-mixed.vtu", "gmsh/part-tetra.vtu", "openfoam/flange-xl-whole.vtu" };
  // More meshes, too large to commit (NNSVOLUME_BENCHMARK_MESHES: paths separated by ':',
  // e.g. the 0.44 million tetrahedra of Testing/Data/gmsh/make_meshes.py --large 0.035).
  if (const char* more = std::getenv("NNSVOLUME_BENCHMARK_MESHES"))
  {
    std::string list = more;
    for (size_t start = 0; start < list.size();)
    {
      const size_t end = std::min(list.find(':', start), list.size());
      if (end > start)
      {
        meshes.push_back(list.substr(start, end - start));
      }
      start = end + 1;
    }
  }
  for (const std::string& mesh : meshes)
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(
      (mesh[0] == '/' ? mesh : std::string(NNSVOLUME_TEST_DATA) + "/" + mesh).c_str());
    reader->Update();
    vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
    tetrahedralise->SetInputConnection(reader->GetOutputPort());
    tetrahedralise->Update();
    for (int split = 0; split < 2; ++split)
    {
      vtkUnstructuredGrid* grid = split ? tetrahedralise->GetOutput() : reader->GetOutput();
      vtkNew<vtkCellCenterDepthSort> centre;
      const double reference = TimeSort(centre, grid, views);
      vtkNew<vtkNNSVisibilitySort> exact, rough;
      exact->GlobalWarningDisplayOff();
      rough->SetMethodToRough();
      const double seconds = TimeSort(exact, grid, views);
      const double roughSeconds = TimeSort(rough, grid, views);
      std::printf("| %s%s | %lld | %.4f | %.4f | %.2f | %.2f | %lld | %lld | %lld |\n",
        mesh.c_str(), split ? " tetrahedralised" : "",
        static_cast<long long>(grid->GetNumberOfCells()), reference, seconds, seconds / reference,
        roughSeconds / reference, static_cast<long long>(exact->GetNumberOfCyclesBroken()),
        static_cast<long long>(exact->GetNumberOfSplitCells()),
        static_cast<long long>(exact->GetNumberOfSkippedCells()));
      std::fflush(stdout);
    }
  }
  return 0;
}
