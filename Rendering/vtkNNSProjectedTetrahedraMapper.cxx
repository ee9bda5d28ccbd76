// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "vtkNNSVisibilitySort.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkNNSProjectedTetrahedraMapper);

//------------------------------------------------------------------------------
vtkNNSProjectedTetrahedraMapper::vtkNNSProjectedTetrahedraMapper()
{
  vtkNew<vtkNNSVisibilitySort> sort;
  this->SetVisibilitySort(sort);
}

//------------------------------------------------------------------------------
vtkNNSProjectedTetrahedraMapper::~vtkNNSProjectedTetrahedraMapper() = default;

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  // The superclass prints the visibility sort and the floating-point framebuffer flag.
  this->Superclass::PrintSelf(os, indent);
}
