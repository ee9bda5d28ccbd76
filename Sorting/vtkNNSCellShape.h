// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSCellShape.h
 * @brief  The face and edge tables of the fixed-topology linear 3-D cells (private).
 *
 * The sort treats every cell as a convex polyhedron given by its faces (Stein, Becker & Max
 * 1994, "The Sorting Algorithm"): the tetrahedron, pyramid, wedge, hexahedron, voxel and the
 * pentagonal and hexagonal prisms have them here, in VTK's point order; a polyhedron brings
 * its own (PolyShape, vtkNNSPolyhedronFaces.h).
 */

#ifndef vtkNNSCellShape_h
#define vtkNNSCellShape_h

#include "NNSVolumeSortingModule.h" // For export macro

namespace nnsvolume
{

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

}

#endif
