// SPDX-License-Identifier: BSD-3-Clause
// Image test: the built-in piston mesh (hexahedra, no tetrahedralising filter) volume-rendered
// by vtkNNSProjectedTetrahedraMapper with its defaults: exact vtkNNSVisibilitySort, texture
// opacity, Williams-Max colour.
#include "vtkNNSPistonSource.h"
#include "vtkNNSProjectedTetrahedraMapper.h"
#include "vtkNNSVisibilitySort.h"

#include "NNSImageTest.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

int TestNNSProjectedTetrahedraMapper(int argc, char* argv[])
{
  vtkNew<vtkNNSPistonSource> piston;
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  mapper->SetInputConnection(piston->GetOutputPort());
  if (!vtkNNSVisibilitySort::SafeDownCast(mapper->GetVisibilitySort()))
  {
    std::printf("The default visibility sort is not a vtkNNSVisibilitySort\n");
    return EXIT_FAILURE;
  }

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(350, 0.15, 0.35, 0.85);
  color->AddRGBPoint(650, 0.55, 0.15, 0.55);
  color->AddRGBPoint(900, 0.95, 0.35, 0.05);
  color->AddRGBPoint(1200, 1.0, 1.0, 0.85);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(350, 0.08);
  opacity->AddPoint(1200, 0.6);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.3);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.08, 0.08, 0.12);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -1, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Azimuth(30);
  camera->Elevation(25);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
  window->Render();

  const int result = nnstest::RegressionTestImage(window, argc, argv);
  if (result == vtkTesting::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
