// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSConvexCells.h
 * @brief  The sort's view-independent data: the cells as convex polyhedra (private).
 *
 * Built when the input changes, not each frame (Stein, Becker & Max 1994, "The Sorting
 * Algorithm": "This pre-processing is all performed while reading in the meshed
 * topology").  For every linear 3-D cell it keeps the vertices and the faces; for the
 * faces it finds which ones two cells share (the same vertex ids), so that the exact
 * sort can order face neighbours by the shared face alone, and it computes, for the cells
 * that need them, each face's outward plane by Newell's method through the face centroid
 * with the per-face tolerance delta of section "Non-planar Faces".
 *
 * Not part of the public API.  Exported are only the cell checks and the split
 * (CellShape, CellChecker, SplitCell, DescribeDefects), which the Rendering module's
 * vtkNNSCellTetrahedra uses too; the unit tests compile this file in (Testing/CMakeLists.txt).
 */

#ifndef vtkNNSConvexCells_h
#define vtkNNSConvexCells_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkIdList.h"              // For vtkNew<vtkIdList>
#include "vtkMath.h"                // For Orientation
#include "vtkNew.h"                 // For vtkNew
#include "vtkType.h"
#include "vtkVersionMacros.h" // For VTK_MAJOR_VERSION, VTK_MINOR_VERSION

// Polyhedron faces are kept in vtkCellArrays since VTK 9.4 (PolyhedronFaceStream).
#if VTK_MAJOR_VERSION > 9 || (VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION >= 4)
#define NNSVOLUME_VTK_CELL_ARRAY_FACES 1
#else
#define NNSVOLUME_VTK_CELL_ARRAY_FACES 0
#endif

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkUnstructuredGrid;

namespace nnsvolume
{

/// Six times the signed volume of tetrahedron (a, b, c, d): which side of plane (a, b, c)
/// point d is on.
inline double Orientation(const double* a, const double* b, const double* c, const double* d)
{
  double u[3], v[3], w[3], vw[3];
  vtkMath::Subtract(b, a, u);
  vtkMath::Subtract(c, a, v);
  vtkMath::Subtract(d, a, w);
  vtkMath::Cross(v, w, vw);
  return vtkMath::Dot(u, vw);
}

/// The one infinity of the sort's code (the Z of points on or behind the eye plane, empty
/// extents).
constexpr double Infinity = std::numeric_limits<double>::infinity();

/**
 * A data set's points as 3 doubles each, for the sort and the renderer: the data set's own
 * array when its points are doubles (read in place), else a copy, made again only when the
 * points change.
 */
class NNSVOLUMESORTING_EXPORT ModelPoints
{
public:
  /// Read the input's points; the pointer is valid until the input's points change.
  const double* Read(vtkDataSet* input);
  const double* Get() const { return this->Data; }
  /// Bytes of the copy (0 when the points are read in place).
  size_t GetCopySize() const { return this->Copy.capacity() * sizeof(double); }

private:
  const double* Data = nullptr;
  std::vector<double> Copy;
  vtkDataArray* CopiedPoints = nullptr; // what Copy was made of, and when
  vtkMTimeType CopiedTime = 0;
};

/// The face and edge tables of a linear 3-D cell, in local vertex indices.
struct NNSVOLUMESORTING_EXPORT CellShape
{
  int NumberOfPoints = 0;
  int NumberOfFaces = 0;
  const int* FaceOffsets = nullptr; // NumberOfFaces + 1 offsets into FaceVertices
  const int* FaceVertices = nullptr;
  int NumberOfEdges = 0;
  const int* Edges = nullptr; // 2 per edge

  /// The shape of a fixed-topology VTK cell type, or nullptr (polyhedra, other cells).
  static const CellShape* ForType(int cellType);
};

/// An outward face plane n.x + d = 0 (|n| = 1, model coordinates) and its tolerance.
struct FacePlane
{
  double N[3];
  double D;
  double Delta; // the paper's delta: largest vertex distance from the plane, plus the floor
};

/// A face two cells share: the face's plane separates them exactly.
struct SharedFace
{
  std::int32_t A;       // cell index of one side
  std::int32_t B;       // cell index of the other side, above A
  std::uint8_t FaceOfA; // local face index in A
  std::uint8_t FaceOfB; // local face index in B
  std::int8_t Sign;     // +1 when the Newell normal of A's vertex order points out of A
};

/// A polyhedron's face and edge lists, in local vertex indices; faces consistently oriented.
struct PolyShape
{
  std::vector<int> FaceOffsets;
  std::vector<int> FaceVertices;
  std::vector<int> Edges;
  std::vector<vtkIdType> Stream; // the face stream as the grid gives it (PolyhedronFaceStream)
};

/**
 * The face stream of polyhedron `cellId` in VTK's legacy layout -- the number of faces, then
 * for each face its number of points and its point ids -- read only inside the grid's face
 * arrays, from either form VTK has kept them in (one id array before VTK 9.4, two cell
 * arrays since).  False, with an empty stream, when the cell has no stream or its stream
 * runs out of the arrays.
 */
bool PolyhedronFaceStream(
  vtkUnstructuredGrid* grid, vtkIdType cellId, std::vector<vtkIdType>& stream);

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

/**
 * The check of one cell that decides whether the sort (and so the renderer) takes it: the
 * ids before any point is read through them, the polyhedron's faces, then the geometry:
 * the cell is split into fan tetrahedra (cell centroid, face centroid, face edge), which all
 * have the same orientation for a convex cell.  Shared by the sort and the renderer, so that
 * both leave out the same cells.
 */
class NNSVOLUMESORTING_EXPORT CellChecker
{
public:
  explicit CellChecker(vtkDataSet* input);
  /// The checks in order; without geometry, only those before the points are read (the ids,
  /// the polyhedron's faces), for a cell whose geometry was checked already.
  CellDefect Check(vtkIdType cellId, bool geometry = true);

  // After Check: the cell's shape (nullptr for a polyhedron, whose faces are in Poly), its
  // point ids, and (when it passed) the largest face non-planarity over the cell's size.
  const CellShape* Shape = nullptr;
  vtkIdType NumberOfPoints = 0;
  const vtkIdType* PointIds = nullptr;
  PolyShape Poly;
  double Warp = 0;

private:
  vtkDataSet* Input;
  vtkUnstructuredGrid* Grid;
  vtkIdType NumberOfInputPoints;
  vtkNew<vtkIdList> IdList;
  std::vector<std::array<double, 3>> Points;
};

/**
 * The tetrahedra a cell is drawn as (vtkNNSCellTetrahedra) and, where it cannot be sorted
 * whole, sorted as: the star from its smallest-id vertex over the fans of the faces away
 * from it, each face fanned from its own smallest-id vertex, so that two cells sharing a face
 * split it along the same diagonal.  With anyApex (cells that are not convex) the apex is
 * the first vertex by id from which the pieces do not overlap (all turn the same way), the
 * smallest id when there is none.  `checker` must just have checked `cellId` with a result
 * of None or NonConvex (the ids are good); the tetrahedra are appended to `tetrahedra`.
 */
NNSVOLUMESORTING_EXPORT void SplitCell(const CellChecker& checker, vtkDataSet* input,
  vtkIdType cellId, std::vector<std::array<vtkIdType, 4>>& tetrahedra, bool anyApex);

/// Cells with a face off its plane by more than this fraction of the cell's size are
/// reported (their order may be approximate).
constexpr double WarpLimit = 0.05;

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
   */
  bool SharedFaceNormal(
    const SharedFace& s, const double* model, double normal[3], double centroid[3]) const;

  /**
   * Compute the outward face planes of the cells that need them: every cell when
   * allCells, else the cells on a boundary (a face no other cell shares).  deltaFloor is
   * the least tolerance, as a fraction of each cell's diameter.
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

  /// Bytes held, for the memory benchmark.
  size_t GetMemorySize() const;

private:
  /// Renumber the cells along a space-filling curve through their centres, so that cells
  /// near each other in space are near each other in memory: the exact sort's walks go
  /// from cell to neighbouring cell, and meshes often come numbered in no spatial order
  /// (gmsh's are close to random).  The order then leaves cell indices at InputId().
  void OrderSpatially(vtkDataSet* input);
  /// The mean of cell c's points.
  void Centre(vtkDataSet* input, vtkIdType c, double centre[3]) const;
  /// A shared face's Sign: +1 when the Newell normal of A's vertex order points out of A
  /// (A's centre behind the face's plane, B's in front), -1 the other way, 0 when the plane
  /// does not separate the two centres (a cell folded over the other) or has no area.
  std::int8_t OrientFace(vtkDataSet* input, const SharedFace& face) const;
  void FindSharedFaces(vtkDataSet* input);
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

/**
 * Scratch space for n elements of a cell (its points, a face's vertices, a projected
 * outline): on the stack up to N, on the heap beyond, so that a cell of any size fits and
 * the common small cell costs no allocation.
 */
template <typename T, int N>
class ScratchArray
{
public:
  explicit ScratchArray(int n)
  {
    if (n > N)
    {
      this->Heap.resize(n);
      this->Data = this->Heap.data();
    }
  }
  ScratchArray(const ScratchArray&) = delete;
  ScratchArray& operator=(const ScratchArray&) = delete;
  T* data() { return this->Data; }
  T& operator[](int i) { return this->Data[i]; }

private:
  T Stack[N];
  std::vector<T> Heap;
  T* Data = this->Stack;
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

/**
 * Newell's method (section "Non-planar Faces"): the area-weighted normal of the polygon of
 * n points (not normalised), and its centroid.
 */
void NewellNormal(const double (*points)[3], int n, double normal[3], double centroid[3]);

}

#endif
