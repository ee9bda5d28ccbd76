// Links NNSVolume::Rendering from an installed NNSVolume and uses both modules.
#include "vtkNNSPistonSource.h"
#include "vtkNNSProjectedTetrahedraMapper.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <cstdio>

int main()
{
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  vtkNNSVisibilitySort* sort = vtkNNSVisibilitySort::SafeDownCast(mapper->GetVisibilitySort());
  vtkNew<vtkNNSPistonSource> piston;
  piston->Update();
  vtkNew<vtkCamera> camera;
  sort->SetInput(piston->GetOutput());
  sort->SetCamera(camera);
  sort->InitTraversal();
  const vtkIdType sorted = sort->GetNumberOfSortedCells();
  std::printf("sorted %lld of %lld cells\n", static_cast<long long>(sorted),
    static_cast<long long>(piston->GetOutput()->GetNumberOfCells()));
  return sorted == piston->GetOutput()->GetNumberOfCells() && sorted > 0 ? 0 : 1;
}
