// SPDX-License-Identifier: BSD-3-Clause
// The benchmarks' grids.
#ifndef NNSBenchmarkData_h
#define NNSBenchmarkData_h

#include "vtkCamera.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkNew.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace nnsbenchmark
{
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
