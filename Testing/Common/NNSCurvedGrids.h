// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSCurvedGrids.h
 * @brief Grids of curved (quadratic, Lagrange, Bézier) cells for the tests: blocks of cells
 * of one type, bent into a quarter of an annulus, with a smooth point scalar.
 *
 * vtkCellTypeSource makes the cells of the types it knows; the others (triquadratic and
 * biquadratic-quadratic hexahedra, quadratic-linear and biquadratic-quadratic wedges) are
 * made here from their parametric coordinates, a hexahedron per block or two wedges.  Every
 * node, mid-edge and mid-face ones too, is then moved by the bend, so that the cells' edges
 * and faces are curved and their isoparametric maps are not affine.
 */
#ifndef NNSCurvedGrids_h
#define NNSCurvedGrids_h

#include "vtkCellTypeSource.h"
#include "vtkCellTypes.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace nnstest
{
/// The smooth scalar of the curved grids at parametric block coordinates u, v, w in [0, 1].
inline double CurvedField(double u, double v, double w)
{
  return 0.5 + 0.5 * std::sin(2.0 * u + 1.5 * v) * std::cos(1.5 * w);
}

/// Cells of `type` in blocks^3 unit blocks (vtkCellTypeSource's layout), made from the
/// type's parametric coordinates: a hexahedron per block, or two wedges.
inline vtkSmartPointer<vtkUnstructuredGrid> BlocksFromParametricCoords(int type, int blocks)
{
  vtkNew<vtkGenericCell> cell;
  cell->SetCellType(type);
  const int n = cell->GetNumberOfPoints();
  const double* pc = cell->GetParametricCoords();
  const bool wedge = cell->GetNumberOfFaces() == 5;
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  std::map<std::tuple<long, long, long>, vtkIdType> merged;
  auto point = [&](double x, double y, double z)
  {
    const auto key = std::make_tuple(std::lround(x * 12), std::lround(y * 12), std::lround(z * 12));
    auto found = merged.find(key);
    if (found != merged.end())
    {
      return found->second;
    }
    const vtkIdType id = points->InsertNextPoint(x, y, z);
    merged.emplace(key, id);
    return id;
  };
  std::vector<vtkIdType> ids(n);
  for (int k = 0; k < blocks; ++k)
    for (int j = 0; j < blocks; ++j)
      for (int i = 0; i < blocks; ++i)
        for (int half = 0; half < (wedge ? 2 : 1); ++half)
        {
          for (int p = 0; p < n; ++p)
          {
            const double r = half ? 1 - pc[3 * p] : pc[3 * p];
            const double s = half ? 1 - pc[3 * p + 1] : pc[3 * p + 1];
            ids[p] = point(i + r, j + s, k + pc[3 * p + 2]);
          }
          grid->InsertNextCell(type, n, ids.data());
        }
  grid->SetPoints(points);
  return grid;
}

/**
 * blocks^3 blocks of cells of `type` (`order` for Lagrange and Bézier cells), the block
 * coordinates (u, v, w) in [0, 1]^3 taken to radius 1 + u, angle `bend` v (radians), height w,
 * with the point scalar "field" (CurvedField at each node's u, v, w).  bend 0: unbent.
 */
inline vtkSmartPointer<vtkUnstructuredGrid> CurvedGrid(
  int type, int blocks, int order = 2, double bend = vtkMath::Pi() / 2)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (type == VTK_TRIQUADRATIC_HEXAHEDRON || type == VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON ||
    type == VTK_QUADRATIC_LINEAR_WEDGE || type == VTK_BIQUADRATIC_QUADRATIC_WEDGE)
  {
    grid = BlocksFromParametricCoords(type, blocks);
  }
  else
  {
    vtkNew<vtkCellTypeSource> source;
    source->SetCellType(type);
    source->SetBlocksDimensions(blocks, blocks, blocks);
    source->SetCellOrder(order);
    source->Update();
    grid = source->GetOutput();
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> field;
  field->SetName("field");
  for (vtkIdType id = 0; id < grid->GetNumberOfPoints(); ++id)
  {
    double p[3];
    grid->GetPoint(id, p);
    const double u = p[0] / blocks, v = p[1] / blocks, w = p[2] / blocks;
    const double radius = 1.0 + u;
    if (bend > 0)
    {
      points->InsertNextPoint(
        radius * std::cos(bend * v), radius * std::sin(bend * v), w * (1.0 + 0.2 * u));
    }
    else
    {
      points->InsertNextPoint(u, v, w);
    }
    field->InsertNextValue(CurvedField(u, v, w));
  }
  grid->SetPoints(points);
  grid->GetPointData()->SetScalars(field);
  return grid;
}
}

#endif
