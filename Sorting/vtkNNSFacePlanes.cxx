// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSFacePlanes.h"

#include "vtkNNSConvexCells.h"

#include "vtkDataSet.h"
#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace nnsvolume
{
namespace
{
using PointId = ConvexCells::PointId;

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

// The outward planes of the cells that have planes (ConvexCells::HasPlanes), into Store at
// each cell's PlaneIndex, for vtkSMPTools::For over the cells.
struct FitCellPlanes
{
  const ConvexCells& Cells;
  vtkDataSet* Input;
  FacePlane* Store;
  double DeltaFloor;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    std::vector<std::array<double, 3>> p;
    std::vector<std::array<double, 3>> face;
    for (vtkIdType c = begin; c < end; ++c)
    {
      if (!this->Cells.HasPlanes(c))
      {
        continue;
      }
      this->FitCell(c, p, face);
    }
  }

  // Cell c's planes; p and face are scratch space for its points and a face's.
  void FitCell(vtkIdType c, std::vector<std::array<double, 3>>& p,
    std::vector<std::array<double, 3>>& face) const
  {
    const int n = this->Cells.NumberOfPoints(c);
    p.resize(n);
    double centre[3] = { 0, 0, 0 };
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN };
    for (int i = 0; i < n; ++i)
    {
      this->Input->GetPoint(this->Cells.Points(c)[i], p[i].data());
      for (int k = 0; k < 3; ++k)
      {
        centre[k] += p[i][k] / n;
        lo[k] = std::min(lo[k], p[i][k]);
        hi[k] = std::max(hi[k], p[i][k]);
      }
    }
    const double diameter = std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi));
    FacePlane* planes = this->Store + this->Cells.PlaneIndex(c);
    const int faces = this->Cells.NumberOfFaces(c);
    for (int f = 0; f < faces; ++f)
    {
      const int* local;
      const int nv = this->Cells.FaceVertices(c, f, local);
      face.resize(nv);
      for (int k = 0; k < nv; ++k)
      {
        face[k] = p[local[k]];
      }
      this->FitFace(face, nv, centre, diameter, planes[f]);
    }
  }

  // The plane of the face of nv points, outward from the cell's centre, and its delta.
  void FitFace(const std::vector<std::array<double, 3>>& face, int nv, const double centre[3],
    double diameter, FacePlane& plane) const
  {
    double normal[3], centroid[3];
    NewellNormal(reinterpret_cast<const double(*)[3]>(face.data()), nv, normal, centroid);
    const double length = vtkMath::Norm(normal);
    // A face of no area (or a NaN point) defines no plane: Delta < 0 marks it unusable.
    if (!(length > 1e-300) || !std::isfinite(length) || !(diameter > 0))
    {
      return;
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
    plane.Delta = deviation + this->DeltaFloor * diameter;
  }
};

// The shared faces' planes in floats (ConvexCells::GetSharedPlanes()), into Out, for
// vtkSMPTools::For over the shared faces.
struct FitSharedPlanes
{
  const ConvexCells& Cells;
  vtkDataSet* Input;
  std::array<float, 4>* Out;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      this->FitFace(i);
    }
  }

  // Shared face i's plane, left not a number where it is not good to a float's precision.
  void FitFace(vtkIdType i) const
  {
    const SharedFace& shared = this->Cells.GetSharedFaces()[i];
    const int* local;
    const int nv = this->Cells.FaceVertices(shared.A, shared.FaceOfA, local);
    double n[3], a[3];
    double sign = shared.Sign; // (SharedNewell has turned a polygon's normal already)
    if (nv == 3)
    {
      double b[3], c[3], u[3], v[3];
      this->Input->GetPoint(this->Cells.Points(shared.A)[local[0]], a);
      this->Input->GetPoint(this->Cells.Points(shared.A)[local[1]], b);
      this->Input->GetPoint(this->Cells.Points(shared.A)[local[2]], c);
      vtkMath::Subtract(b, a, u);
      vtkMath::Subtract(c, a, v);
      vtkMath::Cross(u, v, n);
      // (The per-view points' turn decides a triangle otherwise: the plane must be good to
      // a float's precision, some 3e-12 off over the sine.)
      if (!(vtkMath::Norm(n) > 1e-4 * vtkMath::Norm(u) * vtkMath::Norm(v)))
      {
        return;
      }
    }
    else
    {
      // The plane SharedFaceNormal gives, the one the per-view pass otherwise evaluates.
      vtkDataSet* input = this->Input;
      SharedNewell(
        this->Cells, shared, [input](PointId id, double x[3]) { input->GetPoint(id, x); }, n, a);
      sign = 1;
    }
    const double length = vtkMath::Norm(n);
    if (!(length > 0) || !std::isfinite(length))
    {
      return;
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
      return;
    }
    this->Out[i] = { static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]),
      static_cast<float>(d) };
  }
};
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
  FitCellPlanes cellPlanes{ *this, input, this->PlaneStore.data(), deltaFloor };
  vtkSMPTools::For(0, numberOfCells, cellPlanes);

  const float none = std::numeric_limits<float>::quiet_NaN();
  this->SharedPlanes.assign(this->SharedFaces.size(), { none, none, none, none });
  FitSharedPlanes sharedPlanes{ *this, input, this->SharedPlanes.data() };
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->SharedFaces.size()), sharedPlanes);
}

}
