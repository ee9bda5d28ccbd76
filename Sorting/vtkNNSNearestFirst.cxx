// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSNearestFirst.h"

#include "vtkNNSConvexCells.h" // For Infinity

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

namespace nnsvolume
{

//------------------------------------------------------------------------------
std::vector<std::int32_t> NearestFirst(const std::vector<double>& key)
{
  constexpr size_t MaximumBuckets = 16384;
  double nearest = Infinity, farthest = -Infinity;
  for (double k : key)
  {
    if (std::isfinite(k))
    {
      nearest = std::min(nearest, k);
      farthest = std::max(farthest, k);
    }
  }
  const size_t buckets =
    64 * std::min<size_t>(MaximumBuckets / 64, std::max<size_t>(1, key.size() / 8));
  const double scale = farthest > nearest ? (buckets - 1) / (farthest - nearest) : 0;
  const auto last = static_cast<double>(buckets - 1);
  std::vector<std::uint16_t> bucketOf(key.size());
  std::vector<std::int32_t> start(buckets + 1, 0);
  for (size_t i = 0; i < key.size(); ++i)
  {
    const double at = (key[i] - nearest) * scale;
    const size_t bucket = at > 0 ? static_cast<size_t>(std::min(at, last)) : 0; // (NaN: 0)
    bucketOf[i] = static_cast<std::uint16_t>(bucket);
    ++start[bucket + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::int32_t> order(key.size());
  for (size_t i = 0; i < key.size(); ++i)
  {
    order[start[bucketOf[i]]++] = static_cast<std::int32_t>(i);
  }
  return order;
}

}
