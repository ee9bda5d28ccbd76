// SPDX-License-Identifier: BSD-3-Clause
// Stages 1 and 2 of the paper's sort (screen transform, rough sort by rearmost Z) on
// hand-built grids whose order is known.
#include "vtkNNSVisibilitySort.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
// A grid of tetrahedra, each given by its z range at x = y = 0 (the tetra spans
// [zmin, zmax] along z and is 1 wide in x and y).
vtkSmartPointer<vtkUnstructuredGrid> MakeTetraColumn(
  const std::vector<std::pair<double, double>>& z)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  grid->Allocate(static_cast<vtkIdType>(z.size()));
  for (const auto& range : z)
  {
    const vtkIdType base = points->GetNumberOfPoints();
    points->InsertNextPoint(0, 0, range.first);
    points->InsertNextPoint(1, 0, range.second);
    points->InsertNextPoint(0, 1, range.second);
    points->InsertNextPoint(0, 0, range.second);
    const vtkIdType ids[4] = { base, base + 1, base + 2, base + 3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  grid->SetPoints(points);
  return grid;
}

// A camera on the +z axis looking down -z at the origin.
vtkSmartPointer<vtkCamera> MakeCamera(bool parallel, double distance = 20.0)
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(0.25, 0.25, distance);
  camera->SetFocalPoint(0.25, 0.25, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelProjection(parallel);
  camera->SetClippingRange(1, 2 * distance);
  return camera;
}

std::vector<vtkIdType> Traverse(
  vtkNNSVisibilitySort* sort, std::vector<vtkIdType>* batches = nullptr)
{
  std::vector<vtkIdType> order;
  sort->InitTraversal();
  for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
  {
    if (batches)
    {
      batches->push_back(ids->GetNumberOfTuples());
    }
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      order.push_back(ids->GetValue(i));
    }
  }
  return order;
}

class RoughSort : public ::testing::TestWithParam<bool>
{
};
}

// Cell 0 reaches farthest back (z = -10) although its centre is nearer than cell 1's: the
// rough sort orders by the rearmost vertex, so 0 comes first, then 1, then 2.
TEST_P(RoughSort, OrdersByRearmostVertex)
{
  auto grid = MakeTetraColumn({ { -10, 0 }, { -8, -7 }, { -3, -2 } });
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(GetParam()));
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 1, 2 }));
  EXPECT_EQ(sort->GetNumberOfSortedCells(), 3);
  EXPECT_EQ(sort->GetNumberOfSkippedCells(), 0);
}

TEST_P(RoughSort, FrontToBackReversesTheOrder)
{
  auto grid = MakeTetraColumn({ { -3, -2 }, { -10, 0 }, { -8, -7 } });
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(GetParam()));
  sort->SetDirectionToBackToFront();
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 1, 2, 0 }));
  sort->SetDirectionToFrontToBack();
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 2, 1 }));
  vtkNew<vtkIdTypeArray> all;
  sort->GetSortedCellIds(all);
  ASSERT_EQ(all->GetNumberOfTuples(), 3);
  EXPECT_EQ(all->GetValue(0), 0);
  EXPECT_EQ(all->GetValue(2), 1);
}

// Viewed from the other side (a camera on -z) the order turns round.
TEST_P(RoughSort, FollowsTheCamera)
{
  auto grid = MakeTetraColumn({ { -10, -9 }, { -6, -5 }, { -3, -2 } });
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  auto camera = MakeCamera(GetParam());
  sort->SetCamera(camera);
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 1, 2 }));
  camera->SetPosition(0.25, 0.25, -30);
  camera->SetClippingRange(1, 60);
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 2, 1, 0 }));
}

// The model transform moves the cells before viewing: a half turn about y turns the
// column round in depth.
TEST_P(RoughSort, HonoursTheModelTransform)
{
  auto grid = MakeTetraColumn({ { -10, -9 }, { -6, -5 }, { -3, -2 } });
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(GetParam(), 40));
  vtkNew<vtkTransform> halfTurn;
  halfTurn->RotateY(180);
  sort->SetModelTransform(halfTurn->GetMatrix());
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 2, 1, 0 }));
  vtkNew<vtkMatrix4x4> identity;
  sort->SetModelTransform(identity);
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 1, 2 }));
}

TEST_P(RoughSort, ReturnsBatchesOfMaxCellsReturned)
{
  std::vector<std::pair<double, double>> z;
  for (int i = 0; i < 10; ++i)
  {
    z.emplace_back(-20 + i, -19.5 + i);
  }
  auto grid = MakeTetraColumn(z);
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(GetParam(), 40));
  sort->SetMaxCellsReturned(3);
  std::vector<vtkIdType> batches;
  const auto order = Traverse(sort, &batches);
  EXPECT_EQ(batches, (std::vector<vtkIdType>{ 3, 3, 3, 1 }));
  EXPECT_EQ(order, (std::vector<vtkIdType>{ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 }));
  EXPECT_EQ(sort->GetNextCells(), nullptr);
}

INSTANTIATE_TEST_SUITE_P(Projections, RoughSort, ::testing::Values(false, true),
  [](const ::testing::TestParamInfo<bool>& info)
  { return info.param ? "Parallel" : "Perspective"; });

// Under perspective a vertex behind the eye is nearer than everything in front of it: the
// cell lying wholly behind the eye comes last, the one straddling the eye plane is placed
// by its rearmost vertex.
TEST(RoughSortPerspective, VerticesBehindTheEye)
{
  auto grid = MakeTetraColumn({ { 25, 26 }, { -5, -4 }, { -8, 22 } });
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(false, 20));
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 2, 1, 0 }));
}

// Cells other than linear 3-D cells, and cells with point ids out of range, are skipped.
TEST(RoughSortInput, SkipsCellsItCannotSort)
{
  auto grid = MakeTetraColumn({ { -10, -9 }, { -6, -5 } });
  const vtkIdType triangle[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  const vtkIdType line[2] = { 0, 5 };
  grid->InsertNextCell(VTK_LINE, 2, line);
  const vtkIdType bad[4] = { 0, 1, 2, 99 };
  grid->InsertNextCell(VTK_TETRA, 4, bad);

  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  int warnings = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&warnings);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  sort->AddObserver(vtkCommand::WarningEvent, counter);
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(true));
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 1 }));
  EXPECT_EQ(sort->GetNumberOfSkippedCells(), 3);
  EXPECT_EQ(warnings, 1);
  // The same input sorted again for another view warns no more.
  sort->GetCamera()->Azimuth(30);
  Traverse(sort);
  EXPECT_EQ(warnings, 1);
}

TEST(RoughSortInput, NothingToSortWithoutInputOrCamera)
{
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  int errors = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&errors);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  sort->AddObserver(vtkCommand::ErrorEvent, counter);
  EXPECT_TRUE(Traverse(sort).empty());
  sort->SetInput(MakeTetraColumn({ { -1, 0 } }));
  EXPECT_TRUE(Traverse(sort).empty());
  EXPECT_EQ(errors, 2);
  vtkNew<vtkUnstructuredGrid> empty;
  sort->SetInput(empty);
  sort->SetCamera(MakeCamera(true));
  EXPECT_TRUE(Traverse(sort).empty());
  EXPECT_EQ(errors, 2);
}

// Sorting again for an unchanged view reuses the order; changing the grid re-sorts.
TEST(RoughSortInput, ReusesTheOrderUntilSomethingChanges)
{
  auto grid = MakeTetraColumn({ { -10, -9 }, { -6, -5 } });
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetCamera(MakeCamera(true));
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 1 }));
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 0, 1 }));
  // Move cell 0 to the front.
  vtkPoints* points = grid->GetPoints();
  for (vtkIdType i = 0; i < 4; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0], p[1], p[2] + 9);
  }
  points->Modified();
  EXPECT_EQ(Traverse(sort), (std::vector<vtkIdType>{ 1, 0 }));
}
