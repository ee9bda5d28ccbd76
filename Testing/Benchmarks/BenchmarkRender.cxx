// SPDX-License-Identifier: BSD-3-Clause
// Frame time (sort + render, the camera moving every frame) of vtkNNSProjectedTetrahedraMapper
// with its defaults (exact sort, texture opacity, Williams-Max colour), with
// PER_FRAGMENT_COLOR and with PRE_INTEGRATED_COLOR against VTK's stock
// vtkOpenGLProjectedTetrahedraMapper (vtkCellCenterDepthSort), on the same tetrahedralised
// wavelets, transfer functions (an opacity ramp with a narrow peak: five control points) and
// window, side by side in one run.  Prints a table of median frame seconds and the ratios to
// the stock mapper.  Needs an X display (sh Module/with-xvfb.sh ...).  Run with --help for the
// options.
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSBenchmarkData.h"
#include "NNSBenchmarkOptions.h"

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
#include "vtkVersion.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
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

struct Settings
{
  double MaxCells = 1.0e6;
  double MinCells = 0.0;
  int Frames = 5;
  int Window = 512;
  bool CpuTime = false;
  std::string WaveletDir;
};

// Wall-clock seconds; with --cpu-time, the process's CPU seconds (all threads, llvmpipe's
// included), which other programs on a shared machine disturb less.
double Now(bool cpuTime)
{
  if (cpuTime)
  {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
  return vtkTimerLog::GetUniversalTime();
}

double MedianFrame(
  vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid, const Settings& settings)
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
  vtkRenderWindow* window = Window(settings.Window);
  window->GetRenderers()->RemoveAllItems();
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render(); // warm-up: preparation, shaders
  std::vector<double> seconds;
  for (int f = 0; f < settings.Frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(23);
    renderer->GetActiveCamera()->Elevation(7);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
    const double start = Now(settings.CpuTime);
    window->Render();
    seconds.push_back(Now(settings.CpuTime) - start);
  }
  window->RemoveRenderer(renderer);
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

// The "OpenGL renderer string" line of the window's capabilities (after a first render).
std::string Renderer(vtkRenderWindow* window)
{
  window->Render();
  const char* capabilities = window->ReportCapabilities();
  std::istringstream lines(capabilities ? capabilities : "");
  const std::string key = "OpenGL renderer string:";
  for (std::string line; std::getline(lines, line);)
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      const size_t start = line.find_first_not_of(' ', key.size());
      return start == std::string::npos ? std::string() : line.substr(start);
    }
  }
  return "unknown";
}

// One row: the stock mapper, then each of ours, on one wavelet.
void TimeRow(vtkUnstructuredGrid* grid, const Settings& settings)
{
  vtkNew<vtkOpenGLProjectedTetrahedraMapper> stock;
  const double reference = MedianFrame(stock, grid, settings);
  std::printf("| %lld | %.4f |", static_cast<long long>(grid->GetNumberOfCells()), reference);
  for (int method : { vtkNNSProjectedTetrahedraMapper::WILLIAMS_MAX_COLOR,
         vtkNNSProjectedTetrahedraMapper::PER_FRAGMENT_COLOR,
         vtkNNSProjectedTetrahedraMapper::PRE_INTEGRATED_COLOR })
  {
    vtkNew<vtkNNSProjectedTetrahedraMapper> nns;
    nns->SetColorMethod(method);
    const double ours = MedianFrame(nns, grid, settings);
    std::printf(" %.4f | %.2f |", ours, ours / reference);
  }
  std::printf("\n");
  std::fflush(stdout);
}
}

int main(int argc, char* argv[])
{
  Settings settings;
  nnsbenchmark::Options options("NNSVolumeBenchmarkRender",
    "Median frame seconds (sort and render, the camera turning every frame) of\n"
    "vtkNNSProjectedTetrahedraMapper's colour methods against VTK's stock\n"
    "vtkOpenGLProjectedTetrahedraMapper on tetrahedralised wavelets.  Needs an X display.");
  options.Double("--max-cells", &settings.MaxCells, "N", "wavelets up to N tetrahedra");
  options.Double("--min-cells", &settings.MinCells, "N", "wavelets from N tetrahedra on");
  options.Int("--frames", &settings.Frames, "N", "frames timed per mapper, after a warm-up");
  options.Int("--window", &settings.Window, "PIXELS", "the square window's width");
  options.Flag("--cpu-time", &settings.CpuTime,
    "time the process's CPU seconds (all threads) instead of wall-clock seconds");
  options.String("--wavelet-dir", &settings.WaveletDir, "DIR",
    "read the wavelets that NNSVolumeBenchmarkWavelets wrote there instead of making them");
  int status = 0;
  if (!options.Parse(argc, argv, status))
  {
    return status;
  }
  settings.Frames = std::max(1, settings.Frames);
  settings.Window = std::max(64, settings.Window);
  std::printf("VTK version: %s\n", vtkVersion::GetVTKVersion());
  std::printf("OpenGL renderer: %s\n", Renderer(Window(settings.Window)).c_str());
  std::printf("Clock: %s\n\n",
    settings.CpuTime ? "CPU seconds per frame, all threads" : "wall-clock seconds per frame");
  std::printf("| tetrahedra | stock s | default s | ratio | per-fragment s | ratio | "
              "pre-integrated s | ratio |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int m : nnsbenchmark::RenderWaveletSizes)
  {
    const long long cells = nnsbenchmark::WaveletCells(m);
    if (cells > settings.MaxCells * 1.01)
    {
      break;
    }
    if (cells < settings.MinCells * 0.99)
    {
      continue;
    }
    auto grid = nnsbenchmark::LoadWavelet(settings.WaveletDir, m);
    if (!grid)
    {
      return 1;
    }
    TimeRow(grid, settings);
  }
  return 0;
}
