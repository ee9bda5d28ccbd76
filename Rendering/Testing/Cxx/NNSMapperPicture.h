// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSMapperPicture.h
 * @brief What the picture tests that compare a mapper with a reference share: the tetrahedra
 * vtkNNSProjectedTetrahedraMapper splits a grid into (the reference is computed on those), and
 * one render of a mapper in the shared window, read back.
 */
#ifndef NNSMapperPicture_h
#define NNSMapperPicture_h

#include "NNSRenderScenes.h"

#include "vtkNNSCellTetrahedra.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

namespace nnsmapperpicture
{
/// The grid's cells as the mapper splits them, as a grid of VTK_TETRA on the same points and
/// point scalars.
inline vtkSmartPointer<vtkUnstructuredGrid> MapperTetrahedra(vtkUnstructuredGrid* grid)
{
  nnsvolume::CellTetrahedra split;
  split.Build(grid);
  vtkNew<vtkCellArray> tetrahedra;
  for (vtkIdType t = 0; t < split.GetNumberOfTetrahedra(); ++t)
  {
    tetrahedra->InsertNextCell(4, split.Tetrahedron(t).data());
  }
  auto tetrahedral = vtkSmartPointer<vtkUnstructuredGrid>::New();
  tetrahedral->SetPoints(grid->GetPoints());
  tetrahedral->SetCells(VTK_TETRA, tetrahedra);
  tetrahedral->GetPointData()->SetScalars(grid->GetPointData()->GetScalars());
  return tetrahedral;
}

/// grid drawn by mapper in the shared size x size window (optionally with a model matrix),
/// read back as RGB from the back buffer.
inline vtkSmartPointer<vtkImageData> Draw(vtkUnstructuredGridVolumeMapper* mapper,
  vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera, int size,
  vtkMatrix4x4* model = nullptr)
{
  auto renderer = nnsrenderscenes::VolumeRenderer(mapper, grid, property, camera);
  if (model)
  {
    vtkVolume::SafeDownCast(renderer->GetVolumes()->GetItemAsObject(0))->SetUserMatrix(model);
  }
  vtkRenderWindow* window = nnsrenderscenes::SharedWindow(size);
  window->GetRenderers()->RemoveAllItems();
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  window->RemoveRenderer(renderer);
  return image;
}
}

#endif
