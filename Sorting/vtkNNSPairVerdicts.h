// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSPairVerdicts.h
 * @brief  The paper's tests on a list of cell pairs, in parallel, one verdict per pair
 *         (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": which of two cells must be drawn
 * first, for the candidate pairs of the graph sort (vtkNNSCandidatePairs.h) or the pairs the
 * exterior space cannot order (vtkNNSExteriorSpace.h).  The comparisons themselves are
 * vtkNNSPairTests.h's.
 */

#ifndef vtkNNSPairVerdicts_h
#define vtkNNSPairVerdicts_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSPairTests.h"
#include "vtkNNSScreenBins.h" // For CellPair

#include <array>
#include <cstdint>
#include <vector>

namespace nnsvolume
{

/**
 * The paper's tests on each pair (CompareCells): +1 when the first is behind, -1 when the
 * second is, 0 when neither must be.  Each verdict goes to its own slot, and the edges are
 * later gathered from the slots in pair order: the graph, and so the order, must not depend
 * on how the threads split the pairs (the walk of the components follows each row in the
 * order its edges were added).  With `planes` (one per pair:
 * ExteriorSpace::GetSeparatingPlanes()), a pair with a plane is compared by it
 * (CompareSeparated), or by it alone where `overlap` (one per pair:
 * ExteriorSpace::GetPairsOverlap()) says its cells overlap for certain (CompareOverlapping).
 */
std::vector<std::int8_t> TestPairs(const ConvexCells& cells, const ScreenView& view,
  const std::vector<CellPair>& pairs, PairStatistics& statistics,
  const std::vector<std::array<double, 4>>* planes = nullptr,
  const std::vector<std::uint8_t>* overlap = nullptr);

}

#endif
