// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCellChecks.h"

#include "vtkArrayDispatch.h"
#include "vtkCellType.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace nnsvolume
{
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
namespace
{
// The checks of the coordinates (finite, within range, a size), then the points x centred on
// the cell and scaled by its size, into y: the thresholds of CheckGeometry hold at every scale.
CellDefect ScaledPoints(
  const std::vector<std::array<double, 3>>& x, std::vector<std::array<double, 3>>& y)
{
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
  y.resize(x.size());
  for (size_t i = 0; i < x.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      y[i][k] = (x[i][k] - centre[k]) / size;
    }
  }
  return CellDefect::None;
}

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
  std::vector<std::array<double, 3>> y;
  const CellDefect range = ScaledPoints(x, y);
  if (range != CellDefect::None)
  {
    return range;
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
namespace
{
using FaceList = std::vector<std::vector<vtkIdType>>;

// The faces of the cell `checker` checked last, as point ids, and for each +1, or -1 where
// a polyhedron's face is listed inside out.
void CellFaces(
  const CellChecker& checker, vtkDataSet* input, FaceList& faces, std::vector<double>& turn)
{
  const CellShape* shape = checker.Shape;
  const vtkIdType* pts = checker.PointIds;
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
}

// The star from apex over the fans of the faces away from it, appended to tetrahedra.  With
// checkTurns, false (and nothing appended) when its pieces do not all turn the same way
// (they overlap: the cell is not star-shaped from apex).
bool AppendStar(vtkIdType apex, const FaceList& faces, const std::vector<double>& turn,
  vtkDataSet* input, bool checkTurns, std::vector<std::array<vtkIdType, 4>>& tetrahedra)
{
  const vtkIdType points = input->GetNumberOfPoints();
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
      if (checkTurns)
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
}
}

//------------------------------------------------------------------------------
void SplitCell(const CellChecker& checker, vtkDataSet* input, vtkIdType vtkNotUsed(cellId),
  std::vector<std::array<vtkIdType, 4>>& tetrahedra, bool anyApex)
{
  FaceList faces;
  std::vector<double> turn;
  CellFaces(checker, input, faces, turn);
  const vtkIdType npts = checker.NumberOfPoints;
  const vtkIdType* pts = checker.PointIds;
  if (faces.empty() || npts < 1)
  {
    return;
  }
  std::vector<vtkIdType> apexes(pts, pts + npts);
  std::sort(apexes.begin(), apexes.end());
  apexes.erase(std::unique(apexes.begin(), apexes.end()), apexes.end());
  // The smallest id first (always, for a convex cell); for a cell that is not convex the
  // first vertex by id from which the cell is star-shaped, else the smallest id after all.
  for (size_t a = 0; a < (anyApex ? apexes.size() : 1); ++a)
  {
    if (AppendStar(apexes[a], faces, turn, input, anyApex, tetrahedra))
    {
      return;
    }
  }
  AppendStar(apexes[0], faces, turn, input, false, tetrahedra);
}

}
