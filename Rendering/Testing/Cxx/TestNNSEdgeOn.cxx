// SPDX-License-Identifier: BSD-3-Clause
// Faces seen exactly edge-on.  Views along the six axis directions, in
// parallel and perspective projection, and along directions that lie in the planes of many
// faces, of a tetrahedralised wavelet (vtkDataSetTriangleFilter), a hexahedral grid and the
// piston, against the exact CPU reference (NNSReferenceImage.h) on the same tetrahedra.  A
// face seen edge-on is where the projected-tetrahedra classification can drop a tetrahedron
// (dark triangular wedges).  Asserts, for every colour method: no cluster (2 or more
// 8-connected pixels) off by more than 16/255 in any channel; prints the stock mapper's
// figures beside them.
#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSPistonSource.h"
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSMapperPicture.h"
#include "NNSReferenceImage.h"
#include "NNSRenderScenes.h"
#include "NNSTestCheck.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using nnstest::Check;

namespace
{
constexpr int Size = 160;
constexpr double Tolerance = 16.0; // 8-bit units
constexpr int ClusterSize = 2;     // 8-connected pixels over the tolerance

struct Scene
{
  std::string Name;
  vtkSmartPointer<vtkUnstructuredGrid> Grid;        // what the mappers draw
  vtkSmartPointer<vtkUnstructuredGrid> Tetrahedral; // the same volume as tetrahedra
  vtkSmartPointer<vtkVolumeProperty> Property;
};

vtkSmartPointer<vtkImageData> Wavelet()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-6, 6, -6, 6, -6, 6);
  wavelet->Update();
  return wavelet->GetOutput();
}

// The wavelet's points joined as VTK_HEXAHEDRON cells.
vtkSmartPointer<vtkUnstructuredGrid> HexahedralWavelet()
{
  return nnsrenderscenes::HexahedraOf(Wavelet());
}

vtkSmartPointer<vtkVolumeProperty> PropertyFor(vtkUnstructuredGrid* grid)
{
  double range[2];
  grid->GetPointData()->GetScalars()->GetRange(range);
  double bounds[6];
  grid->GetBounds(bounds);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(range[0], 0.1, 0.2, 0.8);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.9, 0.9, 0.3);
  color->AddRGBPoint(range[1], 0.9, 0.2, 0.1);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(range[0], 0.3);
  opacity->AddPoint(range[1], 1.0);
  return nnsrenderscenes::MakeProperty(color, opacity, 0.25 * (bounds[1] - bounds[0]));
}

// A camera looking along `direction` at the grid's centre, seeing its bounding sphere.
vtkSmartPointer<vtkCamera> AlongCamera(vtkDataSet* grid, const double direction[3], bool parallel)
{
  auto camera = nnsrenderscenes::SceneCamera(grid, 0, 0, parallel);
  double d[3] = { direction[0], direction[1], direction[2] };
  vtkMath::Normalize(d);
  double focal[3];
  camera->GetFocalPoint(focal);
  const double distance = camera->GetDistance();
  camera->SetPosition(
    focal[0] - distance * d[0], focal[1] - distance * d[1], focal[2] - distance * d[2]);
  const bool vertical = std::abs(d[2]) > 0.9;
  camera->SetViewUp(0.0, vertical ? 1.0 : 0.0, vertical ? 0.0 : 1.0);
  camera->OrthogonalizeViewUp();
  return camera;
}

struct Outcome
{
  double Max = 0;  // the largest difference, 8-bit units
  int Over = 0;    // pixels over the tolerance
  int Cluster = 0; // the largest 8-connected set of them
};

// Differences of the window's picture from the reference over its footprint.
Outcome Compare(vtkImageData* image, const nnsreference::ReferenceImage& reference)
{
  Outcome outcome;
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n = reference.Width * reference.Height;
  std::vector<char> over(n, 0);
  for (int p = 0; p < n; ++p)
  {
    double worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double expected = 255.0 * std::min(1.0, std::max(0.0, reference.RGB[3 * p + c]));
      worst = std::max(worst, std::abs(pixels->GetValue(3 * p + c) - expected));
    }
    if (reference.Coverage[p] > 0.01 || worst > Tolerance)
    {
      outcome.Max = std::max(outcome.Max, worst);
    }
    over[p] = worst > Tolerance ? 1 : 0;
    outcome.Over += over[p];
  }
  // The largest 8-connected component of pixels over the tolerance.
  std::vector<int> stack;
  for (int p = 0; p < n; ++p)
  {
    if (over[p] != 1)
    {
      continue;
    }
    int size = 0;
    over[p] = 2;
    stack.push_back(p);
    while (!stack.empty())
    {
      const int q = stack.back();
      stack.pop_back();
      ++size;
      const int x = q % reference.Width, y = q / reference.Width;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < reference.Width && ny < reference.Height &&
            over[nx + reference.Width * ny] == 1)
          {
            over[nx + reference.Width * ny] = 2;
            stack.push_back(nx + reference.Width * ny);
          }
        }
      }
    }
    outcome.Cluster = std::max(outcome.Cluster, size);
  }
  return outcome;
}

Outcome Render(vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid,
  const Scene& scene, vtkCamera* camera, const nnsreference::ReferenceImage& reference)
{
  return Compare(nnsmapperpicture::Draw(mapper, grid, scene.Property, camera, Size), reference);
}
}

int TestNNSEdgeOn(int, char*[])
{
  std::vector<Scene> scenes;
  {
    vtkNew<vtkDataSetTriangleFilter> tetrahedralise;
    tetrahedralise->SetInputData(Wavelet());
    tetrahedralise->Update();
    auto tets = vtkSmartPointer<vtkUnstructuredGrid>::New();
    tets->ShallowCopy(tetrahedralise->GetOutput());
    scenes.push_back({ "tetrahedralised wavelet", tets, tets, PropertyFor(tets) });
  }
  {
    auto hexahedra = HexahedralWavelet();
    scenes.push_back({ "hexahedral wavelet", hexahedra,
      nnsmapperpicture::MapperTetrahedra(hexahedra), PropertyFor(hexahedra) });
  }
  {
    vtkNew<vtkNNSPistonSource> piston;
    piston->Update();
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->ShallowCopy(piston->GetOutput());
    grid->GetPointData()->SetActiveScalars("Temperature");
    scenes.push_back(
      { "piston", grid, nnsmapperpicture::MapperTetrahedra(grid), PropertyFor(grid) });
  }
  // The six axis directions, then directions in face planes: (-0.3, 0.8, 0.5) lies in the
  // planes x + y - z = c of vtkDataSetTriangleFilter's tetrahedra, the diagonals in the
  // diagonal faces of split hexahedra.
  const double directions[][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 },
    { 0, 0, 1 }, { 0, 0, -1 }, { -0.3, 0.8, 0.5 }, { 1, 1, 0 }, { 0, 1, -1 }, { 1, 0, 1 } };
  const int methods[] = { vtkNNSProjectedTetrahedraMapper::WILLIAMS_MAX_COLOR,
    vtkNNSProjectedTetrahedraMapper::AVERAGE_COLOR,
    vtkNNSProjectedTetrahedraMapper::PER_FRAGMENT_COLOR };
  const double background[3] = { 0, 0, 0 };
  std::printf("| scene | direction | projection | stock max/over/cluster | default | average | "
              "per-fragment |\n");
  for (const Scene& scene : scenes)
  {
    for (const auto& direction : directions)
    {
      for (int parallel = 0; parallel < 2; ++parallel)
      {
        auto camera = AlongCamera(scene.Grid, direction, parallel != 0);
        const auto reference = nnsreference::Render(
          scene.Tetrahedral, nullptr, scene.Property, camera, nullptr, Size, Size, background);
        vtkNew<vtkOpenGLProjectedTetrahedraMapper> stock;
        // VTK's mapper draws tetrahedra only.
        const Outcome s = Render(stock, scene.Tetrahedral, scene, camera, reference);
        char label[160];
        std::snprintf(label, sizeof(label), "%s along (%g, %g, %g) %s", scene.Name.c_str(),
          direction[0], direction[1], direction[2], parallel ? "parallel" : "perspective");
        std::printf("| %s | (%g, %g, %g) | %s | %.0f/%d/%d |", scene.Name.c_str(), direction[0],
          direction[1], direction[2], parallel ? "parallel" : "perspective", s.Max, s.Over,
          s.Cluster);
        for (int method : methods)
        {
          vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
          mapper->SetColorMethod(method);
          const Outcome o = Render(mapper, scene.Grid, scene, camera, reference);
          std::printf(" %.0f/%d/%d |", o.Max, o.Over, o.Cluster);
          Check(o.Cluster < ClusterSize,
            std::string(label) + ", " + mapper->GetColorMethodAsString() +
              ": no cluster of pixels off by more than 16/255");
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return nnstest::Result();
}
