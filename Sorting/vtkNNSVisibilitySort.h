// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSVisibilitySort
 * @brief   Exact back-to-front order of the convex cells of a grid (Stein, Becker & Max 1994).
 *
 * vtkNNSVisibilitySort orders the 3-D cells of its input for compositing, after the sorting
 * algorithm of C. Stein, B. Becker and N. Max, "Sorting and Hardware Assisted Rendering for
 * Volume Visualization" (1994), section "The Sorting Algorithm": the Newell, Newell and
 * Sancha painter's sort extended from polygons to convex polyhedra.  It needs no cell
 * adjacency from the caller, so grids with cavities, sliding interfaces and several
 * disconnected parts are handled like any other.
 *
 * The cells are tetrahedra, pyramids, wedges, hexahedra, voxels, pentagonal and hexagonal
 * prisms and convex VTK_POLYHEDRON cells; cells of these types that are not convex are
 * sorted by their tetrahedra (GetNumberOfSplitCells()), with one warning.  Other cells (vertices,
 * lines, polygons, higher-order cells), cells whose point ids are out of range, cells with no
 * geometry (NaN or infinite coordinates, zero volume) and polyhedra whose face list is not a closed
 * surface are not returned; one warning per input says how many were skipped and why.
 * (vtkNNSProjectedTetrahedraMapper subdivides higher-order cells into linear ones and sorts
 * those.)
 *
 * The paper sorts in three stages: (1) every vertex is taken to screen space by the whole
 * viewing transformation with a perspective-corrected Z; (2) the cells are roughly sorted
 * by the Z of their rearmost vertex; (3) the rough order is fine tuned by five tests of
 * rising cost (X extents, Y extents, P behind a back-facing face plane of Q, Q in front of
 * a front-facing face plane of P, intersections of the projected edges), moving a failing
 * Q to the head of the list, detecting cycles by tagging and breaking them by drawing
 * first the cell whose nearest vertex is farthest from the eye.  Face planes come from
 * Newell's method through the face centroid, with a per-face tolerance delta for
 * non-planar faces (section "Non-planar Faces").  All of it is done when the input changes
 * except the per-view work.
 *
 * Three methods:
 * - EXACT (default): orders just as correctly as the paper's fine tuning, and scales to
 *   millions of cells.  Cells that share a face are ordered by that face's plane alone.
 *   Where a ray leaves the mesh and enters it again (the outside of a non-convex mesh,
 *   cavities, sliding interfaces), the empty space between is cut once per input into the
 *   convex leaves of a BSP tree of the boundary faces (as in BSP-XMPVO, Comba et al.
 *   1999): each piece of plane between a cell and a leaf, or two leaves, is one more
 *   relation decided by the side of its plane the eye is on, so no pair of boundary cells
 *   is compared per view.  The paper's tests run only where that cannot decide: cells that
 *   overlap, faces that fold over, strongly connected components the leaves close, and
 *   every pair of boundary cells whose projections overlap when the eye is inside the
 *   mesh's bounding box.  A topological order of the resulting "drawn before" relation is
 *   exact, its strongly connected components are the cycles, broken by the paper's rule.
 * - NNS_LIST: the paper's list algorithm as published, O(n^2) pair tests in the worst
 *   case; the reference.
 * - ROUGH: stage 2 only, the paper's "QuickSort only" mode: fast and not always right.
 *
 * Traversal follows vtkVisibilitySort: InitTraversal() sorts (or reuses the last order
 * when neither the input, the camera, the model transform nor this object changed), then
 * GetNextCells() returns the ids in batches of at most MaxCellsReturned until it returns
 * nullptr.  FRONT_TO_BACK traverses the same order from its far end.  Both projections
 * and the model transform are honoured.  After a sort, PrintSelf and the getters below
 * report what it did.
 *
 * @sa vtkVisibilitySort vtkCellCenterDepthSort vtkNNSProjectedTetrahedraMapper
 */

#ifndef vtkNNSVisibilitySort_h
#define vtkNNSVisibilitySort_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkVisibilitySort.h"

#include <memory> // For std::unique_ptr

class vtkDataSet;
class vtkIdTypeArray;

class NNSVOLUMESORTING_EXPORT vtkNNSVisibilitySort : public vtkVisibilitySort
{
public:
  static vtkNNSVisibilitySort* New();
  vtkTypeMacro(vtkNNSVisibilitySort, vtkVisibilitySort);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Sort the input for the current camera and model transform, then hand out the order in
   * batches.  GetNextCells() returns nullptr once every sorted cell has been returned, or
   * at once when InitTraversal() could not sort (no input, no camera).
   */
  void InitTraversal() override;
  vtkIdTypeArray* GetNextCells() override;
  ///@}

  enum Methods
  {
    EXACT = 0,
    NNS_LIST = 1,
    ROUGH = 2
  };

  ///@{
  /**
   * How the cells are ordered: EXACT (default), NNS_LIST (the paper's list algorithm) or
   * ROUGH (rearmost Z only).
   */
  vtkSetClampMacro(Method, int, EXACT, ROUGH);
  vtkGetMacro(Method, int);
  void SetMethodToExact() { this->SetMethod(EXACT); }
  void SetMethodToNNSList() { this->SetMethod(NNS_LIST); }
  void SetMethodToRough() { this->SetMethod(ROUGH); }
  const char* GetMethodAsString();
  ///@}

  ///@{
  /**
   * The least tolerance delta of a face, as a fraction of its cell's diameter, added to
   * the face's own non-planarity (section "Non-planar Faces").  It absorbs round-off on
   * faces that touch.  Default 1e-6.
   */
  vtkSetClampMacro(ToleranceFloor, double, 0.0, 1.0);
  vtkGetMacro(ToleranceFloor, double);
  ///@}

  ///@{
  /**
   * EXACT only: cut the empty space around and inside the mesh into the convex leaves of a
   * BSP tree of its boundary faces, once per input, and order the boundary cells through
   * those leaves (see the class description).  Off, the paper's tests compare every pair of
   * boundary cells whose projections overlap, in every view: an exact order too, slower on
   * non-convex meshes, cheaper to prepare.  Default on.
   */
  vtkSetMacro(UseExteriorSpace, bool);
  vtkGetMacro(UseExteriorSpace, bool);
  vtkBooleanMacro(UseExteriorSpace, bool);
  ///@}

  /**
   * The number of input cells in the last order: the input's cells less those skipped.
   */
  vtkIdType GetNumberOfSortedCells() const;

  /**
   * Cells that are not convex (faces fold over) are sorted by their tetrahedra: the split of
   * vtkNNSProjectedTetrahedraMapper (the star from the cell's smallest-id vertex over the
   * fans of the faces away from it), each tetrahedron ordered on its own.  Such a cell comes
   * back from GetNextCells() once per tetrahedron (less those of no volume);
   * GetLastCellPieces() says which tetrahedron each id of the last batch stands for: -1 for a
   * cell sorted whole, k for the k-th tetrahedron of the split.  The number of such cells in
   * the last sort, and of entries in the order (sorted cells plus extra pieces).
   */
  vtkIdType GetNumberOfSplitCells() const;
  vtkIdType GetNumberOfSortedEntries() const;
  vtkIdTypeArray* GetLastCellPieces();

  /**
   * The number of input cells the last sort skipped (see the class description).
   */
  vtkIdType GetNumberOfSkippedCells() const;

  /**
   * Copy the whole order of the last InitTraversal(), in the traversal Direction, into ids
   * (one component, one tuple per sorted cell; a split cell at the place of its first
   * tetrahedron in that direction).
   */
  void GetSortedCellIds(vtkIdTypeArray* ids) const;

  /**
   * The whole order as GetNextCells() hands it out, every piece of a split cell included:
   * the input ids into ids, the pieces (as GetLastCellPieces()) into pieces.
   */
  void GetSortedEntries(vtkIdTypeArray* ids, vtkIdTypeArray* pieces) const;

  ///@{
  /**
   * Cycles of the last sort: how many were broken, and the input ids of the cells that
   * took part in one (ascending).
   */
  vtkIdType GetNumberOfCyclesBroken() const;
  void GetCycleCellIds(vtkIdTypeArray* ids) const;
  ///@}

  ///@{
  /**
   * Statistics of the last sort.  test is 1 to 5, the paper's tests: how many cell pairs
   * reached the test, and how many it decided.  Test 6 is the viewing ray through the
   * middle of two overlapping projections that settles pairs test 5 leaves open, test 7
   * the EXACT method's exact comparison of silhouettes, test 8 the EXACT method's plane
   * found once per mesh between two cells it compares in every view (it stands in for
   * tests 3 to 5 there; where the two overlap for certain, for every test: they reach it
   * without tests 1 and 2).
   */
  vtkIdType GetNumberOfPairsTested(int test) const;
  vtkIdType GetNumberOfPairsDecided(int test) const;
  ///@}

  ///@{
  /**
   * Statistics of the last sort: cells moved to the head of the list (NNS_LIST), pairs of
   * face neighbours ordered by their shared face, and the cell pairs given to the paper's
   * tests (EXACT).
   */
  vtkIdType GetNumberOfMoves() const;
  vtkIdType GetNumberOfFaceRelations() const;
  vtkIdType GetNumberOfCandidatePairs() const;
  ///@}

  ///@{
  /**
   * Seconds spent by the last sort: preparing the cells (only when the input changed), the
   * screen transform (stage 1), the rough sort (stage 2) and the fine tuning (stage 3, or
   * the whole EXACT ordering).
   */
  double GetPreparationTime() const;
  double GetTransformTime() const;
  double GetRoughSortTime() const;
  double GetFineSortTime() const;
  ///@}

  ///@{
  /**
   * Profile of the last EXACT sort: the phases of its ordering in the order they ran
   * ("shared-faces", "pair-tests", "graph-build", "components", ...) with the seconds each
   * took, and named sizes of what it built ("candidate pairs", "components", ...).  Empty
   * after the other methods.  Each phase is also logged at vtkLogger's TRACE verbosity.
   * Out-of-range indices give nullptr, or 0.
   */
  int GetNumberOfPhases() const;
  const char* GetPhaseName(int phase) const;
  double GetPhaseTime(int phase) const;
  int GetNumberOfCounters() const;
  const char* GetCounterName(int counter) const;
  vtkIdType GetCounterValue(int counter) const;
  ///@}

  /**
   * Bytes held by the sort between frames (prepared cells, per-view data, the order).
   */
  size_t GetMemorySize() const;

#ifndef __VTK_WRAP__
  /**
   * For vtkNNSProjectedTetrahedraMapper, which draws the cells this sort takes: sets the
   * input, prepares its cells now if they are not (as InitTraversal() would: the same
   * warnings, once) and returns what the checks found for each input cell, one byte per
   * cell (0: sorted whole; the other values are private), so that the mapper need not check
   * the cells again.  nullptr when there is nothing to share (a grid too large to sort).
   * Valid until the input changes.
   */
  const unsigned char* GetCellDefects(vtkDataSet* input);
#endif

protected:
  vtkNNSVisibilitySort();
  ~vtkNNSVisibilitySort() override;

  /**
   * True when the order must be computed again for this view.
   */
  bool NeedsSort();

  /**
   * Prepare the input's cells if the input changed since they were: true if it did.
   */
  bool PrepareCells();

  int Method = EXACT;
  double ToleranceFloor = 1e-6;
  bool UseExteriorSpace = true;

private:
  vtkNNSVisibilitySort(const vtkNNSVisibilitySort&) = delete;
  void operator=(const vtkNNSVisibilitySort&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
