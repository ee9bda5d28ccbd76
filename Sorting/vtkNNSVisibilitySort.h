// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSVisibilitySort
 * @brief   Back-to-front order of the convex polyhedral cells of a grid (Stein, Becker & Max 1994).
 *
 * vtkNNSVisibilitySort orders the 3-D cells of its input for compositing, after the sorting
 * algorithm of C. Stein, B. Becker and N. Max, "Sorting and Hardware Assisted Rendering for
 * Volume Visualization" (1994), section "The Sorting Algorithm": the Newell, Newell and
 * Sancha painter's sort extended from polygons to convex polyhedra.  It needs no cell
 * adjacency, so grids with cavities, sliding interfaces and several disconnected parts are
 * handled like any other.
 *
 * The paper sorts in three stages:
 *  1. every vertex is taken to screen space by the full viewing transformation (model
 *     transform, view, projection) with a perspective-corrected Z;
 *  2. the cells are roughly sorted by the Z of their rearmost vertex;
 *  3. the rough order is fine tuned by the paper's five tests.
 * This class implements stages 1 and 2.  In the paper's screen space the eye looks down
 * the Z axis; here Z is OpenGL's normalised device depth (larger is farther), which orders
 * every point in front of the eye exactly as the paper's perspective-corrected Z does.  A
 * vertex behind the eye is nearer than every vertex in front of it.
 *
 * Cells that are not 3-D (vertices, lines, polygons) and cells whose point ids are out of
 * range are not returned; one warning per input says how many were skipped.
 *
 * Traversal follows vtkVisibilitySort: InitTraversal() sorts (or reuses the last order
 * when neither the input, the camera, the model transform nor this object changed), then
 * GetNextCells() returns the ids in batches of at most MaxCellsReturned until it returns
 * nullptr.  FRONT_TO_BACK traverses the same order from its far end.
 *
 * @sa vtkVisibilitySort vtkCellCenterDepthSort vtkNNSProjectedTetrahedraMapper
 */

#ifndef vtkNNSVisibilitySort_h
#define vtkNNSVisibilitySort_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkVisibilitySort.h"

#include <memory> // For std::unique_ptr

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

  /**
   * The number of cells in the last order: the 3-D cells of the input with valid point ids.
   */
  vtkIdType GetNumberOfSortedCells() const;

  /**
   * The number of input cells the last sort skipped (not 3-D, or point ids out of range).
   */
  vtkIdType GetNumberOfSkippedCells() const;

  /**
   * Copy the whole order of the last InitTraversal(), in the traversal Direction, into ids
   * (one component, one tuple per sorted cell).
   */
  void GetSortedCellIds(vtkIdTypeArray* ids) const;

protected:
  vtkNNSVisibilitySort();
  ~vtkNNSVisibilitySort() override;

  /**
   * Collect the cells to sort and their points.  Runs when the input changes, not each
   * frame.  Returns false when there is nothing that can be sorted.
   */
  bool PrepareCells();

  /**
   * Stage 1 of the paper: take every point to screen space with perspective-corrected Z.
   */
  void TransformPoints();

  /**
   * Stage 2 of the paper: order the cells by the Z of their rearmost vertex, farthest first.
   */
  void RoughSort();

  /**
   * True when the order must be computed again for this view.
   */
  bool NeedsSort();

private:
  vtkNNSVisibilitySort(const vtkNNSVisibilitySort&) = delete;
  void operator=(const vtkNNSVisibilitySort&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
