// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCellShape.h"

#include "vtkCellType.h"

namespace nnsvolume
{
namespace
{
// Face and edge tables in VTK's point order for each fixed-topology linear 3-D cell.
// The faces of a table are consistently oriented (each edge is walked once in each
// direction), which the convexity check needs; which way round (outward or inward) does
// not matter: planes are oriented outward afterwards.
const int TetraFaceOffsets[] = { 0, 3, 6, 9, 12 };
const int TetraFaces[] = { 0, 1, 3, 1, 2, 3, 2, 0, 3, 0, 2, 1 };
const int TetraEdges[] = { 0, 1, 1, 2, 2, 0, 0, 3, 1, 3, 2, 3 };

const int HexFaceOffsets[] = { 0, 4, 8, 12, 16, 20, 24 };
const int HexFaces[] = { 0, 4, 7, 3, 1, 2, 6, 5, 0, 1, 5, 4, 3, 7, 6, 2, 0, 3, 2, 1, 4, 5, 6, 7 };
const int HexEdges[] = { 0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7 };

const int VoxelFaces[] = { 0, 4, 6, 2, 1, 3, 7, 5, 0, 1, 5, 4, 2, 6, 7, 3, 0, 2, 3, 1, 4, 5, 7, 6 };
const int VoxelEdges[] = { 0, 1, 1, 3, 3, 2, 2, 0, 4, 5, 5, 7, 7, 6, 6, 4, 0, 4, 1, 5, 3, 7, 2, 6 };

const int WedgeFaceOffsets[] = { 0, 3, 6, 10, 14, 18 };
const int WedgeFaces[] = { 0, 1, 2, 3, 5, 4, 0, 3, 4, 1, 1, 4, 5, 2, 2, 5, 3, 0 };
const int WedgeEdges[] = { 0, 1, 1, 2, 2, 0, 3, 4, 4, 5, 5, 3, 0, 3, 1, 4, 2, 5 };

const int PyramidFaceOffsets[] = { 0, 4, 7, 10, 13, 16 };
const int PyramidFaces[] = { 0, 3, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4 };
const int PyramidEdges[] = { 0, 1, 1, 2, 2, 3, 3, 0, 0, 4, 1, 4, 2, 4, 3, 4 };

// An n-gonal prism: bottom polygon 0..n-1, top polygon n..2n-1, n side quadrilaterals.
template <int N>
struct PrismTables
{
  int FaceOffsets[N + 3];
  int Faces[2 * N + 4 * N];
  int Edges[2 * 3 * N];
  PrismTables()
  {
    int k = 0;
    FaceOffsets[0] = 0;
    for (int i = 0; i < N; ++i)
    {
      Faces[k++] = N - 1 - i; // reversed: every edge is walked once each way
    }
    FaceOffsets[1] = k;
    for (int i = 0; i < N; ++i)
    {
      Faces[k++] = N + i;
    }
    FaceOffsets[2] = k;
    for (int i = 0; i < N; ++i)
    {
      const int j = (i + 1) % N;
      Faces[k++] = i;
      Faces[k++] = j;
      Faces[k++] = N + j;
      Faces[k++] = N + i;
      FaceOffsets[3 + i] = k;
    }
    int e = 0;
    for (int i = 0; i < N; ++i)
    {
      const int j = (i + 1) % N;
      Edges[e++] = i;
      Edges[e++] = j;
      Edges[e++] = N + i;
      Edges[e++] = N + j;
      Edges[e++] = i;
      Edges[e++] = N + i;
    }
  }
};

const PrismTables<5>& PentagonalPrism()
{
  static const PrismTables<5> tables;
  return tables;
}

const PrismTables<6>& HexagonalPrism()
{
  static const PrismTables<6> tables;
  return tables;
}
}

//------------------------------------------------------------------------------
const CellShape* CellShape::ForType(int cellType)
{
  static const CellShape tetra{ 4, 4, TetraFaceOffsets, TetraFaces, 6, TetraEdges };
  static const CellShape hexahedron{ 8, 6, HexFaceOffsets, HexFaces, 12, HexEdges };
  static const CellShape voxel{ 8, 6, HexFaceOffsets, VoxelFaces, 12, VoxelEdges };
  static const CellShape wedge{ 6, 5, WedgeFaceOffsets, WedgeFaces, 9, WedgeEdges };
  static const CellShape pyramid{ 5, 5, PyramidFaceOffsets, PyramidFaces, 8, PyramidEdges };
  static const CellShape pentagonal{ 10, 7, PentagonalPrism().FaceOffsets, PentagonalPrism().Faces,
    15, PentagonalPrism().Edges };
  static const CellShape hexagonal{ 12, 8, HexagonalPrism().FaceOffsets, HexagonalPrism().Faces, 18,
    HexagonalPrism().Edges };
  switch (cellType)
  {
    case VTK_TETRA:
      return &tetra;
    case VTK_HEXAHEDRON:
      return &hexahedron;
    case VTK_VOXEL:
      return &voxel;
    case VTK_WEDGE:
      return &wedge;
    case VTK_PYRAMID:
      return &pyramid;
    case VTK_PENTAGONAL_PRISM:
      return &pentagonal;
    case VTK_HEXAGONAL_PRISM:
      return &hexagonal;
    default:
      return nullptr;
  }
}

}
