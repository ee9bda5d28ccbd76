// SPDX-License-Identifier: BSD-3-Clause
// The benchmarks' grids.
#ifndef NNSBenchmarkData_h
#define NNSBenchmarkData_h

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
}

#endif
