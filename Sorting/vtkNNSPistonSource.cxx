// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPistonSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace
{
constexpr double InnerRadius = 1.0;
constexpr double OuterRadius = 1.4;
constexpr double WallHeight = 3.0;
constexpr double PistonHeight = 0.8;
constexpr double HeadHeight = 0.4;
constexpr double MinimumChamber = 0.2;

// A planar mesh of quadrilaterals, counterclockwise seen from +z.
struct PlanarMesh
{
  std::vector<std::array<double, 2>> Points;
  std::vector<std::array<vtkIdType, 4>> Quads;
};

// The angle of boundary ray b of 4n rays: uniform, starting at -45 degrees so that the rays
// pass through the corners of an O-grid's square core.
double RayAngle(int b, int n)
{
  return -0.25 * vtkMath::Pi() + b * 0.5 * vtkMath::Pi() / n;
}

// Rings of quadrilaterals on the 4n radial rays, from radius(l = 0) to radius(l = layers).
// inner[b] is the index of the existing point on ray b where the rings start.
void AddRings(PlanarMesh& mesh, std::vector<vtkIdType> inner, int n, int layers,
  const std::vector<std::array<double, 2>>& innerPoints, double outerRadius)
{
  const int rays = 4 * n;
  for (int l = 1; l <= layers; ++l)
  {
    const double t = static_cast<double>(l) / layers;
    std::vector<vtkIdType> outer(rays);
    for (int b = 0; b < rays; ++b)
    {
      const double angle = RayAngle(b, n);
      const std::array<double, 2>& p = innerPoints[b];
      outer[b] = static_cast<vtkIdType>(mesh.Points.size());
      mesh.Points.push_back({ (1 - t) * p[0] + t * outerRadius * std::cos(angle),
        (1 - t) * p[1] + t * outerRadius * std::sin(angle) });
    }
    for (int b = 0; b < rays; ++b)
    {
      const int next = (b + 1) % rays;
      mesh.Quads.push_back({ inner[b], outer[b], outer[next], inner[next] });
    }
    inner = outer;
  }
}

// An O-grid disk: an n x n square core whose boundary nodes lie on the 4n rays, then rings.
PlanarMesh MakeDisk(double radius, int n, int ringLayers)
{
  PlanarMesh mesh;
  const double half = 0.5 * radius;
  std::vector<double> u(n + 1);
  for (int i = 0; i <= n; ++i)
  {
    // tan of a uniform angle puts the side nodes exactly on the rays.
    u[i] = half * std::tan(RayAngle(i, n));
  }
  auto node = [n](int i, int j) { return static_cast<vtkIdType>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      mesh.Points.push_back({ u[i], u[j] });
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      mesh.Quads.push_back({ node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1) });
    }
  }

  // The core's boundary, counterclockwise from the -45 degree corner, one node per ray.
  std::vector<vtkIdType> boundary;
  for (int j = 0; j < n; ++j)
  {
    boundary.push_back(node(n, j)); // right side, going up
  }
  for (int i = n; i > 0; --i)
  {
    boundary.push_back(node(i, n)); // top side, going left
  }
  for (int j = n; j > 0; --j)
  {
    boundary.push_back(node(0, j)); // left side, going down
  }
  for (int i = 0; i < n; ++i)
  {
    boundary.push_back(node(i, 0)); // bottom side, going right
  }
  std::vector<std::array<double, 2>> start;
  for (vtkIdType id : boundary)
  {
    start.push_back(mesh.Points[id]);
  }
  AddRings(mesh, boundary, n, ringLayers, start, radius);
  return mesh;
}

// An annulus on the same 4n rays.
PlanarMesh MakeAnnulus(double innerRadius, double outerRadius, int n, int layers)
{
  PlanarMesh mesh;
  std::vector<vtkIdType> inner;
  std::vector<std::array<double, 2>> start;
  for (int b = 0; b < 4 * n; ++b)
  {
    const double angle = RayAngle(b, n);
    inner.push_back(static_cast<vtkIdType>(mesh.Points.size()));
    start.push_back({ innerRadius * std::cos(angle), innerRadius * std::sin(angle) });
    mesh.Points.push_back(start.back());
  }
  AddRings(mesh, inner, n, layers, start, outerRadius);
  return mesh;
}

// Extrude a planar mesh through z levels into hexahedra of one part.
void Extrude(const PlanarMesh& mesh, double z0, double z1, int layers, int part, vtkPoints* points,
  vtkCellArray* cells, vtkIntArray* parts)
{
  const vtkIdType base = points->GetNumberOfPoints();
  const vtkIdType perLevel = static_cast<vtkIdType>(mesh.Points.size());
  for (int l = 0; l <= layers; ++l)
  {
    const double z = z0 + (z1 - z0) * l / layers;
    for (const auto& p : mesh.Points)
    {
      points->InsertNextPoint(p[0], p[1], z);
    }
  }
  for (int l = 0; l < layers; ++l)
  {
    for (const auto& q : mesh.Quads)
    {
      const vtkIdType bottom = base + l * perLevel;
      const vtkIdType top = bottom + perLevel;
      const vtkIdType hex[8] = { bottom + q[0], bottom + q[1], bottom + q[2], bottom + q[3],
        top + q[0], top + q[1], top + q[2], top + q[3] };
      cells->InsertNextCell(8, hex);
      parts->InsertNextValue(part);
    }
  }
}
}

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkNNSPistonSource);

//------------------------------------------------------------------------------
vtkNNSPistonSource::vtkNNSPistonSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkNNSPistonSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const int n = this->Resolution;
  const int half = std::max(1, n / 2);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> parts;
  parts->SetName("Part");

  const double stroke = WallHeight - PistonHeight - MinimumChamber;
  const double pistonBottom = this->PistonPosition * stroke;
  const double pistonTop = pistonBottom + PistonHeight;

  // The wall's axial layers (height 3 / 3n) and the piston's (0.8 / n) never line up, so
  // the piston's side faces meet the wall's inner faces on parts of faces only.
  Extrude(MakeAnnulus(InnerRadius, OuterRadius, n, half), 0.0, WallHeight, 3 * n, 0, points, cells,
    parts);
  Extrude(MakeDisk(InnerRadius, n, half), pistonBottom, pistonTop, n, 1, points, cells, parts);
  Extrude(MakeDisk(OuterRadius, n, half + 1), WallHeight, WallHeight + HeadHeight, half, 2, points,
    cells, parts);

  // Temperature: hottest in the chamber between the piston crown and the head, falling off
  // with the distance from it, a little hotter on the +x side.
  const vtkIdType numberOfPoints = points->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> temperature;
  temperature->SetName("Temperature");
  temperature->SetNumberOfTuples(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double below = std::max(0.0, pistonTop - p[2]);
    const double above = std::max(0.0, p[2] - WallHeight);
    const double radial = std::max(0.0, std::sqrt(p[0] * p[0] + p[1] * p[1]) - InnerRadius);
    const double distance = below + above + radial;
    const double heat = std::exp(-distance / 0.5) * (0.85 + 0.15 * p[0] / OuterRadius);
    temperature->SetValue(i, 350.0 + 850.0 * heat);
  }

  output->SetPoints(points);
  output->SetCells(VTK_HEXAHEDRON, cells);
  output->GetPointData()->SetScalars(temperature);
  output->GetCellData()->AddArray(parts);
  return 1;
}

//------------------------------------------------------------------------------
void vtkNNSPistonSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "PistonPosition: " << this->PistonPosition << "\n";
}
