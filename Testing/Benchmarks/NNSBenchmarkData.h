// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSBenchmarkData.h
 * @brief The benchmarks' grids: tetrahedralised wavelets, their files, the first view.
 *
 * A wavelet is made in the program, or read from the file NNSVolumeBenchmarkWavelets wrote
 * (`--wavelet-dir`), which `make bench` builds once and reuses. Both give the same cells and
 * points in the same order.
 */
#ifndef NNSBenchmarkData_h
#define NNSBenchmarkData_h

#include "vtkCamera.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkNew.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cstdio>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace nnsbenchmark
{
// The wavelet sizes m (5 m^3 tetrahedra) of the sort benchmark: 29, 37, 46, 58 double the cell
// count from about 125,000 to 1,000,000; 27 gives about 100,000 and 55 about 830,000.
const std::vector<int> SortWaveletSizes = { 13, 22, 27, 29, 37, 46, 55, 58 };
// The frame-time benchmark's sizes: 40 gives 320,000 tetrahedra.
const std::vector<int> RenderWaveletSizes = { 13, 22, 29, 40, 46, 58 };
// The memory benchmark's default size: 975,560 tetrahedra.
const int MemoryWaveletSize = 58;

inline long long WaveletCells(int m)
{
  return 5LL * m * m * m;
}

// A tetrahedralised wavelet of m^3 voxels: 5 m^3 tetrahedra.
inline vtkSmartPointer<vtkUnstructuredGrid> MakeWavelet(int m)
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(0, m, 0, m, 0, m);
  wavelet->SetCenter(m / 2.0, m / 2.0, m / 2.0);
  vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
  tetrahedralise->SetInputConnection(wavelet->GetOutputPort());
  tetrahedralise->Update();
  return tetrahedralise->GetOutput();
}

inline std::string WaveletPath(const std::string& dir, int m)
{
  return dir + "/wavelet-" + std::to_string(m) + ".vtu";
}

inline bool FileExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// An unstructured grid from a .vtu file; null (with a message) when it cannot be read.
inline vtkSmartPointer<vtkUnstructuredGrid> ReadGrid(const std::string& path)
{
  if (!FileExists(path))
  {
    std::fprintf(stderr, "no such file: %s\n", path.c_str());
    return nullptr;
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return nullptr;
  }
  return grid;
}

// The wavelet of size m: made here when `dir` is empty, else read from its file in `dir`.
inline vtkSmartPointer<vtkUnstructuredGrid> LoadWavelet(const std::string& dir, int m)
{
  if (dir.empty())
  {
    return MakeWavelet(m);
  }
  auto grid = ReadGrid(WaveletPath(dir, m));
  if (grid && grid->GetNumberOfCells() != WaveletCells(m))
  {
    std::fprintf(stderr, "%s holds %lld cells, not %lld\n", WaveletPath(dir, m).c_str(),
      static_cast<long long>(grid->GetNumberOfCells()), WaveletCells(m));
    return nullptr;
  }
  return grid;
}

// The sort benchmarks' first view: down -z at the grid's centre from three grid widths.
inline void AimCamera(vtkCamera* camera, vtkUnstructuredGrid* grid)
{
  double bounds[6];
  grid->GetBounds(bounds);
  const double size = bounds[1] - bounds[0];
  camera->SetFocalPoint(
    (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2);
  camera->SetPosition((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, 3 * size);
  camera->SetClippingRange(0.1 * size, 10 * size);
}
}

#endif
