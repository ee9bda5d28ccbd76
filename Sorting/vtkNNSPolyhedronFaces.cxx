// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPolyhedronFaces.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <map>
#include <utility>

namespace nnsvolume
{

//------------------------------------------------------------------------------
// VTK 9.4 moved polyhedron faces from one id array of streams (GetFaces(), indexed by
// GetFaceLocations()) into two cell arrays: GetPolyhedronFaces() holds every face's point
// ids, GetPolyhedronFaceLocations() each cell's face ids.
namespace
{
#if NNSVOLUME_VTK_CELL_ARRAY_FACES
// The stream from the two cell arrays of VTK 9.4 and later.
bool CellArrayFaceStream(
  vtkUnstructuredGrid* grid, vtkIdType cellId, std::vector<vtkIdType>& stream)
{
  vtkCellArray* faces = grid->GetPolyhedronFaces();
  vtkCellArray* locations = grid->GetPolyhedronFaceLocations();
  if (!faces || !locations || cellId < 0 || cellId >= locations->GetNumberOfCells())
  {
    return false;
  }
  vtkIdType nfaces = 0;
  const vtkIdType* faceIds = nullptr;
  vtkNew<vtkIdList> faceIdList;
  locations->GetCellAtId(cellId, nfaces, faceIds, faceIdList);
  if (nfaces <= 0)
  {
    return false;
  }
  std::vector<vtkIdType> ids(faceIds, faceIds + nfaces);
  stream.push_back(nfaces);
  vtkNew<vtkIdList> pointIdList;
  for (const vtkIdType face : ids)
  {
    if (face < 0 || face >= faces->GetNumberOfCells())
    {
      stream.clear();
      return false;
    }
    vtkIdType nv = 0;
    const vtkIdType* pts = nullptr;
    faces->GetCellAtId(face, nv, pts, pointIdList);
    stream.push_back(nv);
    stream.insert(stream.end(), pts, pts + nv);
  }
  return true;
}
#else
// The stream from the one id array of VTK before 9.4.
bool IdArrayFaceStream(vtkUnstructuredGrid* grid, vtkIdType cellId, std::vector<vtkIdType>& stream)
{
  // The stream must lie inside the face array: VTK does not check the face locations a
  // grid is given (SetCells(), a .vtu file), and GetFaceStream() reads before the array
  // for a location of -1 (the fuzzer, Testing/Fuzz, makes such grids).
  vtkIdTypeArray* faceArray = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  if (!faceArray || !locations || cellId < 0 || cellId >= locations->GetNumberOfValues())
  {
    return false;
  }
  const vtkIdType begin = locations->GetValue(cellId);
  const vtkIdType size = faceArray->GetNumberOfValues();
  if (begin < 0 || begin >= size)
  {
    return false;
  }
  const vtkIdType* all = faceArray->GetPointer(0);
  const vtkIdType nfaces = all[begin];
  vtkIdType at = begin + 1;
  for (vtkIdType f = 0; f < nfaces; ++f)
  {
    if (at >= size || all[at] < 0 || all[at] > size - at - 1)
    {
      return false;
    }
    at += all[at] + 1;
  }
  stream.assign(all + begin, all + at);
  return nfaces > 0;
}
#endif
}

//------------------------------------------------------------------------------
bool PolyhedronFaceStream(
  vtkUnstructuredGrid* grid, vtkIdType cellId, std::vector<vtkIdType>& stream)
{
  stream.clear();
#if NNSVOLUME_VTK_CELL_ARRAY_FACES
  return CellArrayFaceStream(grid, cellId, stream);
#else
  return IdArrayFaceStream(grid, cellId, stream);
#endif
}

//------------------------------------------------------------------------------
namespace
{
// Each undirected edge (low, high local index): the faces using it and whether they walk it
// from low to high.
using EdgeUses = std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>>;

// The faces of poly.Stream in local indices (pts: the cell's npts point ids).
CellDefect LocalFaces(const vtkIdType* pts, vtkIdType npts, PolyShape& poly)
{
  const vtkIdType* stream = poly.Stream.data();
  const vtkIdType* streamEnd = stream + poly.Stream.size();
  const vtkIdType nfaces = *stream++;
  if (nfaces < 4)
  {
    return CellDefect::BadFaces;
  }
  if (nfaces >= 255)
  {
    return CellDefect::TooLarge; // face indices are kept in 8 bits
  }
  poly.FaceOffsets.assign(1, 0);
  for (vtkIdType f = 0; f < nfaces; ++f)
  {
    const vtkIdType nv = stream < streamEnd ? *stream++ : 0;
    if (nv < 3 || nv > streamEnd - stream)
    {
      return CellDefect::BadFaces;
    }
    if (nv > 255)
    {
      return CellDefect::TooLarge; // face sizes are kept in 8 bits
    }
    for (vtkIdType k = 0; k < nv; ++k)
    {
      const vtkIdType* where = std::find(pts, pts + npts, stream[k]);
      if (where == pts + npts)
      {
        return CellDefect::BadFaces;
      }
      poly.FaceVertices.push_back(static_cast<int>(where - pts));
    }
    stream += nv;
    poly.FaceOffsets.push_back(static_cast<int>(poly.FaceVertices.size()));
  }
  return CellDefect::None;
}

// The edges of the faces, into edges and poly.Edges; each must be used by exactly two faces.
CellDefect ListEdges(PolyShape& poly, EdgeUses& edges)
{
  const int nfaces = static_cast<int>(poly.FaceOffsets.size()) - 1;
  for (int f = 0; f < nfaces; ++f)
  {
    const int begin = poly.FaceOffsets[f], n = poly.FaceOffsets[f + 1] - begin;
    for (int k = 0; k < n; ++k)
    {
      const int a = poly.FaceVertices[begin + k];
      const int b = poly.FaceVertices[begin + (k + 1) % n];
      if (a == b)
      {
        return CellDefect::BadFaces;
      }
      edges[std::minmax(a, b)].emplace_back(f, a < b);
    }
  }
  for (auto& edge : edges)
  {
    if (edge.second.size() != 2 || edge.second[0].first == edge.second[1].first)
    {
      return CellDefect::BadFaces;
    }
    poly.Edges.push_back(edge.first.first);
    poly.Edges.push_back(edge.first.second);
  }
  return CellDefect::None;
}

// Turn faces round, face by face across shared edges, until each edge is walked both ways.
CellDefect OrientFaces(PolyShape& poly, EdgeUses& edges)
{
  const int nfaces = static_cast<int>(poly.FaceOffsets.size()) - 1;
  std::vector<int> flip(nfaces, -1); // -1 unvisited, 0 kept, 1 turned round
  std::vector<int> stack;
  for (int start = 0; start < nfaces; ++start)
  {
    if (flip[start] >= 0)
    {
      continue;
    }
    flip[start] = 0;
    stack.push_back(start);
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      const int begin = poly.FaceOffsets[f], n = poly.FaceOffsets[f + 1] - begin;
      for (int k = 0; k < n; ++k)
      {
        const int a = poly.FaceVertices[begin + k];
        const int b = poly.FaceVertices[begin + (k + 1) % n];
        for (const auto& use : edges[std::minmax(a, b)])
        {
          if (use.first == f)
          {
            continue;
          }
          // f walks the edge low-to-high when (a < b) != flipped; the other face must not.
          const bool fForward = (a < b) != (flip[f] == 1);
          const int wanted = use.second == fForward ? 1 : 0;
          if (flip[use.first] < 0)
          {
            flip[use.first] = wanted;
            stack.push_back(use.first);
          }
          else if (flip[use.first] != wanted)
          {
            return CellDefect::BadFaces; // not orientable (or a face uses an edge twice)
          }
        }
      }
    }
  }
  for (int f = 0; f < nfaces; ++f)
  {
    if (flip[f] == 1)
    {
      std::reverse(poly.FaceVertices.begin() + poly.FaceOffsets[f],
        poly.FaceVertices.begin() + poly.FaceOffsets[f + 1]);
    }
  }
  return CellDefect::None;
}
}

//------------------------------------------------------------------------------
CellDefect ReadPolyhedronFaces(vtkUnstructuredGrid* grid, vtkIdType cellId, const vtkIdType* pts,
  vtkIdType npts, PolyShape& poly)
{
  if (!PolyhedronFaceStream(grid, cellId, poly.Stream))
  {
    return CellDefect::BadFaces;
  }
  CellDefect defect = LocalFaces(pts, npts, poly);
  if (defect != CellDefect::None)
  {
    return defect;
  }
  EdgeUses edges;
  defect = ListEdges(poly, edges);
  if (defect != CellDefect::None)
  {
    return defect;
  }
  return OrientFaces(poly, edges);
}

}
