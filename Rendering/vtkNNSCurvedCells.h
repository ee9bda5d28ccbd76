// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCurvedCells.h
 * @brief  Curved (non-linear) 3-D cells subdivided into linear cells within a tolerance
 * (private).
 *
 * The paper sorts polyhedra with planar faces (Stein, Becker & Max 1994, "The Sorting
 * Algorithm"); the quadratic, Lagrange and Bézier cells that finite-element codes write have
 * curved edges and faces and a scalar that is not linear inside.  Each such cell is replaced by
 * linear cells of its own family on a regular lattice of its parametric domain, n divisions per
 * edge (vtkNNSLatticeDomain.h: hexahedra for hexahedra, wedges for wedges, tetrahedra by
 * Freudenthal's subdivision, pyramids as collapsed cubes), each lattice point placed by the
 * cell's isoparametric map (its interpolation functions) and carrying every point array
 * interpolated there.  A cell needs the first n of 1, 2, 3, 4, 6 and MaximumLevel at which, at
 * every point of the twice finer lattice, the map and the scalar are within `tolerance` times
 * the cell's size (the diagonal of its nodes' bounding box) and times the scalar's range of the
 * linear interpolation between the lattice points around it, as vtkTessellatorFilter bounds
 * its chord and field errors.  Every cell is cut at the n the finest of them needs: cells of
 * different n would not meet face to face, and the sort would see their seams as boundary.
 * The pieces are then sorted exactly and split as every linear cell is.
 *
 * A lattice point on an edge or face is named by the weights the cell's corners give it, which
 * depend on that edge or face alone: two cells that share a face make the same points on it,
 * and their pieces, split by point ids (CellTetrahedra), cut it the same way.
 *
 * A cell whose map folds (turns some of its pieces inside out and not others: the Jacobian's
 * determinant changes sign)
 * is drawn as its pieces are, and counted (GetNumberOfFoldedCells).  A cell with the wrong
 * number of points for its type or order, with no HigherOrderDegrees where its point count does
 * not give its order, with point ids out of range or NaN or infinite nodes, or of a type this
 * VTK cannot evaluate, is left out and counted in GetSkipReason().
 *
 * Not part of the public API.
 */

#ifndef vtkNNSCurvedCells_h
#define vtkNNSCurvedCells_h

#include "vtkSmartPointer.h"     // For vtkSmartPointer
#include "vtkType.h"             // For vtkIdType
#include "vtkUnstructuredGrid.h" // For the output

#include <string>

class vtkDataArray;
class vtkUnstructuredGridBase;

namespace nnsvolume
{

class CurvedCells
{
public:
  /// The finest lattice: 8 divisions per edge, 512 pieces of a hexahedron.
  static constexpr int MaximumLevel = 8;

  /// True for VTK's non-linear 3-D cell types (quadratic, Lagrange, Bézier, ...).
  static bool IsCurved(int cellType);
  /// True when input has a cell of such a type.
  static bool HasCurvedCells(vtkUnstructuredGridBase* input);

  /**
   * The linear grid of input: its points and point data, then the lattice points; its linear
   * cells as they are and each curved cell's pieces in its place, with the cell's cell data.
   * `scalars` (a point array of input, or nullptr) bounds the field error at `component`
   * (-1: the magnitude).  `level` > 0 subdivides every curved cell at that many divisions per
   * edge instead (beyond MaximumLevel too: for references).
   */
  void Build(vtkUnstructuredGridBase* input, vtkDataArray* scalars, int component, double tolerance,
    int level = 0);

  /**
   * Build when the input has curved cells and it (or its MTime), the scalars, the component
   * or the tolerance changed since the last Update; an input without curved cells is only
   * looked at again when it changes.  True when this made a new output or found none needed.
   */
  bool Update(
    vtkUnstructuredGridBase* input, vtkDataArray* scalars, int component, double tolerance);
  /// Seconds the last Build through Update took.
  double GetBuildTime() const { return this->BuildTime; }
  /// What the last Update found wrong, in words (cells left out, cells that fold), or "".
  const std::string& GetWarning() const { return this->Warning; }

  vtkUnstructuredGrid* GetOutput() const { return this->Output; }
  vtkIdType GetNumberOfCurvedCells() const { return this->NumberOfCurved; }
  vtkIdType GetNumberOfPieces() const { return this->NumberOfPieces; }
  vtkIdType GetNumberOfFoldedCells() const { return this->NumberOfFolded; }
  /// The divisions per edge of the last Build.
  int GetLevel() const { return this->Level; }
  /// The curved cells left out by the last Build, in words, or "".
  const std::string& GetSkipReason() const { return this->SkipReason; }
  /// The curved cells left out by the last Build.
  vtkIdType GetNumberOfSkippedCells() const { return this->NumberOfSkipped; }

private:
  vtkSmartPointer<vtkUnstructuredGrid> Output;
  vtkIdType NumberOfCurved = 0;
  vtkIdType NumberOfPieces = 0;
  vtkIdType NumberOfFolded = 0;
  vtkIdType NumberOfSkipped = 0;
  int Level = 0;
  std::string SkipReason;
  double BuildTime = 0;
  std::string Warning;
  // What the last Update built from (compared only, never dereferenced).
  vtkUnstructuredGridBase* Input = nullptr;
  vtkMTimeType InputTime = 0;
  vtkDataArray* Scalars = nullptr;
  int Component = 0;
  double Tolerance = -1;
};

}

#endif
