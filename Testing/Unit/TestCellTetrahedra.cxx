// SPDX-License-Identifier: BSD-3-Clause
// The renderer's split of cells into tetrahedra (Rendering/vtkNNSCellTetrahedra.h), without a
// window: on the committed snappyHexMesh flanges (hexahedra, wedges, pyramids, polyhedra with
// faces off their planes), every convex cell is split into the very tetrahedra
// vtkDataSetTriangleFilter makes of it (less those of no volume), cell by cell.
#include "vtkNNSCellChecks.h"
#include "vtkNNSCellTetrahedra.h"

#include "vtkCellData.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

namespace
{
using Tetrahedron = std::array<vtkIdType, 4>;

Tetrahedron Sorted(Tetrahedron t)
{
  std::sort(t.begin(), t.end());
  return t;
}

double Volume(vtkPoints* points, const Tetrahedron& t)
{
  double p[4][3];
  for (int k = 0; k < 4; ++k)
  {
    points->GetPoint(t[k], p[k]);
  }
  return nnsvolume::Orientation(p[0], p[1], p[2], p[3]);
}

// Per cell of `file`: the filter's tetrahedra and the renderer's, as sets; the count of
// convex cells compared and of those that differ.
void CompareWithTheFilter(const char* file, int& compared, int& differing)
{
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((std::string(NNSVOLUME_TEST_DATA) + "/openfoam/" + file).c_str());
  reader->Update();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->ShallowCopy(reader->GetOutput());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("cell");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    ids->InsertNextValue(c);
  }
  grid->GetCellData()->AddArray(ids);
  vtkNew<vtkDataSetTriangleFilter> filter;
  filter->SetInputData(grid);
  filter->Update();
  vtkUnstructuredGrid* tetrahedra = filter->GetOutput();
  auto* origin = vtkIdTypeArray::SafeDownCast(tetrahedra->GetCellData()->GetArray("cell"));
  ASSERT_NE(origin, nullptr);
  std::vector<std::set<Tetrahedron>> expected(grid->GetNumberOfCells());
  for (vtkIdType t = 0; t < tetrahedra->GetNumberOfCells(); ++t)
  {
    const vtkIdType* p;
    vtkIdType n;
    tetrahedra->GetCellPoints(t, n, p);
    const Tetrahedron tet = { p[0], p[1], p[2], p[3] };
    if (n == 4 && Volume(grid->GetPoints(), tet) != 0)
    {
      expected[origin->GetValue(t)].insert(Sorted(tet));
    }
  }
  nnsvolume::CellTetrahedra split;
  split.Build(grid);
  nnsvolume::CellChecker checker(grid);
  compared = differing = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (checker.Check(c) != nnsvolume::CellDefect::None)
    {
      continue; // not convex: split as the sort orders it
    }
    std::set<Tetrahedron> drawn;
    for (vtkIdType t = split.First(c); t < split.First(c + 1); ++t)
    {
      drawn.insert(Sorted(split.Tetrahedron(t)));
    }
    ++compared;
    differing += drawn != expected[c] ? 1 : 0;
  }
}
}

TEST(CellTetrahedra, ConvexCellsAreSplitAsTheTriangleFilterSplitsThem)
{
  for (const char* file : { "flange-whole.vtu", "flange-decomposed.vtu" })
  {
    int compared = 0, differing = 0;
    CompareWithTheFilter(file, compared, differing);
    EXPECT_GT(compared, 19000) << file;
    EXPECT_EQ(differing, 0) << file << ": " << differing << " of " << compared << " cells";
  }
}
