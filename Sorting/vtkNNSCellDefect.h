// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCellDefect.h
 * @brief  Why a cell cannot be sorted, and the counts of such cells in words (private).
 *
 * The paper's sort takes convex polyhedra with nearly planar faces (Stein, Becker & Max
 * 1994, "The Sorting Algorithm", "Non-planar Faces"); CellChecker (vtkNNSCellChecks.h) says
 * for each input cell which of these reasons, if any, keeps it out of the sort and the
 * renderer, and ConvexCells reports the counts.
 */

#ifndef vtkNNSCellDefect_h
#define vtkNNSCellDefect_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkType.h"                // For vtkIdType

#include <string>

namespace nnsvolume
{

/// Why a cell cannot be sorted (None: it can), in the order the checks are made.
enum class CellDefect
{
  None,
  NotLinear3D, // not a linear 3-D cell (2-D cells, lines, vertices, higher-order cells)
  BadIds,      // point ids out of range, or the wrong number of them
  BadFaces,    // a polyhedron whose faces are not a closed, orientable surface of its points
  TooLarge,    // a polyhedron of more than 254 faces or with a face of more than 255 vertices
  NonFinite,   // a NaN or infinite coordinate
  OutOfRange,  // coordinates beyond 1e100, or a cell smaller than 1e-100 across
  ZeroVolume,  // repeated points, all points coplanar
  NonConvex,   // faces that fold over: a bow-tie face, a twisted cell
  Count
};

/// "2 with NaN or infinite coordinates, 1 of zero volume": counts (by CellDefect) in words.
NNSVOLUMESORTING_EXPORT std::string DescribeDefects(
  const vtkIdType counts[static_cast<int>(CellDefect::Count)]);

}

#endif
