// SPDX-License-Identifier: BSD-3-Clause
// Times full InitTraversal/GetNextCells traversals of vtkNNSVisibilitySort against VTK's
// vtkCellCenterDepthSort on tetrahedralised wavelets of growing size, side by side in one
// run, and prints a table of median seconds over several views (after a warm-up view); then
// the same on real meshes (by default the ones in Testing/Data: OpenFOAM's flange, gmsh's
// parts), whole and tetrahedralised by vtkDataSetTriangleFilter.  Run with --help for the
// options.
#include "vtkNNSVisibilitySort.h"

#include "NNSBenchmarkData.h"
#include "NNSBenchmarkOptions.h"

#include "vtkCamera.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct Settings
{
  double MaxCells = 1.0e6;
  int Views = 5;
  // NNS_LIST is timed while one traversal of it stays under this many seconds.
  double ListLimit = 60.0;
  std::string WaveletDir;
  std::vector<std::string> Meshes;
};

// The median seconds of each sort on one wavelet; List is negative where NNS_LIST is left out.
struct WaveletTimes
{
  long long Cells;
  double Centre;
  double Rough;
  double Exact;
  double List;
};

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

double TimeMethod(int method, vtkUnstructuredGrid* grid, int views)
{
  vtkNew<vtkNNSVisibilitySort> nns;
  nns->SetMethod(method);
  return TimeSort(nns, grid, views);
}

// The wavelets' table, one row per size, printed as each size is done.
bool TimeWavelets(const Settings& settings, std::vector<WaveletTimes>& rows)
{
  std::printf("| tetrahedra | vtkCellCenterDepthSort s | ROUGH s | ROUGH / centre | EXACT s "
              "| EXACT / centre | NNS_LIST s | NNS_LIST / centre |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  bool timeList = settings.ListLimit > 0;
  for (int m : nnsbenchmark::SortWaveletSizes)
  {
    if (nnsbenchmark::WaveletCells(m) > settings.MaxCells * 1.01)
    {
      break;
    }
    auto grid = nnsbenchmark::LoadWavelet(settings.WaveletDir, m);
    if (!grid)
    {
      return false;
    }
    WaveletTimes row{ grid->GetNumberOfCells(), 0, 0, 0, -1 };
    vtkNew<vtkCellCenterDepthSort> centre;
    row.Centre = TimeSort(centre, grid, settings.Views);
    row.Rough = TimeMethod(vtkNNSVisibilitySort::ROUGH, grid, settings.Views);
    row.Exact = TimeMethod(vtkNNSVisibilitySort::EXACT, grid, settings.Views);
    if (timeList)
    {
      row.List = TimeMethod(vtkNNSVisibilitySort::NNS_LIST, grid, 1);
      timeList = row.List * 2.5 <= settings.ListLimit;
    }
    std::printf("| %lld | %.4f | %.4f | %.2f | %.4f | %.2f |", row.Cells, row.Centre, row.Rough,
      row.Rough / row.Centre, row.Exact, row.Exact / row.Centre);
    if (row.List >= 0)
    {
      std::printf(" %.4f | %.1f |\n", row.List, row.List / row.Centre);
    }
    else
    {
      std::printf(" — | — |\n");
    }
    rows.push_back(row);
    std::fflush(stdout);
  }
  return true;
}

// The cost of each doubling of the cell count from about 120,000 cells on; no table where the
// wavelets are too small to double from there.
void PrintDoublings(const std::vector<WaveletTimes>& rows)
{
  bool header = false;
  for (size_t i = 0; i < rows.size(); ++i)
  {
    for (size_t j = i + 1; j < rows.size(); ++j)
    {
      const long long from = rows[i].Cells, to = rows[j].Cells;
      if (from < 120000 || to < 1.8 * from || to > 2.2 * from)
      {
        continue;
      }
      if (!header)
      {
        std::printf("\n| tetrahedra | doubled to | EXACT time ratio | vtkCellCenterDepthSort "
                    "time ratio | EXACT / centre |\n");
        std::printf("|---:|---:|---:|---:|---:|\n");
        header = true;
      }
      const double exact = rows[j].Exact / rows[i].Exact;
      const double centre = rows[j].Centre / rows[i].Centre;
      std::printf(
        "| %lld | %lld | %.2f | %.2f | %.2f |\n", from, to, exact, centre, exact / centre);
      break;
    }
  }
}

std::string BaseName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// One row of the real meshes' table.
void TimeMesh(const std::string& name, vtkUnstructuredGrid* grid, int views)
{
  vtkNew<vtkCellCenterDepthSort> centre;
  const double reference = TimeSort(centre, grid, views);
  vtkNew<vtkNNSVisibilitySort> exact, rough;
  exact->GlobalWarningDisplayOff();
  rough->SetMethodToRough();
  const double seconds = TimeSort(exact, grid, views);
  const double roughSeconds = TimeSort(rough, grid, views);
  std::printf("| %s | %lld | %.4f | %.4f | %.2f | %.4f | %.2f | %lld | %lld | %lld |\n",
    name.c_str(), static_cast<long long>(grid->GetNumberOfCells()), reference, roughSeconds,
    roughSeconds / reference, seconds, seconds / reference,
    static_cast<long long>(exact->GetNumberOfCyclesBroken()),
    static_cast<long long>(exact->GetNumberOfSplitCells()),
    static_cast<long long>(exact->GetNumberOfSkippedCells()));
  std::fflush(stdout);
}

// Real meshes, whole and tetrahedralised.
bool TimeMeshes(const Settings& settings)
{
  std::printf("\n| mesh | cells | vtkCellCenterDepthSort s | ROUGH s | ROUGH / centre | EXACT s | "
              "EXACT / centre | EXACT cycles | split | skipped |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  bool read = true;
  for (const std::string& mesh : settings.Meshes)
  {
    auto grid = nnsbenchmark::ReadGrid(mesh);
    if (!grid)
    {
      read = false;
      continue;
    }
    TimeMesh(BaseName(mesh), grid, settings.Views);
    vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
    tetrahedralise->SetInputData(grid);
    tetrahedralise->Update();
    TimeMesh(BaseName(mesh) + " tetrahedralised", tetrahedralise->GetOutput(), settings.Views);
  }
  return read;
}
}

int main(int argc, char* argv[])
{
  Settings settings;
  nnsbenchmark::Options options("NNSVolumeBenchmarkSort",
    "Times vtkNNSVisibilitySort (ROUGH, EXACT, NNS_LIST) against vtkCellCenterDepthSort on\n"
    "tetrahedralised wavelets of growing size, then on real meshes, whole and tetrahedralised:\n"
    "median seconds of a full traversal over --views views after a warm-up view.");
  options.Double("--max-cells", &settings.MaxCells, "N", "wavelets up to N tetrahedra (0: none)");
  options.Int("--views", &settings.Views, "N", "views timed per sort and mesh");
  options.Double("--list-limit", &settings.ListLimit, "SECONDS",
    "NNS_LIST is timed (one view) while a traversal is expected to stay under this (0: never)");
  options.String("--wavelet-dir", &settings.WaveletDir, "DIR",
    "read the wavelets that NNSVolumeBenchmarkWavelets wrote there instead of making them");
  options.Strings("--mesh", &settings.Meshes, "PATH",
    "a real mesh (.vtu), repeatable; without any, the meshes in Testing/Data");
  int status = 0;
  if (!options.Parse(argc, argv, status))
  {
    return status;
  }
  settings.Views = std::max(1, settings.Views);
  if (settings.Meshes.empty())
  {
    // flange-xl-whole: 60,018 cells, 423,727 tetrahedra once tetrahedralised.
    for (const char* mesh : { "openfoam/flange-whole.vtu", "openfoam/flange-decomposed.vtu",
           "openfoam/opposite_walls-whole.vtu", "openfoam/opposite_walls-decomposed.vtu",
           "gmsh/part-mixed.vtu", "gmsh/part-tetra.vtu", "openfoam/flange-xl-whole.vtu" })
    {
      settings.Meshes.push_back(std::string(NNSVOLUME_TEST_DATA) + "/" + mesh);
    }
  }
  std::printf("VTK version: %s\n\n", vtkVersion::GetVTKVersion());

  std::vector<WaveletTimes> rows;
  if (!TimeWavelets(settings, rows))
  {
    return 1;
  }
  PrintDoublings(rows);
  return TimeMeshes(settings) ? 0 : 1;
}
