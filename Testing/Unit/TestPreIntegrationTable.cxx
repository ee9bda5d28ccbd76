// SPDX-License-Identifier: BSD-3-Clause
// PRE_INTEGRATED_COLOR's node table (Rendering/vtkNNSPreIntegrationTable.h), without a
// window: the colour and opacity functions' breakpoints merged into one sorted table with
// the values there, jumps as two nodes, the data range's ends, sampling of functions that
// are not piecewise linear and the scalars in the table's units.
#include "vtkNNSPreIntegrationTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
// Node k of a table: scalar, R, G, B, extinction.
void ExpectNode(
  const std::vector<double>& nodes, size_t k, double x, double r, double g, double b, double tau)
{
  ASSERT_LT(5 * k + 4, nodes.size());
  const double* n = nodes.data() + 5 * k;
  EXPECT_DOUBLE_EQ(n[0], x) << "node " << k;
  EXPECT_NEAR(n[1], r, 1e-12) << "node " << k;
  EXPECT_NEAR(n[2], g, 1e-12) << "node " << k;
  EXPECT_NEAR(n[3], b, 1e-12) << "node " << k;
  EXPECT_NEAR(n[4], tau, 1e-12) << "node " << k;
}
}

TEST(PreIntegrationTable, BreakpointsOfBothFunctionsMerged)
{
  // Colour breakpoints at 0 and 10, opacity breakpoints at 0, 4 and 10: nodes at 0, 4, 10,
  // the colour at 4 interpolated, extinction = opacity / unit distance (2).
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 0, 0);
  color->AddRGBPoint(10, 0, 0, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(4, 0.4);
  opacity->AddPoint(10, 1.0);
  const double range[2] = { 0, 10 };
  const std::vector<double> nodes = nnsvolume::PreIntegrationTable::Merge(color, opacity, 2, range);
  ASSERT_EQ(nodes.size(), 15u);
  ExpectNode(nodes, 0, 0, 1, 0, 0, 0);
  ExpectNode(nodes, 1, 4, 0.6, 0, 0.4, 0.2);
  ExpectNode(nodes, 2, 10, 0, 0, 1, 0.5);
}

TEST(PreIntegrationTable, JumpGivesTwoNodesAndDataRangeAddsItsEnds)
{
  // The colour jumps from red to blue at 5; the data run from -2 to 12, past the functions'
  // points, where the clamped values hold.
  vtkNew<vtkColorTransferFunction> color;
  color->AllowDuplicateScalarsOn();
  color->AddRGBPoint(0, 1, 0, 0);
  color->AddRGBPoint(5, 1, 0, 0);
  color->AddRGBPoint(5, 0, 0, 1);
  color->AddRGBPoint(10, 0, 0, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.5);
  opacity->AddPoint(10, 0.5);
  const double range[2] = { -2, 12 };
  const std::vector<double> nodes = nnsvolume::PreIntegrationTable::Merge(color, opacity, 1, range);
  ASSERT_EQ(nodes.size(), 6u * 5u);
  ExpectNode(nodes, 0, -2, 1, 0, 0, 0.5);
  ExpectNode(nodes, 1, 0, 1, 0, 0, 0.5);
  ExpectNode(nodes, 2, 5, 1, 0, 0, 0.5); // below the jump
  ExpectNode(nodes, 3, 5, 0, 0, 1, 0.5); // above it
  ExpectNode(nodes, 4, 10, 0, 0, 1, 0.5);
  ExpectNode(nodes, 5, 12, 0, 0, 1, 0.5);
  // A data range that is not finite adds nothing.
  const double infinite[2] = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN() };
  EXPECT_EQ(nnsvolume::PreIntegrationTable::Merge(color, opacity, 1, infinite).size(), 4u * 5u);
}

TEST(PreIntegrationTable, FunctionsNotLinearAreSampled)
{
  // A midpoint of 0.3 is not linear between the points: 32 samples to each of the two
  // intervals, plus the last point.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 0);
  color->AddRGBPoint(1, 1, 1, 1, 0.3, 0.0);
  color->AddRGBPoint(2, 0, 0, 0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 1.0);
  opacity->AddPoint(2, 1.0);
  const double range[2] = { 0, 2 };
  const std::vector<double> nodes = nnsvolume::PreIntegrationTable::Merge(color, opacity, 1, range);
  ASSERT_EQ(nodes.size(), 65u * 5u);
  for (size_t k = 0; k < 65; ++k)
  {
    EXPECT_NEAR(nodes[5 * k], k / 32.0, 1e-15) << "node " << k;
    double rgb[3];
    color->GetColor(nodes[5 * k], rgb);
    EXPECT_NEAR(nodes[5 * k + 1], rgb[0], 1e-12) << "node " << k;
  }
}

TEST(PreIntegrationTable, BuildGivesScalarsInTheTablesUnits)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(10, 0, 1, 0);
  color->AddRGBPoint(30, 1, 0, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(10, 0.25);
  opacity->AddPoint(20, 0.75);
  opacity->AddPoint(30, 0.25);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  vtkNew<vtkDoubleArray> scalars;
  for (double s : { 15.0, 30.0, 10.0, std::numeric_limits<double>::quiet_NaN() })
  {
    scalars->InsertNextValue(s);
  }
  nnsvolume::PreIntegrationTable table;
  EXPECT_TRUE(table.Build(scalars, property, 0.5));
  ASSERT_EQ(table.GetNumberOfNodes(), 3u);
  EXPECT_EQ(table.GetOffset(), 10.0);
  EXPECT_EQ(table.GetScale(), 20.0);
  ExpectNode(table.GetNodes(), 1, 20, 0.5, 0.5, 0.5, 1.5);
  const std::vector<double>& units = table.GetScalars();
  ASSERT_EQ(units.size(), 4u);
  EXPECT_DOUBLE_EQ(units[0], 0.25);
  EXPECT_DOUBLE_EQ(units[1], 1.0);
  EXPECT_DOUBLE_EQ(units[2], 0.0);
  EXPECT_TRUE(std::isnan(units[3]));
  EXPECT_EQ(table.GetNodeScalars(), (std::vector<double>{ 0.0, 0.5, 1.0 }));
  // The same functions again: the same table; a changed function: another.
  EXPECT_FALSE(table.Build(scalars, property, 0.5));
  opacity->AddPoint(20, 0.5);
  EXPECT_TRUE(table.Build(scalars, property, 0.5));
}

TEST(PreIntegrationTable, MoreNodesThanTheTableHoldsAreCutAndSaidSo)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 1);
  color->AddRGBPoint(1, 1, 0, 0);
  // All the points at once: AddPoint sorts the function each time.
  const int points = nnsvolume::PreIntegrationTable::MaximumNodes + 4000;
  std::vector<double> xy;
  for (int k = 0; k < points; ++k)
  {
    xy.insert(xy.end(), { k / (points - 1.0), k % 2 ? 0.9 : 0.1 });
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->FillFromDataPointer(points, xy.data());
  const double range[2] = { 0, 1 };
  bool truncated = false;
  const std::vector<double> nodes =
    nnsvolume::PreIntegrationTable::Merge(color, opacity, 1, range, &truncated);
  EXPECT_TRUE(truncated);
  EXPECT_LE(nodes.size() / 5, static_cast<size_t>(nnsvolume::PreIntegrationTable::MaximumNodes));
  EXPECT_GT(
    nodes.size() / 5, static_cast<size_t>(nnsvolume::PreIntegrationTable::MaximumNodes) - 2);
  // Within the table, nothing lost.
  truncated = false;
  vtkNew<vtkPiecewiseFunction> fewer;
  for (int k = 0; k < 1000; ++k)
  {
    fewer->AddPoint(k / 999.0, k % 2 ? 0.9 : 0.1);
  }
  EXPECT_EQ(
    nnsvolume::PreIntegrationTable::Merge(color, fewer, 1, range, &truncated).size(), 1000u * 5u);
  EXPECT_FALSE(truncated);
}
