// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCellTetrahedra.h
 * @brief  Each convex cell split into tetrahedra, drawn back to front among themselves (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": the polyhedra are sorted whole and
 * "each polyhedron can then be subdivided into a set of tetrahedra for rendering".  A convex
 * cell is split as vtkDataSetTriangleFilter splits it (vtkOrderedTriangulator over its points
 * and point ids, with its templates; a polyhedron by its own triangulation), so that where
 * its faces are not planar it is the solid, and carries the scalar field, of the tetrahedra
 * ParaView's "Volume" draws.  A cell that is not convex is split as the sort splits it
 * (SplitCell: the star from its vertex of smallest point id), since the sort orders those
 * tetrahedra one by one.  The pieces of one cell meet face to face, so their order for a view
 * follows from the faces they share.
 *
 * Not part of the public API.
 */

#ifndef vtkNNSCellTetrahedra_h
#define vtkNNSCellTetrahedra_h

#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataSet;

namespace nnsvolume
{

class CellTetrahedra
{
public:
  /// Split every cell of input that the sort takes (CellChecker: those it sorts whole and
  /// those it sorts by their tetrahedra, SplitCell); others get no tetrahedra.  `defects`,
  /// when given, is what vtkNNSVisibilitySort's checks found (GetCellDefects()): the cells'
  /// geometry is not checked again.
  void Build(vtkDataSet* input, const unsigned char* defects = nullptr);

  /// The cells left out by the last Build, in words ("2 not linear 3-D cells, ..."), or "".
  const std::string& GetSkipReason() const { return this->SkipReason; }

  vtkIdType GetNumberOfTetrahedra() const
  {
    return static_cast<vtkIdType>(this->Tetrahedra.size());
  }
  /// The tetrahedra of input cell c are [First(c), First(c + 1)).
  vtkIdType First(vtkIdType c) const { return this->Offsets[c]; }
  const std::array<vtkIdType, 4>& Tetrahedron(vtkIdType t) const { return this->Tetrahedra[t]; }

  /**
   * The tetrahedra of cell c back to front for an eye at `eye` (perspective) or looking
   * along `direction` (parallel), model coordinates; `points` holds 3 doubles per point.
   */
  void Order(vtkIdType c, const double* points, bool parallel, const double eye[3],
    const double direction[3], std::vector<vtkIdType>& order) const;

  /**
   * As Order() for piece -1 (a cell the sort took whole); for piece k >= 0 (the sort ordered
   * the cell's tetrahedra one by one: vtkNNSVisibilitySort::GetLastCellPieces()) its k-th
   * tetrahedron alone.
   */
  void OrderPiece(vtkIdType c, vtkIdType piece, const double* points, bool parallel,
    const double eye[3], const double direction[3], std::vector<vtkIdType>& order) const;

  /// The largest edge length of any tetrahedron (for the opacity tables' ranges).
  double GetMaximumEdgeLength() const { return this->MaximumEdgeLength; }
  /// The bounds of the tetrahedra's points (uninitialized, as vtkMath's, when there are none).
  void GetBounds(double bounds[6]) const { std::copy(this->Bounds, this->Bounds + 6, bounds); }

private:
  std::string SkipReason;
  std::vector<vtkIdType> Offsets;
  std::vector<std::array<vtkIdType, 4>> Tetrahedra;
  // Faces shared by two tetrahedra of one cell, for ordering them.
  struct InnerFace
  {
    std::int32_t First, Second; // tetrahedra (global indices)
    vtkIdType Face[3];          // the shared face's points
    vtkIdType Apex;             // First's vertex off the face
  };
  std::vector<vtkIdType> InnerOffsets; // per cell
  std::vector<InnerFace> InnerFaces;
  double MaximumEdgeLength = 0;
  double Bounds[6] = { 1, -1, 1, -1, 1, -1 };
};

}

#endif
