// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCellChecks.h
 * @brief  Which cells the sort and the renderer take, and how a cell splits (private).
 *
 * The paper's sort takes convex polyhedra whose faces are close to planar (Stein, Becker &
 * Max 1994, "The Sorting Algorithm", "Non-planar Faces"), and "each polyhedron can then be
 * subdivided into a set of tetrahedra for rendering".  CellChecker decides, one cell at a
 * time, whether a cell is such a polyhedron (CellDefect says why not); SplitCell gives its
 * tetrahedra.  The Rendering module's vtkNNSCellTetrahedra uses both, so that the renderer
 * draws what the sort orders and leaves out the same cells; with them come the pieces of
 * geometry both modules share: the input's points as doubles (ModelPoints), the sign of a
 * tetrahedron (Orientation), Newell's face normal (NewellNormal) and scratch space sized
 * from the cell (ScratchArray).  The only Sorting private header that Rendering includes.
 */

#ifndef vtkNNSCellChecks_h
#define vtkNNSCellChecks_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkIdList.h"              // For vtkNew<vtkIdList>
#include "vtkMath.h"                // For Orientation
#include "vtkNNSCellDefect.h"       // For CellDefect
#include "vtkNNSCellShape.h"        // For CellShape
#include "vtkNNSPolyhedronFaces.h"  // For PolyShape
#include "vtkNew.h"                 // For vtkNew
#include "vtkType.h"                // For vtkIdType, vtkMTimeType

#include <array>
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

/**
 * Newell's method (section "Non-planar Faces"): the area-weighted normal of the polygon of
 * n points (not normalised), and its centroid.
 */
void NewellNormal(const double (*points)[3], int n, double normal[3], double centroid[3]);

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
 * The tetrahedra a cell that cannot be sorted whole (not convex) is sorted and drawn as, and
 * those the checks split a cell into: the star from its smallest-id vertex over the fans of the
 * faces away from it, each face fanned from its own smallest-id vertex, so that two cells sharing a
 * face split it along the same diagonal.  With anyApex (cells that are not convex) the apex is the
 * first vertex by id from which the pieces do not overlap (all turn the same way), the smallest id
 * when there is none.  `checker` must just have checked `cellId` with a result of None or NonConvex
 * (the ids are good); the tetrahedra are appended to `tetrahedra`.
 */
NNSVOLUMESORTING_EXPORT void SplitCell(const CellChecker& checker, vtkDataSet* input,
  vtkIdType cellId, std::vector<std::array<vtkIdType, 4>>& tetrahedra, bool anyApex);

}

#endif
