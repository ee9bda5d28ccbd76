// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSVisibilityOrder.h"

#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

vtkStandardNewMacro(vtkNNSVisibilityOrder);
vtkCxxSetObjectMacro(vtkNNSVisibilityOrder, Camera, vtkCamera);

//------------------------------------------------------------------------------
vtkNNSVisibilityOrder::vtkNNSVisibilityOrder() = default;

//------------------------------------------------------------------------------
vtkNNSVisibilityOrder::~vtkNNSVisibilityOrder()
{
  this->SetCamera(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkNNSVisibilityOrder::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Camera)
  {
    time = std::max(time, this->Camera->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkNNSVisibilityOrder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input);
  if (!this->Camera)
  {
    vtkErrorMacro(<< "No camera: call SetCamera() to say which view to order the cells for.");
    return 0;
  }

  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethod(this->Method);
  sort->SetToleranceFloor(this->ToleranceFloor);
  sort->SetInput(input);
  sort->SetCamera(this->Camera);
  sort->SetDirectionToBackToFront();
  // The sort's warnings (skipped cells) are the filter's.
  sort->AddObserver(vtkCommand::WarningEvent, this, &vtkNNSVisibilityOrder::ForwardWarning);
  sort->InitTraversal();

  const vtkIdType cells = input->GetNumberOfCells();
  vtkNew<vtkIdTypeArray> rank;
  rank->SetName("VisibilityRank");
  rank->SetNumberOfTuples(cells);
  rank->FillValue(-1);
  vtkNew<vtkIdTypeArray> order;
  sort->GetSortedCellIds(order);
  for (vtkIdType i = 0; i < order->GetNumberOfTuples(); ++i)
  {
    rank->SetValue(order->GetValue(i), i);
  }

  vtkNew<vtkUnsignedCharArray> cycle;
  cycle->SetName("VisibilityCycle");
  cycle->SetNumberOfTuples(cells);
  cycle->FillValue(0);
  vtkNew<vtkIdTypeArray> cycleCells;
  sort->GetCycleCellIds(cycleCells);
  for (vtkIdType i = 0; i < cycleCells->GetNumberOfTuples(); ++i)
  {
    cycle->SetValue(cycleCells->GetValue(i), 1);
  }

  output->GetCellData()->AddArray(rank);
  output->GetCellData()->AddArray(cycle);
  return 1;
}

//------------------------------------------------------------------------------
void vtkNNSVisibilityOrder::ForwardWarning(vtkObject*, unsigned long, void* message)
{
  vtkWarningMacro(<< static_cast<const char*>(message));
}

//------------------------------------------------------------------------------
void vtkNNSVisibilityOrder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "ToleranceFloor: " << this->ToleranceFloor << "\n";
}
