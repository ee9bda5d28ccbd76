// SPDX-License-Identifier: BSD-3-Clause
// Times full InitTraversal/GetNextCells traversals of vtkNNSVisibilitySort against VTK's
// vtkCellCenterDepthSort on tetrahedralised wavelets of growing size, side by side in one
// run, and prints a table of median seconds over several views (after a warm-up view).
//
//   NNSVolumeBenchmarkSort [max-cells] [views] [NNS_LIST seconds limit]
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> MakeWavelet(int half)
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-half, half, -half, half, -half, half);
  vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
  tetrahedralise->SetInputConnection(wavelet->GetOutputPort());
  tetrahedralise->Update();
  return tetrahedralise->GetOutput();
}

// Median seconds of one full traversal, over `views` camera positions after a warm-up.
double TimeSort(vtkVisibilitySort* sort, vtkUnstructuredGrid* grid, int views)
{
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 100);
  camera->SetClippingRange(1, 300);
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
    if (count != grid->GetNumberOfCells())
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
  // A wavelet of (2h)^3 voxels gives 5 (2h)^3 tetrahedra.
  for (int half = 6; 5.0 * std::pow(2.0 * half, 3) <= maxCells * 1.01; half = int(half * 1.26 + 1))
  {
    auto grid = MakeWavelet(half);
    const long long cells = grid->GetNumberOfCells();
    vtkNew<vtkCellCenterDepthSort> centre;
    const double reference = TimeSort(centre, grid, views);
    std::printf("| %lld | vtkCellCenterDepthSort | %.4f | 1.00 |\n", cells, reference);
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
      if (method == vtkNNSVisibilitySort::NNS_LIST && seconds * 2.5 > listLimit)
      {
        timeList = false;
      }
    }
    std::fflush(stdout);
  }
  return 0;
}
