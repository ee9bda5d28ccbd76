// SPDX-License-Identifier: BSD-3-Clause
// What vtkOpenGLProjectedTetrahedraMapper does keeps working in vtkNNSProjectedTetrahedraMapper:
// every cell type without a tetrahedralising filter, point and cell scalars, array selection,
// dependent components, the floating-point framebuffer on and off, the model transform,
// opaque geometry in the scene, several volumes, progress events, ReleaseGraphicsResources,
// every method combination.  Pictures are read back and compared numerically.
#include "NNSPictureScene.h"
#include "NNSTestCheck.h"

#include "vtkNNSPistonSource.h"
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

using nnsrenderscenes::Covered;
using nnsrenderscenes::PictureScene;
using nnsrenderscenes::RMS;

using nnstest::Check;

namespace
{
constexpr int Size = 160;
const double Background[3] = { 0, 0, 0 };

vtkSmartPointer<vtkVolumeProperty> Property(double low, double high)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(low, 0.2, 0.3, 1.0);
  color->AddRGBPoint(high, 1.0, 0.6, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(low, 0.2);
  opacity->AddPoint(high, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.5);
  return property;
}

}

int TestNNSProjectedTetrahedraFeatures(int, char*[])
{
  vtkNew<vtkNNSPistonSource> piston;
  piston->SetResolution(2);
  piston->Update();
  vtkUnstructuredGrid* hexahedra = piston->GetOutput();
  vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
  tetrahedralise->SetInputData(hexahedra);
  tetrahedralise->Update();
  auto property = Property(350, 1200);

  // Hexahedra directly, and the default picture every other case is compared with.
  std::vector<double> reference;
  {
    PictureScene scene(Size, Background);
    scene.Add(hexahedra, property);
    reference = scene.Picture();
    std::printf("hexahedra cover %.3f of the picture\n", Covered(reference));
    Check(Covered(reference) > 0.2 && Covered(reference) < 0.9, "the hexahedra are drawn");
  }
  // The same grid tetrahedralised by VTK looks nearly the same (other diagonals).
  {
    PictureScene scene(Size, Background);
    scene.Add(tetrahedralise->GetOutput(), property);
    const double rms = RMS(scene.Picture(), reference);
    std::printf("tetrahedralised vs hexahedra: RMS %.2f\n", rms);
    Check(rms < 6, "tetrahedralised by VTK gives nearly the same picture");
  }
  // Every method combination draws, and they differ from each other only modestly.
  for (int opacity = 0; opacity < 3; ++opacity)
  {
    for (int color = 0; color < 3; ++color)
    {
      PictureScene scene(Size, Background);
      vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
      mapper->SetOpacityMethod(opacity);
      mapper->SetColorMethod(color);
      scene.Add(hexahedra, property, mapper.Get());
      const auto picture = scene.Picture();
      const double rms = RMS(picture, reference);
      std::printf("%s + %s: RMS %.2f against the default\n", mapper->GetOpacityMethodAsString(),
        mapper->GetColorMethodAsString(), rms);
      Check(Covered(picture) > 0.2, "every method draws");
      Check(rms < 25, "every method gives a similar picture");
    }
  }
  // The floating-point framebuffer off.
  {
    PictureScene scene(Size, Background);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->UseFloatingPointFrameBufferOff();
    scene.Add(hexahedra, property, mapper.Get());
    const double rms = RMS(scene.Picture(), reference);
    std::printf("8-bit framebuffer: RMS %.2f\n", rms);
    Check(rms < 3, "without the floating-point framebuffer the picture is the same");
  }
  // A multisampled window gives the same picture.
  {
    vtkNew<vtkRenderWindow> window;
    window->SetSize(Size, Size);
    window->SetMultiSamples(8);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(Background[0], Background[1], Background[2]);
    window->AddRenderer(renderer);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetInputData(hexahedra);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, -1, 0.4);
    camera->SetViewUp(0, 0, 1);
    renderer->ResetCamera();
    window->Render();
    const double rms = RMS(nnsrenderscenes::WindowPixels(window), reference);
    std::printf("multisampled window: RMS %.2f\n", rms);
    Check(rms < 3, "a multisampled window gives the same picture");
  }
  // Cell scalars, selected by name: the Part array, 0 / 1 / 2.
  {
    PictureScene scene(Size, Background);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectScalarArray("Part");
    scene.Add(hexahedra, Property(0, 2), mapper.Get());
    const auto picture = scene.Picture();
    Check(Covered(picture) > 0.2, "cell scalars draw");
    Check(RMS(picture, reference) > 5, "cell scalars are used");
  }
  // A point array selected by name equals the active scalars.
  {
    vtkNew<vtkUnstructuredGrid> copy;
    copy->DeepCopy(hexahedra);
    vtkNew<vtkDoubleArray> other;
    other->SetName("Other");
    other->SetNumberOfTuples(copy->GetNumberOfPoints());
    other->FillValue(700);
    copy->GetPointData()->AddArray(other);
    copy->GetPointData()->SetActiveScalars("Other");
    PictureScene scene(Size, Background);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectScalarArray("Temperature");
    scene.Add(copy, property, mapper.Get());
    Check(RMS(scene.Picture(), reference) < 1, "array selection by name");
  }
  // Vector mode: a 3-component array (Temperature, 0, 0) by magnitude, or its component 0,
  // gives the Temperature picture; component 1 (all zero) does not.
  {
    vtkNew<vtkUnstructuredGrid> copy;
    copy->DeepCopy(hexahedra);
    vtkDataArray* temperature = copy->GetPointData()->GetArray("Temperature");
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("Vectors");
    vectors->SetNumberOfComponents(3);
    vectors->SetNumberOfTuples(copy->GetNumberOfPoints());
    for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
    {
      vectors->SetTuple3(i, temperature->GetTuple1(i), 0, 0);
    }
    copy->GetPointData()->SetScalars(vectors);
    for (int mode = 0; mode < 3; ++mode)
    {
      PictureScene scene(Size, Background);
      vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
      mapper->SetVectorMode(mode == 0 ? vtkNNSProjectedTetrahedraMapper::MAGNITUDE
                                      : vtkNNSProjectedTetrahedraMapper::COMPONENT);
      mapper->SetVectorComponent(mode == 2 ? 1 : 0);
      scene.Add(copy, property, mapper.Get());
      const double rms = RMS(scene.Picture(), reference);
      std::printf("vector mode %d: RMS %.2f\n", mode, rms);
      Check(mode < 2 ? rms < 1 : rms > 5, "vector magnitude and components");
    }
  }
  // Four dependent unsigned char components are colours and opacity themselves.
  {
    vtkNew<vtkUnstructuredGrid> copy;
    copy->DeepCopy(hexahedra);
    vtkNew<vtkUnsignedCharArray> rgba;
    rgba->SetName("RGBA");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(copy->GetNumberOfPoints());
    for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
    {
      rgba->SetTypedTuple(i, std::vector<unsigned char>{ 255, 40, 40, 128 }.data());
    }
    copy->GetPointData()->SetScalars(rgba);
    auto dependent = Property(0, 1);
    dependent->IndependentComponentsOff();
    PictureScene scene(Size, Background);
    scene.Add(copy, dependent);
    const auto picture = scene.Picture();
    double red = 0, green = 0;
    for (size_t i = 0; i + 2 < picture.size(); i += 3)
    {
      red += picture[i];
      green += picture[i + 1];
    }
    Check(Covered(picture) > 0.2 && red > 3 * green, "dependent RGBA components colour it red");
  }
  // The model transform: turning the volume equals turning the camera the other way.
  {
    PictureScene turned(Size, Background);
    vtkVolume* volume = turned.Add(hexahedra, property);
    volume->RotateZ(40);
    vtkCamera* camera = turned.Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 1.7);
    camera->SetPosition(0, -9, 4);
    camera->SetViewUp(0, 0, 1);
    turned.Renderer->ResetCameraClippingRange();
    const auto a = turned.Picture(false);
    PictureScene still(Size, Background);
    still.Add(hexahedra, property);
    vtkCamera* other = still.Renderer->GetActiveCamera();
    other->SetFocalPoint(0, 0, 1.7);
    other->SetPosition(0, -9, 4);
    other->SetViewUp(0, 0, 1);
    other->Azimuth(-40);
    still.Renderer->ResetCameraClippingRange();
    const auto b = still.Picture(false);
    const double rms = RMS(a, b);
    std::printf("model transform vs camera: RMS %.2f\n", rms);
    Check(rms < 2, "the model transform is honoured");
  }
  // Opaque geometry: a white sphere in front of the volume stays white where it is drawn.
  {
    auto addSphere = [](PictureScene& scene)
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetCenter(0, -2.5, 1.7);
      sphere->SetRadius(0.5);
      vtkNew<vtkPolyDataMapper> sphereMapper;
      sphereMapper->SetInputConnection(sphere->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(sphereMapper);
      actor->GetProperty()->SetColor(1, 1, 1);
      actor->GetProperty()->SetAmbient(1);
      actor->GetProperty()->SetDiffuse(0);
      scene.Renderer->AddActor(actor);
    };
    auto view = [](PictureScene& scene)
    {
      vtkCamera* camera = scene.Renderer->GetActiveCamera();
      camera->SetFocalPoint(0, 0, 1.7);
      camera->SetPosition(0, -9, 3);
      camera->SetViewUp(0, 0, 1);
      scene.Renderer->ResetCameraClippingRange();
    };
    PictureScene alone(Size, Background);
    addSphere(alone);
    view(alone);
    const auto sphereOnly = alone.Picture(false);
    PictureScene both(Size, Background);
    addSphere(both);
    both.Add(hexahedra, property);
    view(both);
    const auto picture = both.Picture(false);
    size_t white = 0, kept = 0;
    for (size_t i = 0; i + 2 < picture.size(); i += 3)
    {
      if (sphereOnly[i] > 250 && sphereOnly[i + 1] > 250 && sphereOnly[i + 2] > 250)
      {
        ++white;
        kept += picture[i] > 250 && picture[i + 1] > 250 && picture[i + 2] > 250 ? 1 : 0;
      }
    }
    std::printf("sphere pixels %zu, still white with the volume behind %zu\n", white, kept);
    Check(white > 200 && kept == white, "opaque geometry in front is not covered by the volume");
  }
  // Several volumes; progress events; ReleaseGraphicsResources.
  {
    auto view = [](PictureScene& scene)
    {
      vtkCamera* camera = scene.Renderer->GetActiveCamera();
      camera->SetFocalPoint(1.75, 0, 1.7);
      camera->SetPosition(1.75, -14, 5);
      camera->SetViewUp(0, 0, 1);
      scene.Renderer->ResetCameraClippingRange();
    };
    PictureScene one(Size, Background);
    one.Add(hexahedra, property);
    view(one);
    const auto single = one.Picture(false);
    PictureScene scene(Size, Background);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    int progress = 0;
    vtkNew<vtkCallbackCommand> counter;
    counter->SetClientData(&progress);
    counter->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
    mapper->AddObserver(vtkCommand::ProgressEvent, counter);
    scene.Add(hexahedra, property, mapper.Get());
    vtkVolume* second = scene.Add(hexahedra, property);
    second->SetPosition(3.5, 0, 0);
    view(scene);
    const auto two = scene.Picture(false);
    std::printf("one volume covers %.3f, two cover %.3f\n", Covered(single), Covered(two));
    Check(Covered(two) > Covered(single) * 1.6, "two volumes cover about twice as much");
    Check(progress >= 2, "progress events are fired");
    mapper->ReleaseGraphicsResources(scene.Window);
    Check(RMS(scene.Picture(false), two) < 1, "the same picture after ReleaseGraphicsResources");
  }

  return nnstest::Result();
}
