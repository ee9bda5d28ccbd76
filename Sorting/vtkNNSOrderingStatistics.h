// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSOrderingStatistics.h
 * @brief  What one ordering of the cells did, for vtkNNSVisibilitySort's statistics
 *         (private).
 *
 * Filled by RoughOrder, ListOrder and GraphOrder (vtkNNSOrderings.h) and the stages they
 * are made of; read by vtkNNSVisibilitySort (GetPhaseTime, GetCounterValue, the pair tests'
 * counts).
 */

#ifndef vtkNNSOrderingStatistics_h
#define vtkNNSOrderingStatistics_h

#include "vtkNNSPairTests.h" // For PairStatistics

#include <utility>
#include <vector>

namespace nnsvolume
{

/// What one ordering did, for vtkNNSVisibilitySort's statistics.
struct OrderingStatistics
{
  PairStatistics Pairs;
  long long Moves = 0;               // ListOrder: cells moved to the head of the list
  long long CyclesBroken = 0;        // cycles broken (one cell taken out of each)
  long long FaceRelations = 0;       // GraphOrder: pairs ordered by a shared face
  long long CandidatePairs = 0;      // GraphOrder: boundary pairs with overlapping screen boxes
  long long PairRelations = 0;       // GraphOrder: boundary pairs given an order by the tests
  std::vector<vtkIdType> CycleCells; // cell indices that took part in a broken cycle
  // GraphOrder, for profiling: seconds per phase in the order the phases ran, and the sizes
  // of what the ordering built (vtkNNSVisibilitySort::GetPhaseTime, GetCounterValue).
  std::vector<std::pair<const char*, double>> Phases;
  std::vector<std::pair<const char*, long long>> Counters;
};

}

#endif
