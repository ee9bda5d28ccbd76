// SPDX-License-Identifier: BSD-3-Clause
// Curved cells against their true picture: the transfer functions applied along rays through
// the isoparametric geometry and field (NNSReferenceImage.h with alongRays, on every curved
// cell cut into 8^3 pieces, rays through them).  Per cell family (quadratic tetrahedra,
// hexahedra, wedges and pyramids, Lagrange hexahedra of order 3, Bézier tetrahedra of order 3;
// 4^3 blocks bent into a quarter annulus) and gmsh's second-order CAD part, and per view
// (oblique, along an axis), prints the RMS error (8-bit units) and the pixels off by more than
// 16 of VTK's stock path (vtkDataSetTriangleFilter's tetrahedra through the nodes,
// vtkOpenGLProjectedTetrahedraMapper: ParaView's "Volume"), of vtkNNSProjectedTetrahedraMapper
// (pre-integrated, its default CurvedTolerance), of the same on the stock tetrahedra, and with
// CurvedTolerance 1 (corners only).  Asserts: ours within 1.5/255 and below stock, with no more
// of the footprint undrawn than stock; the corners-only picture, and the node-split one in
// some view, beyond 1.5 (so that the test fails when the cells are linearised).  Options, for
// the tables of docs/correctness.md: --level N (the reference's divisions per edge, 8),
// --convergence (also how much the reference moves at twice that), --tolerance T, --blocks B
// (4), --family TEXT (only the families whose name holds it).
#include "vtkNNSCurvedCells.h"
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSCurvedGrids.h"
#include "NNSMapperPicture.h"
#include "NNSReferenceImage.h"
#include "NNSRenderScenes.h"
#include "NNSTestCheck.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using nnstest::Check;

namespace
{
constexpr int Size = 128;
const double Background[3] = { 0, 0, 0 };

// RMS error and the pixels of the footprint off by more than 16 (any channel) or not drawn.
struct Score
{
  double RMS = 0;
  int Off = 0;
  int Undrawn = 0;
};

Score Compare(vtkImageData* picture, const nnsreference::ReferenceImage& reference)
{
  Score score;
  score.RMS = nnsreference::RMSError(picture, reference);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(picture->GetPointData()->GetScalars());
  for (std::size_t p = 0; p < reference.Coverage.size(); ++p)
  {
    if (!(reference.Coverage[p] > 0.01))
    {
      continue;
    }
    double worst = 0, sum = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double got = pixels->GetValue(static_cast<vtkIdType>(3 * p + c));
      worst = std::max(worst, std::abs(got - 255.0 * std::min(1.0, reference.RGB[3 * p + c])));
      sum += got;
    }
    score.Off += worst > 16 ? 1 : 0;
    score.Undrawn += sum == 0 && reference.Coverage[p] > 0.05 ? 1 : 0;
  }
  return score;
}

// The RMS difference of two references, unrounded, in 8-bit units over the footprint.
double Difference(const nnsreference::ReferenceImage& a, const nnsreference::ReferenceImage& b)
{
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < b.Coverage.size(); ++p)
  {
    if (b.Coverage[p] > 0.01)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = 255.0 * (a.RGB[3 * p + c] - b.RGB[3 * p + c]);
        sum += d * d;
      }
      ++count;
    }
  }
  return count ? std::sqrt(sum / (3.0 * count)) : 0.0;
}

vtkSmartPointer<vtkUnstructuredGrid> NodeTetrahedra(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkDataSetTriangleFilter> split;
  split->SetInputData(grid);
  split->Update();
  auto tetrahedra = vtkSmartPointer<vtkUnstructuredGrid>::New();
  tetrahedra->ShallowCopy(split->GetOutput());
  return tetrahedra;
}

// The true picture: every curved cell cut into level^3 pieces, their tetrahedra ray-cast.
nnsreference::ReferenceImage Truth(
  vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera, int level)
{
  nnsvolume::CurvedCells fine;
  fine.Build(grid, grid->GetPointData()->GetScalars(), 0, 0.0, level);
  return nnsreference::Render(nnsmapperpicture::MapperTetrahedra(fine.GetOutput()), nullptr,
    property, camera, nullptr, Size, Size, Background, 1, true);
}

vtkSmartPointer<vtkImageData> Ours(
  vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera, double tolerance)
{
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  mapper->SetColorMethodToPreIntegrated();
  if (tolerance > 0)
  {
    mapper->SetCurvedTolerance(tolerance);
  }
  return nnsmapperpicture::Draw(mapper, grid, property, camera, Size);
}

vtkSmartPointer<vtkCamera> View(vtkUnstructuredGrid* grid, bool axis)
{
  double bounds[6];
  grid->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1], centre[2] + 8);
  camera->SetViewUp(0, 1, 0);
  if (!axis)
  {
    camera->Azimuth(35);
    camera->Elevation(30);
    camera->OrthogonalizeViewUp();
  }
  camera->SetViewAngle(24);
  camera->SetClippingRange(1, 20);
  return camera;
}

struct Family
{
  const char* Name;
  int Type;
  int Order;
};

// ParaView's default colour map (Cool to Warm, diverging) and a ramp of opacity over the
// grid's scalar range, `depth` optical depths across `length`.
vtkSmartPointer<vtkVolumeProperty> DefaultProperty(vtkUnstructuredGrid* grid, double unit)
{
  double range[2];
  grid->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToDiverging();
  color->AddRGBPoint(range[0], 0.23137254902, 0.298039215686, 0.752941176471);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.865, 0.865, 0.865);
  color->AddRGBPoint(range[1], 0.705882352941, 0.0156862745098, 0.149019607843);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 0.9);
  return nnsrenderscenes::MakeProperty(color, opacity, unit);
}

// The table's rows for one grid, and its checks; returns the worst error of the grid split
// through its nodes and drawn by vtkNNSProjectedTetrahedraMapper.
double Row(const char* name, vtkUnstructuredGrid* grid, double unit, int level, double tolerance,
  bool convergence)
{
  auto property = DefaultProperty(grid, unit);
  auto nodeTetrahedra = NodeTetrahedra(grid);
  double linearised = 0;
  for (const bool axis : { false, true })
  {
    auto camera = View(grid, axis);
    const auto truth = Truth(grid, property, camera, level);
    vtkNew<vtkOpenGLProjectedTetrahedraMapper> stockMapper;
    const Score stock =
      Compare(nnsmapperpicture::Draw(stockMapper, nodeTetrahedra, property, camera, Size), truth);
    const Score ours = Compare(Ours(grid, property, camera, tolerance), truth);
    const Score ourStock = Compare(Ours(nodeTetrahedra, property, camera, tolerance), truth);
    const Score corners = Compare(Ours(grid, property, camera, 1.0), truth);
    std::printf("%-28s %-8s %9.2f (%4d) %9.2f (%4d) %9.2f (%4d) %9.2f (%4d)\n", name,
      axis ? "axis" : "oblique", stock.RMS, stock.Off, ours.RMS, ours.Off, ourStock.RMS,
      ourStock.Off, corners.RMS, corners.Off);
    const std::string what = std::string(name) + (axis ? ", axis view" : ", oblique");
    Check(ours.RMS <= 1.5, what + ": within 1.5/255 of the true picture");
    Check(ours.RMS < stock.RMS, what + ": truer than VTK's stock path");
    Check(ours.Undrawn <= stock.Undrawn, what + ": the whole footprint drawn");
    Check(corners.RMS > 1.5, what + ": cells cut at their corners are caught");
    linearised = std::max(linearised, ourStock.RMS);
    if (convergence)
    {
      const auto finer = Truth(grid, property, camera, 2 * level);
      std::printf(
        "  reference %d^3 against %d^3 pieces: %.3f\n", level, 2 * level, Difference(truth, finer));
    }
  }
  return linearised;
}
}

int TestNNSCurvedCells(int argc, char* argv[])
{
  bool convergence = false;
  int level = 8;
  double tolerance = -1; // the mapper's default
  int blocks = 4;
  std::string only;
  for (int a = 1; a < argc; ++a)
  {
    convergence = convergence || std::strcmp(argv[a], "--convergence") == 0;
    level = std::strcmp(argv[a], "--level") == 0 && a + 1 < argc ? std::atoi(argv[a + 1]) : level;
    tolerance =
      std::strcmp(argv[a], "--tolerance") == 0 && a + 1 < argc ? std::atof(argv[a + 1]) : tolerance;
    blocks =
      std::strcmp(argv[a], "--blocks") == 0 && a + 1 < argc ? std::atoi(argv[a + 1]) : blocks;
    only = std::strcmp(argv[a], "--family") == 0 && a + 1 < argc ? argv[a + 1] : only;
  }
  const Family families[] = { { "quadratic tetrahedra", VTK_QUADRATIC_TETRA, 2 },
    { "quadratic hexahedra", VTK_QUADRATIC_HEXAHEDRON, 2 },
    { "Lagrange hexahedra, order 3", VTK_LAGRANGE_HEXAHEDRON, 3 },
    { "quadratic wedges", VTK_QUADRATIC_WEDGE, 2 },
    { "quadratic pyramids", VTK_QUADRATIC_PYRAMID, 2 },
    { "Bezier tetrahedra, order 3", VTK_BEZIER_TETRAHEDRON, 3 } };
  std::printf("%-28s %-8s %16s %16s %16s %16s\n", "cells", "view", "stock", "ours",
    "ours on stock's", "corners only");
  for (const Family& family : families)
  {
    if (std::string(family.Name).find(only) == std::string::npos)
    {
      continue;
    }
    auto grid = nnstest::CurvedGrid(family.Type, blocks, family.Order);
    const double linearised = Row(family.Name, grid, 0.4, level, tolerance, convergence);
    Check(
      linearised > 1.5, std::string(family.Name) + ": cells split through their nodes are caught");
  }
  // A real mesh: gmsh's second-order tetrahedra of a CAD part (Testing/Data/gmsh).
  if (std::string("gmsh part, order 2").find(only) == std::string::npos)
  {
    return nnstest::Result();
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(NNSVOLUME_TEST_DATA "/gmsh/part-quadratic.vtu");
  reader->Update();
  Row("gmsh part, order 2", reader->GetOutput(), 0.6, level, tolerance, convergence);
  return nnstest::Result();
}
