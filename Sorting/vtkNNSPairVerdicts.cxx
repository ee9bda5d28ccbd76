// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPairVerdicts.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <cmath>

namespace nnsvolume
{
namespace
{

/// The verdict on pair k (see TestPairs).
std::int8_t PairVerdict(const ConvexCells& cells, const ScreenView& view,
  const std::vector<CellPair>& pairs, vtkIdType k, const std::vector<std::array<double, 4>>* planes,
  const std::vector<std::uint8_t>* overlap, PairStatistics& statistics)
{
  // The tests need both cells' planes.  (A cell folded over a neighbour across a face
  // that a third cell orders is no boundary cell and has none: no relation.)
  if (!cells.HasPlanes(pairs[k].first) || !cells.HasPlanes(pairs[k].second))
  {
    return 0;
  }
  const double* plane = planes ? (*planes)[k].data() : nullptr;
  const Order order = plane && overlap && (*overlap)[k]
    ? CompareOverlapping(view, plane, &statistics)
    : plane && !std::isnan(plane[0])
    ? CompareSeparated(cells, view, pairs[k].first, pairs[k].second, plane, &statistics)
    : CompareCells(cells, view, pairs[k].first, pairs[k].second, &statistics);
  switch (order)
  {
    case Order::FirstBehind:
      return 1;
    case Order::SecondBehind:
      return -1;
    case Order::None:
      break;
  }
  return 0;
}

}

//------------------------------------------------------------------------------
std::vector<std::int8_t> TestPairs(const ConvexCells& cells, const ScreenView& view,
  const std::vector<CellPair>& pairs, PairStatistics& statistics,
  const std::vector<std::array<double, 4>>* planes, const std::vector<std::uint8_t>* overlap)
{
  std::vector<std::int8_t> verdict(pairs.size(), 0);
  vtkSMPThreadLocal<PairStatistics> locals;
  vtkSMPTools::For(0, static_cast<vtkIdType>(pairs.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      PairStatistics& local = locals.Local();
      for (vtkIdType k = begin; k < end; ++k)
      {
        verdict[k] = PairVerdict(cells, view, pairs, k, planes, overlap, local);
      }
    });
  for (const PairStatistics& local : locals)
  {
    statistics.Add(local);
  }
  return verdict;
}

}
