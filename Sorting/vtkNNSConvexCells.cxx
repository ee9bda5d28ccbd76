// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSConvexCells.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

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

// The three smallest vertex ids and the count identify a face for matching; equal keys
// are then compared in full.  Id is ConvexCells::PointId (32 bits: 20 bytes a key instead
// of 32; the keys are the largest transient of the preparation).
template <typename Id>
struct FaceKey
{
  Id K[3];
  std::int32_t Cell;
  std::uint8_t Face;
  std::uint8_t Count;

  bool operator<(const FaceKey& o) const
  {
    if (this->K[0] != o.K[0])
      return this->K[0] < o.K[0];
    if (this->K[1] != o.K[1])
      return this->K[1] < o.K[1];
    if (this->K[2] != o.K[2])
      return this->K[2] < o.K[2];
    if (this->Count != o.Count)
      return this->Count < o.Count;
    if (this->Cell != o.Cell)
      return this->Cell < o.Cell;
    return this->Face < o.Face;
  }
  bool SameFace(const FaceKey& o) const
  {
    return this->K[0] == o.K[0] && this->K[1] == o.K[1] && this->K[2] == o.K[2] &&
      this->Count == o.Count;
  }
};

// A face is "far from planar" when a vertex is off the face's Newell plane by more than
// this fraction of the cell's size.  Such cells are still sorted (section "Non-planar
// Faces": delta grows with the deviation) but the user is told.

/**
 * Can the sort treat this cell as a convex polyhedron?  x holds the cell's points; the
 * faces (local indices) must be consistently oriented.  The cell is split into fan
 * tetrahedra (cell centroid, face centroid, one edge of the face); for a convex cell they
 * all have the same orientation, while a face that folds over (a bow-tie quadrilateral, a
 * twisted or self-intersecting cell) gives some of the opposite sign.  The computation is
 * done in coordinates centred on the cell and scaled by its size, so its thresholds hold
 * at every scale.  warp returns the largest face non-planarity, as a fraction of the size.
 */
CellDefect CheckGeometry(const std::vector<std::array<double, 3>>& x, const int* offsets,
  const int* vertices, int faces, double& warp)
{
  warp = 0;
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (const auto& p : x)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(p[k]))
      {
        return CellDefect::NonFinite;
      }
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  // The pair tests multiply up to three coordinates: keep them well inside double range.
  const double size = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  for (int k = 0; k < 3; ++k)
  {
    if (std::abs(lo[k]) > 1e100 || std::abs(hi[k]) > 1e100)
    {
      return CellDefect::OutOfRange;
    }
  }
  if (size == 0)
  {
    return CellDefect::ZeroVolume;
  }
  if (size < 1e-100)
  {
    return CellDefect::OutOfRange;
  }
  const double centre[3] = { (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2 };
  std::vector<std::array<double, 3>> y(x.size());
  for (size_t i = 0; i < x.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      y[i][k] = (x[i][k] - centre[k]) / size;
    }
  }
  double c[3] = { 0, 0, 0 };
  for (const auto& p : y)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] += p[k] / static_cast<double>(y.size());
    }
  }

  double total = 0, lowest = 0, highest = 0;
  bool folded = false;
  std::vector<std::array<double, 3>> face;
  for (int f = 0; f < faces; ++f)
  {
    const int n = offsets[f + 1] - offsets[f];
    face.resize(n);
    for (int k = 0; k < n; ++k)
    {
      face[k] = y[vertices[offsets[f] + k]];
    }
    double normal[3], g[3];
    NewellNormal(reinterpret_cast<const double(*)[3]>(face.data()), n, normal, g);
    double area = 0; // twice the area of the face's fan triangles, without signs
    for (int k = 0; k < n; ++k)
    {
      const double* a = face[k].data();
      const double* b = face[(k + 1) % n].data();
      const double r[3] = { a[0] - g[0], a[1] - g[1], a[2] - g[2] };
      const double t[3] = { b[0] - g[0], b[1] - g[1], b[2] - g[2] };
      double cross[3];
      vtkMath::Cross(r, t, cross);
      area += vtkMath::Norm(cross);
      const double volume = Orientation(c, g, a, b);
      total += volume;
      lowest = std::min(lowest, volume);
      highest = std::max(highest, volume);
    }
    const double length = vtkMath::Norm(normal);
    // Newell's normal is twice the face's vector area: much less than its triangles' area
    // when the face folds over itself (a bow-tie, or the sides of a twisted cell).
    folded = folded || (n > 3 && length < 0.5 * area);
    if (n > 3 && length > 0)
    {
      for (int k = 0; k < n; ++k)
      {
        const double along = normal[0] * (face[k][0] - g[0]) + normal[1] * (face[k][1] - g[1]) +
          normal[2] * (face[k][2] - g[2]);
        const double distance = along / length;
        warp = std::max(warp, std::abs(distance));
      }
    }
  }
  // Six times the volume, in units of the size cubed: a unit cube gives 6.
  if (!(std::abs(total) > 1e-12))
  {
    return CellDefect::ZeroVolume;
  }
  const double wrongWay = total > 0 ? -lowest : highest;
  if (folded || wrongWay > 1e-9 * std::abs(total))
  {
    return CellDefect::NonConvex;
  }
  return CellDefect::None;
}

/**
 * A polyhedron's faces in local indices, consistently oriented.  BadFaces unless the face
 * list is a closed, orientable surface over the cell's points: every face has at least
 * three distinct points of the cell and every edge is shared by exactly two faces that walk
 * it in opposite directions (after faces are turned round where needed); TooLarge for more
 * faces, or larger faces, than the sort's 8-bit face indices and sizes hold.
 */
CellDefect ReadPolyhedronFaces(vtkUnstructuredGrid* grid, vtkIdType cellId, const vtkIdType* pts,
  vtkIdType npts, PolyShape& poly)
{
  std::vector<vtkIdType>& faceStream = poly.Stream;
  if (!PolyhedronFaceStream(grid, cellId, faceStream))
  {
    return CellDefect::BadFaces;
  }
  const vtkIdType* stream = faceStream.data();
  const vtkIdType* streamEnd = stream + faceStream.size();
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

  // Each undirected edge: the faces using it and whether they walk it from low to high.
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edges;
  for (int f = 0; f < static_cast<int>(nfaces); ++f)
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
  std::vector<int> flip(nfaces, -1); // -1 unvisited, 0 kept, 1 turned round
  for (auto& edge : edges)
  {
    if (edge.second.size() != 2 || edge.second[0].first == edge.second[1].first)
    {
      return CellDefect::BadFaces;
    }
    poly.Edges.push_back(edge.first.first);
    poly.Edges.push_back(edge.first.second);
  }
  // Turn faces round, face by face across shared edges, until each edge is walked both ways.
  std::vector<int> stack;
  for (int start = 0; start < static_cast<int>(nfaces); ++start)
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
  for (int f = 0; f < static_cast<int>(nfaces); ++f)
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
// VTK 9.4 moved polyhedron faces from one id array of streams (GetFaces(), indexed by
// GetFaceLocations()) into two cell arrays: GetPolyhedronFaces() holds every face's point
// ids, GetPolyhedronFaceLocations() each cell's face ids.
bool PolyhedronFaceStream(
  vtkUnstructuredGrid* grid, vtkIdType cellId, std::vector<vtkIdType>& stream)
{
  stream.clear();
#if NNSVOLUME_VTK_CELL_ARRAY_FACES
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
#else
  // The stream must lie inside the face array: VTK does not check the face locations a
  // grid is given (SetCells(), a .vtu file), and GetFaceStream() reads before the array
  // for a location of -1.  Found by the fuzzer (Testing/Fuzz).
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
#endif
}

//------------------------------------------------------------------------------
namespace
{
// Any point array to doubles, in parallel.
struct CopyPoints
{
  double* Out;
  template <typename ArrayT>
  void operator()(ArrayT* points)
  {
    const auto range = vtk::DataArrayTupleRange<3>(points);
    vtkSMPTools::For(0, range.size(),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          const auto p = range[i];
          this->Out[3 * i] = static_cast<double>(p[0]);
          this->Out[3 * i + 1] = static_cast<double>(p[1]);
          this->Out[3 * i + 2] = static_cast<double>(p[2]);
        }
      });
  }
};
}

//------------------------------------------------------------------------------
const double* ModelPoints::Read(vtkDataSet* input)
{
  const vtkIdType n = input->GetNumberOfPoints();
  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points =
    pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  auto* doubles = vtkDoubleArray::FastDownCast(points);
  if (doubles && doubles->GetNumberOfComponents() == 3 && doubles->GetNumberOfTuples() == n)
  {
    std::vector<double>().swap(this->Copy);
    this->CopiedPoints = nullptr;
    return this->Data = doubles->GetPointer(0); // read in place: no copy
  }
  if (!points || points != this->CopiedPoints || points->GetMTime() != this->CopiedTime ||
    this->Copy.size() != 3 * static_cast<size_t>(n))
  {
    this->Copy.resize(3 * static_cast<size_t>(n));
    CopyPoints copy{ this->Copy.data() };
    if (!points || !vtkArrayDispatch::Dispatch::Execute(points, copy))
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        input->GetPoint(i, this->Copy.data() + 3 * i);
      }
    }
    this->CopiedPoints = points;
    this->CopiedTime = points ? points->GetMTime() : 0;
  }
  return this->Data = this->Copy.data();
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

//------------------------------------------------------------------------------
void NewellNormal(const double (*p)[3], int n, double normal[3], double centroid[3])
{
  // Section "Non-planar Faces": a = sum (y_i - y_j)(z_i + z_j), b = sum (z_i - z_j)(x_i + x_j),
  // c = sum (x_i - x_j)(y_i + y_j), j = (i + 1) mod n; the plane passes through the centre
  // of gravity of the face's vertices.
  normal[0] = normal[1] = normal[2] = 0.0;
  centroid[0] = centroid[1] = centroid[2] = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double* a = p[i];
    const double* b = p[i + 1 < n ? i + 1 : 0];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    centroid[0] += a[0];
    centroid[1] += a[1];
    centroid[2] += a[2];
  }
  centroid[0] /= n;
  centroid[1] /= n;
  centroid[2] /= n;
}

//------------------------------------------------------------------------------

//------------------------------------------------------------------------------
int ConvexCells::NumberOfEdges(vtkIdType c) const
{
  const CellShape* shape = this->Shape(c);
  if (shape)
  {
    return shape->NumberOfEdges;
  }
  return static_cast<int>(this->PolyShapes[this->PolyIndex[c]].Edges.size() / 2);
}

//------------------------------------------------------------------------------
const int* ConvexCells::Edge(vtkIdType c, int e) const
{
  const CellShape* shape = this->Shape(c);
  if (shape)
  {
    return shape->Edges + 2 * e;
  }
  return this->PolyShapes[this->PolyIndex[c]].Edges.data() + 2 * e;
}

//------------------------------------------------------------------------------
std::string DescribeDefects(const vtkIdType counts[static_cast<int>(CellDefect::Count)])
{
  static const char* const what[] = { "", "not linear 3-D cells", "with point ids out of range",
    "polyhedra with a bad face list",
    "polyhedra of more than 254 faces or with a face of more than 255 vertices",
    "with NaN or infinite coordinates", "with coordinates beyond 1e100 or a size below 1e-100",
    "of zero volume", "not convex (faces fold over)" };
  std::string text;
  for (int d = 1; d < static_cast<int>(CellDefect::Count); ++d)
  {
    if (counts[d])
    {
      text += (text.empty() ? "" : ", ") + std::to_string(counts[d]) + " " + what[d];
    }
  }
  return text;
}

//------------------------------------------------------------------------------
CellChecker::CellChecker(vtkDataSet* input)
  : Input(input)
  , Grid(vtkUnstructuredGrid::SafeDownCast(input))
  , NumberOfInputPoints(input->GetNumberOfPoints())
{
}

//------------------------------------------------------------------------------
CellDefect CellChecker::Check(vtkIdType cellId, bool geometry)
{
  this->Shape = nullptr;
  this->NumberOfPoints = 0;
  this->PointIds = nullptr;
  this->Warp = 0;
  const int type = this->Input->GetCellType(cellId);
  this->Shape = CellShape::ForType(type);
  if (!this->Shape && !(type == VTK_POLYHEDRON && this->Grid))
  {
    return CellDefect::NotLinear3D;
  }
  if (this->Grid)
  {
    this->Grid->GetCellPoints(cellId, this->NumberOfPoints, this->PointIds);
  }
  else
  {
    this->Input->GetCellPoints(cellId, this->IdList);
    this->NumberOfPoints = this->IdList->GetNumberOfIds();
    this->PointIds = this->IdList->GetPointer(0);
  }
  // Point ids are checked before any point is read through them.
  const vtkIdType npts = this->NumberOfPoints;
  const vtkIdType* pts = this->PointIds;
  const vtkIdType points = this->NumberOfInputPoints;
  const bool idsValid = npts >= 4 && (!this->Shape || npts == this->Shape->NumberOfPoints) &&
    std::all_of(pts, pts + npts, [=](vtkIdType id) { return id >= 0 && id < points; });
  if (!idsValid)
  {
    return CellDefect::BadIds;
  }
  this->Poly = PolyShape();
  if (!this->Shape)
  {
    const CellDefect faces = ReadPolyhedronFaces(this->Grid, cellId, pts, npts, this->Poly);
    if (faces != CellDefect::None)
    {
      return faces;
    }
  }

  if (!geometry)
  {
    return CellDefect::None;
  }
  // The geometry, read now that the ids are known to be good.
  this->Points.resize(npts);
  for (vtkIdType k = 0; k < npts; ++k)
  {
    this->Input->GetPoint(pts[k], this->Points[k].data());
  }
  return this->Shape
    ? CheckGeometry(this->Points, this->Shape->FaceOffsets, this->Shape->FaceVertices,
        this->Shape->NumberOfFaces, this->Warp)
    : CheckGeometry(this->Points, this->Poly.FaceOffsets.data(), this->Poly.FaceVertices.data(),
        static_cast<int>(this->Poly.FaceOffsets.size()) - 1, this->Warp);
}

//------------------------------------------------------------------------------
void SplitCell(const CellChecker& checker, vtkDataSet* input, vtkIdType vtkNotUsed(cellId),
  std::vector<std::array<vtkIdType, 4>>& tetrahedra, bool anyApex)
{
  const CellShape* shape = checker.Shape;
  const vtkIdType npts = checker.NumberOfPoints;
  const vtkIdType* pts = checker.PointIds;
  const vtkIdType points = input->GetNumberOfPoints();
  std::vector<std::vector<vtkIdType>> faces;
  std::vector<double> turn; // +1, or -1 where a polyhedron's face is listed inside out
  if (shape)
  {
    for (int f = 0; f < shape->NumberOfFaces; ++f)
    {
      faces.emplace_back();
      turn.push_back(1);
      for (int k = shape->FaceOffsets[f]; k < shape->FaceOffsets[f + 1]; ++k)
      {
        faces.back().push_back(pts[shape->FaceVertices[k]]);
      }
    }
  }
  else if (vtkUnstructuredGrid::SafeDownCast(input))
  {
    // The face stream as given (CellChecker has read and checked it, and oriented it in
    // Poly).
    const PolyShape& poly = checker.Poly;
    const vtkIdType* stream = poly.Stream.empty() ? nullptr : poly.Stream.data();
    const vtkIdType nfaces = stream ? *stream++ : 0;
    for (vtkIdType f = 0; f < nfaces; ++f)
    {
      const vtkIdType nv = *stream++;
      faces.emplace_back(stream, stream + nv);
      const bool oriented = static_cast<size_t>(f + 1) < poly.FaceOffsets.size() && nv >= 2 &&
        pts[poly.FaceVertices[poly.FaceOffsets[f] + 1]] == stream[1];
      turn.push_back(oriented ? 1 : -1);
      stream += nv;
    }
  }
  if (faces.empty() || npts < 1)
  {
    return;
  }
  // The star from apex over the fans of the faces away from it; false when its pieces do
  // not all turn the same way (they overlap: the cell is not star-shaped from apex).
  auto star = [&](vtkIdType apex)
  {
    const size_t first = tetrahedra.size();
    int positive = 0, negative = 0;
    for (size_t f = 0; f < faces.size(); ++f)
    {
      const auto& face = faces[f];
      if (face.size() < 3 || std::find(face.begin(), face.end(), apex) != face.end() ||
        std::any_of(face.begin(), face.end(), [=](vtkIdType id) { return id < 0 || id >= points; }))
      {
        continue;
      }
      const size_t start = std::min_element(face.begin(), face.end()) - face.begin();
      for (size_t k = 1; k + 1 < face.size(); ++k)
      {
        const std::array<vtkIdType, 4> t = { apex, face[start], face[(start + k) % face.size()],
          face[(start + k + 1) % face.size()] };
        tetrahedra.push_back(t);
        if (anyApex)
        {
          double x[4][3];
          for (int i = 0; i < 4; ++i)
          {
            input->GetPoint(t[i], x[i]);
          }
          const double volume = turn[f] * Orientation(x[0], x[1], x[2], x[3]);
          positive += volume > 0;
          negative += volume < 0;
        }
      }
    }
    if (positive > 0 && negative > 0)
    {
      tetrahedra.resize(first);
      return false;
    }
    return true;
  };
  std::vector<vtkIdType> apexes(pts, pts + npts);
  std::sort(apexes.begin(), apexes.end());
  apexes.erase(std::unique(apexes.begin(), apexes.end()), apexes.end());
  // The smallest id first (always, for a convex cell); for a cell that is not convex the
  // first vertex by id from which the cell is star-shaped, else the smallest id after all.
  for (size_t a = 0; a < (anyApex ? apexes.size() : 1); ++a)
  {
    if (star(apexes[a]))
    {
      return;
    }
  }
  anyApex = false;
  star(apexes[0]);
}

//------------------------------------------------------------------------------
void ConvexCells::AddCell(vtkIdType cellId, const CellShape* shape, const vtkIdType* pts,
  vtkIdType npts, PolyShape* poly, int piece)
{
  if (!shape)
  {
    this->PolyIndex.resize(this->CellIds.size(), -1);
    this->PolyIndex.push_back(static_cast<std::int32_t>(this->PolyShapes.size()));
    this->PolyShapes.push_back(std::move(*poly));
    std::vector<vtkIdType>().swap(this->PolyShapes.back().Stream); // read: not kept
  }
  if (piece >= 0 || !this->Pieces.empty())
  {
    this->Pieces.resize(this->CellIds.size(), -1);
    this->Pieces.push_back(piece);
  }
  this->CellIds.push_back(static_cast<std::int32_t>(cellId));
  std::uint8_t index = 0;
  while (shape && this->ShapeTable[index] != shape)
  {
    if (!this->ShapeTable[++index])
    {
      this->ShapeTable[index] = shape; // at most the 7 fixed-topology types
    }
  }
  this->Shapes.push_back(index);
  this->PointIds.insert(this->PointIds.end(), pts, pts + npts);
  this->PointOffsets.push_back(static_cast<vtkIdType>(this->PointIds.size()));
}

//------------------------------------------------------------------------------
vtkIdType ConvexCells::Build(vtkDataSet* input)
{
  *this = ConvexCells();
  this->PointOffsets.push_back(0);

  const vtkIdType numberOfCells = input->GetNumberOfCells();
  const vtkIdType limit = std::numeric_limits<std::int32_t>::max();
  if (numberOfCells > limit || input->GetNumberOfPoints() > limit)
  {
    this->NumberOfSkipped = numberOfCells;
    this->SkipReason = "the grid has more than 2^31 - 1 cells or points, more than the sort's "
                       "32-bit indices hold";
    return 0;
  }
  vtkIdType defects[static_cast<int>(CellDefect::Count)] = {};
  this->CellIds.reserve(numberOfCells);
  this->Shapes.reserve(numberOfCells);
  this->PointIds.reserve(4 * numberOfCells);

  CellChecker checker(input);
  std::vector<std::array<vtkIdType, 4>> tetrahedra;
  const CellShape* tetra = CellShape::ForType(VTK_TETRA);
  this->Defects.resize(numberOfCells);
  for (vtkIdType cellId = 0; cellId < numberOfCells; ++cellId)
  {
    const CellDefect defect = checker.Check(cellId);
    this->Defects[cellId] = static_cast<std::uint8_t>(defect);
    if (defect == CellDefect::NonConvex)
    {
      // No plane test holds for the cell whole: its tetrahedra (the ones the mapper draws)
      // are sorted instead, each a convex cell of its own.  Pieces of no volume are left
      // out (they draw nothing).
      tetrahedra.clear();
      SplitCell(checker, input, cellId, tetrahedra, true);
      const vtkIdType before = this->GetNumberOfCells();
      for (size_t k = 0; k < tetrahedra.size(); ++k)
      {
        double x[4][3];
        for (int i = 0; i < 4; ++i)
        {
          input->GetPoint(tetrahedra[k][i], x[i]);
        }
        if (Orientation(x[0], x[1], x[2], x[3]) != 0)
        {
          this->AddCell(cellId, tetra, tetrahedra[k].data(), 4, nullptr, static_cast<int>(k));
        }
      }
      // Skipped (as not convex) only when no piece has a volume.
      const bool kept = this->GetNumberOfCells() > before;
      ++(kept ? this->NumberOfNonConvex : defects[static_cast<int>(defect)]);
      this->NumberOfInputCells += kept ? 1 : 0;
      continue;
    }
    if (defect != CellDefect::None)
    {
      ++defects[static_cast<int>(defect)];
      continue;
    }
    if (checker.Warp > WarpLimit)
    {
      // Kept whole, sorted with the paper's tolerance delta as large as the warp (splitting
      // them as the cells above made the flange mesh's cycles go from 3 to 424).
      ++this->NumberOfWarped;
      this->LargestWarp = std::max(this->LargestWarp, checker.Warp);
    }
    ++this->NumberOfInputCells;
    this->AddCell(cellId, checker.Shape, checker.PointIds, checker.NumberOfPoints,
      checker.Shape ? nullptr : &checker.Poly, -1);
  }
  if (!this->PolyShapes.empty())
  {
    this->PolyIndex.resize(this->CellIds.size(), -1);
  }

  this->NumberOfSkipped = 0;
  for (vtkIdType count : defects)
  {
    this->NumberOfSkipped += count;
  }
  this->SkipReason = DescribeDefects(defects);

  this->OrderSpatially(input);
  this->FindSharedFaces(input);
  return this->GetNumberOfCells();
}

//------------------------------------------------------------------------------
namespace
{
// The mean of cell c's points, pointOf(id, x) giving each.
template <typename PointOf>
void MeanOfPoints(const ConvexCells& cells, vtkIdType c, PointOf&& pointOf, double centre[3])
{
  centre[0] = centre[1] = centre[2] = 0;
  const int m = cells.NumberOfPoints(c);
  for (int k = 0; k < m; ++k)
  {
    double x[3];
    pointOf(cells.Points(c)[k], x);
    centre[0] += x[0] / m;
    centre[1] += x[1] / m;
    centre[2] += x[2] / m;
  }
}
}

void ConvexCells::Centre(vtkDataSet* input, vtkIdType c, double centre[3]) const
{
  MeanOfPoints(
    *this, c, [input](PointId id, double x[3]) { input->GetPoint(id, x); }, centre);
}

void ConvexCells::Centre(const double* model, vtkIdType c, double centre[3]) const
{
  MeanOfPoints(
    *this, c,
    [model](PointId id, double x[3])
    {
      const double* p = model + 3 * static_cast<vtkIdType>(id);
      x[0] = p[0];
      x[1] = p[1];
      x[2] = p[2];
    },
    centre);
}

//------------------------------------------------------------------------------
std::int8_t ConvexCells::OrientFace(vtkDataSet* input, const SharedFace& face) const
{
  const int* local;
  const int n = this->FaceVertices(face.A, face.FaceOfA, local);
  std::vector<std::array<double, 3>> p(n);
  for (int k = 0; k < n; ++k)
  {
    input->GetPoint(this->Points(face.A)[local[k]], p[k].data());
  }
  double normal[3], centroid[3];
  NewellNormal(reinterpret_cast<const double(*)[3]>(p.data()), n, normal, centroid);
  // Which side of the face's plane a cell's centre lies on.
  auto sideOf = [&](vtkIdType c)
  {
    double centre[3];
    this->Centre(input, c, centre);
    vtkMath::Subtract(centre, centroid, centre);
    return vtkMath::Dot(normal, centre);
  };
  const double side = sideOf(face.A);
  // B's centre too: where both lie on one side (an inverted cell folded over its neighbour)
  // the face's plane does not separate them.
  const double otherSide = sideOf(face.B);
  if (!std::isfinite(side))
  {
    return 0;
  }
  return side < 0 && otherSide > 0 ? 1 : side > 0 && otherSide < 0 ? -1 : 0;
}

//------------------------------------------------------------------------------
void ConvexCells::OrderSpatially(vtkDataSet* input)
{
  const vtkIdType n = this->GetNumberOfCells();
  if (n < 2)
  {
    return;
  }
  // The centres (the mean of the points; every kept cell's coordinates are finite) and
  // their box.
  auto centre = [this, input](vtkIdType c, double x[3]) { this->Centre(input, c, x); };
  double low[3] = { Infinity, Infinity, Infinity }, high[3] = { -Infinity, -Infinity, -Infinity };
  for (vtkIdType c = 0; c < n; ++c)
  {
    double x[3];
    centre(c, x);
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], x[k]);
      high[k] = std::max(high[k], x[k]);
    }
  }
  // Each centre's position on a Z-order (Morton) curve through the box: 21 bits an axis,
  // interleaved.  Ties keep the input's order.
  auto spread = [](std::uint64_t v)
  {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  std::vector<std::pair<std::uint64_t, std::int32_t>> keys(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    double x[3];
    centre(c, x);
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double t = high[k] > low[k] ? (x[k] - low[k]) / (high[k] - low[k]) : 0;
      const auto q = static_cast<std::uint64_t>(std::min(std::max(t, 0.0), 1.0) * 0x1fffff);
      code |= spread(q) << k;
    }
    keys[c] = { code, static_cast<std::int32_t>(c) };
  }
  vtkSMPTools::Sort(keys.begin(), keys.end());

  // Every per-cell array in the new order.
  auto permute = [&keys](auto& values)
  {
    if (values.empty())
    {
      return;
    }
    std::remove_reference_t<decltype(values)> sorted(values.size());
    for (size_t i = 0; i < keys.size(); ++i)
    {
      sorted[i] = values[keys[i].second];
    }
    values.swap(sorted);
  };
  permute(this->CellIds);
  permute(this->Shapes);
  permute(this->PolyIndex);
  permute(this->Pieces);
  std::vector<vtkIdType> offsets(1, 0);
  offsets.reserve(n + 1);
  std::vector<PointId> ids;
  ids.reserve(this->PointIds.size());
  for (const auto& key : keys)
  {
    ids.insert(ids.end(), this->Points(key.second), this->Points(key.second + 1));
    offsets.push_back(static_cast<vtkIdType>(ids.size()));
  }
  this->PointOffsets.swap(offsets);
  this->PointIds.swap(ids);
}

//------------------------------------------------------------------------------
void ConvexCells::FindSharedFaces(vtkDataSet* input)
{
  const vtkIdType numberOfCells = this->GetNumberOfCells();
  this->Boundary.assign(numberOfCells, 0);
  // Builds, sorts and groups the face keys; they are freed before the faces are oriented.
  auto matchFaces = [this, numberOfCells](auto idType)
  {
    using Id = decltype(idType);
    std::vector<FaceKey<Id>> keys;
    keys.reserve(4 * numberOfCells);
    std::vector<vtkIdType> ids;
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      const PointId* points = this->Points(c);
      const int faces = this->NumberOfFaces(c);
      for (int f = 0; f < faces; ++f)
      {
        const int* local;
        const int n = this->FaceVertices(c, f, local);
        ids.resize(n);
        for (int k = 0; k < n; ++k)
        {
          ids[k] = points[local[k]];
        }
        std::partial_sort(ids.begin(), ids.begin() + 3, ids.end());
        keys.push_back(
          { { static_cast<Id>(ids[0]), static_cast<Id>(ids[1]), static_cast<Id>(ids[2]) },
            static_cast<std::int32_t>(c), static_cast<std::uint8_t>(f),
            static_cast<std::uint8_t>(std::min(n, 255)) });
      }
    }
    vtkSMPTools::Sort(keys.begin(), keys.end());

    auto sortedFace = [this](const FaceKey<Id>& key)
    {
      const int* local;
      const int n = this->FaceVertices(key.Cell, key.Face, local);
      std::vector<vtkIdType> v(n);
      for (int k = 0; k < n; ++k)
      {
        v[k] = this->Points(key.Cell)[local[k]];
      }
      std::sort(v.begin(), v.end());
      return v;
    };
    for (size_t i = 0; i < keys.size();)
    {
      size_t j = i + 1;
      while (j < keys.size() && keys[j].SameFace(keys[i]))
      {
        ++j;
      }
      // Exactly two cells on one face (triangles are identified by their key; larger faces
      // are compared in full) make a shared face.  Three or more cells on one triangle
      // (tetrahedra that overlap, as vtkDataSetTriangleFilter makes of concave polyhedra)
      // make a shared face of each pair: those on opposite sides are ordered by it, those on
      // one side are folded over each other (below).  Anything else is boundary.
      bool shared = j - i == 2 && keys[i].Cell != keys[i + 1].Cell;
      if (shared && keys[i].Count > 3)
      {
        shared = sortedFace(keys[i]) == sortedFace(keys[i + 1]);
      }
      if (shared)
      {
        this->SharedFaces.push_back(
          { keys[i].Cell, keys[i + 1].Cell, keys[i].Face, keys[i + 1].Face, 0 });
      }
      else if (j - i > 2 && keys[i].Count == 3)
      {
        for (size_t a = i; a < j; ++a)
        {
          for (size_t b = a + 1; b < j; ++b)
          {
            if (keys[a].Cell != keys[b].Cell)
            {
              this->SharedFaces.push_back(
                { keys[a].Cell, keys[b].Cell, keys[a].Face, keys[b].Face, 0 });
            }
          }
        }
      }
      else
      {
        for (size_t k = i; k < j; ++k)
        {
          this->Boundary[keys[k].Cell] |=
            static_cast<std::uint8_t>(1u << std::min<int>(keys[k].Face, 7));
        }
      }
      i = j;
    }
  };
  matchFaces(PointId{});

  // Orient each shared face once: does the Newell normal of A's vertex order point out of
  // A?  A face of no area, or one with both cells on the same side, cannot order its cells;
  // both become boundary cells instead.
  std::vector<SharedFace> kept, folded;
  kept.reserve(this->SharedFaces.size());
  std::vector<std::uint8_t> covered(numberOfCells, 0); // per cell: face f ordered by a kept face
  for (SharedFace& shared : this->SharedFaces)
  {
    shared.Sign = this->OrientFace(input, shared);
    if (shared.Sign == 0)
    {
      this->FoldedPairs.emplace_back(std::min(shared.A, shared.B), std::max(shared.A, shared.B));
      folded.push_back(shared);
      continue;
    }
    kept.push_back(shared);
    covered[shared.A] |= static_cast<std::uint8_t>(1u << std::min<int>(shared.FaceOfA, 6));
    covered[shared.B] |= static_cast<std::uint8_t>(1u << std::min<int>(shared.FaceOfB, 6));
  }
  // A folded cell's copy of the face becomes a boundary face, unless a cell on its other side
  // orders it (a face of three or more cells).  (Faces from the seventh on are always.)
  for (const SharedFace& shared : folded)
  {
    for (int k = 0; k < 2; ++k)
    {
      const std::int32_t c = k ? shared.B : shared.A;
      const int f = k ? shared.FaceOfB : shared.FaceOfA;
      if (f >= 6 || !((covered[c] >> f) & 1))
      {
        this->Boundary[c] |= static_cast<std::uint8_t>(1u << std::min(f, 7));
      }
    }
  }
  this->MatchSplitQuadrilaterals(input, kept);
  // By their first cell, so that the sort's per-frame pass over them reads the cells' point
  // ids in order (and the points mostly near each other).
  std::sort(kept.begin(), kept.end(),
    [](const SharedFace& x, const SharedFace& y)
    { return x.A < y.A || (x.A == y.A && x.FaceOfA < y.FaceOfA); });
  this->SharedFaces.swap(kept);
}

//------------------------------------------------------------------------------
void ConvexCells::MatchSplitQuadrilaterals(vtkDataSet* input, std::vector<SharedFace>& shared)
{
  // The triangles of one side within about 8 degrees of each other, the two sides' facing
  // each other as closely: a mildly warped quadrilateral, whose triangles' planes order the
  // cells nearly as its own plane would.  (At 0.9, some 25 degrees, the decomposed flange's
  // order violations went from 6 to 45 of 292,546 pairs: polyhedron faces warped that much
  // are better left to the exterior space and the pair tests.)
  constexpr double QuadrilateralCosine = 0.99;
  // The boundary triangles, each with its outward unit normal (away from its cell's centre).
  struct Triangle
  {
    std::int32_t Cell;
    std::uint8_t Face;
    PointId Ids[3];
    double Normal[3];
  };
  std::vector<Triangle> triangles;
  const vtkIdType n = this->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (!this->IsBoundary(c))
    {
      continue;
    }
    double centre[3];
    this->Centre(input, c, centre);
    for (int f = 0; f < std::min(this->NumberOfFaces(c), 7); ++f)
    {
      const int* local;
      if (!this->IsBoundaryFace(c, f) || this->FaceVertices(c, f, local) != 3)
      {
        continue;
      }
      Triangle t{ static_cast<std::int32_t>(c), static_cast<std::uint8_t>(f), {}, {} };
      double x[3][3];
      for (int k = 0; k < 3; ++k)
      {
        t.Ids[k] = this->Points(c)[local[k]];
        input->GetPoint(t.Ids[k], x[k]);
      }
      double u[3], v[3], w[3];
      vtkMath::Subtract(x[1], x[0], u);
      vtkMath::Subtract(x[2], x[0], v);
      vtkMath::Cross(u, v, t.Normal);
      vtkMath::Subtract(centre, x[0], w);
      if (vtkMath::Normalize(t.Normal) == 0)
      {
        continue;
      }
      if (vtkMath::Dot(t.Normal, w) > 0)
      {
        vtkMath::MultiplyScalar(t.Normal, -1.0);
      }
      triangles.push_back(t);
    }
  }

  // One side of a quadrilateral: two boundary triangles across their common edge (its
  // diagonal), nearly coplanar, facing the same way, the other vertices on either side.
  struct Side
  {
    std::array<PointId, 4> Quad; // sorted
    PointId Diagonal[2];
    std::int32_t T[2];
  };
  std::vector<Side> sides;
  {
    struct EdgeOf
    {
      PointId Low, High;
      std::int32_t T;
      int Opposite;
      bool operator<(const EdgeOf& o) const
      {
        return std::tie(this->Low, this->High, this->T) < std::tie(o.Low, o.High, o.T);
      }
    };
    std::vector<EdgeOf> edges;
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const PointId a = triangles[t].Ids[k], b = triangles[t].Ids[(k + 1) % 3];
        edges.push_back(
          { std::min(a, b), std::max(a, b), static_cast<std::int32_t>(t), (k + 2) % 3 });
      }
    }
    std::sort(edges.begin(), edges.end());
    ForEachPairOnAnEdge(edges,
      [&](size_t a, size_t b)
      {
        const Triangle& ta = triangles[edges[a].T];
        const Triangle& tb = triangles[edges[b].T];
        const PointId ra = ta.Ids[edges[a].Opposite], rb = tb.Ids[edges[b].Opposite];
        if (ra == rb || vtkMath::Dot(ta.Normal, tb.Normal) < QuadrilateralCosine)
        {
          return;
        }
        double p[3], q[3], x[3], y[3], e[3], u[3], v[3], cu[3], cv[3];
        input->GetPoint(edges[a].Low, p);
        input->GetPoint(edges[a].High, q);
        input->GetPoint(ra, x);
        input->GetPoint(rb, y);
        vtkMath::Subtract(q, p, e);
        vtkMath::Subtract(x, p, u);
        vtkMath::Subtract(y, p, v);
        vtkMath::Cross(e, u, cu);
        vtkMath::Cross(e, v, cv);
        if (vtkMath::Dot(cu, cv) >= 0)
        {
          return; // the triangles fold onto each other: not a quadrilateral
        }
        Side side{ { edges[a].Low, edges[a].High, ra, rb }, { edges[a].Low, edges[a].High },
          { edges[a].T, edges[b].T } };
        std::sort(side.Quad.begin(), side.Quad.end());
        sides.push_back(side);
      });
  }
  std::sort(
    sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.Quad < y.Quad; });

  // A quadrilateral with exactly two sides, split along its two different diagonals and
  // facing each other: the cells of one side against those of the other.
  std::vector<std::uint8_t> used(triangles.size(), 0);
  struct Match
  {
    std::int32_t T[4];
    double Fit; // how far the two sides are from facing each other exactly (0: exactly)
  };
  std::vector<Match> matches;
  for (size_t i = 0; i < sides.size();)
  {
    size_t j = i + 1;
    while (j < sides.size() && sides[j].Quad == sides[i].Quad)
    {
      ++j;
    }
    for (size_t a = i; a < j; ++a)
    {
      for (size_t b = a + 1; b < j; ++b)
      {
        if (!(sides[a].Diagonal[0] == sides[b].Diagonal[0] &&
              sides[a].Diagonal[1] == sides[b].Diagonal[1]) &&
          vtkMath::Dot(triangles[sides[a].T[0]].Normal, triangles[sides[b].T[0]].Normal) <
            -QuadrilateralCosine)
        {
          double fit = 0;
          for (int x = 0; x < 2; ++x)
          {
            for (int y = 0; y < 2; ++y)
            {
              fit = std::max(fit,
                1 + vtkMath::Dot(triangles[sides[a].T[x]].Normal, triangles[sides[b].T[y]].Normal));
            }
          }
          matches.push_back(
            { { sides[a].T[0], sides[a].T[1], sides[b].T[0], sides[b].T[1] }, fit });
        }
      }
    }
    i = j;
  }
  // Best fitting first; a triangle goes to one quadrilateral only.
  std::stable_sort(
    matches.begin(), matches.end(), [](const Match& x, const Match& y) { return x.Fit < y.Fit; });
  for (const Match& match : matches)
  {
    if (std::any_of(match.T, match.T + 4, [&](std::int32_t t) { return used[t] != 0; }))
    {
      continue;
    }
    // Each cell of one side with each of the other, ordered by the first one's triangle, as
    // a shared face would be: only when the plane separates their centres.
    std::vector<SharedFace> faces;
    for (int a = 0; a < 2; ++a)
    {
      for (int b = 2; b < 4; ++b)
      {
        const Triangle* x = &triangles[match.T[a]];
        const Triangle* y = &triangles[match.T[b]];
        if (x->Cell == y->Cell)
        {
          continue;
        }
        if (x->Cell > y->Cell)
        {
          std::swap(x, y);
        }
        faces.push_back({ x->Cell, y->Cell, x->Face, y->Face, 0 });
      }
    }
    bool separated = !faces.empty();
    for (SharedFace& face : faces)
    {
      face.Sign = this->OrientFace(input, face);
      separated = separated && face.Sign != 0;
    }
    if (!separated)
    {
      continue;
    }
    shared.insert(shared.end(), faces.begin(), faces.end());
    for (std::int32_t t : match.T)
    {
      used[t] = 1;
      this->Boundary[triangles[t].Cell] &= static_cast<std::uint8_t>(~(1u << triangles[t].Face));
    }
    ++this->NumberOfSplitQuadrilaterals;
  }
}

//------------------------------------------------------------------------------
bool ConvexCells::AreFaceNeighbours(std::int32_t a, std::int32_t b) const
{
  const std::int32_t low = std::min(a, b), high = std::max(a, b);
  auto face = std::lower_bound(this->SharedFaces.begin(), this->SharedFaces.end(), low,
    [](const SharedFace& s, std::int32_t c) { return s.A < c; });
  for (; face != this->SharedFaces.end() && face->A == low; ++face)
  {
    if (face->B == high)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
namespace
{
// SharedFaceNormal with the points read by read(id, x) (x: 3 doubles): one form for the
// per-view pass (the model points) and the shared planes kept (the input's), so that the
// two give the same plane.
template <typename Read>
bool SharedNewell(
  const ConvexCells& cells, const SharedFace& s, Read&& read, double normal[3], double centroid[3])
{
  const int* local;
  const int n = cells.FaceVertices(s.A, s.FaceOfA, local);
  ScratchArray<std::array<double, 3>, 64> p(n);
  for (int k = 0; k < n; ++k)
  {
    read(cells.Points(s.A)[local[k]], p[k].data());
  }
  NewellNormal(reinterpret_cast<const double(*)[3]>(p.data()), n, normal, centroid);
  normal[0] *= s.Sign;
  normal[1] *= s.Sign;
  normal[2] *= s.Sign;
  return normal[0] != 0 || normal[1] != 0 || normal[2] != 0;
}
}

//------------------------------------------------------------------------------
bool ConvexCells::SharedFaceNormal(
  const SharedFace& s, const double* model, double normal[3], double centroid[3]) const
{
  return SharedNewell(
    *this, s,
    [model](PointId id, double x[3])
    {
      const double* m = model + 3 * static_cast<vtkIdType>(id);
      x[0] = m[0];
      x[1] = m[1];
      x[2] = m[2];
    },
    normal, centroid);
}

//------------------------------------------------------------------------------
void ConvexCells::ComputePlanes(vtkDataSet* input, bool allCells, double deltaFloor)
{
  const vtkIdType numberOfCells = this->GetNumberOfCells();
  this->PlaneOffsets.assign(numberOfCells, -1);
  vtkIdType total = 0;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    if (allCells || this->Boundary[c])
    {
      this->PlaneOffsets[c] = total;
      total += this->NumberOfFaces(c);
    }
  }
  this->PlaneStore.assign(total, FacePlane{ { 0, 0, 0 }, 0, -1 });

  vtkSMPTools::For(0, numberOfCells,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<std::array<double, 3>> p;
      std::vector<std::array<double, 3>> face;
      for (vtkIdType c = begin; c < end; ++c)
      {
        if (this->PlaneOffsets[c] < 0)
        {
          continue;
        }
        const int n = this->NumberOfPoints(c);
        p.resize(n);
        double centre[3] = { 0, 0, 0 };
        double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
        double hi[3] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN };
        for (int i = 0; i < n; ++i)
        {
          input->GetPoint(this->Points(c)[i], p[i].data());
          for (int k = 0; k < 3; ++k)
          {
            centre[k] += p[i][k] / n;
            lo[k] = std::min(lo[k], p[i][k]);
            hi[k] = std::max(hi[k], p[i][k]);
          }
        }
        const double diameter = std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi));
        FacePlane* planes = this->PlaneStore.data() + this->PlaneOffsets[c];
        const int faces = this->NumberOfFaces(c);
        for (int f = 0; f < faces; ++f)
        {
          const int* local;
          const int nv = this->FaceVertices(c, f, local);
          face.resize(nv);
          for (int k = 0; k < nv; ++k)
          {
            face[k] = p[local[k]];
          }
          double normal[3], centroid[3];
          NewellNormal(reinterpret_cast<const double(*)[3]>(face.data()), nv, normal, centroid);
          const double length = vtkMath::Norm(normal);
          FacePlane& plane = planes[f];
          // A face of no area (or a NaN point) defines no plane: Delta < 0 marks it unusable.
          if (!(length > 1e-300) || !std::isfinite(length) || !(diameter > 0))
          {
            continue;
          }
          for (int k = 0; k < 3; ++k)
          {
            plane.N[k] = normal[k] / length;
          }
          plane.D = -vtkMath::Dot(plane.N, centroid);
          // Outward: the cell's centre lies on the inner (negative) side.
          const double inside = vtkMath::Dot(plane.N, centre) + plane.D;
          if (inside > 0)
          {
            plane.N[0] = -plane.N[0];
            plane.N[1] = -plane.N[1];
            plane.N[2] = -plane.N[2];
            plane.D = -plane.D;
          }
          // Section "Non-planar Faces": a unique delta per face, the largest deviation of a
          // vertex from its average plane; the floor absorbs round-off on planar faces.
          double deviation = 0;
          for (int k = 0; k < nv; ++k)
          {
            const double distance =
              plane.N[0] * face[k][0] + plane.N[1] * face[k][1] + plane.N[2] * face[k][2] + plane.D;
            deviation = std::max(deviation, std::abs(distance));
          }
          plane.Delta = deviation + deltaFloor * diameter;
        }
      }
    });

  // The shared faces' planes (GetSharedPlanes()).
  const float none = std::numeric_limits<float>::quiet_NaN();
  this->SharedPlanes.assign(this->SharedFaces.size(), { none, none, none, none });
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->SharedFaces.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const SharedFace& shared = this->SharedFaces[i];
        const int* local;
        const int nv = this->FaceVertices(shared.A, shared.FaceOfA, local);
        double n[3], a[3];
        double sign = shared.Sign; // (SharedNewell has turned a polygon's normal already)
        if (nv == 3)
        {
          double b[3], c[3], u[3], v[3];
          input->GetPoint(this->Points(shared.A)[local[0]], a);
          input->GetPoint(this->Points(shared.A)[local[1]], b);
          input->GetPoint(this->Points(shared.A)[local[2]], c);
          vtkMath::Subtract(b, a, u);
          vtkMath::Subtract(c, a, v);
          vtkMath::Cross(u, v, n);
          // (The per-view points' turn decides a triangle otherwise: the plane must be good to
          // a float's precision, some 3e-12 off over the sine.)
          if (!(vtkMath::Norm(n) > 1e-4 * vtkMath::Norm(u) * vtkMath::Norm(v)))
          {
            continue;
          }
        }
        else
        {
          // The plane SharedFaceNormal gives, the one the per-view pass otherwise evaluates.
          SharedNewell(
            *this, shared, [input](PointId id, double x[3]) { input->GetPoint(id, x); }, n, a);
          sign = 1;
        }
        const double length = vtkMath::Norm(n);
        if (!(length > 0) || !std::isfinite(length))
        {
          continue;
        }
        const double scale = sign / length;
        for (int k = 0; k < 3; ++k)
        {
          n[k] *= scale;
        }
        // The double plane is off by some 3e-12 |a| at most (a: the triangle's first vertex,
        // the face's centroid): within the per-view reach of the float plane's rounding,
        // 2^-22 |d| at least, unless the plane passes this close to the origin.
        const double d = -vtkMath::Dot(n, a);
        if (!(std::abs(d) >= 1e-4 * (std::abs(a[0]) + std::abs(a[1]) + std::abs(a[2]))))
        {
          continue;
        }
        this->SharedPlanes[i] = { static_cast<float>(n[0]), static_cast<float>(n[1]),
          static_cast<float>(n[2]), static_cast<float>(d) };
      }
    });
}

//------------------------------------------------------------------------------
size_t ConvexCells::GetMemorySize() const
{
  size_t bytes = this->CellIds.capacity() * sizeof(std::int32_t) +
    this->PointOffsets.capacity() * sizeof(vtkIdType) +
    this->PointIds.capacity() * sizeof(PointId) + this->Shapes.capacity() +
    this->PolyIndex.capacity() * sizeof(std::int32_t) + this->Boundary.capacity() +
    this->Pieces.capacity() * sizeof(std::int32_t) +
    this->SharedFaces.capacity() * sizeof(SharedFace) +
    this->SharedPlanes.capacity() * sizeof(this->SharedPlanes[0]) +
    this->FoldedPairs.capacity() * sizeof(this->FoldedPairs[0]) +
    this->PlaneOffsets.capacity() * sizeof(vtkIdType) +
    this->PlaneStore.capacity() * sizeof(FacePlane) + this->Defects.capacity();
  for (const PolyShape& poly : this->PolyShapes)
  {
    bytes += (poly.FaceOffsets.capacity() + poly.FaceVertices.capacity() + poly.Edges.capacity()) *
      sizeof(int);
  }
  return bytes;
}

}
