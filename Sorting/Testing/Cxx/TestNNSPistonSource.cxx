// SPDX-License-Identifier: BSD-3-Clause
// The built-in dataset has the properties the paper's Figure 3 asks of it: convex
// hexahedra with planar faces, three parts, a piston inside the wall that meets it on a
// sliding interface (coplanar faces, different axial layering), and the piston moves.
#include "NNSTestCheck.h"

#include "vtkNNSPistonSource.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

using nnstest::Check;

namespace
{
// Signed volume of the tetrahedron (a, b, c, d).
double TetraVolume(const double a[3], const double b[3], const double c[3], const double d[3])
{
  double u[3], v[3], w[3], n[3];
  vtkMath::Subtract(b, a, u);
  vtkMath::Subtract(c, a, v);
  vtkMath::Subtract(d, a, w);
  vtkMath::Cross(u, v, n);
  return vtkMath::Dot(n, w) / 6.0;
}
}

int TestNNSPistonSource(int, char*[])
{
  vtkNew<vtkNNSPistonSource> source;
  source->Update();
  vtkUnstructuredGrid* grid = source->GetOutput();

  // Resolution 4: wall 16 x 2 x 12, piston (16 + 2 x 16) x 4, head (16 + 3 x 16) x 2.
  Check(grid->GetNumberOfCells() == 384 + 192 + 128, "cell count at resolution 4");
  vtkIntArray* parts = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("Part"));
  Check(parts != nullptr, "Part cell array");
  vtkDataArray* temperature = grid->GetPointData()->GetScalars();
  Check(temperature && std::string(temperature->GetName()) == "Temperature",
    "Temperature is the active point scalar");
  if (!parts || !temperature)
  {
    return EXIT_FAILURE;
  }
  double range[2];
  temperature->GetRange(range);
  Check(range[0] >= 350 && range[1] <= 1200 && range[1] - range[0] > 500, "temperature range");

  std::set<double> wallInnerLevels, pistonSideLevels;
  int counts[3] = { 0, 0, 0 };
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    Check(grid->GetCellType(c) == VTK_HEXAHEDRON, "every cell is a hexahedron");
    const int part = parts->GetValue(c);
    Check(part >= 0 && part <= 2, "part id");
    ++counts[part];
    const vtkIdType* ids;
    vtkIdType npts;
    grid->GetCellPoints(c, npts, ids);
    double p[8][3];
    for (int i = 0; i < 8; ++i)
    {
      grid->GetPoint(ids[i], p[i]);
    }
    // Positive volume: the five-tetrahedra split of a correctly ordered hexahedron.
    const double volume = TetraVolume(p[0], p[1], p[3], p[4]) +
      TetraVolume(p[1], p[2], p[3], p[6]) + TetraVolume(p[1], p[3], p[4], p[6]) +
      TetraVolume(p[1], p[4], p[5], p[6]) + TetraVolume(p[3], p[4], p[6], p[7]);
    Check(volume > 1e-6, "positive hexahedron volume");
    // Planar faces: every vertical quad's 4th corner lies on the plane of the other three.
    static const int sides[4][4] = { { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
      { 3, 0, 4, 7 } };
    for (const auto& f : sides)
    {
      Check(std::abs(TetraVolume(p[f[0]], p[f[1]], p[f[2]], p[f[3]])) < 1e-12, "planar side face");
    }
    Check(p[0][2] == p[1][2] && p[0][2] == p[2][2] && p[0][2] == p[3][2], "planar bottom face");
    for (int i = 0; i < 8; ++i)
    {
      const double r = std::sqrt(p[i][0] * p[i][0] + p[i][1] * p[i][1]);
      if (part == 0)
      {
        Check(r > 1 - 1e-9 && r < 1.4 + 1e-9, "wall between radius 1 and 1.4");
        if (std::abs(r - 1) < 1e-9)
        {
          wallInnerLevels.insert(p[i][2]);
        }
      }
      else if (part == 1)
      {
        Check(r < 1 + 1e-9, "piston inside radius 1");
        if (std::abs(r - 1) < 1e-9)
        {
          pistonSideLevels.insert(p[i][2]);
        }
      }
      else
      {
        Check(p[i][2] >= 3 - 1e-12, "head on top of the wall");
      }
    }
  }
  Check(counts[0] == 384 && counts[1] == 192 && counts[2] == 128, "cells per part");

  // The sliding interface: the piston's side touches the wall's inner faces (same radius,
  // same rays), but most of its axial levels are not the wall's.
  int unmatched = 0;
  for (double z : pistonSideLevels)
  {
    bool matched = false;
    for (double w : wallInnerLevels)
    {
      matched = matched || std::abs(z - w) < 1e-9;
    }
    unmatched += matched ? 0 : 1;
  }
  Check(pistonSideLevels.size() == 5 && unmatched >= 3, "non-matching sliding interface");

  // The piston slides: at the bottom of its stroke it sits on z = 0.
  source->SetPistonPosition(0.0);
  source->Update();
  grid = source->GetOutput();
  parts = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("Part"));
  double zmin = 1e30;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (parts->GetValue(c) == 1)
    {
      double bounds[6];
      grid->GetCellBounds(c, bounds);
      zmin = std::min(zmin, bounds[4]);
    }
  }
  Check(std::abs(zmin) < 1e-12, "piston at the bottom of its stroke");

  return nnstest::Result();
}
