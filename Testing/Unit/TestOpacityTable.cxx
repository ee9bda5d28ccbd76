// SPDX-License-Identifier: BSD-3-Clause
// TEXTURE_OPACITY's table (Rendering/vtkNNSOpacityTable.h), without a window: the values of
// 1 - exp(-u) at entries of known optical depth, the ends of the axis (no depth, infinite
// depth), monotony, and when the table is computed again.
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

TEST(OpacityTable, HoldsOneMinusExpOfTheDepth)
{
  // 1025 entries: entry i at t = i / 1024, u = R t / (1 - t) with R = 4.
  nnsvolume::OpacityTable table;
  ASSERT_TRUE(table.Update(1025, 4.0));
  const std::vector<float>& t1 = table.GetTable();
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

TEST(OpacityTable, ComputedAgainOnlyWhenTheSizeOrRangeChanges)
{
  nnsvolume::OpacityTable table;
  EXPECT_EQ(table.GetSize(), 0);
  EXPECT_TRUE(table.Update(33, 4.0));
  EXPECT_FALSE(table.Update(33, 4.0));
  EXPECT_NEAR(table.GetTable()[16], Opacity(4.0), 1e-7);
  EXPECT_TRUE(table.Update(33, 8.0)); // another range
  EXPECT_NEAR(table.GetTable()[16], Opacity(8.0), 1e-7);
  EXPECT_TRUE(table.Update(65, 8.0)); // another size
  EXPECT_EQ(table.GetTable().size(), 65u);
  EXPECT_NEAR(table.GetTable()[32], Opacity(8.0), 1e-7);
  table.Invalidate(); // the texture was released
  EXPECT_EQ(table.GetSize(), 0);
  EXPECT_TRUE(table.Update(65, 8.0));
}
