// SPDX-License-Identifier: BSD-3-Clause
// The points in eye and clip coordinates (Rendering/vtkNNSViewPoints.h), without a window:
// a camera at a known place, with and without a model transform, in perspective and parallel
// projection, against the camera's own matrices.
#include "vtkNNSViewPoints.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

namespace
{
// The camera at (0, 0, 10) looking at the origin, y up.
void LookDownZ(vtkCamera* camera)
{
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(1, 100);
}
}

TEST(ViewPoints, EyeCoordinatesAndTheEyeInModelCoordinates)
{
  vtkNew<vtkCamera> camera;
  LookDownZ(camera);
  vtkNew<vtkMatrix4x4> model; // identity
  const double points[6] = { 1, 2, 3, 0, 0, 0 };
  nnsvolume::ViewPoints view;
  view.Transform(camera, 1.0, model, points, 2);
  const double* eye = view.GetEyePoints();
  EXPECT_NEAR(eye[0], 1, 1e-12);
  EXPECT_NEAR(eye[1], 2, 1e-12);
  EXPECT_NEAR(eye[2], -7, 1e-12);
  EXPECT_NEAR(eye[5], -10, 1e-12);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(view.GetEye()[k], k == 2 ? 10 : 0, 1e-12);
    EXPECT_NEAR(view.GetDirection()[k], k == 2 ? -1 : 0, 1e-12);
  }
  // The model moved 5 up along z: the points are 5 nearer, the eye 5 lower in the model.
  model->SetElement(2, 3, 5);
  view.Transform(camera, 1.0, model, points, 2);
  EXPECT_NEAR(view.GetEyePoints()[2], -2, 1e-12);
  EXPECT_NEAR(view.GetEye()[2], 5, 1e-12);
}

TEST(ViewPoints, ClipCoordinatesAreTheCamerasProjection)
{
  vtkNew<vtkCamera> camera;
  LookDownZ(camera);
  vtkNew<vtkMatrix4x4> model;
  model->SetElement(0, 3, 0.5);
  const double points[3] = { 1, 2, 3 };
  for (bool parallel : { false, true })
  {
    camera->SetParallelProjection(parallel);
    nnsvolume::ViewPoints view;
    view.Transform(camera, 2.0, model, points, 1);
    vtkNew<vtkMatrix4x4> toEye, toClip;
    vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), model, toEye);
    vtkMatrix4x4::Multiply4x4(camera->GetProjectionTransformMatrix(2.0, -1, 1), toEye, toClip);
    const double point[4] = { 1, 2, 3, 1 };
    double clip[4];
    toClip->MultiplyPoint(point, clip);
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_NEAR(view.GetClipPoints()[k], clip[k], 1e-12) << "parallel " << parallel;
    }
    // Perspective: w is the distance in front of the eye; parallel: 1.
    EXPECT_NEAR(view.GetClipPoints()[3], parallel ? 1.0 : 7.0, 1e-12);
  }
}
