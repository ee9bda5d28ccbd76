// SPDX-License-Identifier: BSD-3-Clause
// The scalars' colours and extinctions (Rendering/vtkNNSScalarColors.h), without a window:
// the transfer functions' values in floating point, tau = opacity / unit distance, scalars
// that are not finite drawn transparent, byte colours, and one component of a vector.
#include "vtkNNSScalarColors.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <limits>

TEST(ScalarColors, TransferFunctionsGiveColourAndExtinction)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 0, 0);
  color->AddRGBPoint(10, 0, 0, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.2);
  opacity->AddPoint(10, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  vtkNew<vtkDoubleArray> scalars;
  for (double s : { 0.0, 5.0, 10.0, std::numeric_limits<double>::quiet_NaN() })
  {
    scalars->InsertNextValue(s);
  }
  nnsvolume::ScalarColors colors;
  EXPECT_EQ(colors.Map(scalars, scalars, property, 2.0), 1); // one NaN
  ASSERT_EQ(colors.GetNumberOfColors(), 4);
  const float* c = colors.GetColors();
  const float expected[4][4] = { { 1, 0, 0, 0.2f }, { 0.5f, 0, 0.5f, 0.5f }, { 0, 0, 1, 0.8f },
    { 0, 0, 0, 0 } };
  for (int i = 0; i < 4; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_NEAR(c[4 * i + k], expected[i][k], 1e-6) << "tuple " << i << ", component " << k;
    }
  }
  const std::vector<double>& tau = colors.GetTau();
  ASSERT_EQ(tau.size(), 4u);
  EXPECT_NEAR(tau[0], 0.1, 1e-7);
  EXPECT_NEAR(tau[1], 0.25, 1e-7);
  EXPECT_NEAR(tau[2], 0.4, 1e-7);
  EXPECT_EQ(tau[3], 0.0); // the NaN: no extinction
}

TEST(ScalarColors, DependentByteComponentsAreColoursInZeroTo255)
{
  vtkNew<vtkVolumeProperty> property;
  property->IndependentComponentsOff();
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  const unsigned char tuple[4] = { 255, 51, 0, 102 };
  rgba->InsertNextTypedTuple(tuple);
  nnsvolume::ScalarColors colors;
  EXPECT_EQ(colors.Map(rgba, rgba, property, 0.5), 0);
  const float* c = colors.GetColors();
  EXPECT_NEAR(c[0], 1.0, 1e-6);
  EXPECT_NEAR(c[1], 0.2, 1e-6);
  EXPECT_NEAR(c[2], 0.0, 1e-6);
  EXPECT_NEAR(c[3], 0.4, 1e-6);
  EXPECT_NEAR(colors.GetTau()[0], 0.8, 1e-6); // 0.4 / 0.5
}

TEST(ScalarColors, SingleComponentOfAVector)
{
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetNumberOfComponents(2);
  vectors->InsertNextTuple2(3, 4);
  vectors->InsertNextTuple2(-6, 8);
  auto magnitude = nnsvolume::ScalarColors::SingleComponent(vectors, true, 0);
  ASSERT_EQ(magnitude->GetNumberOfTuples(), 2);
  EXPECT_EQ(magnitude->GetNumberOfComponents(), 1);
  EXPECT_DOUBLE_EQ(magnitude->GetComponent(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(magnitude->GetComponent(1, 0), 10.0);
  auto second = nnsvolume::ScalarColors::SingleComponent(vectors, false, 1);
  EXPECT_DOUBLE_EQ(second->GetComponent(1, 0), 8.0);
  // A component past the last is the last one; below the first, the first.
  auto past = nnsvolume::ScalarColors::SingleComponent(vectors, false, 7);
  EXPECT_DOUBLE_EQ(past->GetComponent(0, 0), 4.0);
  auto below = nnsvolume::ScalarColors::SingleComponent(vectors, false, -3);
  EXPECT_DOUBLE_EQ(below->GetComponent(1, 0), -6.0);
}
