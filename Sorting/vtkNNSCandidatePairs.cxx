// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCandidatePairs.h"

#include "vtkNNSScreenDepth.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <numeric>

namespace nnsvolume
{
namespace
{

/// The boundary faces of boundary cell c (index `index` in the boundary cells), appended to
/// `faces`.  Returns whether one of them, or the cell, reaches behind the eye.
bool AddBoundaryFaces(const ConvexCells& cells, const ScreenView& view, vtkIdType c,
  std::int32_t index, std::vector<BoundaryFaceBox>& faces)
{
  const ConvexCells::PointId* ids = cells.Points(c);
  const FacePlane* planes = cells.Planes(c);
  bool behind = view.GetExtent(c).BehindEye;
  for (int f = 0; f < cells.NumberOfFaces(c); ++f)
  {
    if (!cells.IsBoundaryFace(c, f))
    {
      continue;
    }
    BoundaryFaceBox face;
    face.Cell = index;
    if (planes[f].Delta >= 0)
    {
      const double facing = view.Facing(planes[f]);
      face.Exit = facing <= 0;
      face.Entry = facing >= 0;
    }
    const int* local;
    const int nv = cells.FaceVertices(c, f, local);
    for (int k = 0; k < nv; ++k)
    {
      face.Add(view.Point(ids[local[k]]));
    }
    behind = behind || face.BehindEye;
    faces.push_back(face);
  }
  return behind;
}

/**
 * Boundary cells.  A ray leaves a cell A through one of its back-facing boundary faces (an
 * exit) and enters a cell B through one of B's front-facing boundary faces (an entry) lying
 * behind the exit (ScreenBins).  A face with a vertex behind the eye has no screen box: its
 * cell is "unboxed", compared with every other boundary cell, and its faces are left out of
 * `faces`.
 */
void CollectBoundaryFaces(const ConvexCells& cells, const ScreenView& view,
  std::vector<BoundaryFaceBox>& faces, std::vector<std::int32_t>& boundaryCells,
  std::vector<std::uint8_t>& isUnboxed, const std::vector<std::int32_t>* only)
{
  const vtkIdType n = only ? static_cast<vtkIdType>(only->size()) : cells.GetNumberOfCells();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType c = only ? (*only)[i] : i;
    if (!cells.IsBoundary(c))
    {
      continue;
    }
    // A cell wholly behind the eye is not seen: any order will do.
    const ConvexCells::PointId* ids = cells.Points(c);
    if (!view.Parallel &&
      std::none_of(
        ids, ids + cells.NumberOfPoints(c), [&](vtkIdType p) { return InFront(view, p); }))
    {
      continue;
    }
    const auto index = static_cast<std::int32_t>(boundaryCells.size());
    boundaryCells.push_back(static_cast<std::int32_t>(c));
    const size_t firstFace = faces.size();
    const bool behind = AddBoundaryFaces(cells, view, c, index, faces);
    isUnboxed.push_back(behind ? 1 : 0);
    if (behind)
    {
      faces.resize(firstFace); // the cell meets everybody anyway
    }
  }
}

/// Every unboxed boundary cell with every other boundary cell (each such pair once).
void AddUnboxedPairs(
  const std::vector<std::uint8_t>& isUnboxed, vtkSMPThreadLocal<std::vector<CellPair>>& pairs)
{
  std::vector<CellPair>& local = pairs.Local();
  const auto count = static_cast<std::int32_t>(isUnboxed.size());
  for (std::int32_t u = 0; u < count; ++u)
  {
    for (std::int32_t b = 0; isUnboxed[u] && b < count; ++b)
    {
      if (b != u && !(isUnboxed[b] && b < u))
      {
        local.emplace_back(std::min(u, b), std::max(u, b));
      }
    }
  }
}

/**
 * The partners of each first cell of the found pairs, gathered by a counting sort into rows
 * (row b: firstOffsets[b] .. firstOffsets[b + 1]).  The thread-local lists are emptied.
 * `facePairs`: how many pairs the lists held.
 */
std::vector<std::int32_t> PartnersByFirst(vtkSMPThreadLocal<std::vector<CellPair>>& found,
  vtkIdType boundaryCount, std::vector<vtkIdType>& firstOffsets, size_t& facePairs)
{
  firstOffsets.assign(boundaryCount + 1, 0);
  facePairs = 0;
  for (const std::vector<CellPair>& local : found)
  {
    facePairs += local.size();
    for (const CellPair& pair : local)
    {
      ++firstOffsets[pair.first + 1];
    }
  }
  std::partial_sum(firstOffsets.begin(), firstOffsets.end(), firstOffsets.begin());
  std::vector<std::int32_t> partners(facePairs);
  std::vector<vtkIdType> fill(firstOffsets.begin(), firstOffsets.end() - 1);
  for (std::vector<CellPair>& local : found)
  {
    for (const CellPair& pair : local)
    {
      partners[fill[pair.first]++] = pair.second;
    }
    std::vector<CellPair>().swap(local);
  }
  return partners;
}

/**
 * Each cell pair once, in (first, second) order and in cell ids: the pairs, in indices into
 * boundaryCells (which is in cell order), are gathered by their first cell (a counting
 * sort), and each cell's few partners sorted and made unique -- cheaper than sorting all
 * face pairs.  The thread-local lists are emptied.  `facePairs`: how many pairs the lists
 * held.
 */
std::vector<CellPair> UniqueCellPairs(vtkSMPThreadLocal<std::vector<CellPair>>& found,
  const std::vector<std::int32_t>& boundaryCells, size_t& facePairs)
{
  const auto boundaryCount = static_cast<vtkIdType>(boundaryCells.size());
  std::vector<vtkIdType> firstOffsets;
  std::vector<std::int32_t> partners =
    PartnersByFirst(found, boundaryCount, firstOffsets, facePairs);
  std::vector<vtkIdType> uniqueOffsets(boundaryCount + 1, 0);
  vtkSMPTools::For(0, boundaryCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        auto first = partners.begin() + firstOffsets[b];
        auto last = partners.begin() + firstOffsets[b + 1];
        std::sort(first, last);
        uniqueOffsets[b + 1] = std::unique(first, last) - first;
      }
    });
  std::partial_sum(uniqueOffsets.begin(), uniqueOffsets.end(), uniqueOffsets.begin());
  std::vector<CellPair> pairs(uniqueOffsets[boundaryCount]);
  vtkSMPTools::For(0, boundaryCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        for (vtkIdType k = uniqueOffsets[b]; k < uniqueOffsets[b + 1]; ++k)
        {
          pairs[k] = CellPair(
            boundaryCells[b], boundaryCells[partners[firstOffsets[b] + k - uniqueOffsets[b]]]);
        }
      }
    });
  return pairs;
}

}

//------------------------------------------------------------------------------
std::vector<CellPair> OverlappingBoundaryPairs(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>* subset, PhaseTimer* timer, PairSearch* search)
{
  auto mark = [timer](const char* phase)
  {
    if (timer)
    {
      timer->Mark(phase);
    }
  };
  std::vector<BoundaryFaceBox> faces;
  std::vector<std::int32_t> boundaryCells;
  std::vector<std::uint8_t> isUnboxed;
  CollectBoundaryFaces(cells, view, faces, boundaryCells, isUnboxed, subset);
  mark("boundary-faces");
  vtkSMPThreadLocal<std::vector<CellPair>> found;
  const size_t boundaryFaces = faces.size();
  if (!faces.empty())
  {
    const ScreenBins bins(faces);
    std::vector<BoundaryFaceBox>().swap(faces);
    mark("binning");
    bins.FindPairs(found);
  }
  AddUnboxedPairs(isUnboxed, found);
  mark("face-pairs");
  size_t facePairs = 0;
  std::vector<CellPair> pairs = UniqueCellPairs(found, boundaryCells, facePairs);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                [&cells](const CellPair& p) { return cells.AreFaceNeighbours(p.first, p.second); }),
    pairs.end());
  mark("cell-pairs");
  if (search)
  {
    *search = { boundaryCells.size(), boundaryFaces, facePairs };
  }
  return pairs;
}

}
