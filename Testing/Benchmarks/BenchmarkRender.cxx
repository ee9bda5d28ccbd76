// SPDX-License-Identifier: BSD-3-Clause
// Frame time (sort + render, the camera moving every frame) of vtkNNSProjectedTetrahedraMapper
// with its defaults (exact sort, texture opacity, Williams-Max colour), with
// PER_FRAGMENT_COLOR and with PRE_INTEGRATED_COLOR against VTK's stock
// vtkOpenGLProjectedTetrahedraMapper (vtkCellCenterDepthSort), on the same tetrahedralised
// wavelets, transfer functions (an opacity ramp with a narrow peak: five control points) and
// window, side by side in one run.  Prints a table of median frame seconds and the ratios to
// the stock mapper.  Needs an X display (xvfb-run -a).
//
//   NNSVolumeBenchmarkRender [max-tetrahedra] [frames] [window-size] [min-tetrahedra]
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSBenchmarkData.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkNew.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace
{

// One window for the whole run: opening many X windows in a row can lose a busy Xvfb.
vtkRenderWindow* Window(int size)
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetSize(size, size);
  }
  return window;
}

// Wall-clock seconds; with NNS_BENCHMARK_CPU set, the process's CPU seconds (all threads,
// llvmpipe's included), which other programs on a shared machine disturb less.
double Now()
{
  if (std::getenv("NNS_BENCHMARK_CPU"))
  {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
  return vtkTimerLog::GetUniversalTime();
}

double MedianFrame(
  vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid, int frames, int size)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(37, 0.1, 0.2, 0.8);
  color->AddRGBPoint(160, 0.9, 0.4, 0.1);
  color->AddRGBPoint(277, 1.0, 1.0, 0.6);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(37, 0.0);
  opacity->AddPoint(150, 0.15);
  opacity->AddPoint(160, 0.8);
  opacity->AddPoint(170, 0.17);
  opacity->AddPoint(277, 0.4);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(2.0);
  mapper->SetInputData(grid);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkRenderWindow* window = Window(size);
  window->GetRenderers()->RemoveAllItems();
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render(); // warm-up: preparation, shaders
  std::vector<double> seconds;
  for (int f = 0; f < frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(23);
    renderer->GetActiveCamera()->Elevation(7);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
    const double start = Now();
    window->Render();
    seconds.push_back(Now() - start);
  }
  window->RemoveRenderer(renderer);
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}
}

int main(int argc, char* argv[])
{
  const double maxCells = argc > 1 ? std::atof(argv[1]) : 1.0e6;
  const int frames = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const int size = argc > 3 ? std::max(64, std::atoi(argv[3])) : 512;
  const double minCells = argc > 4 ? std::atof(argv[4]) : 0.0;
  std::printf("| tetrahedra | stock s | default s | ratio | per-fragment s | ratio | "
              "pre-integrated s | ratio |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int m : { 13, 22, 29, 40, 46, 58 })
  {
    if (5.0 * m * m * m > maxCells * 1.01)
    {
      break;
    }
    if (5.0 * m * m * m < minCells * 0.99)
    {
      continue;
    }
    auto grid = nnsbenchmark::MakeWavelet(m);
    const long long cells = grid->GetNumberOfCells();
    vtkNew<vtkOpenGLProjectedTetrahedraMapper> stock;
    const double reference = MedianFrame(stock, grid, frames, size);
    std::printf("| %lld | %.4f |", cells, reference);
    for (int method : { vtkNNSProjectedTetrahedraMapper::WILLIAMS_MAX_COLOR,
           vtkNNSProjectedTetrahedraMapper::PER_FRAGMENT_COLOR,
           vtkNNSProjectedTetrahedraMapper::PRE_INTEGRATED_COLOR })
    {
      vtkNew<vtkNNSProjectedTetrahedraMapper> nns;
      nns->SetColorMethod(method);
      const double ours = MedianFrame(nns, grid, frames, size);
      std::printf(" %.4f | %.2f |", ours, ours / reference);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}
