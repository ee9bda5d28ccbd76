// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSListOrder.h
 * @brief  The paper's own orders: the rough order by rearmost Z, and its list algorithm
 *         (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm":
 * - RoughOrder, stage 2: by the Z of each cell's rearmost vertex, farthest first (the
 *   paper's "QuickSort only" mode).
 * - ListOrder, stage 3, the paper's fine tuning of the rough list: the head P is drawn once
 *   Test_Polyhedra(P, Q) holds for every Q behind P's frontmost Z; a failing Q is tagged and
 *   moved to the head; meeting a tagged Q again is a cycle, broken by drawing first
 *   whichever of P and Q has its nearest vertex farther from the eye.
 */

#ifndef vtkNNSListOrder_h
#define vtkNNSListOrder_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSPairTests.h" // For ScreenView

#include <vector>

namespace nnsvolume
{

/// Rough order: cell indices, rearmost Z farthest first (ties by index).
void RoughOrder(const ConvexCells& cells, const ScreenView& view, std::vector<vtkIdType>& order);

/**
 * The paper's list algorithm, from the rough order in `order` (replaced by the result).
 * Needs planes and extents for every cell.
 */
void ListOrder(const ConvexCells& cells, const ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics);

}

#endif
