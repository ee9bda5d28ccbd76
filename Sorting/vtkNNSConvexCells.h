// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSConvexCells.h
 * @brief  The sort's view-independent data: the cells as convex polyhedra (private).
 *
 * Built when the input changes, not each frame (Stein, Becker & Max 1994, "The Sorting
 * Algorithm": "This pre-processing is all performed while reading in the meshed
 * topology").  ConvexCells::Build keeps, for every input cell that CellChecker takes
 * (vtkNNSCellChecks.h), its vertices and its faces (a non-convex cell as its tetrahedra),
 * renumbers the cells along a space-filling curve (vtkNNSSpatialOrder.h) and finds the faces
 * two cells share (vtkNNSSharedFaces.h), so that the exact sort can order face neighbours by
 * the shared face alone; ComputePlanes then gives the cells that need them their outward
 * face planes with the per-face tolerance delta of section "Non-planar Faces"
 * (vtkNNSFacePlanes.h).  Each stage's code is in the file named after it.
 *
 * Not part of the public API: the module's library and the unit tests link it from the
 * module's object library (Sorting/CMakeLists.txt).
 */

#ifndef vtkNNSConvexCells_h
#define vtkNNSConvexCells_h

#include "vtkNNSCellChecks.h"  // For CellChecker, CellShape, PolyShape, the cell geometry
#include "vtkNNSFacePlanes.h"  // For FacePlane
#include "vtkNNSSharedFaces.h" // For SharedFace
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

class vtkDataSet;

namespace nnsvolume
{

/// The one infinity of the sort's code (the Z of points on or behind the eye plane, empty
/// extents).
constexpr double Infinity = std::numeric_limits<double>::infinity();

/// Cells with a face off its plane by more than this fraction of the cell's size are still
/// sorted whole (section "Non-planar Faces": delta grows with the deviation), but reported:
/// their order may be approximate.
constexpr double WarpLimit = 0.05;

/**
 * The sortable cells of a data set, as convex polyhedra: each cell's points, faces and
 * edges, which faces it shares with which cell, and (after ComputePlanes) its face planes.
 * Cells are numbered along a space-filling curve (InputId() gives a cell's input id).
 */
class ConvexCells
{
public:
  /**
   * Gather the sortable cells of input.  Cells that are not linear 3-D cells, that have
   * point ids out of range (checked before any point is read), (polyhedra) a face list
   * that is not a closed, orientable surface over the cell's points, NaN or infinite
   * coordinates, coordinates beyond 1e100, zero volume, or faces that fold over (not
   * convex: a bow-tie face, a twisted cell) are skipped and counted, each kind with its
   * reason in GetSkipReason().  Returns the number of cells kept.
   */
  vtkIdType Build(vtkDataSet* input);

  /**
   * The outward normal (not normalised) and the centroid of shared face s, from the
   * points `model` (3 doubles per input point).  Returns false for a face of no area.
   * (vtkNNSFacePlanes.cxx)
   */
  bool SharedFaceNormal(
    const SharedFace& s, const double* model, double normal[3], double centroid[3]) const;

  /**
   * Compute the outward face planes of the cells that need them: every cell when
   * allCells, else the cells on a boundary (a face no other cell shares).  deltaFloor is
   * the least tolerance, as a fraction of each cell's diameter.  (vtkNNSFacePlanes.cxx)
   */
  void ComputePlanes(vtkDataSet* input, bool allCells, double deltaFloor);

  vtkIdType GetNumberOfCells() const { return static_cast<vtkIdType>(this->CellIds.size()); }
  /// What CellChecker found for each input cell (a CellDefect each), empty before Build.
  const std::vector<std::uint8_t>& GetDefects() const { return this->Defects; }
  vtkIdType GetNumberOfSkipped() const { return this->NumberOfSkipped; }
  const std::string& GetSkipReason() const { return this->SkipReason; }

  /// The input id of cell c.
  vtkIdType InputId(vtkIdType c) const { return this->CellIds[c]; }
  /// Point ids are kept in 32 bits (Build refuses grids of more than 2^31 - 1 points or
  /// cells): 16 bytes a tetrahedron less than vtkIdType.
  using PointId = std::int32_t;
  int NumberOfPoints(vtkIdType c) const
  {
    return static_cast<int>(this->PointOffsets[c + 1] - this->PointOffsets[c]);
  }
  const PointId* Points(vtkIdType c) const { return this->PointIds.data() + this->PointOffsets[c]; }

  int NumberOfFaces(vtkIdType c) const
  {
    const CellShape* shape = this->Shape(c);
    return shape ? shape->NumberOfFaces
                 : static_cast<int>(this->PolyShapes[this->PolyIndex[c]].FaceOffsets.size()) - 1;
  }
  /// Local vertex indices of face f of cell c; returns the count.  (Inline: the sort's
  /// per-frame pass over the shared faces calls it for each.)
  int FaceVertices(vtkIdType c, int f, const int*& vertices) const
  {
    const CellShape* shape = this->Shape(c);
    if (shape)
    {
      vertices = shape->FaceVertices + shape->FaceOffsets[f];
      return shape->FaceOffsets[f + 1] - shape->FaceOffsets[f];
    }
    const PolyShape& poly = this->PolyShapes[this->PolyIndex[c]];
    vertices = poly.FaceVertices.data() + poly.FaceOffsets[f];
    return poly.FaceOffsets[f + 1] - poly.FaceOffsets[f];
  }
  int NumberOfEdges(vtkIdType c) const;
  /// Local vertex indices (2) of edge e of cell c.
  const int* Edge(vtkIdType c, int e) const;

  bool IsBoundary(vtkIdType c) const { return this->Boundary[c] != 0; }
  /// Is face f of cell c on a boundary (shared by no other cell)?  Bit 7 stands for the
  /// faces from the eighth on, so a polyhedron's extra faces count as boundary faces.
  bool IsBoundaryFace(vtkIdType c, int f) const
  {
    return (this->Boundary[c] >> std::min(f, 7)) & 1;
  }
  const std::vector<std::uint8_t>& GetBoundaryFlags() const { return this->Boundary; }
  /// The shared faces, by A then FaceOfA.
  const std::vector<SharedFace>& GetSharedFaces() const { return this->SharedFaces; }
  /// Per shared face (in GetSharedFaces()' order), its plane in floats, n.x + d with the unit
  /// normal n pointing out of A (positive on B's side): a triangle's own, another face's
  /// Newell normal through its centroid (SharedFaceNormal(), the plane that orders its two
  /// cells).  For the sort's per-view pass, which then reads 16 bytes in order instead of the
  /// face's scattered points.  Not numbers where that plane is not good to a float's
  /// precision: a triangle so thin that the sine of its angle at the first vertex is below
  /// 1e-4, a plane passing within 1e-4 |a|_1 of the origin (a: the first vertex, or the
  /// centroid), a face of no area.  Made by ComputePlanes().
  const std::vector<std::array<float, 4>>& GetSharedPlanes() const { return this->SharedPlanes; }
  /// Do cells a and b have a shared face (one oriented, in GetSharedFaces())?
  /// (vtkNNSSharedFaces.cxx)
  bool AreFaceNeighbours(std::int32_t a, std::int32_t b) const;
  /// The pairs of cells with a face in common that could not be oriented (no area, or both
  /// cells on one side of it: a cell folded over its neighbour): their relation is left to
  /// the pair tests.
  const std::vector<std::pair<std::int32_t, std::int32_t>>& GetFoldedPairs() const
  {
    return this->FoldedPairs;
  }

  bool HasPlanes(vtkIdType c) const { return this->PlaneOffsets[c] >= 0; }
  /// Index of cell c's first plane among all cells' planes (HasPlanes(c) must hold).
  vtkIdType PlaneIndex(vtkIdType c) const { return this->PlaneOffsets[c]; }
  vtkIdType GetNumberOfPlanes() const { return static_cast<vtkIdType>(this->PlaneStore.size()); }
  /// The planes of cell c, NumberOfFaces(c) of them (HasPlanes(c) must hold).
  const FacePlane* Planes(vtkIdType c) const
  {
    return this->PlaneStore.data() + this->PlaneOffsets[c];
  }

  /// Cells sorted by their tetrahedra (SplitCell) instead of whole: those not convex (faces
  /// fold over).  Cells kept whole although a face is far from planar (off its plane by more
  /// than WarpLimit of the cell's size), and the largest such deviation over the cell's size.
  vtkIdType GetNumberOfNonConvex() const { return this->NumberOfNonConvex; }
  vtkIdType GetNumberOfWarped() const { return this->NumberOfWarped; }
  /// Quadrilaterals split along different diagonals on their two sides, matched as shared.
  vtkIdType GetNumberOfSplitQuadrilaterals() const { return this->NumberOfSplitQuadrilaterals; }
  double GetLargestWarp() const { return this->LargestWarp; }
  /// The input cells kept, whole or split (GetNumberOfCells() counts each piece).
  vtkIdType GetNumberOfInputCells() const { return this->NumberOfInputCells; }
  /// -1 when cell c is an input cell whole, else k: the k-th tetrahedron of its SplitCell.
  int Piece(vtkIdType c) const { return this->Pieces.empty() ? -1 : this->Pieces[c]; }

  /// The mean of cell c's points, from the model points (3 doubles a point).
  void Centre(const double* model, vtkIdType c, double centre[3]) const;
  /// The mean of cell c's points, read from the input.
  void Centre(vtkDataSet* input, vtkIdType c, double centre[3]) const;

  /// Bytes held, for the memory benchmark.
  size_t GetMemorySize() const;

private:
  /// Cell cellId, not convex, as the tetrahedra of its SplitCell that have a volume (the
  /// checker has just checked it); false when none has.
  bool AddTetrahedra(const CellChecker& checker, vtkDataSet* input, vtkIdType cellId,
    std::vector<std::array<vtkIdType, 4>>& tetrahedra);
  /// Renumber the cells in their SpatialOrder (vtkNNSSpatialOrder.h), so that cells near
  /// each other in space are near each other in memory.  The order then leaves cell indices
  /// at InputId().
  void OrderSpatially(vtkDataSet* input);

  // The shared faces (vtkNNSSharedFaces.cxx): matched by their vertex ids, oriented, and
  // the boundary faces marked.
  void FindSharedFaces(vtkDataSet* input);
  /// Each pair of cells on one face into SharedFaces (not yet oriented); the faces of one
  /// cell, or of cells that do not pair, marked in Boundary.
  void MatchFaces();
  /// Orient SharedFaces; returns those that order their two cells.  The pairs of the others
  /// go to FoldedPairs, and their faces to Boundary unless another cell orders them.
  std::vector<SharedFace> OrientSharedFaces(vtkDataSet* input);
  /// Quadrilaterals that the cells on their two sides split into triangles along different
  /// diagonals (vtkDataSetTriangleFilter does this to neighbouring hexahedra): their
  /// triangles stop being boundary faces, and each cell of one side is ordered against each
  /// of the other by its triangle's plane, as across a warped shared face.
  void MatchSplitQuadrilaterals(vtkDataSet* input, std::vector<SharedFace>& shared);

  std::vector<std::int32_t> CellIds;
  std::vector<vtkIdType> PointOffsets;
  std::vector<PointId> PointIds;
  // Per cell an index into ShapeTable (1 byte, not an 8-byte pointer); 0 for polyhedra.
  std::vector<std::uint8_t> Shapes;
  const CellShape* ShapeTable[8] = {};
  const CellShape* Shape(vtkIdType c) const { return this->ShapeTable[this->Shapes[c]]; }
  // Polyhedra: per cell an index into PolyShapes, -1 for other cells.
  std::vector<std::int32_t> PolyIndex;
  std::vector<PolyShape> PolyShapes;

  std::vector<std::uint8_t> Boundary; // per cell: bit f set when face f is a boundary face
  std::vector<SharedFace> SharedFaces;
  std::vector<std::array<float, 4>> SharedPlanes;
  std::vector<std::pair<std::int32_t, std::int32_t>> FoldedPairs;
  std::vector<vtkIdType> PlaneOffsets;
  std::vector<FacePlane> PlaneStore;

  // Per cell its piece (Piece()); empty while no cell is split.
  std::vector<std::int32_t> Pieces;
  void AddCell(vtkIdType cellId, const CellShape* shape, const vtkIdType* pts, vtkIdType npts,
    PolyShape* poly, int piece);

  std::vector<std::uint8_t> Defects; // per input cell
  vtkIdType NumberOfSkipped = 0;
  std::string SkipReason;
  vtkIdType NumberOfInputCells = 0;
  vtkIdType NumberOfNonConvex = 0;
  vtkIdType NumberOfWarped = 0;
  vtkIdType NumberOfSplitQuadrilaterals = 0;
  double LargestWarp = 0;
};

}

#endif
