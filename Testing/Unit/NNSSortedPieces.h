// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSSortedPieces.h
 * @brief The order of the last sort as a grid of what it ordered: whole cells and pieces.
 *
 * vtkNNSVisibilitySort orders cells that are not convex, or whose faces are far from planar,
 * by their tetrahedra (nnsvolume::SplitCell).  The ray oracle judges convex cells, so the
 * order is checked on a grid that holds, in sorted order, each whole cell as it is and each
 * piece as its tetrahedron: the identity order of that grid is the sort's order.
 */
#ifndef NNSSortedPieces_h
#define NNSSortedPieces_h

#include "NNSRayOracle.h"
#include "vtkNNSCellChecks.h" // For CellChecker, SplitCell
#include "vtkNNSVisibilitySort.h"

#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <map>
#include <numeric>
#include <vector>

namespace nnspieces
{
/// The sorted entries of sort's last order (back to front) as a grid; splits counts the
/// entries that were pieces.
inline vtkSmartPointer<vtkUnstructuredGrid> SortedPieces(
  vtkUnstructuredGrid* grid, vtkNNSVisibilitySort* sort, vtkIdType* splits = nullptr)
{
  vtkNew<vtkIdTypeArray> ids, pieces;
  sort->GetSortedEntries(ids, pieces);
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(grid->GetPoints());
  out->Allocate(ids->GetNumberOfTuples());
  nnsvolume::CellChecker checker(grid);
  std::map<vtkIdType, std::vector<std::array<vtkIdType, 4>>> split;
  vtkNew<vtkIdList> points, stream;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    const vtkIdType c = ids->GetValue(i);
    const vtkIdType piece = pieces->GetValue(i);
    if (piece < 0)
    {
      grid->GetCellPoints(c, points);
      if (grid->GetCellType(c) == VTK_POLYHEDRON)
      {
        grid->GetFaceStream(c, stream);
        out->InsertNextCell(VTK_POLYHEDRON, stream);
      }
      else
      {
        out->InsertNextCell(grid->GetCellType(c), points);
      }
      continue;
    }
    auto found = split.find(c);
    if (found == split.end())
    {
      const bool nonConvex = checker.Check(c) == nnsvolume::CellDefect::NonConvex;
      found = split.emplace(c, std::vector<std::array<vtkIdType, 4>>()).first;
      nnsvolume::SplitCell(checker, grid, c, found->second, nonConvex);
    }
    out->InsertNextCell(VTK_TETRA, 4, found->second.at(piece).data());
    ++count;
  }
  if (splits)
  {
    *splits = count;
  }
  return out;
}

/// Order violations (the ray oracle) of sort's last order, pieces as drawn.
inline nnsoracle::OracleResult CountViolations(vtkUnstructuredGrid* grid,
  vtkNNSVisibilitySort* sort, vtkCamera* camera, int rays, vtkIdType* splits = nullptr)
{
  auto sorted = SortedPieces(grid, sort, splits);
  std::vector<vtkIdType> order(sorted->GetNumberOfCells());
  std::iota(order.begin(), order.end(), 0);
  return nnsoracle::CountViolations(sorted, camera, nullptr, order, rays, rays);
}
}

#endif
