// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSPictureScene.h
 * @brief A scene drawn by vtkNNSProjectedTetrahedraMapper (or another mapper) in the shared
 * test window, read back as RGB values, and the measures the feature tests compare with.
 */
#ifndef NNSPictureScene_h
#define NNSPictureScene_h

#include "NNSRenderScenes.h"

#include "vtkNNSProjectedTetrahedraMapper.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <vector>

namespace nnsrenderscenes
{
/**
 * The RGB values of what window shows (back buffer), row by row from the bottom.
 */
inline std::vector<double> WindowPixels(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto* data = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  std::vector<double> pixels(data ? data->GetNumberOfValues() : 0);
  for (size_t i = 0; i < pixels.size(); ++i)
  {
    pixels[i] = data->GetValue(static_cast<vtkIdType>(i));
  }
  return pixels;
}

/**
 * A renderer in the shared window with volumes added through vtkNNSProjectedTetrahedraMapper
 * (or the mapper given), whose picture is read back as RGB values.
 */
struct PictureScene
{
  vtkNew<vtkRenderer> Renderer;
  vtkRenderWindow* Window;
  PictureScene(int size, const double background[3])
    : Window(SharedWindow(size))
  {
    this->Renderer->SetBackground(background[0], background[1], background[2]);
    this->Window->GetRenderers()->RemoveAllItems();
    this->Window->AddRenderer(this->Renderer);
  }
  ~PictureScene() { this->Window->RemoveRenderer(this->Renderer); }
  vtkVolume* Add(vtkDataSet* grid, vtkVolumeProperty* property,
    vtkSmartPointer<vtkUnstructuredGridVolumeMapper> mapper = nullptr)
  {
    if (!mapper)
    {
      mapper = vtkSmartPointer<vtkNNSProjectedTetrahedraMapper>::New();
    }
    mapper->SetInputData(grid);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    this->Renderer->AddVolume(volume);
    return volume;
  }
  std::vector<double> Picture(bool resetCamera = true)
  {
    if (resetCamera)
    {
      vtkCamera* camera = this->Renderer->GetActiveCamera();
      camera->SetFocalPoint(0, 0, 0);
      camera->SetPosition(0, -1, 0.4);
      camera->SetViewUp(0, 0, 1);
      this->Renderer->ResetCamera();
    }
    this->Window->Render();
    return WindowPixels(this->Window);
  }
};

inline double RMS(const std::vector<double>& a, const std::vector<double>& b)
{
  double sum = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    sum += (a[i] - b[i]) * (a[i] - b[i]);
  }
  return a.size() == b.size() && !a.empty() ? std::sqrt(sum / a.size()) : 1e9;
}

// The fraction of pixels the volume covers (differs from the black background).
inline double Covered(const std::vector<double>& p)
{
  size_t covered = 0;
  for (size_t i = 0; i + 2 < p.size(); i += 3)
  {
    covered += (p[i] + p[i + 1] + p[i + 2]) > 6 ? 1 : 0;
  }
  return 3.0 * covered / p.size();
}
}

#endif
