// SPDX-License-Identifier: BSD-3-Clause
// The rough sort (the paper's stages 1 and 2) on the built-in piston mesh, checked against
// an independent computation: each cell's rearmost vertex depth in eye coordinates, which
// orders points in front of the eye as the perspective-corrected Z does.  Many views,
// both projections, both directions, a model transform, batches of 7 cells.
#include "vtkNNSPistonSource.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkTransform.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace
{
// Depth of the rearmost vertex of every cell: distance in front of the eye along the view
// direction, after the model transform.
std::vector<double> RearmostDepths(
  vtkUnstructuredGrid* grid, vtkCamera* camera, vtkMatrix4x4* model)
{
  vtkNew<vtkMatrix4x4> toEye;
  vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), model, toEye);
  std::vector<double> depth(grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType npts;
    grid->GetCellPoints(c, npts, ids);
    double rear = -1e300;
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[4] = { 0, 0, 0, 1 };
      grid->GetPoint(ids[i], p);
      double e[4];
      toEye->MultiplyPoint(p, e);
      rear = std::max(rear, -e[2]);
    }
    depth[c] = rear;
  }
  return depth;
}

int CheckView(vtkNNSVisibilitySort* sort, vtkUnstructuredGrid* grid, vtkCamera* camera,
  vtkMatrix4x4* model, const char* label)
{
  const std::vector<double> depth = RearmostDepths(grid, camera, model);
  std::vector<vtkIdType> order;
  sort->InitTraversal();
  for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
  {
    if (ids->GetNumberOfTuples() > sort->GetMaxCellsReturned())
    {
      std::printf(
        "%s: batch of %lld cells\n", label, static_cast<long long>(ids->GetNumberOfTuples()));
      return 1;
    }
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      order.push_back(ids->GetValue(i));
    }
  }
  std::vector<vtkIdType> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (vtkIdType i = 0; i < grid->GetNumberOfCells(); ++i)
  {
    if (static_cast<vtkIdType>(sorted.size()) != grid->GetNumberOfCells() || sorted[i] != i)
    {
      std::printf("%s: the order is not a permutation of the cells\n", label);
      return 1;
    }
  }
  const bool backToFront = sort->GetDirection() == vtkVisibilitySort::BACK_TO_FRONT;
  for (size_t i = 1; i < order.size(); ++i)
  {
    const double previous = depth[order[i - 1]], current = depth[order[i]];
    // Rearmost depths ascend front to back, descend back to front (equal up to rounding).
    const double tolerance = 1e-9 * (1 + std::abs(previous));
    if (backToFront ? current > previous + tolerance : current < previous - tolerance)
    {
      std::printf("%s: cell %lld (rear depth %g) after cell %lld (rear depth %g)\n", label,
        static_cast<long long>(order[i]), current, static_cast<long long>(order[i - 1]), previous);
      return 1;
    }
  }
  return 0;
}
}

int TestNNSVisibilitySortRough(int, char*[])
{
  vtkNew<vtkNNSPistonSource> source;
  source->Update();
  vtkUnstructuredGrid* grid = source->GetOutput();

  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetMethodToRough();
  sort->SetInput(grid);
  sort->SetMaxCellsReturned(7);
  vtkNew<vtkCamera> camera;
  sort->SetCamera(camera);

  vtkNew<vtkTransform> model;
  int failures = 0;
  int views = 0;
  for (int transformed = 0; transformed < 2; ++transformed)
  {
    if (transformed)
    {
      model->RotateX(35);
      model->Translate(0.5, -1, 2);
      model->Scale(1, 1, 1.5);
      sort->SetModelTransform(model->GetMatrix());
    }
    for (int parallel = 0; parallel < 2; ++parallel)
    {
      for (int direction = 0; direction < 2; ++direction)
      {
        camera->SetParallelProjection(parallel);
        camera->SetFocalPoint(0, 0, 1.7);
        camera->SetPosition(0, -9, 1.7);
        camera->SetViewUp(0, 0, 1);
        camera->SetClippingRange(1, 30);
        sort->SetDirection(direction);
        for (int step = 0; step < 12; ++step)
        {
          // Axis-aligned views first (along -y, then along z), then oblique ones.
          if (step == 1)
          {
            camera->Elevation(90);
            camera->OrthogonalizeViewUp();
          }
          else if (step > 1)
          {
            camera->Azimuth(41);
            camera->Elevation(-23);
            camera->OrthogonalizeViewUp();
          }
          char label[128];
          std::snprintf(label, sizeof(label), "%s %s %s view %d",
            transformed ? "transformed" : "identity", parallel ? "parallel" : "perspective",
            direction ? "front-to-back" : "back-to-front", step);
          failures += CheckView(sort, grid, camera, sort->GetModelTransform(), label);
          ++views;
        }
      }
    }
  }
  std::printf("%d views checked, %d failed\n", views, failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
