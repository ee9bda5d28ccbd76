// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSSpatialOrder.h"

#include "vtkNNSConvexCells.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <utility>

namespace nnsvolume
{
namespace
{
// The low 21 bits of v, spread out to every third bit (bit k to bit 3k).
std::uint64_t SpreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}

//------------------------------------------------------------------------------
std::vector<std::int32_t> SpatialOrder(const ConvexCells& cells, vtkDataSet* input)
{
  const vtkIdType n = cells.GetNumberOfCells();
  // The centres (the mean of the points; every kept cell's coordinates are finite) and
  // their box.
  double low[3] = { Infinity, Infinity, Infinity }, high[3] = { -Infinity, -Infinity, -Infinity };
  for (vtkIdType c = 0; c < n; ++c)
  {
    double x[3];
    cells.Centre(input, c, x);
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], x[k]);
      high[k] = std::max(high[k], x[k]);
    }
  }
  // Each centre's position on the curve through the box: 21 bits an axis, interleaved.
  std::vector<std::pair<std::uint64_t, std::int32_t>> keys(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    double x[3];
    cells.Centre(input, c, x);
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double t = high[k] > low[k] ? (x[k] - low[k]) / (high[k] - low[k]) : 0;
      const auto q = static_cast<std::uint64_t>(std::min(std::max(t, 0.0), 1.0) * 0x1fffff);
      code |= SpreadBits(q) << k;
    }
    keys[c] = { code, static_cast<std::int32_t>(c) };
  }
  vtkSMPTools::Sort(keys.begin(), keys.end());
  std::vector<std::int32_t> order(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    order[i] = keys[i].second;
  }
  return order;
}

}
