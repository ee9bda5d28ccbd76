// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCellTetrahedra.h"

#include "vtkNNSCellChecks.h" // For CellChecker, SplitCell, Orientation, ScratchArray

#include "vtkBoundingBox.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOrderedTriangulator.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace nnsvolume
{
namespace
{
// A convex cell's tetrahedra as vtkDataSetTriangleFilter makes them (and ParaView's "Volume"
// draws them): the cell's points, with their point ids, through vtkOrderedTriangulator in the
// cell's parametric coordinates, with its templates; a polyhedron through its own
// triangulation.  Where faces are not planar, the cell is then the same solid as the filter's
// tetrahedra, and its scalar the same piecewise-linear field.  Flat tetrahedra are left out.
// With templates the triangulator works in parametric coordinates and orders the points by
// id, so a cell type's tetrahedra depend only on the order of its point ids: they are kept
// per type and order, and a cell whose ids come in an order seen before takes them from
// there.
class VTKTriangulation
{
public:
  VTKTriangulation()
  {
    this->Triangulator->PreSortedOff();
    this->Triangulator->UseTemplatesOn();
  }

  void Split(vtkDataSet* input, vtkIdType c, std::vector<std::array<vtkIdType, 4>>& out)
  {
    input->GetCell(c, this->Cell);
    this->Ids->Reset();
    if (this->Cell->GetCellType() == VTK_POLYHEDRON)
    {
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
      this->Cell->TriangulateIds(0, this->Ids);
#else
      this->Cell->Triangulate(0, this->Ids, this->Points);
#endif
    }
    else if (!this->FromCache())
    {
      this->Ordered(input);
      this->Remember();
    }
    for (vtkIdType t = 0; t + 3 < this->Ids->GetNumberOfIds(); t += 4)
    {
      std::array<vtkIdType, 4> tet;
      for (int k = 0; k < 4; ++k)
      {
        tet[k] = this->Ids->GetId(t + k);
      }
      double x[4][3];
      for (int k = 0; k < 4; ++k)
      {
        input->GetPoint(tet[k], x[k]);
      }
      if (Orientation(x[0], x[1], x[2], x[3]) != 0)
      {
        out.push_back(tet);
      }
    }
  }

private:
  // The key of the cell's type and the order of its point ids (4 bits a point); false for a
  // cell of more than 13 points or one that is not a primary cell.
  bool Key(std::uint64_t& key) const
  {
    const int n = static_cast<int>(this->Cell->GetNumberOfPoints());
    if (n > 13 || !this->Cell->IsPrimaryCell())
    {
      return false;
    }
    std::array<int, 13> local;
    for (int j = 0; j < n; ++j)
    {
      local[j] = j;
    }
    vtkGenericCell* cell = this->Cell;
    std::sort(local.begin(), local.begin() + n,
      [cell](int a, int b) { return cell->GetPointId(a) < cell->GetPointId(b); });
    key = static_cast<std::uint64_t>(this->Cell->GetCellType());
    for (int j = 0; j < n; ++j)
    {
      key = (key << 4) | static_cast<std::uint64_t>(local[j]);
    }
    return true;
  }

  bool FromCache()
  {
    std::uint64_t key;
    if (!this->Key(key))
    {
      return false;
    }
    const auto found = this->Cache.find(key);
    if (found == this->Cache.end())
    {
      return false;
    }
    for (int local : found->second)
    {
      this->Ids->InsertNextId(this->Cell->GetPointId(local));
    }
    return true;
  }

  // The triangulator's tetrahedra in the cell's own point numbers, under the cell's key.
  void Remember()
  {
    std::uint64_t key;
    if (!this->Key(key))
    {
      return;
    }
    std::vector<int>& local = this->Cache[key];
    local.clear();
    const int n = static_cast<int>(this->Cell->GetNumberOfPoints());
    for (vtkIdType t = 0; t < this->Ids->GetNumberOfIds(); ++t)
    {
      int j = 0;
      while (j < n && this->Cell->GetPointId(j) != this->Ids->GetId(t))
      {
        ++j;
      }
      local.push_back(j);
    }
  }

  void Ordered(vtkDataSet* input)
  {
    const int type = this->Cell->GetCellType();
    const vtkIdType n = this->Cell->GetNumberOfPoints();
    const double* parametric = this->Cell->GetParametricCoords();
    // vtkDataSetTriangleFilter gives the wedge's points in the order of its flipped first face.
    static const vtkIdType wedge[6] = { 3, 4, 5, 0, 1, 2 };
    this->Triangulator->InitTriangulation(0.0, 1.0, 0.0, 1.0, 0.0, 1.0, static_cast<int>(n));
    for (vtkIdType j = 0; j < n; ++j)
    {
      const vtkIdType local = type == VTK_WEDGE ? wedge[j] : j;
      double x[3];
      this->Cell->GetPoints()->GetPoint(local, x);
      this->Triangulator->InsertPoint(
        this->Cell->GetPointId(local), x, const_cast<double*>(parametric + 3 * j), 0);
    }
    if (this->Cell->IsPrimaryCell())
    {
      this->Triangulator->TemplateTriangulate(
        type, static_cast<int>(n), this->Cell->GetNumberOfEdges());
    }
    else
    {
      this->Triangulator->Triangulate();
    }
    this->Points->Reset();
    this->Triangulator->AddTetras(0, this->Ids, this->Points);
  }

  vtkNew<vtkGenericCell> Cell;
  vtkNew<vtkOrderedTriangulator> Triangulator;
  vtkNew<vtkIdList> Ids;
  vtkNew<vtkPoints> Points;
  std::unordered_map<std::uint64_t, std::vector<int>> Cache;
};
}

//------------------------------------------------------------------------------
void CellTetrahedra::Build(vtkDataSet* input, const unsigned char* knownDefects)
{
  const vtkIdType cells = input->GetNumberOfCells();
  this->Offsets.assign(1, 0);
  this->Offsets.reserve(cells + 1);
  this->Tetrahedra.clear();
  this->InnerOffsets.assign(1, 0);
  this->InnerFaces.clear();
  this->MaximumEdgeLength = 0;
  CellChecker checker(input);
  VTKTriangulation triangulation;
  vtkIdType defects[static_cast<int>(CellDefect::Count)] = {};

  for (vtkIdType c = 0; c < cells; ++c)
  {
    // The cells the sort leaves out (CellChecker) are not split either: nothing of them is
    // drawn, and nothing of them (an edge length, say) affects how the rest is drawn.  Cells
    // that are not convex are split as the rest: the sort orders their tetrahedra.
    CellDefect defect = knownDefects ? static_cast<CellDefect>(knownDefects[c]) : checker.Check(c);
    if (knownDefects && (defect == CellDefect::None || defect == CellDefect::NonConvex) &&
      checker.Check(c, false) != CellDefect::None)
    {
      defect = CellDefect::BadIds; // cannot happen: the sort has read the same cell
    }
    const vtkIdType firstTetrahedron = static_cast<vtkIdType>(this->Tetrahedra.size());
    if (defect == CellDefect::None && input->GetCellType(c) != VTK_TETRA)
    {
      triangulation.Split(input, c, this->Tetrahedra);
    }
    else if (defect == CellDefect::None || defect == CellDefect::NonConvex)
    {
      SplitCell(checker, input, c, this->Tetrahedra, defect == CellDefect::NonConvex);
    }
    else
    {
      ++defects[static_cast<int>(defect)];
    }
    const vtkIdType lastTetrahedron = static_cast<vtkIdType>(this->Tetrahedra.size());
    this->Offsets.push_back(lastTetrahedron);

    // Faces shared by two pieces of this cell.
    for (vtkIdType t = firstTetrahedron; t < lastTetrahedron; ++t)
    {
      for (vtkIdType u = t + 1; u < lastTetrahedron; ++u)
      {
        const auto& a = this->Tetrahedra[t];
        const auto& b = this->Tetrahedra[u];
        InnerFace shared{ static_cast<std::int32_t>(t), static_cast<std::int32_t>(u), { 0, 0, 0 },
          -1 };
        int common = 0;
        for (vtkIdType id : a)
        {
          if (std::find(b.begin(), b.end(), id) != b.end())
          {
            if (common < 3)
            {
              shared.Face[common] = id;
            }
            ++common;
          }
          else
          {
            shared.Apex = id;
          }
        }
        if (common == 3 && shared.Apex >= 0)
        {
          this->InnerFaces.push_back(shared);
        }
      }
    }
    this->InnerOffsets.push_back(static_cast<vtkIdType>(this->InnerFaces.size()));
  }

  double p[4][3];
  vtkMath::UninitializeBounds(this->Bounds);
  vtkBoundingBox box;
  for (const auto& t : this->Tetrahedra)
  {
    for (int i = 0; i < 4; ++i)
    {
      input->GetPoint(t[i], p[i]);
      box.AddPoint(p[i]);
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p[i], p[j]));
        if (std::isfinite(d))
        {
          this->MaximumEdgeLength = std::max(this->MaximumEdgeLength, d);
        }
      }
    }
  }
  if (box.IsValid())
  {
    box.GetBounds(this->Bounds);
  }
  this->SkipReason = DescribeDefects(defects);
}

//------------------------------------------------------------------------------
void CellTetrahedra::OrderPiece(vtkIdType c, vtkIdType piece, const double* points, bool parallel,
  const double eye[3], const double direction[3], std::vector<vtkIdType>& order) const
{
  if (piece < 0)
  {
    this->Order(c, points, parallel, eye, direction, order);
    return;
  }
  order.clear();
  if (piece < this->Offsets[c + 1] - this->Offsets[c])
  {
    order.push_back(this->Offsets[c] + piece);
  }
}

//------------------------------------------------------------------------------
void CellTetrahedra::Order(vtkIdType c, const double* points, bool parallel, const double eye[3],
  const double direction[3], std::vector<vtkIdType>& order) const
{
  const vtkIdType first = this->Offsets[c], last = this->Offsets[c + 1];
  order.clear();
  if (last - first <= 1)
  {
    if (last > first)
    {
      order.push_back(first);
    }
    return;
  }
  // Kahn's algorithm over "drawn before" from the shared faces: the piece on the eye's
  // side of a shared face is in front.
  const int n = static_cast<int>(last - first);
  ScratchArray<int, 64> before(n);
  std::fill(before.data(), before.data() + n, 0);
  std::vector<std::pair<int, int>> edges;
  for (vtkIdType k = this->InnerOffsets[c]; k < this->InnerOffsets[c + 1]; ++k)
  {
    const InnerFace& f = this->InnerFaces[k];
    const double* a = points + 3 * f.Face[0];
    const double* b = points + 3 * f.Face[1];
    const double* d = points + 3 * f.Face[2];
    const double apexSide = Orientation(a, b, d, points + 3 * f.Apex);
    double eyeSide;
    if (parallel)
    {
      const double far[3] = { a[0] - direction[0], a[1] - direction[1], a[2] - direction[2] };
      eyeSide = Orientation(a, b, d, far);
    }
    else
    {
      eyeSide = Orientation(a, b, d, eye);
    }
    if (apexSide == 0 || eyeSide == 0)
    {
      continue;
    }
    const int firstLocal = static_cast<int>(f.First - first);
    const int secondLocal = static_cast<int>(f.Second - first);
    // Eye on First's side: First in front, Second drawn before it.
    if ((apexSide > 0) == (eyeSide > 0))
    {
      edges.emplace_back(secondLocal, firstLocal);
    }
    else
    {
      edges.emplace_back(firstLocal, secondLocal);
    }
  }
  for (const auto& e : edges)
  {
    ++before[e.second];
  }
  std::vector<int> ready;
  for (int i = 0; i < n; ++i)
  {
    if (before[i] == 0)
    {
      ready.push_back(i);
    }
  }
  std::vector<std::uint8_t> done(n, 0);
  while (static_cast<int>(order.size()) < n)
  {
    if (ready.empty())
    {
      // A cycle can only come from a cell that is not convex: draw the rest as they come.
      for (int i = 0; i < n; ++i)
      {
        if (!done[i])
        {
          ready.push_back(i);
          break;
        }
      }
    }
    const int i = ready.back();
    ready.pop_back();
    if (done[i])
    {
      continue;
    }
    done[i] = 1;
    order.push_back(first + i);
    for (const auto& e : edges)
    {
      if (e.first == i && !done[e.second] && --before[e.second] == 0)
      {
        ready.push_back(e.second);
      }
    }
  }
}

}
