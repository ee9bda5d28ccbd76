// SPDX-License-Identifier: BSD-3-Clause
// PRE_INTEGRATED_COLOR's pre-integration tables (Rendering/vtkNNSSegmentTable.h), without a
// window: the segment integral against a fine Riemann sum of the ray, the colour table's
// entries against that integral at its grid points, the optical depth table against the
// exact integral of the extinction, the range of kappa, and when the tables are rebuilt.
#include "vtkNNSPreIntegrationTable.h"
#include "vtkNNSSegmentTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using nnsvolume::SegmentTable;

// Nodes in table units (scalar, R, G, B, extinction): a ramp of colour, a tent of extinction
// and a jump of both at 0.7.
std::vector<double> TentAndJump()
{
  return { 0.0, 0.1, 0.2, 0.9, 0.0, //
    0.3, 0.3, 0.4, 0.7, 0.0,        //
    0.4, 0.6, 0.6, 0.3, 40.0,       //
    0.5, 0.9, 0.5, 0.1, 0.0,        //
    0.7, 0.9, 0.3, 0.1, 0.0,        //
    0.7, 0.2, 0.8, 0.2, 6.0,        //
    1.0, 0.1, 0.9, 0.4, 2.0 };
}

// The nodes' linear value (R, G, B, extinction) at s, approached from `above` or below.
void ValueAt(const std::vector<double>& nodes, double s, double value[4])
{
  const size_t count = nodes.size() / 5;
  for (size_t n = 0; n + 1 < count; ++n)
  {
    const double* a = &nodes[5 * n];
    const double* b = a + 5;
    if (s >= a[0] && s < b[0])
    {
      const double t = (s - a[0]) / (b[0] - a[0]);
      for (int c = 0; c < 4; ++c)
      {
        value[c] = a[1 + c] + t * (b[1 + c] - a[1 + c]);
      }
      return;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    value[c] = nodes[5 * (count - 1) + 1 + c];
  }
}

// Front-to-back compositing of `steps` thin slabs from sFront to sBack, the scalar linear
// along a ray of length kappa |sBack - sFront|: premultiplied colour and opacity.
void RiemannSum(const std::vector<double>& nodes, double sFront, double sBack, double kappa,
  int steps, double rgba[4])
{
  const double length = kappa * std::abs(sBack - sFront) / steps;
  double transmittance = 1;
  std::fill(rgba, rgba + 4, 0.0);
  for (int i = 0; i < steps; ++i)
  {
    double value[4];
    ValueAt(nodes, sFront + (sBack - sFront) * (i + 0.5) / steps, value);
    const double alpha = 1 - std::exp(-value[3] * length);
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] += transmittance * alpha * value[c];
    }
    transmittance *= 1 - alpha;
  }
  rgba[3] = 1 - transmittance;
}

// A node table of the same functions through VTK's: colour ramp, opacity tent, data [0, 10].
nnsvolume::PreIntegrationTable TentTable(double peak)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(10, 0.9, 0.5, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(3, 0);
  opacity->AddPoint(4, peak);
  opacity->AddPoint(5, 0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  vtkNew<vtkDoubleArray> scalars;
  scalars->InsertNextValue(0);
  scalars->InsertNextValue(10);
  nnsvolume::PreIntegrationTable table;
  table.Build(scalars, property, 0.5);
  return table;
}

double Kappa(const SegmentTable& table, int layer)
{
  return std::exp(table.GetLogKappaMin() +
    (table.GetLogKappaMax() - table.GetLogKappaMin()) * layer / (SegmentTable::KappaSamples - 1));
}

const float* Entry(const SegmentTable& table, int front, int back, int layer)
{
  return table.GetColors().data() + SegmentTable::EntryIndex(front, back, layer);
}
}

TEST(SegmentTable, IntegralMatchesAFineRiemannSumOfTheRay)
{
  const std::vector<double> nodes = TentAndJump();
  const double segments[][3] = { { 0.2, 0.6, 0.5 }, { 0.6, 0.2, 0.5 }, { 0.05, 0.95, 3.0 },
    { 0.95, 0.05, 3.0 }, { 0.42, 0.43, 2.0 }, { 0.65, 0.75, 0.1 }, { 0.8, 0.71, 40.0 } };
  for (const auto& s : segments)
  {
    double exact[4], sum[4];
    SegmentTable::Integrate(nodes, s[0], s[1], s[2], exact);
    RiemannSum(nodes, s[0], s[1], s[2], 200000, sum);
    for (int c = 0; c < 4; ++c)
    {
      EXPECT_NEAR(exact[c], sum[c], 2e-5) << s[0] << " to " << s[1] << " at kappa " << s[2];
    }
  }
  // Both directions see the same opacity, but not the same colour: the front one dominates.
  double up[4], down[4];
  SegmentTable::Integrate(nodes, 0.0, 1.0, 5.0, up);
  SegmentTable::Integrate(nodes, 1.0, 0.0, 5.0, down);
  EXPECT_NEAR(up[3], down[3], 1e-12);
  EXPECT_GT(std::abs(up[0] - down[0]), 0.05);
}

TEST(SegmentTable, ColourEntriesAreTheIntegralsAtTheGridPoints)
{
  SegmentTable table;
  ASSERT_TRUE(table.Update(TentTable(0.8), 2.0));
  const std::vector<double>& nodes = table.GetNodes();
  constexpr int n = SegmentTable::ScalarSamples;
  const int fronts[] = { 0, 17, 38, 51, 64, n - 1 };
  const int backs[] = { 0, 5, 38, 40, 45, 77, n - 1 };
  for (int layer : { 0, SegmentTable::KappaSamples / 3, SegmentTable::KappaSamples - 1 })
  {
    for (int front : fronts)
    {
      for (int back : backs)
      {
        if (front == back)
        {
          continue;
        }
        double rgba[4];
        SegmentTable::Integrate(
          nodes, front / (n - 1.0), back / (n - 1.0), Kappa(table, layer), rgba);
        const float* entry = Entry(table, front, back, layer);
        for (int c = 0; c < 4; ++c)
        {
          EXPECT_NEAR(entry[c], rgba[c], 2e-6 + 1e-5 * rgba[c])
            << "front " << front << ", back " << back << ", layer " << layer;
        }
      }
    }
  }
}

TEST(SegmentTable, SameScalarEntriesHoldTheColourThere)
{
  SegmentTable table;
  table.Update(TentTable(0.8), 1.0);
  constexpr int n = SegmentTable::ScalarSamples;
  const int at = 51; // inside the tent
  double value[4];
  const std::vector<double>& nodes = table.GetNodes();
  double rgba[4];
  SegmentTable::Integrate(nodes, at / (n - 1.0), (at + 1) / (n - 1.0), Kappa(table, 20), rgba);
  const float* entry = Entry(table, at, at, 20);
  ASSERT_GT(entry[3], 0.0f);
  // The colour ramp at s = 51 / 127 of [0, 10]: red 0.1 + 0.8 s.
  value[0] = 0.1 + 0.8 * at / (n - 1.0);
  EXPECT_NEAR(entry[0] / entry[3], value[0], 1e-5);
}

TEST(SegmentTable, OpticalDepthTableIsTheExactIntegralOfTheExtinction)
{
  SegmentTable table;
  table.Update(TentTable(0.8), 2.0);
  const std::vector<double>& nodes = table.GetNodes();
  constexpr int m = SegmentTable::DepthSamples;
  const std::vector<float>& depths = table.GetDepths();
  for (int i : { 0, 100, 1228, 1500, 1638, 2000, 2047, 3000, m - 1 })
  {
    const double s = i / (m - 1.0);
    const double exact = SegmentTable::OpticalDepth(nodes, s);
    const double stored = static_cast<double>(depths[4 * i]) + depths[4 * i + 1];
    EXPECT_NEAR(stored, exact, 1e-12 + 1e-9 * exact) << "entry " << i;
  }
  // The tent [0.3, 0.5] of height 0.8 / 0.5 per world unit, lengths in units of 2: its area.
  EXPECT_NEAR(SegmentTable::OpticalDepth(nodes, 1.0), 0.5 * 0.2 * 0.8 / 0.5 * 2.0, 1e-12);
}

TEST(SegmentTable, KappaRangeSpansThinToThick)
{
  SegmentTable table;
  table.Update(TentTable(0.8), 1.0);
  constexpr int n = SegmentTable::ScalarSamples;
  // The first layer: optically thin across the whole range; the last: opaque across it.
  EXPECT_LE(Entry(table, 0, n - 1, 0)[3], 1.01e-4);
  EXPECT_GT(Entry(table, 0, n - 1, 0)[3], 0.0f);
  EXPECT_GT(Entry(table, 0, n - 1, SegmentTable::KappaSamples - 1)[3], 0.999f);
}

TEST(SegmentTable, RebuiltOnlyWhenTheFunctionsOrTheLengthScaleChange)
{
  SegmentTable table;
  EXPECT_TRUE(table.Update(TentTable(0.8), 1.0));
  EXPECT_FALSE(table.Update(TentTable(0.8), 1.0));
  EXPECT_TRUE(table.Update(TentTable(0.8), 3.0));
  EXPECT_TRUE(table.Update(TentTable(0.6), 3.0));
  EXPECT_GE(table.GetBuildTime(), 0.0);
}

TEST(SegmentTable, NoOpacityGivesATransparentTable)
{
  SegmentTable table;
  table.Update(TentTable(0.0), 1.0);
  for (float v : table.GetColors())
  {
    ASSERT_EQ(v, 0.0f);
  }
  EXPECT_EQ(table.GetDepths()[4 * (SegmentTable::DepthSamples - 1)], 0.0f);
}
