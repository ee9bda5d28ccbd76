// SPDX-License-Identifier: BSD-3-Clause
// Every colour and opacity method, and VTK's stock projected-tetrahedra mapper, against the
// exact CPU reference (NNSReferenceImage.h: for each pixel ray the emission-absorption
// integral through the tetrahedra with linear colour and extinction, composited in depth
// order).  RMS differences in 8-bit units over the volume's footprint, printed as a table.
// Asserts: PER_FRAGMENT_COLOR within 1.5 on every scene and view; the default (texture
// opacity, Williams-Max colour) at most half the stock mapper's error on the thick scene;
// linear opacity worse than texture opacity, and texture opacity within 0.02 of the exact
// exponential's error with the paper's colours; a mixed-cell grid and polyhedra of 144
// points (faces of 72 vertices) within 1.5 of the reference built on the same tetrahedra.
#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSMapperPicture.h"
#include "NNSReferenceImage.h"
#include "NNSRenderScenes.h"
#include "NNSTestCheck.h"
#include "NNSTestScenes.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using nnstest::Check;

namespace
{
constexpr int Size = 200;
// Renders grid with mapper and returns the RMS error against the reference.
double Error(vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid,
  vtkVolumeProperty* property, vtkCamera* camera, const nnsreference::ReferenceImage& reference)
{
  return nnsreference::RMSError(
    nnsmapperpicture::Draw(mapper, grid, property, camera, Size), reference);
}

// The mapper on grid (cells of any type) against the reference built on the tetrahedra the
// mapper splits it into: within 1.5/255 RMS (drawn in index order, the polyhedra's pieces
// are off by 2.7-2.9).
void SplitCells(const std::string& name, vtkUnstructuredGrid* grid, const double background[3])
{
  const auto tetrahedral = nnsmapperpicture::MapperTetrahedra(grid);
  const vtkIdType pieces = tetrahedral->GetNumberOfCells();
  double range[2];
  grid->GetPointData()->GetScalars()->GetRange(range);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(range[0], 0.1, 0.2, 0.7);
  color->AddRGBPoint(range[1], 0.9, 0.5, 0.1);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(range[0], 0.6);
  opacity->AddPoint(range[1], 0.2);
  double bounds[6];
  grid->GetBounds(bounds);
  auto property = nnsrenderscenes::MakeProperty(color, opacity, 0.05 * (bounds[1] - bounds[0]));
  for (int parallel = 0; parallel < 2; ++parallel)
  {
    auto camera = nnsrenderscenes::SceneCamera(grid, 30, 40, parallel != 0);
    const auto reference = nnsreference::Render(tetrahedral, nullptr, color, opacity,
      property->GetScalarOpacityUnitDistance(), camera, nullptr, Size, Size, background);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    const double error = Error(mapper, grid, property, camera, reference);
    std::printf("%s (%lld cells, %lld tetrahedra), %s: RMS %.2f\n", name.c_str(),
      static_cast<long long>(grid->GetNumberOfCells()), static_cast<long long>(pieces),
      parallel ? "parallel" : "perspective", error);
    Check(
      pieces > 0 && error <= 1.5, name + " within 1.5/255 of the reference on the same tetrahedra");
  }
}

struct SceneCase
{
  std::string Name;
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  vtkSmartPointer<vtkVolumeProperty> Property;
};
}

int TestNNSExactness(int, char*[])
{
  std::vector<SceneCase> scenes;
  scenes.push_back({ "smooth", nnsrenderscenes::CubeArray(4),
    nnsrenderscenes::MakeProperty(
      nnsrenderscenes::SmoothColors(), nnsrenderscenes::LinearOpacity(0.2, 0.6), 1.0) });
  // Optically thick, strongly varying vertex colours.
  scenes.push_back({ "thick", nnsrenderscenes::CubeArray(2, true, 3),
    nnsrenderscenes::MakeProperty(
      nnsrenderscenes::RandomColorTF(4, 40), nnsrenderscenes::LinearOpacity(0.6, 1.0), 0.15) });

  const double background[3] = { 0, 0, 0 };
  const char* methods[3][3] = { { "linear+average", "linear+WM", "linear+per-fragment" },
    { "texture+average", "texture+WM (default)", "texture+per-fragment" },
    { "exact+average", "exact+WM", "exact+per-fragment" } };
  std::printf("| scene | view | stock | ");
  for (int o = 0; o < 3; ++o)
  {
    for (int c = 0; c < 3; ++c)
    {
      std::printf("%s | ", methods[o][c]);
    }
  }
  std::printf("\n");

  for (const SceneCase& scene : scenes)
  {
    vtkColorTransferFunction* color = scene.Property->GetRGBTransferFunction();
    vtkPiecewiseFunction* opacity = scene.Property->GetScalarOpacity();
    for (int parallel = 0; parallel < 2; ++parallel)
    {
      // Views 0 and 1 from outside; view 2 (perspective) from inside the grid, where the
      // near plane cuts cells.
      for (int view = 0; view < (parallel ? 2 : 3); ++view)
      {
        auto camera = nnsrenderscenes::SceneCamera(
          scene.Grid, view == 0 ? 30 : -55, view == 0 ? 20 : 35, parallel != 0);
        if (view == 2)
        {
          double bounds[6];
          scene.Grid->GetBounds(bounds);
          const double size = bounds[1] - bounds[0];
          camera->SetPosition(
            bounds[0] + 0.33 * size, bounds[2] + 0.18 * size, bounds[4] + 0.52 * size);
          camera->SetFocalPoint(
            bounds[0] + 0.9 * size, bounds[2] + 0.8 * size, bounds[4] + 0.6 * size);
          camera->SetViewUp(0, 0, 1);
          camera->SetViewAngle(70);
          camera->SetClippingRange(0.01 * size, 3 * size);
        }
        const auto reference = nnsreference::Render(scene.Grid, nullptr, color, opacity,
          scene.Property->GetScalarOpacityUnitDistance(), camera, nullptr, Size, Size, background);
        vtkNew<vtkOpenGLProjectedTetrahedraMapper> stock;
        const double stockError = Error(stock, scene.Grid, scene.Property, camera, reference);
        double errors[3][3];
        for (int o = 0; o < 3; ++o)
        {
          for (int c = 0; c < 3; ++c)
          {
            vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
            mapper->SetOpacityMethod(o);
            mapper->SetColorMethod(c);
            errors[o][c] = Error(mapper, scene.Grid, scene.Property, camera, reference);
          }
        }
        const std::string label =
          scene.Name + (parallel ? " parallel" : " perspective") + " view " + std::to_string(view);
        std::printf("| %s | %s %s | %.2f | ", scene.Name.c_str(),
          parallel ? "parallel" : "perspective",
          view == 2 ? "inside" : std::to_string(view).c_str(), stockError);
        for (int o = 0; o < 3; ++o)
        {
          for (int c = 0; c < 3; ++c)
          {
            std::printf("%.2f | ", errors[o][c]);
          }
        }
        std::printf("\n");
        std::fflush(stdout);

        for (int o = 0; o < 3; ++o)
        {
          Check(errors[o][2] <= 1.5, label + ": per-fragment colour within 1.5/255");
        }
        if (view < 2)
        {
          Check(errors[0][1] > errors[1][1], label + ": linear opacity worse than texture opacity");
        }
        for (int c = 0; c < 2; ++c)
        {
          Check(std::abs(errors[1][c] - errors[2][c]) <= 0.02,
            label + ": texture opacity within 0.02 of the exact exponential's error");
        }
        if (scene.Name == "thick" && view < 2)
        {
          Check(errors[1][1] <= 0.5 * stockError,
            label + ": the default at most half the stock mapper's error");
        }
      }
    }
  }

  // A mixed-cell grid (hexahedra, wedges, pyramids, tetrahedra) and polyhedra of 144 points
  // with faces of 72 vertices, each against the reference built on the tetrahedra the mapper
  // splits it into.
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(NNSVOLUME_TEST_DATA "/gmsh/part-mixed.vtu");
    reader->Update();
    SplitCells("mixed cells", reader->GetOutput(), background);
    SplitCells("polyhedra of 144 points", nnsscenes::LargePolyhedra(72, 2), background);
    // Cells that are not convex (a corner of each pushed past the cell's centre), which the
    // sort orders by their tetrahedra.
    auto dented = nnsscenes::NonPlanarHexahedra(2, 0.0);
    for (vtkIdType c = 0; c < dented->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      dented->GetCellPoints(c, npts, pts);
      double centre[3] = { 0, 0, 0 }, x[3];
      for (vtkIdType k = 0; k < npts; ++k)
      {
        dented->GetPoint(pts[k], x);
        for (int j = 0; j < 3; ++j)
        {
          centre[j] += x[j] / npts;
        }
      }
      // The cell's corner that is a corner of the block (its point shared by no other).
      double bounds[6];
      dented->GetBounds(bounds);
      vtkIdType corner = -1;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        dented->GetPoint(pts[k], x);
        if ((x[0] == bounds[0] || x[0] == bounds[1]) && (x[1] == bounds[2] || x[1] == bounds[3]) &&
          (x[2] == bounds[4] || x[2] == bounds[5]))
        {
          corner = pts[k];
        }
      }
      if (corner < 0)
      {
        continue;
      }
      dented->GetPoint(corner, x);
      for (int j = 0; j < 3; ++j)
      {
        x[j] += 1.2 * (centre[j] - x[j]);
      }
      dented->GetPoints()->SetPoint(corner, x);
    }
    SplitCells("cells that are not convex", dented, background);
  }

  return nnstest::Result();
}
