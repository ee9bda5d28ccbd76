// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSScreenBins.h
 * @brief  A uniform grid of screen bins over the mesh's boundary faces, which pairs the
 *         faces whose screen boxes overlap (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm", tests 1 and 2: cells whose X or Y
 * extents do not overlap need no order.  The graph sort compares only boundary cells (see
 * vtkNNSCandidatePairs.h), and only those whose boundary faces' screen boxes overlap; the
 * bins find those pairs without comparing every face with every other.
 */

#ifndef vtkNNSScreenBins_h
#define vtkNNSScreenBins_h

#include "vtkNNSPairTests.h" // For ScreenView::Extent

#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace nnsvolume
{

/// Two cells (or two indices of cells), the lower first.
using CellPair = std::pair<std::int32_t, std::int32_t>;

/// A boundary face's screen box, and whether rays may leave (Exit) or enter (Entry) by it.
struct BoundaryFaceBox : ScreenView::Extent
{
  std::int32_t Cell = -1; // index of the face's cell in the boundary cells
  std::uint8_t Exit = 1, Entry = 1;
};

/**
 * A uniform grid of screen bins over the boundary faces, one set of bins for the exits and
 * one for the entries (a face seen edge-on, or without a plane, is both), in compressed
 * rows.  Each bin holds copies of what the pairing reads -- the box, the exit's frontmost or
 * the entry's rearmost Z, the cell -- one after the other: no indirection in the inner loop.
 */
class ScreenBins
{
public:
  /// Bins for `faces` (at least one), about two faces across a bin, at most 1024 bins a side
  /// and 4 per face.
  explicit ScreenBins(const std::vector<BoundaryFaceBox>& faces);

  /// Each pair of an exit u and an entry v of another cell, boxes overlapping and v reaching
  /// behind u, once, into the thread-local lists (the two faces' cells, the lower first).
  void FindPairs(vtkSMPThreadLocal<std::vector<CellPair>>& pairs) const;

private:
  struct BinnedFace
  {
    double X[2], Y[2], Z;
    std::int32_t Cell;
  };

  void SizeGrid(const std::vector<BoundaryFaceBox>& faces);
  void Fill(const std::vector<BoundaryFaceBox>& faces);
  void SortEntries();
  void FindPairsInBin(vtkIdType bin, std::vector<CellPair>& pairs) const;

  int Column(double x) const
  {
    return std::min(
      this->NX - 1, std::max(0, static_cast<int>((x - this->Low[0]) / this->Width * this->NX)));
  }
  int Row(double y) const
  {
    return std::min(
      this->NY - 1, std::max(0, static_cast<int>((y - this->Low[1]) / this->Height * this->NY)));
  }
  template <typename Visit>
  void ForBins(const BoundaryFaceBox& f, Visit&& visit) const
  {
    for (int j = this->Row(f.Y[0]); j <= this->Row(f.Y[1]); ++j)
    {
      for (int i = this->Column(f.X[0]); i <= this->Column(f.X[1]); ++i)
      {
        visit(static_cast<size_t>(j) * this->NX + i);
      }
    }
  }

  double Low[2] = { Infinity, Infinity };
  double Width = 1, Height = 1;
  int NX = 1, NY = 1;
  std::vector<std::int32_t> ExitOffsets, EntryOffsets;
  std::vector<BinnedFace> Exits, Entries;
};

}

#endif
