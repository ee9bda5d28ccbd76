// SPDX-License-Identifier: BSD-3-Clause
// TEXTURE_OPACITY's tables (Rendering/vtkNNSOpacityTable.h), without a window: the values of
// 1 - exp(-u) and 1 - exp(-tau l) at entries of known optical depth, the ends of the axes
// (no depth, infinite depth), monotony, and when the tables are computed again.
#include "vtkNNSOpacityTable.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
double Opacity(double u)
{
  return 1.0 - std::exp(-u);
}
}

TEST(OpacityTable, OneDimensionalTableHoldsOneMinusExpOfTheDepth)
{
  // 1025 entries: entry i at t = i / 1024, u = R t / (1 - t) with R = 4.
  nnsvolume::OpacityTable table;
  ASSERT_TRUE(table.Update(1025, 4.0, 1.0, 1.0, 16));
  const std::vector<float>& t1 = table.GetTable1D();
  ASSERT_EQ(t1.size(), 1025u);
  EXPECT_EQ(table.GetSize(), 1025);
  EXPECT_EQ(t1[0], 0.0f);                          // t = 0: no depth
  EXPECT_NEAR(t1[512], Opacity(4.0), 1e-7);        // t = 1/2: u = R
  EXPECT_NEAR(t1[256], Opacity(4.0 / 3.0), 1e-7);  // t = 1/4: u = R / 3
  EXPECT_NEAR(t1[768], Opacity(12.0), 1e-7);       // t = 3/4: u = 3 R
  EXPECT_NEAR(t1[1], Opacity(4.0 / 1023.0), 1e-9); // small depths keep their digits
  EXPECT_EQ(t1[1024], 1.0f);                       // t = 1: infinite depth
  for (size_t i = 1; i < t1.size(); ++i)
  {
    EXPECT_LE(t1[i - 1], t1[i]) << "entry " << i;
  }
}

TEST(OpacityTable, TwoDimensionalTableHoldsOneMinusExpOfTauTimesLength)
{
  // 17 x 17 entries: tau = T ti / (1 - ti), l = L tl / (1 - tl), ti = i / 16, tl = j / 16,
  // with T = 2 and L = 0.5.
  nnsvolume::OpacityTable table;
  ASSERT_TRUE(table.Update(64, 4.0, 2.0, 0.5, 17));
  const std::vector<float>& t2 = table.GetTable2D();
  ASSERT_EQ(t2.size(), 17u * 17u);
  EXPECT_EQ(table.GetSize2(), 17);
  auto at = [&](int i, int j) { return t2[static_cast<size_t>(j) * 17 + i]; };
  EXPECT_NEAR(at(8, 8), Opacity(2.0 * 0.5), 1e-7);              // tau = T, l = L
  EXPECT_NEAR(at(4, 12), Opacity(2.0 / 3.0 * 1.5), 1e-7);       // tau = T / 3, l = 3 L
  EXPECT_NEAR(at(12, 4), Opacity(6.0 * 0.5 / 3.0), 1e-7);       // tau = 3 T, l = L / 3
  EXPECT_NEAR(at(2, 8), Opacity(2.0 * 2.0 / 14.0 * 0.5), 1e-7); // tau = T / 7
  for (int k = 0; k < 17; ++k)
  {
    EXPECT_EQ(at(0, k), 0.0f) << "no extinction, row " << k;
    EXPECT_EQ(at(k, 0), 0.0f) << "no length, column " << k;
  }
  for (int k = 1; k < 17; ++k)
  {
    EXPECT_EQ(at(16, k), 1.0f) << "infinite extinction, row " << k;
    EXPECT_EQ(at(k, 16), 1.0f) << "infinite length, column " << k;
  }
  for (int j = 1; j < 17; ++j)
  {
    for (int i = 1; i < 17; ++i)
    {
      EXPECT_LE(at(i - 1, j), at(i, j));
      EXPECT_LE(at(i, j - 1), at(i, j));
    }
  }
}

TEST(OpacityTable, ComputedAgainOnlyWhenTheScalesChange)
{
  nnsvolume::OpacityTable table;
  EXPECT_EQ(table.GetSize(), 0);
  EXPECT_TRUE(table.Update(32, 4.0, 1.0, 1.0, 16));
  EXPECT_FALSE(table.Update(32, 4.0, 1.0, 1.0, 16));
  EXPECT_TRUE(table.Update(32, 4.0, 2.0, 1.0, 16)); // another largest extinction
  EXPECT_NEAR(table.GetTable2D()[16 * 8 + 8], Opacity(2.0 * 8 / 7 * 8 / 7), 1e-6);
  EXPECT_TRUE(table.Update(32, 4.0, 2.0, 3.0, 16)); // another longest edge
  EXPECT_TRUE(table.Update(32, 8.0, 2.0, 3.0, 16)); // another range
  EXPECT_NEAR(table.GetTable1D()[0], 0.0, 0.0);
  table.Invalidate(); // the textures were released
  EXPECT_EQ(table.GetSize(), 0);
  EXPECT_TRUE(table.Update(32, 8.0, 2.0, 3.0, 16));
}
