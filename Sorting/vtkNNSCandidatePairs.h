// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCandidatePairs.h
 * @brief  The pairs of boundary cells the graph sort compares: those whose exit and entry
 *         faces overlap on screen (private).
 *
 * Along a viewing ray the cells met one after the other either share the face the ray
 * crosses, which orders them, or the ray leaves one cell A through a boundary face (an exit)
 * and, past a cavity or across a sliding interface, enters a cell B through one of B's
 * boundary faces (an entry) lying behind the exit.  So the tests of Stein, Becker & Max
 * (1994), "The Sorting Algorithm", are needed only on the pairs of boundary cells of an exit
 * and an entry whose screen boxes overlap (vtkNNSScreenBins.h).
 */

#ifndef vtkNNSCandidatePairs_h
#define vtkNNSCandidatePairs_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSPairTests.h" // For ScreenView
#include "vtkNNSPhaseTimer.h"
#include "vtkNNSScreenBins.h" // For CellPair

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nnsvolume
{

/// What a search for overlapping boundary pairs met, for the profile.
struct PairSearch
{
  size_t BoundaryCells = 0, BoundaryFaces = 0, FacePairs = 0;
};

/**
 * The pairs of boundary cells -- all, or those among `subset` (ascending cell ids) -- whose
 * exit and entry faces' screen boxes overlap, each once, in (first, second) order of cell
 * ids (the candidates of the paper's tests), less the face neighbours: their shared face
 * orders them exactly, and a test's verdict beside it could only repeat that or close a
 * cycle with it (and, for cells reaching behind the eye, would make BreakCycles give up the
 * face's relation with the test's).  A boundary face with a vertex behind the eye has no screen
 * box: its cell is paired with every other boundary cell.  Needs the screen extents of the boundary
 * cells. The faces are freed once binned (the sort's memory peak).  With `timer`, each phase is
 * marked; `search` receives the sizes met.
 */
std::vector<CellPair> OverlappingBoundaryPairs(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>* subset, PhaseTimer* timer = nullptr,
  PairSearch* search = nullptr);

}

#endif
