// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSRenderScenes.h
 * @brief Tetrahedral grids, transfer functions and cameras for the rendering tests, after the
 * paper's Figure 7.
 *
 * Every grid is made of VTK_TETRA cells of positive volume ((p1-p0) x (p2-p0) . (p3-p0) > 0)
 * and carries the point scalar "Scalar" (double), also its active scalars.  The scenes use VTK
 * only, so that NNSReferenceImage.h can render them independently of NNSVolume.
 */
#ifndef NNSRenderScenes_h
#define NNSRenderScenes_h

#include "NNSTestCheck.h"
#include "NNSTestGeometry.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace nnsrenderscenes
{
namespace detail
{
/**
 * A grid of tetrahedra from points, per-point scalars and cells of four point ids; each cell's
 * second and third points are swapped where that makes its volume positive.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> MakeGrid(const std::vector<double>& xyz,
  const std::vector<double>& scalar, const std::vector<vtkIdType>& cells)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = static_cast<vtkIdType>(scalar.size());
  points->SetNumberOfPoints(n);
  for (vtkIdType id = 0; id < n; ++id)
  {
    points->SetPoint(id, xyz[3 * id], xyz[3 * id + 1], xyz[3 * id + 2]);
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(cells.size() / 4));
  for (std::size_t c = 0; c + 3 < cells.size(); c += 4)
  {
    vtkIdType ids[4] = { cells[c], cells[c + 1], cells[c + 2], cells[c + 3] };
    if (nnstest::TetraVolume(points, ids) < 0.0)
    {
      std::swap(ids[1], ids[2]);
    }
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  vtkNew<vtkDoubleArray> values;
  values->SetName("Scalar");
  values->SetNumberOfTuples(n);
  for (vtkIdType id = 0; id < n; ++id)
  {
    values->SetValue(id, scalar[id]);
  }
  grid->GetPointData()->SetScalars(values);
  return grid;
}

// A uniform double in [0, 1) from the 32-bit Mersenne twister, the same on every platform
// (std::uniform_real_distribution is not).
inline double Uniform(std::mt19937& random)
{
  return (static_cast<double>(random()) + 0.5) / 4294967296.0;
}
}

/**
 * A camera looking at the centre of `grid`'s bounds, first from -y with +z up, then turned by
 * `azimuth` about the view up and `elevation` about the camera's right (degrees, as
 * vtkCamera::Azimuth and Elevation; keep |elevation| < 90).  It sees the whole bounding sphere
 * (a 30 degree view angle, or a parallel scale of its radius, with 5% to spare), and its
 * clipping range covers it.
 */
inline vtkSmartPointer<vtkCamera> SceneCamera(
  vtkDataSet* grid, double azimuth, double elevation, bool parallel)
{
  double bounds[6];
  grid->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = std::max(1e-12,
    0.5 *
      std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
        (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
        (bounds[5] - bounds[4]) * (bounds[5] - bounds[4])));
  const double viewAngle = 30.0;
  const double distance = 1.05 * radius / std::sin(vtkMath::RadiansFromDegrees(0.5 * viewAngle));
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] - distance, centre[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(viewAngle);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.05 * radius);
  camera->SetClippingRange(distance - 1.01 * radius, distance + 1.01 * radius);
  return camera;
}

/**
 * Figure 7(a, b): a triangular prism (wedge) of unit edges divided into three tetrahedra.  Point
 * k has the scalar k (0..5): points 0, 1, 2 are the bottom triangle at z = 0 and 3, 4, 5 the top
 * one above them.  Point 0, at the origin, is the one that TriangularPrismColours makes
 * yellow-orange and that TriangularPrismCamera puts nearest the viewer.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> TriangularPrism()
{
  const double h = 0.5 * std::sqrt(3.0);
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0.5, h, 0, 0, 0, 1, 1, 0, 1, 0.5, h, 1 };
  const std::vector<double> scalar = { 0, 1, 2, 3, 4, 5 };
  // The bottom triangle with the top of point 0, then the pyramid left over cut along 2-4.
  const std::vector<vtkIdType> cells = { 0, 1, 2, 3, 1, 2, 3, 4, 2, 3, 4, 5 };
  return detail::MakeGrid(xyz, scalar, cells);
}

/**
 * Six distinct colours for the prism's scalars 0..5 (linear in RGB between them): 0
 * yellow-orange, 1 blue, 2 green, 3 red, 4 violet, 5 cyan.
 */
inline vtkSmartPointer<vtkColorTransferFunction> TriangularPrismColors()
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(0.0, 1.0, 0.65, 0.05);
  color->AddRGBPoint(1.0, 0.1, 0.25, 1.0);
  color->AddRGBPoint(2.0, 0.1, 0.8, 0.2);
  color->AddRGBPoint(3.0, 0.9, 0.1, 0.1);
  color->AddRGBPoint(4.0, 0.65, 0.2, 0.9);
  color->AddRGBPoint(5.0, 0.1, 0.85, 0.9);
  return color;
}

/**
 * The prism's scalar opacity: `value` at every scalar.  With a unit distance of 1 the prism is
 * about one optical depth thick at the default.
 */
inline vtkSmartPointer<vtkPiecewiseFunction> TriangularPrismOpacity(double value = 1.0)
{
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(0.0, value);
  opacity->AddPoint(5.0, value);
  return opacity;
}

/**
 * A camera on the far side of point 0 from the prism's centre (slightly off the line, so that
 * no edge is seen end-on), which puts the yellow-orange point 0 nearest the viewer.
 */
inline vtkSmartPointer<vtkCamera> TriangularPrismCamera(bool parallel = false)
{
  vtkSmartPointer<vtkUnstructuredGrid> prism = TriangularPrism();
  double bounds[6];
  prism->GetBounds(bounds);
  const double centre[3] = { 0.5, std::sqrt(3.0) / 6.0, 0.5 };
  double direction[3] = { 0.0 - centre[0] + 0.07, 0.0 - centre[1] - 0.05, 0.0 - centre[2] + 0.11 };
  vtkMath::Normalize(direction);
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double viewAngle = 30.0;
  const double distance = 1.05 * radius / std::sin(vtkMath::RadiansFromDegrees(0.5 * viewAngle));
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + distance * direction[0], centre[1] + distance * direction[1],
    centre[2] + distance * direction[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->OrthogonalizeViewUp();
  camera->SetViewAngle(viewAngle);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.05 * radius);
  camera->SetClippingRange(distance - 1.01 * radius, distance + 1.01 * radius);
  return camera;
}

/**
 * Figure 7(c, d): an n x n x n array of unit cubes on [0, n]^3, points shared, each cube divided
 * into five tetrahedra: a central one on the cube's four corners of even i + j + k and one at
 * each odd corner.  Choosing the corners by global parity alternates the split between
 * neighbouring cubes, so the diagonals of shared faces match and the grid is conforming.
 * Scalars in [0, 1]: a smooth function of position by default, independent uniform ones per
 * point (from `seed`) when `randomScalars`.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> CubeArray(
  int n = 2, bool randomScalars = false, unsigned seed = 1)
{
  n = std::max(1, n);
  const int m = n + 1;
  auto index = [m](int i, int j, int k) { return static_cast<vtkIdType>(i + m * (j + m * k)); };
  std::vector<double> xyz;
  std::vector<double> scalar;
  std::mt19937 random(seed);
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        xyz.insert(xyz.end(), { double(i), double(j), double(k) });
        const double u = double(i) / n, v = double(j) / n, w = double(k) / n;
        scalar.push_back(randomScalars
            ? detail::Uniform(random)
            : 0.5 + 0.25 * std::sin(2.2 * u + 1.1 * v + 0.3) + 0.2 * std::cos(1.7 * w - 0.9 * v));
      }
    }
  }
  std::vector<vtkIdType> cells;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        // Corner c of the cube is (i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)).
        auto corner = [&](int c) { return index(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1)); };
        std::vector<vtkIdType> central;
        for (int c = 0; c < 8; ++c)
        {
          if ((i + j + k + (c & 1) + (c >> 1 & 1) + (c >> 2 & 1)) % 2 == 0)
          {
            central.push_back(corner(c));
          }
          else
          {
            // The odd corner and its three neighbours along the cube's edges.
            cells.insert(cells.end(), { corner(c), corner(c ^ 1), corner(c ^ 2), corner(c ^ 4) });
          }
        }
        cells.insert(cells.end(), central.begin(), central.end());
      }
    }
  }
  return detail::MakeGrid(xyz, scalar, cells);
}

/**
 * A single tetrahedron, the corner (0,0,0), (1,0,0), (0,1,0), (0,0,1) of the unit cube, with
 * the given point scalars.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> Tetrahedron(
  double s0 = 0.0, double s1 = 0.0, double s2 = 0.0, double s3 = 0.0)
{
  return detail::MakeGrid(
    { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { s0, s1, s2, s3 }, { 0, 1, 2, 3 });
}

/**
 * Every tetrahedron of `grid` split into four at its centroid, whose scalar is the mean of its
 * vertices' (other cells are dropped).  With transfer functions linear over the scalars used,
 * the split grid has the same colour and extinction everywhere, and so the same image.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> SplitAtCentroids(vtkUnstructuredGrid* grid)
{
  vtkDataArray* values = grid->GetPointData()->GetScalars();
  std::vector<double> xyz;
  std::vector<double> scalar;
  for (vtkIdType id = 0; id < grid->GetNumberOfPoints(); ++id)
  {
    double p[3];
    grid->GetPoint(id, p);
    xyz.insert(xyz.end(), p, p + 3);
    scalar.push_back(values ? values->GetComponent(id, 0) : 0.0);
  }
  std::vector<vtkIdType> cells;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType cell = 0; cell < grid->GetNumberOfCells(); ++cell)
  {
    if (grid->GetCellType(cell) != VTK_TETRA)
    {
      continue;
    }
    grid->GetCellPoints(cell, npts, pts);
    double centroid[3] = { 0.0, 0.0, 0.0 };
    double mean = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        centroid[c] += 0.25 * xyz[3 * pts[k] + c];
      }
      mean += 0.25 * scalar[pts[k]];
    }
    const vtkIdType middle = static_cast<vtkIdType>(scalar.size());
    xyz.insert(xyz.end(), centroid, centroid + 3);
    scalar.push_back(mean);
    for (int f = 0; f < 4; ++f)
    {
      for (int k = 0; k < 4; ++k)
      {
        cells.push_back(k == f ? middle : pts[k]);
      }
    }
  }
  return detail::MakeGrid(xyz, scalar, cells);
}

/**
 * A smooth colour map over [0, 1]: dark blue, cyan, yellow, red.
 */
inline vtkSmartPointer<vtkColorTransferFunction> SmoothColors()
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(0.0, 0.1, 0.15, 0.6);
  color->AddRGBPoint(0.35, 0.1, 0.75, 0.85);
  color->AddRGBPoint(0.65, 0.95, 0.85, 0.2);
  color->AddRGBPoint(1.0, 0.85, 0.1, 0.1);
  return color;
}

/**
 * For the optically thick scene with strongly varying vertex colours: `points` colours,
 * uniformly random in RGB (from `seed`), at evenly spaced scalars over [0, 1].
 */
inline vtkSmartPointer<vtkColorTransferFunction> RandomColorTF(unsigned seed, int points)
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  std::mt19937 random(seed);
  points = std::max(2, points);
  for (int k = 0; k < points; ++k)
  {
    const double r = detail::Uniform(random);
    const double g = detail::Uniform(random);
    const double b = detail::Uniform(random);
    color->AddRGBPoint(static_cast<double>(k) / (points - 1), r, g, b);
  }
  return color;
}

/**
 * A scalar opacity linear over [0, 1], from `at0` to `at1`.
 */
inline vtkSmartPointer<vtkPiecewiseFunction> LinearOpacity(double at0, double at1)
{
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(0.0, at0);
  opacity->AddPoint(1.0, at1);
  return opacity;
}

/**
 * A volume property for a mapper, holding what nnsreference::Render takes separately.
 */
inline vtkSmartPointer<vtkVolumeProperty> MakeProperty(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, double unitDistance)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

/**
 * A black renderer showing grid through mapper with property, seen by camera.
 */
inline vtkSmartPointer<vtkRenderer> VolumeRenderer(vtkUnstructuredGridVolumeMapper* mapper,
  vtkUnstructuredGrid* grid, vtkVolumeProperty* property, vtkCamera* camera)
{
  mapper->SetInputData(grid);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0, 0, 0);
  renderer->AddVolume(volume);
  renderer->SetActiveCamera(camera);
  return renderer;
}

/**
 * The points of image data joined as VTK_HEXAHEDRON cells (voxel order to hexahedron order),
 * with its point scalars.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> HexahedraOf(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, image->GetPoint(i));
  }
  auto id = [&](int i, int j, int k) { return i + dims[0] * (j + dims[1] * k); };
  vtkNew<vtkCellArray> cells;
  for (int k = 0; k + 1 < dims[2]; ++k)
  {
    for (int j = 0; j + 1 < dims[1]; ++j)
    {
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        const vtkIdType hex[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
          id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) };
        cells->InsertNextCell(8, hex);
      }
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_HEXAHEDRON, cells);
  grid->GetPointData()->SetScalars(image->GetPointData()->GetScalars());
  return grid;
}

/**
 * One single-sampled size x size window for every scene of a test: opening and closing many
 * X windows in a row sometimes loses the connection to a busy Xvfb.
 */
inline vtkRenderWindow* SharedWindow(int size)
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetSize(size, size);
    window->SetMultiSamples(0);
    nnstest::AtEnd().push_back([]() { window = nullptr; });
  }
  else if (window->GetSize()[0] != size || window->GetSize()[1] != size)
  {
    window->SetSize(size, size);
  }
  return window;
}
}

#endif
