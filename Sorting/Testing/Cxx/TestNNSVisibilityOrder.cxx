// SPDX-License-Identifier: BSD-3-Clause
// vtkNNSVisibilityOrder adds VisibilityRank (the back-to-front position, -1 for skipped
// cells) and VisibilityCycle to the piston mesh, follows the camera, and keeps its sort's
// preparation between cameras.
#include "NNSTestCheck.h"

#include "vtkNNSPistonSource.h"
#include "vtkNNSVisibilityOrder.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdio>
#include <vector>

using nnstest::Check;

namespace
{
}

int TestNNSVisibilityOrder(int, char*[])
{
  vtkNew<vtkNNSPistonSource> piston;
  piston->Update();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->DeepCopy(piston->GetOutput());
  // A triangle the sort cannot order: it must get rank -1.
  const vtkIdType triangle[3] = { 0, 1, 2 };
  const vtkIdType triangleId = grid->InsertNextCell(VTK_TRIANGLE, 3, triangle);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(5, -7, 6);
  camera->SetFocalPoint(0, 0, 1.7);
  camera->SetViewUp(0, 0, 1);

  vtkNew<vtkNNSVisibilityOrder> order;
  order->SetInputData(grid);
  int warnings = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&warnings);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  order->AddObserver(vtkCommand::WarningEvent, counter);

  // No camera: the default one, down -z at the centre, equals that camera set explicitly.
  order->Update();
  Check(warnings == 1, "one warning for the skipped triangle");
  vtkNew<vtkIdTypeArray> defaultRanks;
  defaultRanks->DeepCopy(order->GetOutput()->GetCellData()->GetArray("VisibilityRank"));
  {
    double bounds[6];
    grid->GetBounds(bounds);
    const double radius = 0.5 *
      std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
        (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
        (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    vtkNew<vtkCamera> down;
    down->SetFocalPoint(
      (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2);
    down->SetPosition((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 + 3 * radius);
    vtkNew<vtkNNSVisibilityOrder> explicitOrder;
    explicitOrder->SetInputData(grid);
    explicitOrder->SetCamera(down);
    explicitOrder->AddObserver(vtkCommand::WarningEvent, counter);
    explicitOrder->Update();
    auto* ranks = vtkIdTypeArray::SafeDownCast(
      explicitOrder->GetOutput()->GetCellData()->GetArray("VisibilityRank"));
    bool same = ranks && ranks->GetNumberOfTuples() == defaultRanks->GetNumberOfTuples();
    for (vtkIdType i = 0; same && i < ranks->GetNumberOfTuples(); ++i)
    {
      same = ranks->GetValue(i) == defaultRanks->GetValue(i);
    }
    Check(same, "the default camera looks down -z at the centre");
  }
  warnings = 0;

  order->SetCamera(camera);
  order->Update();
  vtkUnstructuredGrid* output = order->GetOutput();
  auto* rank = vtkIdTypeArray::SafeDownCast(output->GetCellData()->GetArray("VisibilityRank"));
  auto* cycle =
    vtkUnsignedCharArray::SafeDownCast(output->GetCellData()->GetArray("VisibilityCycle"));
  Check(rank != nullptr && cycle != nullptr, "both arrays are added");
  Check(output->GetNumberOfCells() == grid->GetNumberOfCells(), "all cells are passed through");
  Check(output->GetCellData()->GetArray("Part") != nullptr, "input arrays are kept");
  Check(warnings == 0, "the skipped triangle is reported once per input, not per camera");
  if (!rank || !cycle)
  {
    return EXIT_FAILURE;
  }
  const vtkIdType hexahedra = grid->GetNumberOfCells() - 1;
  std::vector<int> seen(hexahedra, 0);
  for (vtkIdType c = 0; c < hexahedra; ++c)
  {
    const vtkIdType r = rank->GetValue(c);
    Check(r >= 0 && r < hexahedra, "rank in range");
    if (r >= 0 && r < hexahedra)
    {
      ++seen[r];
    }
    Check(cycle->GetValue(c) == 0, "no cycles in the piston mesh");
  }
  for (int s : seen)
  {
    Check(s == 1, "the ranks are a permutation");
  }
  Check(rank->GetValue(triangleId) == -1, "the triangle is ranked -1");

  // The ranks are the sort's back-to-front order.
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetInput(grid);
  sort->SetCamera(camera);
  sort->InitTraversal();
  vtkNew<vtkIdTypeArray> ids;
  sort->GetSortedCellIds(ids);
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    Check(rank->GetValue(ids->GetValue(i)) == i, "rank follows the sort");
  }

  // Moving the camera re-executes the filter and reverses the depth of the first cell.
  const vtkIdType firstBefore = ids->GetValue(0);
  camera->SetPosition(-5, 7, -2);
  order->Update();
  rank =
    vtkIdTypeArray::SafeDownCast(order->GetOutput()->GetCellData()->GetArray("VisibilityRank"));
  Check(rank && rank->GetValue(firstBefore) > hexahedra / 2,
    "from the other side the first cell is drawn late");
  // The filter keeps its sort: a new camera re-sorts without preparing the cells again (and
  // without warning again); a modified input is prepared anew.
  Check(order->GetSort()->GetPreparationTime() == 0, "a camera change does not prepare again");
  grid->Modified();
  order->Update();
  Check(order->GetSort()->GetPreparationTime() > 0, "a modified input is prepared again");
  Check(warnings == 1, "and its skipped cells reported again");

  return nnstest::Result();
}
