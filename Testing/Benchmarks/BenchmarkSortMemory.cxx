// SPDX-License-Identifier: BSD-3-Clause
// The sorts' extra memory on a tetrahedralised wavelet of about a million cells, side by side
// in one run: what a sort keeps between frames (heap in use after a traversal, the sort still
// alive, minus the heap in use before it was made) and the most it ever needs (peak resident
// memory over its first two frames minus the resident memory before it was made), in bytes
// per cell.
// Each sort runs in its own forked process, so one sort's freed memory cannot hide another's.
// Run with --help for the options.
#include "vtkNNSVisibilitySort.h"

#include "NNSBenchmarkData.h"
#include "NNSBenchmarkOptions.h"

#include "vtkCamera.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace
{
// Bytes of heap in use (glibc): small blocks plus mmapped ones.
double HeapInUse()
{
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks) + static_cast<double>(info.hblkhd);
}

// A field of /proc/self/status in bytes (VmRSS, VmHWM).
double StatusBytes(const char* field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const size_t length = std::strlen(field);
  while (std::getline(status, line))
  {
    if (line.compare(0, length, field) == 0 && line.size() > length && line[length] == ':')
    {
      return 1024.0 * std::atof(line.c_str() + length + 1);
    }
  }
  return -1;
}

// Resets VmHWM to the current resident size (Linux: write 5 to clear_refs).
bool ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  return static_cast<bool>(clear.flush());
}

struct Figures
{
  double Kept;     // bytes kept between frames
  double Peak;     // peak extra resident bytes over the two frames
  double Reported; // the sort's own GetMemorySize(), -1 where it has none
  long long Cells; // cells returned
};

// Makes the sort and traverses it for two views (the first frame builds what it keeps).
Figures Measure(int method, vtkUnstructuredGrid* grid)
{
  Figures figures{ 0, 0, -1, 0 };
  if (!ResetPeak())
  {
    std::fprintf(stderr, "cannot reset the peak resident size (/proc/self/clear_refs)\n");
  }
  const double residentBefore = StatusBytes("VmRSS");
  const double heapBefore = HeapInUse();
  vtkSmartPointer<vtkVisibilitySort> sort;
  vtkNNSVisibilitySort* nns = nullptr;
  if (method < 0)
  {
    sort = vtkSmartPointer<vtkCellCenterDepthSort>::New();
  }
  else
  {
    nns = vtkNNSVisibilitySort::New();
    nns->SetMethod(method);
    sort.TakeReference(nns);
  }
  vtkNew<vtkCamera> camera;
  nnsbenchmark::AimCamera(camera, grid);
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->SetMaxCellsReturned(1000);
  for (int pass = 0; pass < 2; ++pass)
  {
    camera->Azimuth(37);
    camera->Elevation(11);
    camera->OrthogonalizeViewUp();
    long long count = 0;
    sort->InitTraversal();
    for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
    {
      count += ids->GetNumberOfTuples();
    }
    figures.Cells = count;
  }
  figures.Peak = StatusBytes("VmHWM") - residentBefore;
  figures.Kept = HeapInUse() - heapBefore;
  if (nns)
  {
    figures.Reported = static_cast<double>(nns->GetMemorySize());
  }
  return figures;
}

// One sort measured in a child process; false where the child failed.
bool MeasureInChild(int method, vtkUnstructuredGrid* grid, Figures& figures)
{
  int channel[2];
  if (pipe(channel) != 0)
  {
    std::perror("pipe");
    return false;
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(channel[0]);
    const Figures measured = Measure(method, grid);
    const ssize_t written = write(channel[1], &measured, sizeof(measured));
    _exit(written == sizeof(measured) ? 0 : 1);
  }
  close(channel[1]);
  const ssize_t got = read(channel[0], &figures, sizeof(figures));
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return got == sizeof(figures) && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}
}

int main(int argc, char* argv[])
{
  int m = nnsbenchmark::MemoryWaveletSize;
  std::string waveletDir;
  nnsbenchmark::Options options("NNSVolumeBenchmarkSortMemory",
    "The memory vtkNNSVisibilitySort (ROUGH, EXACT) and vtkCellCenterDepthSort keep between\n"
    "frames and need at their peak, in bytes per cell, on a tetrahedralised wavelet.");
  options.Int("--size", &m, "M", "the wavelet's size: 5 M^3 tetrahedra (58: 975,560)");
  options.String("--wavelet-dir", &waveletDir, "DIR",
    "read the wavelet that NNSVolumeBenchmarkWavelets wrote there instead of making it");
  int status = 0;
  if (!options.Parse(argc, argv, status))
  {
    return status;
  }
  auto grid = nnsbenchmark::LoadWavelet(waveletDir, std::max(2, m));
  if (!grid)
  {
    return 1;
  }
  const double cells = static_cast<double>(grid->GetNumberOfCells());
  // Touch every page of the grid before forking, so no sort is charged for reading it in.
  grid->GetBounds();

  std::printf("%lld tetrahedra (wavelet %d^3)\n\n", static_cast<long long>(cells), m);
  std::printf("| sort | kept between frames, B/cell | kept / centre | peak extra, B/cell | "
              "peak / centre | GetMemorySize, B/cell |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  const int methods[] = { -1, vtkNNSVisibilitySort::ROUGH, vtkNNSVisibilitySort::EXACT };
  Figures centre{ 0, 0, -1, 0 };
  int failed = 0;
  for (int method : methods)
  {
    const char* name = method < 0             ? "vtkCellCenterDepthSort"
      : method == vtkNNSVisibilitySort::ROUGH ? "vtkNNSVisibilitySort ROUGH"
                                              : "vtkNNSVisibilitySort EXACT";
    Figures figures{};
    if (!MeasureInChild(method, grid, figures))
    {
      std::printf("| %s | failed | | failed | | failed |\n", name);
      ++failed;
      continue;
    }
    if (method < 0)
    {
      centre = figures;
    }
    if (figures.Cells != static_cast<long long>(cells))
    {
      std::fprintf(stderr, "%s returned %lld of %.0f cells\n", name, figures.Cells, cells);
    }
    std::printf("| %s | %.1f | %.2f | %.1f | %.2f |", name, figures.Kept / cells,
      figures.Kept / centre.Kept, figures.Peak / cells, figures.Peak / centre.Peak);
    if (figures.Reported < 0)
    {
      std::printf(" — |\n");
    }
    else
    {
      std::printf(" %.1f |\n", figures.Reported / cells);
    }
    std::fflush(stdout);
  }
  return failed ? 1 : 0;
}
