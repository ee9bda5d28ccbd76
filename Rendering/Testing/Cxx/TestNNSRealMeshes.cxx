// SPDX-License-Identifier: BSD-3-Clause
// A real CFD mesh (Testing/Data/openfoam: OpenFOAM's snappyHexMesh tutorial "flange", with
// polyhedra whole and decomposed by the reader), drawn by vtkNNSProjectedTetrahedraMapper
// from its own cells and by VTK's stock projected-tetrahedra mapper from
// vtkDataSetTriangleFilter's tetrahedra (what ParaView gives it, sorted by
// vtkCellCenterDepthSort), each against the exact reference (NNSReferenceImage.h) on the
// tetrahedra it draws.  Printed as a table: RMS and pixels off by more than 16/255.
// The same meshes tetrahedralised by vtkDataSetTriangleFilter (ParaView's "Volume" path, and
// a harder one: the filter splits neighbouring cells' faces along different diagonals, so
// the tetrahedra overlap and leave gaps along them) are drawn by both mappers too.
// Asserts: the sort drops nothing VTK draws (no cell skipped but the tetrahedra of exactly
// zero volume the filter makes), its order has at most a tenth of the
// violations on the ray oracle (whole cells and the pieces of split cells) of VTK's
// vtkCellCenterDepthSort of the same cells, and the NNS picture has no more pixels off by
// more than 16/255 and no larger RMS than the stock one.  With a tent of opacity,
// pre-integrated, against the true picture on the filter's tetrahedra: the whole cells within
// 0.1/255 RMS of those tetrahedra.
// With --mesh FILE (and --size N, 160; --rays N, 100) it checks nothing and prints, for any
// .vtu mesh in four views, the tent's errors and the order violations that
// docs/correctness.md quotes for the snappyHexMesh tutorials.  The tent also runs on the
// committed opposite_walls mesh, whole, against the true picture on the mapper's own split.
#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSProjectedTetrahedraMapper.h"
#include "vtkNNSVisibilitySort.h"

#include "NNSMapperPicture.h"
#include "NNSReferenceImage.h"
#include "NNSRenderScenes.h"
#include "NNSSortedPieces.h"
#include "NNSTestCheck.h"
#include "NNSTestGeometry.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellCenterDepthSort.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using nnstest::Check;

namespace
{
constexpr int Size = 200;

struct PictureError
{
  double RMS = 0;
  long long Off = 0; // pixels with a channel off by more than 16/255
};

PictureError Compare(vtkImageData* image, const nnsreference::ReferenceImage& reference)
{
  PictureError error;
  error.RMS = nnsreference::RMSError(image, reference);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int components = pixels->GetNumberOfComponents();
  for (size_t p = 0; p < reference.Coverage.size(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double expected = 255.0 * std::min(1.0, std::max(0.0, reference.RGB[3 * p + c]));
      if (std::abs(pixels->GetValue(static_cast<vtkIdType>(p) * components + c) - expected) > 16)
      {
        ++error.Off;
        break;
      }
    }
  }
  return error;
}

PictureError Draw(vtkUnstructuredGridVolumeMapper* mapper, vtkUnstructuredGrid* grid,
  vtkVolumeProperty* property, vtkCamera* camera, const nnsreference::ReferenceImage& reference)
{
  return Compare(nnsmapperpicture::Draw(mapper, grid, property, camera, Size), reference);
}

// A committed OpenFOAM mesh (Testing/Data/openfoam), and vtkDataSetTriangleFilter's
// tetrahedra of it (ParaView's "Volume" path).
struct FlangeMesh
{
  vtkSmartPointer<vtkUnstructuredGrid> Cells;
  vtkSmartPointer<vtkUnstructuredGrid> Tetrahedra;
};

FlangeMesh ReadPath(const std::string& path)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkDataSetTriangleFilter> triangulate;
  triangulate->SetInputData(reader->GetOutput());
  triangulate->Update();
  return { reader->GetOutput(), triangulate->GetOutput() };
}

FlangeMesh ReadMesh(const char* file)
{
  return ReadPath(std::string(NNSVOLUME_TEST_DATA) + "/openfoam/" + file);
}

// Violations of VTK's centre sort of the cells on the ray oracle (rays x rays).
long long CentreViolations(vtkUnstructuredGrid* grid, vtkCamera* camera, int rays)
{
  vtkNew<vtkCellCenterDepthSort> centre;
  centre->SetInput(grid);
  centre->SetCamera(camera);
  centre->SetDirectionToBackToFront();
  centre->InitTraversal();
  std::vector<vtkIdType> order;
  for (vtkIdTypeArray* ids = centre->GetNextCells(); ids; ids = centre->GetNextCells())
  {
    order.insert(order.end(), ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfTuples());
  }
  return nnsoracle::CountViolations(grid, camera, nullptr, order, rays, rays).Violations;
}

void Mesh(const char* file, bool tetrahedralised = false)
{
  const FlangeMesh mesh = ReadMesh(file);
  vtkUnstructuredGrid* grid = mesh.Cells;
  vtkUnstructuredGrid* tetrahedra = mesh.Tetrahedra;
  vtkIdType zeroVolume = 0;
  if (tetrahedralised)
  {
    grid = tetrahedra;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      const vtkIdType* ids;
      vtkIdType n;
      grid->GetCellPoints(c, n, ids);
      zeroVolume += n == 4 && nnstest::TetraVolume(grid->GetPoints(), ids) == 0;
    }
  }
  const std::string name = std::string(file) + (tetrahedralised ? " tetrahedralised" : "");
  auto ours = nnsmapperpicture::MapperTetrahedra(grid);

  double range[2];
  grid->GetPointData()->GetScalars()->GetRange(range);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(range[0], 0.9, 0.5, 0.1);
  color->AddRGBPoint(range[1], 0.1, 0.3, 0.9);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(range[0], 0.8);
  opacity->AddPoint(range[1], 0.3);
  double bounds[6];
  grid->GetBounds(bounds);
  // Dense enough that a wrong order shows: with the face relations of folded cell pairs
  // kept, the decomposed mesh gave RMS 1.28 and 5 pixels off by >16/255 (stock: 0.47, 0).
  auto property = nnsrenderscenes::MakeProperty(color, opacity, 0.01 * (bounds[1] - bounds[0]));
  const double background[3] = { 0, 0, 0 };

  std::printf("| mesh | view | cells | split | skipped | cycles | EXACT violations | centre "
              "sort violations | stock RMS | stock >16 | NNS RMS | NNS >16 |\n");
  for (int view = 0; view < 2; ++view)
  {
    auto camera = nnsrenderscenes::SceneCamera(grid, view ? -55 : 30, view ? 35 : 20, false);
    const auto stockReference = nnsreference::Render(tetrahedra, nullptr, color, opacity,
      property->GetScalarOpacityUnitDistance(), camera, nullptr, Size, Size, background);
    const auto ourReference = nnsreference::Render(ours, nullptr, color, opacity,
      property->GetScalarOpacityUnitDistance(), camera, nullptr, Size, Size, background);
    vtkNew<vtkOpenGLProjectedTetrahedraMapper> stockMapper;
    const PictureError stock = Draw(stockMapper, tetrahedra, property, camera, stockReference);
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    const PictureError nns = Draw(mapper, grid, property, camera, ourReference);

    auto sort = vtkNNSVisibilitySort::SafeDownCast(mapper->GetVisibilitySort());
    const auto order = nnspieces::CountViolations(grid, sort, camera, 40);
    // VTK's centre sort of the same cells, by the same oracle.
    const long long centreViolations = CentreViolations(grid, camera, 40);
    std::printf("| %s | %d | %lld | %lld | %lld | %lld | %lld (%lld pairs) | %lld | %.2f | "
                "%lld | %.2f | %lld |\n",
      name.c_str(), view, static_cast<long long>(grid->GetNumberOfCells()),
      static_cast<long long>(sort->GetNumberOfSplitCells()),
      static_cast<long long>(sort->GetNumberOfSkippedCells()),
      static_cast<long long>(sort->GetNumberOfCyclesBroken()), order.Violations, order.PairsChecked,
      centreViolations, stock.RMS, stock.Off, nns.RMS, nns.Off);
    std::fflush(stdout);
    const std::string label = name + " view " + std::to_string(view);
    Check(sort->GetNumberOfSkippedCells() == zeroVolume,
      label + ": no cell skipped (but tetrahedra of zero volume)");
    Check(sort->GetNumberOfSortedCells() == grid->GetNumberOfCells() - zeroVolume,
      label + ": all sorted");
    // (A tenth, not none: the tetrahedralised flanges hold cells that overlap, which no order
    // draws right on every ray.)
    Check(order.PairsChecked > 0 && 10 * order.Violations <= centreViolations,
      label + ": at most a tenth of the centre sort's order violations");
    Check(nns.Off <= stock.Off, label + ": no more pixels off by >16/255 than the stock mapper");
    Check(nns.RMS <= stock.RMS, label + ": RMS no larger than the stock mapper's");
  }
}

// A tent of opacity 8 % of the range wide, around the middle of the scalar range.
vtkSmartPointer<vtkVolumeProperty> TentProperty(vtkUnstructuredGrid* grid)
{
  double range[2], bounds[6];
  grid->GetPointData()->GetScalars()->GetRange(range);
  grid->GetBounds(bounds);
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(range[0], 0.1, 0.2, 0.85);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.95, 0.95, 0.4);
  color->AddRGBPoint(range[1], 0.85, 0.1, 0.1);
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  const double middle = 0.5 * (range[0] + range[1]), half = 0.04 * (range[1] - range[0]);
  opacity->AddPoint(middle - half, 0);
  opacity->AddPoint(middle, 1);
  opacity->AddPoint(middle + half, 0);
  return nnsrenderscenes::MakeProperty(color, opacity, 0.05 * (bounds[1] - bounds[0]));
}

// The tent, pre-integrated, against the true picture on mesh.Tetrahedra (as ReadMesh gives
// them, vtkDataSetTriangleFilter's: ParaView's "Volume" path): whole cells [0] and those
// tetrahedra [1] by vtkNNSProjectedTetrahedraMapper, and the tetrahedra by VTK's stock
// mapper [2]; the first `pictures` of them are drawn (the rest left zero).
std::array<PictureError, 3> TentErrors(
  const FlangeMesh& mesh, vtkCamera* camera, int size, int pictures = 3)
{
  auto property = TentProperty(mesh.Cells);
  const double background[3] = { 0, 0, 0 };
  const auto reference = nnsreference::Render(
    mesh.Tetrahedra, nullptr, property, camera, nullptr, size, size, background, 1, true);
  std::array<PictureError, 3> errors;
  vtkUnstructuredGrid* forms[2] = { mesh.Cells, mesh.Tetrahedra };
  for (int f = 0; f < std::min(pictures, 2); ++f)
  {
    vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
    mapper->SetColorMethodToPreIntegrated();
    errors[f] =
      Compare(nnsmapperpicture::Draw(mapper, forms[f], property, camera, size), reference);
  }
  if (pictures > 2)
  {
    vtkNew<vtkOpenGLProjectedTetrahedraMapper> stock;
    errors[2] =
      Compare(nnsmapperpicture::Draw(stock, mesh.Tetrahedra, property, camera, size), reference);
  }
  return errors;
}

// The tent on a committed mesh: the whole cells within 0.1/255 RMS of their tetrahedra drawn by
// the same mapper, and no more pixels off by more than 16/255.  The tetrahedra are the
// filter's, or with `ownSplit` the mapper's own split, which differs where a cell is not
// convex (the filter fills such a polyhedron to its convex hull).
void Tent(const char* file, bool ownSplit = false, double azimuth = 30, double elevation = 20)
{
  // Smaller than the other pictures: the along-ray reference is the costly part.
  constexpr int size = 128;
  FlangeMesh mesh = ReadMesh(file);
  if (ownSplit)
  {
    mesh.Tetrahedra = nnsmapperpicture::MapperTetrahedra(mesh.Cells);
  }
  const auto errors =
    TentErrors(mesh, nnsrenderscenes::SceneCamera(mesh.Cells, azimuth, elevation, false), size, 2);
  std::printf("tent, pre-integrated, %s%s: whole cells RMS %.2f (%lld > 16), tetrahedra %.2f "
              "(%lld)\n",
    file, ownSplit ? " on its own split" : "", errors[0].RMS, errors[0].Off, errors[1].RMS,
    errors[1].Off);
  const std::string label = std::string(file) + ", tent: ";
  Check(errors[0].RMS <= errors[1].RMS + 0.1, label + "whole cells within 0.1/255 of tetrahedra");
  Check(errors[0].Off <= errors[1].Off, label + "no more pixels off than the tetrahedra");
}

// Violations of the sort's order on the ray oracle (rays x rays), and of VTK's centre sort.
std::array<long long, 2> OrderViolations(vtkUnstructuredGrid* grid, vtkCamera* camera, int rays)
{
  vtkNew<vtkNNSVisibilitySort> sort;
  return { nnspieces::CountViolations(grid, sort, camera, rays).Violations,
    CentreViolations(grid, camera, rays) };
}

// --mesh FILE: the tent table and the order violations of any .vtu mesh, in four views (three
// oblique, one along an axis), as docs/correctness.md quotes them.  Checks nothing.
void Survey(const std::string& path, int size, int rays)
{
  const FlangeMesh mesh = ReadPath(path);
  // The same cells as the mapper splits them: the filter's split but where a cell is not
  // convex, which the filter fills to its points' convex hull (vtkPolyhedron::Triangulate).
  const FlangeMesh own{ mesh.Cells, nnsmapperpicture::MapperTetrahedra(mesh.Cells) };
  std::printf("%s: %lld cells, %lld tetrahedra; tent at %d x %d, oracle %d x %d rays\n",
    path.c_str(), static_cast<long long>(mesh.Cells->GetNumberOfCells()),
    static_cast<long long>(mesh.Tetrahedra->GetNumberOfCells()), size, size, rays, rays);
  std::printf("| view | stock, tetrahedra | ours, tetrahedra | ours, whole cells | ours, whole "
              "cells, on their own split | violations, whole (centre sort) | violations, "
              "tetrahedra (centre sort) |\n");
  const double views[4][2] = { { 30, 20 }, { -55, 35 }, { 150, -30 }, { 0, 0 } };
  for (const auto& view : views)
  {
    auto camera = nnsrenderscenes::SceneCamera(mesh.Cells, view[0], view[1], false);
    const auto e = TentErrors(mesh, camera, size);
    const PictureError onOwn = TentErrors(own, camera, size, 1)[0];
    const auto whole = OrderViolations(mesh.Cells, camera, rays);
    const auto tetrahedra = OrderViolations(mesh.Tetrahedra, camera, rays);
    std::printf("| %g, %g | %.2f (%lld) | %.2f (%lld) | %.2f (%lld) | %.2f (%lld) | %lld (%lld) | "
                "%lld (%lld) |\n",
      view[0], view[1], e[2].RMS, e[2].Off, e[1].RMS, e[1].Off, e[0].RMS, e[0].Off, onOwn.RMS,
      onOwn.Off, whole[0], whole[1], tetrahedra[0], tetrahedra[1]);
    std::fflush(stdout);
  }
}
}

int TestNNSRealMeshes(int argc, char* argv[])
{
  for (int a = 1; a + 1 < argc; ++a)
  {
    if (std::strcmp(argv[a], "--mesh") == 0)
    {
      int size = 160, rays = 100;
      for (int b = 1; b + 1 < argc; ++b)
      {
        size = std::strcmp(argv[b], "--size") == 0 ? std::atoi(argv[b + 1]) : size;
        rays = std::strcmp(argv[b], "--rays") == 0 ? std::atoi(argv[b + 1]) : rays;
      }
      Survey(argv[a + 1], size, rays);
      return 0;
    }
  }
  Tent("flange-whole.vtu");
  Tent("flange-decomposed.vtu");
  // Faces up to 43 % off their plane, and cells that overlap for the sort's tests, seen along
  // an axis.
  Tent("opposite_walls-whole.vtu", true, 0, 0);
  Mesh("flange-whole.vtu");
  Mesh("flange-decomposed.vtu");
  Mesh("flange-whole.vtu", true);
  Mesh("flange-decomposed.vtu", true);
  return nnstest::Result();
}
