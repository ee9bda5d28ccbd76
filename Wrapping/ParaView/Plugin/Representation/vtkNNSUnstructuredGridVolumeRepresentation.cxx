// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSUnstructuredGridVolumeRepresentation.h"

#include "vtkNNSProjectedTetrahedraMapper.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCompositeDataSet.h"
#include "vtkExtractBlockUsingDataAssembly.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMergeBlocks.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeRepresentationPreprocessor.h"

vtkStandardNewMacro(vtkNNSUnstructuredGridVolumeRepresentation);

namespace
{
// The one place the NNS mapper's name is written: the XML lists GetVolumeMapperNames().
constexpr const char* NNSMapperName = "NNS Projected Tetra";
}

//------------------------------------------------------------------------------
vtkNNSUnstructuredGridVolumeRepresentation::vtkNNSUnstructuredGridVolumeRepresentation()
{
  this->NNSMapper->SetVisibilitySort(this->NNSSort);
  this->AddVolumeMapper(NNSMapperName, this->NNSMapper);
  this->SetActiveVolumeMapper(NNSMapperName);
}

//------------------------------------------------------------------------------
vtkNNSUnstructuredGridVolumeRepresentation::~vtkNNSUnstructuredGridVolumeRepresentation() = default;

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::AddVolumeMapper(
  const char* name, vtkAbstractVolumeMapper* mapper)
{
  if (!name || !*name)
  {
    vtkErrorMacro("A volume mapper needs a name.");
    return;
  }
  if (this->VolumeMapperNames->LookupValue(name) < 0)
  {
    this->VolumeMapperNames->InsertNextValue(name);
  }
  this->Superclass::AddVolumeMapper(name, mapper);
}

vtkStringArray* vtkNNSUnstructuredGridVolumeRepresentation::GetVolumeMapperNames()
{
  return this->VolumeMapperNames;
}

void vtkNNSUnstructuredGridVolumeRepresentation::SetActiveVolumeMapper(const char* name)
{
  this->Superclass::SetActiveVolumeMapper(name && *name ? name : NNSMapperName);
}

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::SetActiveAssembly(const char* name)
{
  this->BlockExtractor->SetAssemblyName(name);
  this->Superclass::SetActiveAssembly(name);
}

void vtkNNSUnstructuredGridVolumeRepresentation::AddBlockSelector(const char* selector)
{
  this->BlockExtractor->AddSelector(selector);
  this->Superclass::AddBlockSelector(selector);
}

void vtkNNSUnstructuredGridVolumeRepresentation::RemoveAllBlockSelectors()
{
  this->BlockExtractor->ClearSelectors();
  this->Superclass::RemoveAllBlockSelectors();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> vtkNNSUnstructuredGridVolumeRepresentation::WholeCells(
  vtkDataObject* input)
{
  vtkSmartPointer<vtkDataObject> data = input;
  if (auto composite = vtkCompositeDataSet::SafeDownCast(input))
  {
    // The blocks ParaView's preprocessor would take, merged the same way (points not merged).
    this->BlockExtractor->SetInputData(composite);
    this->BlockExtractor->Update();
    this->BlockExtractor->SetInputData(nullptr);
    vtkNew<vtkMergeBlocks> merger;
    merger->SetInputData(this->BlockExtractor->GetOutputDataObject(0));
    merger->MergePointsOff();
    merger->Update();
    data = merger->GetOutputDataObject(0);
  }
  auto dataset = vtkDataSet::SafeDownCast(data);
  if (!dataset)
  {
    return nullptr;
  }
  vtkNew<vtkUnstructuredGrid> grid;
  if (auto unstructured = vtkUnstructuredGrid::SafeDownCast(dataset))
  {
    grid->ShallowCopy(unstructured);
  }
  else
  {
    // Another vtkUnstructuredGridBase (or a merged non-grid block): copied cell by cell.
    grid->DeepCopy(dataset);
  }
  grid->RemoveGhostCells();
  return grid;
}

//------------------------------------------------------------------------------
int vtkNNSUnstructuredGridVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->GetActiveVolumeMapper() != this->NNSMapper ||
    inputVector[0]->GetNumberOfInformationObjects() != 1)
  {
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  // ParaView's RequestData, less the split into tetrahedra: the preprocessor's output, which
  // ProcessViewRequest hands to the view as the piece to draw, gets the cells as they are.
  // The preprocessor runs on an empty grid only so that its output exists.
  vtkMath::UninitializeBounds(this->DataBounds);
  vtkNew<vtkUnstructuredGrid> placeholder;
  this->Preprocessor->RemoveAllInputs();
  this->Preprocessor->SetInputData(0, placeholder);
  this->Preprocessor->Update();
  auto piece = vtkUnstructuredGrid::SafeDownCast(this->Preprocessor->GetOutputDataObject(0));
  vtkSmartPointer<vtkUnstructuredGrid> whole =
    this->WholeCells(vtkDataObject::GetData(inputVector[0], 0));
  if (!whole)
  {
    vtkErrorMacro("Could not make an unstructured grid of the input.");
    return 0;
  }
  piece->ShallowCopy(whole);
  piece->GetBounds(this->DataBounds);
  if (this->UseSeparateOpacityArray)
  {
    this->AppendOpacityComponent(piece);
  }
  return this->vtkVolumeRepresentation::RequestData(request, inputVector, outputVector);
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
void vtkNNSUnstructuredGridVolumeRepresentation::SetUseExteriorSpace(int use)
{
  this->NNSSort->SetUseExteriorSpace(use != 0);
  this->MarkModified();
}

int vtkNNSUnstructuredGridVolumeRepresentation::GetUseExteriorSpace()
{
  return this->NNSSort->GetUseExteriorSpace() ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkNNSUnstructuredGridVolumeRepresentation::SetCurvedTolerance(double tolerance)
{
  this->NNSMapper->SetCurvedTolerance(tolerance);
  this->MarkModified();
}

double vtkNNSUnstructuredGridVolumeRepresentation::GetCurvedTolerance()
{
  return this->NNSMapper->GetCurvedTolerance();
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
  os << indent << "UseExteriorSpace: " << this->GetUseExteriorSpace() << "\n";
  os << indent << "OpacityMethod: " << this->GetOpacityMethod() << "\n";
  os << indent << "ColorMethod: " << this->GetColorMethod() << "\n";
  os << indent << "CurvedTolerance: " << this->GetCurvedTolerance() << "\n";
  os << indent << "VolumeMapperNames:";
  for (vtkIdType i = 0; i < this->VolumeMapperNames->GetNumberOfValues(); ++i)
  {
    os << (i ? ", " : " ") << this->VolumeMapperNames->GetValue(i);
  }
  os << "\n";
  vtkAbstractVolumeMapper* active = this->GetActiveVolumeMapper();
  os << indent << "ActiveVolumeMapper: " << (active ? active->GetClassName() : "(none)") << "\n";
  // Cells the NNS sort ordered for the last frame it drew (0 before the first).
  os << indent << "NumberOfSortedCells: " << this->NNSSort->GetNumberOfSortedCells() << "\n";
  os << indent << "NumberOfSkippedCells: " << this->NNSSort->GetNumberOfSkippedCells() << "\n";
}
