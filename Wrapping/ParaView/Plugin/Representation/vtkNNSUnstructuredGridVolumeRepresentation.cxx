// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSUnstructuredGridVolumeRepresentation.h"

#include "vtkNNSProjectedTetrahedraMapper.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkNNSUnstructuredGridVolumeRepresentation);

//------------------------------------------------------------------------------
vtkNNSUnstructuredGridVolumeRepresentation::vtkNNSUnstructuredGridVolumeRepresentation()
{
  this->NNSMapper = vtkNNSProjectedTetrahedraMapper::New();
  this->NNSSort = vtkNNSVisibilitySort::New();
  this->NNSMapper->SetVisibilitySort(this->NNSSort);
  this->AddVolumeMapper("NNS Projected Tetra", this->NNSMapper);
  this->SetActiveVolumeMapper("NNS Projected Tetra");
}

//------------------------------------------------------------------------------
vtkNNSUnstructuredGridVolumeRepresentation::~vtkNNSUnstructuredGridVolumeRepresentation()
{
  this->NNSMapper->Delete();
  this->NNSSort->Delete();
}

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::SetSortMethod(int method)
{
  this->NNSSort->SetMethod(method);
  this->MarkModified();
}

int vtkNNSUnstructuredGridVolumeRepresentation::GetSortMethod()
{
  return this->NNSSort->GetMethod();
}

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::SetOpacityMethod(int method)
{
  this->NNSMapper->SetOpacityMethod(method);
  this->MarkModified();
}

int vtkNNSUnstructuredGridVolumeRepresentation::GetOpacityMethod()
{
  return this->NNSMapper->GetOpacityMethod();
}

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::SetColorMethod(int method)
{
  this->NNSMapper->SetColorMethod(method);
  this->MarkModified();
}

int vtkNNSUnstructuredGridVolumeRepresentation::GetColorMethod()
{
  return this->NNSMapper->GetColorMethod();
}

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SortMethod: " << this->GetSortMethod() << "\n";
  os << indent << "OpacityMethod: " << this->GetOpacityMethod() << "\n";
  os << indent << "ColorMethod: " << this->GetColorMethod() << "\n";
  vtkAbstractVolumeMapper* active = this->GetActiveVolumeMapper();
  os << indent << "ActiveVolumeMapper: " << (active ? active->GetClassName() : "(none)") << "\n";
  // Cells the NNS sort ordered for the last frame it drew (0 before the first).
  os << indent << "NumberOfSortedCells: " << this->NNSSort->GetNumberOfSortedCells() << "\n";
}
