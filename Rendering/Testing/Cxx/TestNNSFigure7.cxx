// SPDX-License-Identifier: BSD-3-Clause
// The paper's Figure 7 (Stein, Becker & Max 1994, "Volume Rendering"), as regression images:
//   a: a triangular prism divided into three tetrahedra, average colour at the thick vertex;
//   b: the same with Williams-Max colour (the yellow-orange vertex nearest the viewer more
//      prominent);
//   c: a 2 x 2 x 2 array of cubes, five tetrahedra each, linearly interpolated opacity
//      (Mach bands along the projected edges);
//   d: the same with texture-lookup opacity;
//   e: a real mixed-cell mesh (gmsh's piece-extr-rec example: hexahedra, wedges, pyramids,
//      tetrahedra) sorted and rendered with texture opacity and Williams-Max colour;
//   parallel: (d) in parallel projection; inside: the camera inside a 4 x 4 x 4 cube array,
//      cells crossing the near plane clipped.
// The case is the argument after --case.
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSImageTest.h"
#include "NNSRenderScenes.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cstdio>
#include <cstring>
#include <string>

int TestNNSFigure7(int argc, char* argv[])
{
  std::string which = "a";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--case") == 0)
    {
      which = argv[i + 1];
    }
  }

  vtkSmartPointer<vtkUnstructuredGrid> grid;
  vtkSmartPointer<vtkVolumeProperty> property;
  vtkSmartPointer<vtkCamera> camera;
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  if (which == "a" || which == "b")
  {
    grid = nnsrenderscenes::TriangularPrism();
    property = nnsrenderscenes::MakeProperty(
      nnsrenderscenes::TriangularPrismColors(), nnsrenderscenes::TriangularPrismOpacity(1.0), 0.15);
    camera = nnsrenderscenes::TriangularPrismCamera(false);
    mapper->SetColorMethod(which == "a" ? vtkNNSProjectedTetrahedraMapper::AVERAGE_COLOR
                                        : vtkNNSProjectedTetrahedraMapper::WILLIAMS_MAX_COLOR);
  }
  else if (which == "c" || which == "d" || which == "parallel")
  {
    grid = nnsrenderscenes::CubeArray(2);
    property = nnsrenderscenes::MakeProperty(
      nnsrenderscenes::SmoothColors(), nnsrenderscenes::LinearOpacity(0.5, 1.0), 0.6);
    camera = nnsrenderscenes::SceneCamera(grid, 35, 25, which == "parallel");
    mapper->SetOpacityMethod(which == "c" ? vtkNNSProjectedTetrahedraMapper::LINEAR_OPACITY
                                          : vtkNNSProjectedTetrahedraMapper::TEXTURE_OPACITY);
  }
  else if (which == "e")
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(NNSVOLUME_TEST_DATA "/gmsh/part-mixed.vtu");
    reader->Update();
    grid = reader->GetOutput();
    double range[2];
    grid->GetPointData()->GetScalars()->GetRange(range);
    auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
    color->AddRGBPoint(range[0], 0.1, 0.2, 0.7);
    color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.9, 0.9, 0.3);
    color->AddRGBPoint(range[1], 0.8, 0.1, 0.1);
    auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    opacity->AddPoint(range[0], 0.6);
    opacity->AddPoint(range[1], 0.2);
    double bounds[6];
    grid->GetBounds(bounds);
    property = nnsrenderscenes::MakeProperty(color, opacity, 0.05 * (bounds[1] - bounds[0]));
    camera = nnsrenderscenes::SceneCamera(grid, 30, 40, false);
  }
  else if (which == "inside")
  {
    grid = nnsrenderscenes::CubeArray(4);
    property = nnsrenderscenes::MakeProperty(
      nnsrenderscenes::SmoothColors(), nnsrenderscenes::LinearOpacity(0.3, 0.6), 1.0);
    camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetPosition(1.3, 0.7, 2.1); // inside the grid, in the middle of a cube
    camera->SetFocalPoint(3.5, 3.2, 2.4);
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(70);
    camera->SetClippingRange(0.05, 20);
  }
  else
  {
    std::printf("unknown case %s\n", which.c_str());
    return EXIT_FAILURE;
  }

  auto renderer = nnsrenderscenes::VolumeRenderer(mapper, grid, property, camera);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  if (which == "inside")
  {
    std::printf("%lld tetrahedra drawn, %lld clipped by the near plane\n",
      static_cast<long long>(mapper->GetNumberOfRenderedTetrahedra()),
      static_cast<long long>(mapper->GetNumberOfClippedTetrahedra()));
    if (mapper->GetNumberOfClippedTetrahedra() == 0)
    {
      std::printf("FAILED: the camera inside the grid clipped nothing\n");
      return EXIT_FAILURE;
    }
  }

  const int result = nnstest::RegressionTestImage(window, argc, argv);
  if (result == vtkTesting::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
