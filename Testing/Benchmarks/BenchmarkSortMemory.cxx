// SPDX-License-Identifier: BSD-3-Clause
// The sorts' extra memory on a tetrahedralised wavelet of about a million cells, side by side
// in one run: what a sort keeps between frames (heap in use after a traversal, the sort still
// alive, minus the heap in use before it was made) and the most it ever needs (peak resident
// memory over its first two frames minus the resident memory before it was made), in bytes
// per cell.
// Each sort runs in its own forked process, so one sort's freed memory cannot hide another's.
//
//   NNSVolumeBenchmarkSortMemory [wavelet size m: 5 m^3 cells, default 58 = 975,560 cells]
#include "vtkNNSVisibilitySort.h"

#include "NNSBenchmarkData.h"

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
}

int main(int argc, char* argv[])
{
  const int m = argc > 1 ? std::max(2, std::atoi(argv[1])) : 58;
  auto grid = nnsbenchmark::MakeWavelet(m);
  const double cells = static_cast<double>(grid->GetNumberOfCells());
  // Touch every page of the grid before forking, so no sort is charged for reading it in.
  grid->GetBounds();

  std::printf("%lld tetrahedra (wavelet %d^3)\n\n", static_cast<long long>(cells), m);
  std::printf("| sort | kept between frames, B/cell | peak extra, B/cell | "
              "GetMemorySize, B/cell |\n");
  std::printf("|---|---:|---:|---:|\n");
  const int methods[] = { -1, vtkNNSVisibilitySort::ROUGH, vtkNNSVisibilitySort::EXACT };
  for (int method : methods)
  {
    int channel[2];
    if (pipe(channel) != 0)
    {
      std::perror("pipe");
      return 1;
    }
    const pid_t child = fork();
    if (child == 0)
    {
      close(channel[0]);
      const Figures figures = Measure(method, grid);
      const ssize_t written = write(channel[1], &figures, sizeof(figures));
      _exit(written == sizeof(figures) ? 0 : 1);
    }
    close(channel[1]);
    Figures figures{};
    const ssize_t got = read(channel[0], &figures, sizeof(figures));
    close(channel[0]);
    int status = 0;
    waitpid(child, &status, 0);
    const char* name = method < 0             ? "vtkCellCenterDepthSort"
      : method == vtkNNSVisibilitySort::ROUGH ? "vtkNNSVisibilitySort ROUGH"
                                              : "vtkNNSVisibilitySort EXACT";
    if (got != sizeof(figures) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
      std::printf("| %s | failed | failed | failed |\n", name);
      continue;
    }
    if (figures.Cells != static_cast<long long>(cells))
    {
      std::fprintf(stderr, "%s returned %lld of %.0f cells\n", name, figures.Cells, cells);
    }
    if (figures.Reported < 0)
    {
      std::printf("| %s | %.1f | %.1f | — |\n", name, figures.Kept / cells, figures.Peak / cells);
    }
    else
    {
      std::printf("| %s | %.1f | %.1f | %.1f |\n", name, figures.Kept / cells, figures.Peak / cells,
        figures.Reported / cells);
    }
    std::fflush(stdout);
  }
  return 0;
}
