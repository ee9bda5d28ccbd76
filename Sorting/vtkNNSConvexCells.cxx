// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSConvexCells.h"

#include "vtkNNSSpatialOrder.h"

#include "vtkCellType.h"
#include "vtkDataSet.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace nnsvolume
{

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
  std::vector<std::array<vtkIdType, 4>> tetrahedra; // scratch space for AddTetrahedra
  this->Defects.resize(numberOfCells);
  for (vtkIdType cellId = 0; cellId < numberOfCells; ++cellId)
  {
    const CellDefect defect = checker.Check(cellId);
    this->Defects[cellId] = static_cast<std::uint8_t>(defect);
    if (defect == CellDefect::NonConvex)
    {
      // No plane test holds for the cell whole: its tetrahedra (the ones the mapper draws)
      // are sorted instead, each a convex cell of its own.  Pieces of no volume are left
      // out (they draw nothing); the cell is skipped (as not convex) only when no piece has
      // a volume.
      const bool kept = this->AddTetrahedra(checker, input, cellId, tetrahedra);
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
      // Kept whole, sorted with the paper's tolerance delta as large as the warp: split as
      // the cells above, warped cells make many more cycles than whole ones.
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
bool ConvexCells::AddTetrahedra(const CellChecker& checker, vtkDataSet* input, vtkIdType cellId,
  std::vector<std::array<vtkIdType, 4>>& tetrahedra)
{
  const CellShape* tetra = CellShape::ForType(VTK_TETRA);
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
  return this->GetNumberOfCells() > before;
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
namespace
{
// values[order[i]] to values[i]: a per-cell array in the new order (an empty one stays empty).
template <typename Values>
void Permute(Values& values, const std::vector<std::int32_t>& order)
{
  if (values.empty())
  {
    return;
  }
  Values sorted(values.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    sorted[i] = values[order[i]];
  }
  values.swap(sorted);
}
}

//------------------------------------------------------------------------------
void ConvexCells::OrderSpatially(vtkDataSet* input)
{
  const vtkIdType n = this->GetNumberOfCells();
  if (n < 2)
  {
    return;
  }
  const std::vector<std::int32_t> order = SpatialOrder(*this, input);
  Permute(this->CellIds, order);
  Permute(this->Shapes, order);
  Permute(this->PolyIndex, order);
  Permute(this->Pieces, order);
  std::vector<vtkIdType> offsets(1, 0);
  offsets.reserve(n + 1);
  std::vector<PointId> ids;
  ids.reserve(this->PointIds.size());
  for (const std::int32_t c : order)
  {
    ids.insert(ids.end(), this->Points(c), this->Points(c + 1));
    offsets.push_back(static_cast<vtkIdType>(ids.size()));
  }
  this->PointOffsets.swap(offsets);
  this->PointIds.swap(ids);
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
