// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSSharedFaces.h
 * @brief  The faces two cells share, which order the two by their plane alone (private).
 *
 * The paper's sort finds a separating plane for each pair of polyhedra it compares (Stein,
 * Becker & Max 1994, "The Sorting Algorithm"); for two cells on one face that plane is the
 * face's own, known when the mesh is read.  ConvexCells::FindSharedFaces
 * (vtkNNSSharedFaces.cxx) matches the faces by their vertex ids, orients each once (which
 * side is which cell), marks the rest as boundary faces, and matches the quadrilaterals that
 * the cells on their two sides split along different diagonals.
 */

#ifndef vtkNNSSharedFaces_h
#define vtkNNSSharedFaces_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nnsvolume
{

/// A face two cells share: the face's plane separates them exactly.
struct SharedFace
{
  std::int32_t A;       // cell index of one side
  std::int32_t B;       // cell index of the other side, above A
  std::uint8_t FaceOfA; // local face index in A
  std::uint8_t FaceOfB; // local face index in B
  std::int8_t Sign;     // +1 when the Newell normal of A's vertex order points out of A
};

/**
 * For records sorted by their edge (members Low and High, the edge's two point ids) first:
 * visit(a, b) for each two records a < b (indices) on one edge -- the faces around it.
 */
template <typename Record, typename Visit>
void ForEachPairOnAnEdge(const std::vector<Record>& records, Visit&& visit)
{
  for (size_t i = 0; i < records.size();)
  {
    size_t j = i + 1;
    while (
      j < records.size() && records[j].Low == records[i].Low && records[j].High == records[i].High)
    {
      ++j;
    }
    for (size_t a = i; a < j; ++a)
    {
      for (size_t b = a + 1; b < j; ++b)
      {
        visit(a, b);
      }
    }
    i = j;
  }
}

}

#endif
