// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSVisibilityOrder.h"

#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkNNSVisibilityOrder);
vtkCxxSetObjectMacro(vtkNNSVisibilityOrder, Camera, vtkCamera);

//------------------------------------------------------------------------------
vtkNNSVisibilityOrder::vtkNNSVisibilityOrder()
{
  // The sort's warnings (skipped cells) are the filter's.
  this->Sort->AddObserver(vtkCommand::WarningEvent, this, &vtkNNSVisibilityOrder::ForwardWarning);
}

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
  vtkSmartPointer<vtkCamera> camera = this->Camera;
  if (!camera)
  {
    camera = vtkSmartPointer<vtkCamera>::New();
    double position[3], focal[3];
    std::copy_n(this->CameraPosition, 3, position);
    std::copy_n(this->CameraFocalPoint, 3, focal);
    if (position[0] == focal[0] && position[1] == focal[1] && position[2] == focal[2])
    {
      double bounds[6];
      input->GetBounds(bounds);
      const double radius = 0.5 *
        std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
          (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
          (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
      for (int k = 0; k < 3; ++k)
      {
        focal[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
        position[k] = focal[k];
      }
      position[2] += 3 * (radius > 0 ? radius : 1.0);
    }
    camera->SetPosition(position);
    camera->SetFocalPoint(focal);
    camera->SetViewUp(this->CameraViewUp);
    camera->SetViewAngle(this->CameraViewAngle);
    camera->SetParallelProjection(this->CameraParallelProjection);
  }

  vtkNNSVisibilitySort* sort = this->Sort;
  sort->SetMethod(this->Method);
  sort->SetToleranceFloor(this->ToleranceFloor);
  sort->SetInput(input);
  sort->SetCamera(camera);
  sort->SetDirectionToBackToFront();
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
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
     << " " << this->CameraPosition[2] << "\n";
  os << indent << "CameraFocalPoint: " << this->CameraFocalPoint[0] << " "
     << this->CameraFocalPoint[1] << " " << this->CameraFocalPoint[2] << "\n";
  os << indent << "CameraViewUp: " << this->CameraViewUp[0] << " " << this->CameraViewUp[1] << " "
     << this->CameraViewUp[2] << "\n";
  os << indent << "CameraViewAngle: " << this->CameraViewAngle << "\n";
  os << indent << "CameraParallelProjection: " << this->CameraParallelProjection << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "ToleranceFloor: " << this->ToleranceFloor << "\n";
  os << indent << "Sort: " << this->Sort << "\n";
}
