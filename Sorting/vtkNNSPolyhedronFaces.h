// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSPolyhedronFaces.h
 * @brief  A VTK_POLYHEDRON cell's faces, read from the grid and checked (private).
 *
 * A polyhedron has no fixed face table (vtkNNSCellShape.h): its faces come from the grid's
 * face stream, which VTK keeps in one id array before VTK 9.4 and in two cell arrays since
 * (NNSVOLUME_VTK_CELL_ARRAY_FACES).  The sort needs them as a closed, consistently oriented
 * surface over the cell's points, as it needs every cell's faces (Stein, Becker & Max 1994,
 * "The Sorting Algorithm": the faces' outward planes).
 */

#ifndef vtkNNSPolyhedronFaces_h
#define vtkNNSPolyhedronFaces_h

#include "vtkNNSCellDefect.h" // For CellDefect
#include "vtkType.h"          // For vtkIdType
#include "vtkVersionMacros.h" // For VTK_MAJOR_VERSION, VTK_MINOR_VERSION

// Polyhedron faces are kept in vtkCellArrays since VTK 9.4 (PolyhedronFaceStream).
#if VTK_MAJOR_VERSION > 9 || (VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION >= 4)
#define NNSVOLUME_VTK_CELL_ARRAY_FACES 1
#else
#define NNSVOLUME_VTK_CELL_ARRAY_FACES 0
#endif

#include <vector>

class vtkUnstructuredGrid;

namespace nnsvolume
{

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

/**
 * Polyhedron `cellId`'s faces in local indices (pts: its npts point ids), consistently
 * oriented, into poly (its Stream too).  BadFaces unless the face list is a closed,
 * orientable surface over the cell's points: every face has at least three distinct points
 * of the cell and every edge is shared by exactly two faces that walk it in opposite
 * directions (after faces are turned round where needed); TooLarge for more faces, or larger
 * faces, than the sort's 8-bit face indices and sizes hold.
 */
CellDefect ReadPolyhedronFaces(vtkUnstructuredGrid* grid, vtkIdType cellId, const vtkIdType* pts,
  vtkIdType npts, PolyShape& poly);

}

#endif
