// SPDX-License-Identifier: BSD-3-Clause
// PRE_INTEGRATED_COLOR against the true picture: the transfer functions
// applied to the scalar along each ray (NNSReferenceImage.h with alongRays, fine sampling of
// VTK's own evaluation of the functions, nothing of the mapper).  Prints the error table of
// every colour method and VTK's stock mapper (RMS, 8-bit units, over the footprint) on a
// tetrahedralised 13^3 wavelet, 160 x 160, two views, on opacity functions with features
// between the vertex values.  Asserts: the along-ray reference equals the exact model on
// linear functions; PRE_INTEGRATED_COLOR within 1.5/255 on every function and view, also
// with the camera inside the grid, a model transform, 40 control points, hexahedral cells,
// a vector's magnitude and 4000 control points; more nodes than the table holds give one
// warning; with cell scalars it draws as PER_FRAGMENT_COLOR, with a warning.  The opacity functions
// include 40-point ones and the colour functions ParaView's default, "Cool to Warm" in its
// diverging colour space.
#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSPreIntegrationTable.h"
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSMapperPicture.h"
#include "NNSReferenceImage.h"
#include "NNSRenderScenes.h"
#include "NNSTestCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeCollection.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using nnstest::Check;

namespace
{
constexpr int Size = 160;
const double Background[3] = { 0, 0, 0 };

vtkSmartPointer<vtkUnstructuredGrid> Wavelet(bool tetrahedra)
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-6, 6, -6, 6, -6, 6);
  vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
  tetrahedralise->SetInputConnection(wavelet->GetOutputPort());
  tetrahedralise->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(tetrahedralise->GetOutput());
  if (tetrahedra)
  {
    return grid;
  }
  return nnsrenderscenes::HexahedraOf(wavelet->GetOutput());
}

// An opacity function over the scalar range [low, high], from points at fractions of it.
vtkSmartPointer<vtkPiecewiseFunction> Opacity(
  double low, double high, const std::vector<std::pair<double, double>>& points)
{
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AllowDuplicateScalarsOn();
  for (const auto& p : points)
  {
    opacity->AddPoint(low + p.first * (high - low), p.second);
  }
  return opacity;
}

vtkSmartPointer<vtkColorTransferFunction> ThreePointColors(double low, double high)
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(low, 0.1, 0.2, 0.85);
  color->AddRGBPoint(0.5 * (low + high), 0.95, 0.95, 0.4);
  color->AddRGBPoint(high, 0.85, 0.1, 0.1);
  return color;
}

// ParaView's default colour map, "Cool to Warm", in its diverging colour space.
vtkSmartPointer<vtkColorTransferFunction> CoolToWarm(double low, double high)
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->SetColorSpaceToDiverging();
  color->AddRGBPoint(low, 0.23137254902, 0.298039215686, 0.752941176471);
  color->AddRGBPoint(0.5 * (low + high), 0.865, 0.865, 0.865);
  color->AddRGBPoint(high, 0.705882352941, 0.0156862745098, 0.149019607843);
  return color;
}

// 40 control points: 20 bands, each rising from 0 to 0.8 and falling back.
std::vector<std::pair<double, double>> Bands()
{
  std::vector<std::pair<double, double>> points;
  for (int b = 0; b < 20; ++b)
  {
    points.push_back({ b / 20.0, 0.0 });
    points.push_back({ (b + 0.5) / 20.0, 0.8 });
  }
  return points;
}

vtkSmartPointer<vtkImageData> Draw(vtkUnstructuredGridVolumeMapper* mapper,
  vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera,
  vtkMatrix4x4* model = nullptr)
{
  return nnsmapperpicture::Draw(mapper, grid, property, camera, Size, model);
}

double Error(vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid,
  vtkVolumeProperty* property, vtkCamera* camera, const nnsreference::ReferenceImage& reference,
  vtkMatrix4x4* model = nullptr)
{
  return nnsreference::RMSError(Draw(mapper, grid, property, camera, model), reference);
}

double PreIntegratedError(vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera,
  const nnsreference::ReferenceImage& reference, vtkMatrix4x4* model = nullptr)
{
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  mapper->SetColorMethodToPreIntegrated();
  return Error(mapper, grid, property, camera, reference, model);
}

// RMS difference of two references in 8-bit units over the first one's footprint.
double ReferenceDifference(
  const nnsreference::ReferenceImage& a, const nnsreference::ReferenceImage& b)
{
  double sum = 0;
  int count = 0;
  for (size_t p = 0; p < a.Coverage.size(); ++p)
  {
    if (a.Coverage[p] > 0.01)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = 255.0 * (a.RGB[3 * p + c] - b.RGB[3 * p + c]);
        sum += d * d;
      }
      ++count;
    }
  }
  return count ? std::sqrt(sum / (3.0 * count)) : std::nan("");
}

vtkSmartPointer<vtkCamera> InsideCamera(vtkUnstructuredGrid* grid)
{
  double b[6];
  grid->GetBounds(b);
  const double size = b[1] - b[0];
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(b[0] + 0.35 * size, b[2] + 0.2 * size, b[4] + 0.55 * size);
  camera->SetFocalPoint(b[0] + 0.9 * size, b[2] + 0.8 * size, b[4] + 0.6 * size);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(70);
  camera->SetClippingRange(0.01 * size, 3 * size);
  return camera;
}

// Where pre-integration is not possible: PRE_INTEGRATED_COLOR against PER_FRAGMENT_COLOR, each
// drawn twice by a mapper that configure sets up; the warnings of both mappers and the number
// of RGB values that differ between the two pictures.
struct Fallback
{
  int Warnings = 0;
  int Differing = 0;
};

template <typename Configure>
Fallback DrawFallback(
  vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera, Configure configure)
{
  Fallback fallback;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&fallback.Warnings);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  vtkSmartPointer<vtkImageData> images[2];
  for (int m = 0; m < 2; ++m)
  {
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetColorMethod(m ? vtkNNSProjectedTetrahedraMapper::PRE_INTEGRATED_COLOR
                             : vtkNNSProjectedTetrahedraMapper::PER_FRAGMENT_COLOR);
    configure(mapper);
    mapper->AddObserver(vtkCommand::WarningEvent, counter);
    images[m] = Draw(mapper, grid, property, camera);
    images[m] = Draw(mapper, grid, property, camera);
  }
  const auto* a = vtkUnsignedCharArray::SafeDownCast(images[0]->GetPointData()->GetScalars());
  const auto* b = vtkUnsignedCharArray::SafeDownCast(images[1]->GetPointData()->GetScalars());
  for (vtkIdType v = 0; v < a->GetNumberOfValues(); ++v)
  {
    fallback.Differing += a->GetValue(v) != b->GetValue(v) ? 1 : 0;
  }
  return fallback;
}
}

int TestNNSPreIntegrated(int, char*[])
{
  auto grid = Wavelet(true);
  double range[2];
  grid->GetPointData()->GetScalars()->GetRange(range);
  const double low = range[0], high = range[1];
  auto color = ThreePointColors(low, high);
  const double unit = 1.5;

  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkPiecewiseFunction> Opacity;
    double Unit;
    vtkSmartPointer<vtkColorTransferFunction> Color; // the three-point one when null
  };
  const std::vector<Case> cases = {
    { "tent 6% wide at 55%, peak 1", Opacity(low, high, { { 0.52, 0 }, { 0.55, 1 }, { 0.58, 0 } }),
      unit },
    { "two bands (0.6 at 35%, 0.9 at 70%)",
      Opacity(low, high,
        { { 0.31, 0 }, { 0.33, 0.6 }, { 0.37, 0.6 }, { 0.39, 0 }, { 0.66, 0 }, { 0.68, 0.9 },
          { 0.72, 0.9 }, { 0.74, 0 } }),
      unit },
    { "linear ramp 0 to 0.6", Opacity(low, high, { { 0, 0 }, { 1, 0.6 } }), unit },
    { "step 0.05 to 0.5 at 50%",
      Opacity(low, high, { { 0, 0.05 }, { 0.5, 0.05 }, { 0.5, 0.5 }, { 1, 0.5 } }), unit },
    // Optically thick: up to 10 optical depths in one tetrahedron.
    { "thick band 40-60% (unit distance 0.1)",
      Opacity(low, high, { { 0.4, 0 }, { 0.45, 1 }, { 0.55, 1 }, { 0.6, 0 } }), 0.1 },
    { "40 points: 20 bands", Opacity(low, high, Bands()), unit },
    { "tent, ParaView's Cool to Warm (diverging)",
      Opacity(low, high, { { 0.52, 0 }, { 0.55, 1 }, { 0.58, 0 } }), unit, CoolToWarm(low, high) },
    { "40 points, Cool to Warm", Opacity(low, high, Bands()), unit, CoolToWarm(low, high) },
  };
  const int methods[4] = { vtkNNSProjectedTetrahedraMapper::AVERAGE_COLOR,
    vtkNNSProjectedTetrahedraMapper::WILLIAMS_MAX_COLOR,
    vtkNNSProjectedTetrahedraMapper::PER_FRAGMENT_COLOR,
    vtkNNSProjectedTetrahedraMapper::PRE_INTEGRATED_COLOR };

  // The along-ray reference is the exact model where the functions are linear.
  {
    auto linearColor = vtkSmartPointer<vtkColorTransferFunction>::New();
    linearColor->AddRGBPoint(low, 0.1, 0.2, 0.85);
    linearColor->AddRGBPoint(high, 0.95, 0.6, 0.1);
    auto property = nnsrenderscenes::MakeProperty(linearColor, cases[2].Opacity, unit);
    auto camera = nnsrenderscenes::SceneCamera(grid, 30, 20, false);
    const auto exact =
      nnsreference::Render(grid, nullptr, property, camera, nullptr, Size, Size, Background);
    const auto along = nnsreference::Render(
      grid, nullptr, property, camera, nullptr, Size, Size, Background, 1, true);
    const double difference = ReferenceDifference(exact, along);
    std::printf(
      "along-ray reference vs the exact model on linear functions: RMS %.4f\n", difference);
    Check(difference < 0.05, "the along-ray reference equals the exact model on linear functions");
  }

  std::printf("| opacity function | view | VTK stock | average | Williams-Max (default) | "
              "per-fragment | pre-integrated |\n|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases)
  {
    auto property = nnsrenderscenes::MakeProperty(c.Color ? c.Color : color, c.Opacity, c.Unit);
    for (int view = 0; view < 2; ++view)
    {
      auto camera = nnsrenderscenes::SceneCamera(grid, view ? -55 : 30, view ? 35 : 20, view == 1);
      const auto reference = nnsreference::Render(
        grid, nullptr, property, camera, nullptr, Size, Size, Background, 1, true);
      vtkNew<vtkOpenGLProjectedTetrahedraMapper> stock;
      std::printf("| %s | %s | %.2f |", c.Name, view ? "parallel" : "perspective",
        Error(stock, grid, property, camera, reference));
      double errors[4];
      for (int m = 0; m < 4; ++m)
      {
        vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
        mapper->SetColorMethod(methods[m]);
        errors[m] = Error(mapper, grid, property, camera, reference);
        std::printf(" %.2f |", errors[m]);
      }
      std::printf("\n");
      std::fflush(stdout);
      Check(errors[3] <= 1.5,
        std::string(c.Name) + (view ? " parallel" : " perspective") +
          ": pre-integrated within 1.5/255");
    }
  }

  // Everything else the mapper does, on the tent.
  auto tent = nnsrenderscenes::MakeProperty(color, cases[0].Opacity, unit);
  {
    auto camera = InsideCamera(grid);
    const auto reference =
      nnsreference::Render(grid, nullptr, tent, camera, nullptr, Size, Size, Background, 1, true);
    const double error = PreIntegratedError(grid, tent, camera, reference);
    std::printf("camera inside the grid (near plane cuts cells): %.2f\n", error);
    Check(error <= 1.5, "camera inside: pre-integrated within 1.5/255");
  }
  {
    vtkNew<vtkTransform> transform;
    transform->RotateZ(25);
    transform->RotateX(-40);
    transform->Scale(0.5, 0.5, 0.5);
    transform->Translate(3, -2, 1);
    vtkMatrix4x4* model = transform->GetMatrix();
    auto camera = nnsrenderscenes::SceneCamera(grid, 10, 30, false);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, -20, 6);
    camera->SetClippingRange(5, 40);
    const auto reference =
      nnsreference::Render(grid, nullptr, tent, camera, model, Size, Size, Background, 1, true);
    const double error = PreIntegratedError(grid, tent, camera, reference, model);
    std::printf("model transform: %.2f\n", error);
    Check(error <= 1.5, "model transform: pre-integrated within 1.5/255");
  }
  {
    // 40 control points, random opacities: a ParaView-preset-sized function.
    std::mt19937 random(7);
    std::vector<std::pair<double, double>> points;
    for (int k = 0; k < 40; ++k)
    {
      points.push_back({ k / 39.0, nnsrenderscenes::detail::Uniform(random) });
    }
    auto property = nnsrenderscenes::MakeProperty(color, Opacity(low, high, points), unit);
    auto camera = nnsrenderscenes::SceneCamera(grid, 30, 20, false);
    const auto reference = nnsreference::Render(
      grid, nullptr, property, camera, nullptr, Size, Size, Background, 1, true);
    vtkNew<vtkNNSProjectedTetrahedraMapper> average;
    const double error = PreIntegratedError(grid, property, camera, reference);
    std::printf("40 control points: pre-integrated %.2f, default %.2f\n", error,
      Error(average, grid, property, camera, reference));
    Check(error <= 1.5, "40 control points: pre-integrated within 1.5/255");
  }
  {
    auto hexahedra = Wavelet(false);
    auto camera = nnsrenderscenes::SceneCamera(hexahedra, 30, 20, false);
    const auto reference = nnsreference::Render(nnsmapperpicture::MapperTetrahedra(hexahedra),
      nullptr, tent, camera, nullptr, Size, Size, Background, 1, true);
    const double error = PreIntegratedError(hexahedra, tent, camera, reference);
    std::printf("hexahedral cells: %.2f\n", error);
    Check(error <= 1.5, "hexahedral cells: pre-integrated within 1.5/255");
  }
  {
    // A 3-vector whose magnitude is the wavelet's scalar.
    vtkDataArray* scalars = grid->GetPointData()->GetScalars();
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("vector");
    vectors->SetNumberOfComponents(3);
    vectors->SetNumberOfTuples(scalars->GetNumberOfTuples());
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      const double s = scalars->GetTuple1(i);
      vectors->SetTuple3(i, 0.6 * s, 0.0, 0.8 * s);
    }
    vtkNew<vtkUnstructuredGrid> withVectors;
    withVectors->ShallowCopy(grid);
    withVectors->GetPointData()->AddArray(vectors);
    auto camera = nnsrenderscenes::SceneCamera(grid, 30, 20, false);
    const auto reference =
      nnsreference::Render(grid, nullptr, tent, camera, nullptr, Size, Size, Background, 1, true);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetColorMethodToPreIntegrated();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectScalarArray("vector");
    mapper->SetVectorModeToMagnitude();
    const double error = Error(mapper, withVectors, tent, camera, reference);
    std::printf("vector magnitude: %.2f\n", error);
    Check(error <= 1.5, "vector magnitude: pre-integrated within 1.5/255");
  }
  {
    // Cell scalars: nothing to pre-integrate; drawn as PER_FRAGMENT_COLOR, with a warning.
    vtkNew<vtkDoubleArray> cellScalars;
    cellScalars->SetName("cellScalar");
    cellScalars->SetNumberOfTuples(grid->GetNumberOfCells());
    for (vtkIdType i = 0; i < grid->GetNumberOfCells(); ++i)
    {
      cellScalars->SetValue(i, low + (high - low) * ((i * 37) % 101) / 100.0);
    }
    vtkNew<vtkUnstructuredGrid> cells;
    cells->ShallowCopy(grid);
    cells->GetCellData()->AddArray(cellScalars);
    auto camera = nnsrenderscenes::SceneCamera(grid, 30, 20, false);
    const Fallback fallback = DrawFallback(cells, tent, camera,
      [](vtkNNSProjectedTetrahedraMapper* mapper)
      {
        mapper->SetScalarModeToUseCellFieldData();
        mapper->SelectScalarArray("cellScalar");
      });
    std::printf("cell scalars: %d warning(s), %d values differ from PER_FRAGMENT_COLOR\n",
      fallback.Warnings, fallback.Differing);
    Check(fallback.Warnings == 1, "cell scalars: one warning");
    Check(fallback.Differing == 0, "cell scalars: drawn as PER_FRAGMENT_COLOR");
  }
  {
    // 4000 control points: pre-integrated as well, with no warning, over two frames.
    std::vector<std::pair<double, double>> points;
    for (int k = 0; k < 4000; ++k)
    {
      points.push_back({ k / 3999.0, 0.5 + 0.4 * std::sin(0.37 * k) });
    }
    auto property = nnsrenderscenes::MakeProperty(color, Opacity(low, high, points), unit);
    auto camera = nnsrenderscenes::SceneCamera(grid, 30, 20, false);
    const auto reference = nnsreference::Render(
      grid, nullptr, property, camera, nullptr, Size, Size, Background, 1, true);
    int warnings = 0;
    vtkNew<vtkCallbackCommand> counter;
    counter->SetClientData(&warnings);
    counter->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetColorMethodToPreIntegrated();
    mapper->AddObserver(vtkCommand::WarningEvent, counter);
    Draw(mapper, grid, property, camera);
    const double error = Error(mapper, grid, property, camera, reference);
    std::printf("4000 control points: pre-integrated %.2f, %d warning(s)\n", error, warnings);
    Check(warnings == 0, "4000 control points: no warning");
    Check(error <= 1.5, "4000 control points: pre-integrated within 1.5/255");

    // More nodes than the table holds: one warning, over two frames.
    const int many = nnsvolume::PreIntegrationTable::MaximumNodes + 1000;
    std::vector<double> xy;
    for (int k = 0; k < many; ++k)
    {
      xy.push_back(low + (high - low) * k / (many - 1.0));
      xy.push_back(0.5 + 0.4 * std::sin(0.37 * k));
    }
    vtkNew<vtkPiecewiseFunction> manyPoints;
    manyPoints->FillFromDataPointer(many, xy.data()); // AddPoint would sort each time
    auto manyProperty = nnsrenderscenes::MakeProperty(color, manyPoints, unit);
    warnings = 0;
    Draw(mapper, grid, manyProperty, camera);
    Draw(mapper, grid, manyProperty, camera);
    std::printf("%d control points: %d warning(s)\n", many, warnings);
    Check(warnings == 1, "more nodes than the table holds: one warning");
  }
  return nnstest::Result();
}
