// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSScreenView.h"

#include "vtkNNSScreenHulls.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <atomic>

namespace nnsvolume
{
namespace
{

// Row r of a 4x4 matrix (row-major) applied to the point p.
double Row(const double* matrix, int r, const double* p)
{
  const double* a = matrix + 4 * r;
  return a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + a[3];
}

// Takes model points to screen space, for vtkSMPTools::For: x and y through the composite
// projection, then a perspective-corrected Z that grows away from the eye.
struct ProjectPoints
{
  const double* Model;
  double* Screen;
  const double* ToClip;
  const double* ToEye;
  bool Parallel;
  std::atomic<bool>& Behind; // set where a point is on or behind the eye plane

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double* p = this->Model + 3 * i;
      double* out = this->Screen + 3 * i;
      const double x = Row(this->ToClip, 0, p);
      const double y = Row(this->ToClip, 1, p);
      if (this->Parallel)
      {
        out[0] = x;
        out[1] = y;
        out[2] = -Row(this->ToEye, 2, p);
        continue;
      }
      const double w = Row(this->ToClip, 3, p);
      if (w > 0)
      {
        out[0] = x / w;
        out[1] = y / w;
        out[2] = -1.0 / w; // affine along projected lines; grows away from the eye
      }
      else
      {
        out[0] = x;
        out[1] = y;
        out[2] = -Infinity; // on or behind the eye plane: nearer than anything in front
        this->Behind.store(true, std::memory_order_relaxed);
      }
    }
  }
};

// ScreenView::ScreenTurn: how a triangle's turn on screen tells the side of its plane the
// eye is on.  Projects one triangle in front of the eye, whose side is known, as the points
// are projected.
int ScreenTurnOf(
  const double* toClip, bool parallel, const double eye[3], const double direction[3])
{
  double a[3], u[3], v[3], d[3] = { direction[0], direction[1], direction[2] };
  vtkMath::Normalize(d);
  vtkMath::Perpendiculars(d, u, v, 0);
  const double scale = std::max(1.0, vtkMath::Norm(eye));
  double probe[3][3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = eye[k] + scale * d[k];
    probe[0][k] = a[k];
    probe[1][k] = a[k] + scale * u[k];
    probe[2][k] = a[k] + scale * v[k];
  }
  double screen[3][2];
  for (int i = 0; i < 3; ++i)
  {
    const double w = parallel ? 1.0 : Row(toClip, 3, probe[i]);
    screen[i][0] = Row(toClip, 0, probe[i]) / w;
    screen[i][1] = Row(toClip, 1, probe[i]) / w;
  }
  const double turn = (screen[1][0] - screen[0][0]) * (screen[2][1] - screen[0][1]) -
    (screen[1][1] - screen[0][1]) * (screen[2][0] - screen[0][0]);
  double normal[3];
  vtkMath::Cross(u, v, normal); // the probe's normal; the eye is on the side -d of it
  const double facing = -vtkMath::Dot(normal, d);
  return (turn > 0) == (facing > 0) ? 1 : -1;
}
}

//------------------------------------------------------------------------------
void ScreenView::Transform(vtkDataSet* input, vtkCamera* camera, vtkMatrix4x4* model)
{
  // Stage 1 of the paper: all viewing transformations, then a perspective-corrected Z.
  // The aspect ratio only scales screen X, which changes no visibility relation.
  vtkNew<vtkMatrix4x4> toClip, toEye;
  vtkMatrix4x4::Multiply4x4(
    camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0), model, toClip);
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), model, toEye);
  this->Parallel = camera->GetParallelProjection() != 0;
  this->PlaceEye(toEye);

  this->ForgetCaches();
  const vtkIdType n = input->GetNumberOfPoints();
  this->Model = this->Points.Read(input);
  this->Screen.resize(3 * static_cast<size_t>(n));
  std::atomic<bool> behind(false);
  ProjectPoints project{ this->Model, this->Screen.data(), toClip->GetData(), toEye->GetData(),
    this->Parallel, behind };
  vtkSMPTools::For(0, n, project);
  this->AnyBehindEye = behind.load();

  this->ScreenTurn = ScreenTurnOf(toClip->GetData(), this->Parallel, this->Eye, this->Direction);
}

//------------------------------------------------------------------------------
void ScreenView::PlaceEye(vtkMatrix4x4* toEye)
{
  vtkNew<vtkMatrix4x4> fromEye;
  vtkMatrix4x4::Invert(toEye, fromEye);
  const double origin[4] = { 0, 0, 0, 1 };
  const double forward[4] = { 0, 0, -1, 0 };
  double eye[4], direction[4];
  fromEye->MultiplyPoint(origin, eye);
  fromEye->MultiplyPoint(forward, direction);
  for (int k = 0; k < 3; ++k)
  {
    this->Eye[k] = eye[3] != 0 ? eye[k] / eye[3] : eye[k];
    this->Direction[k] = direction[k];
  }
  const double* e = toEye->GetData();
  for (int k = 0; k < 4; ++k)
  {
    this->Depth[k] = -e[8 + k]; // (eye space looks down -z)
  }
}

//------------------------------------------------------------------------------
void ScreenView::ComputeExtents(const ConvexCells& cells, const std::vector<std::int32_t>* list,
  bool forPairTests, bool facingSigns)
{
  this->ForgetCaches();
  const vtkIdType n = cells.GetNumberOfCells();
  this->AssignSlots(n, list);
  const vtkIdType slots = list ? static_cast<vtkIdType>(list->size()) : n;
  this->Extents.resize(slots);
  if (forPairTests)
  {
    this->ReserveCaches(cells, list, slots, facingSigns);
  }
  // One pass over the cells' points and planes for all three: three passes would each miss
  // the cache on the same scattered cells.
  vtkSMPTools::For(0, slots,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType slot = begin; slot < end; ++slot)
      {
        this->ComputeSlot(cells, slot, list ? (*list)[slot] : slot, forPairTests);
      }
    });
}

//------------------------------------------------------------------------------
void ScreenView::AssignSlots(vtkIdType n, const std::vector<std::int32_t>* list)
{
  if (!list)
  {
    this->Slots.clear();
    this->Listed.clear();
    return;
  }
  if (static_cast<vtkIdType>(this->Slots.size()) != n)
  {
    this->Slots.assign(n, -1);
  }
  else
  {
    for (std::int32_t c : this->Listed)
    {
      this->Slots[c] = -1;
    }
  }
  this->Listed = *list;
  for (size_t i = 0; i < this->Listed.size(); ++i)
  {
    this->Slots[this->Listed[i]] = static_cast<std::int32_t>(i);
  }
}

//------------------------------------------------------------------------------
void ScreenView::ReserveCaches(const ConvexCells& cells, const std::vector<std::int32_t>* list,
  vtkIdType slots, bool facingSigns)
{
  this->HullSizes.resize(slots);
  this->HullOffsets.resize(slots);
  this->SignOffsets.resize(slots);
  vtkIdType hullTotal = 0;
  std::int32_t signTotal = 0;
  for (vtkIdType slot = 0; slot < slots; ++slot)
  {
    const vtkIdType c = list ? (*list)[slot] : slot;
    this->HullOffsets[slot] = hullTotal;
    hullTotal += 2 * HullRoom(cells.NumberOfPoints(c));
    const bool signs = facingSigns && cells.HasPlanes(c);
    this->SignOffsets[slot] = signs ? signTotal : -1;
    signTotal += signs ? cells.NumberOfFaces(c) : 0;
  }
  this->HullPoints.resize(hullTotal);
  this->SignStore.resize(signTotal);
}

//------------------------------------------------------------------------------
void ScreenView::ComputeSlot(
  const ConvexCells& cells, vtkIdType slot, vtkIdType c, bool forPairTests)
{
  Extent& e = this->Extents[slot];
  e = Extent();
  const ConvexCells::PointId* ids = cells.Points(c);
  for (int i = 0; i < cells.NumberOfPoints(c); ++i)
  {
    e.Add(this->Point(ids[i]));
  }
  if (!forPairTests)
  {
    return;
  }
  this->HullSizes[slot] = ProjectedHull(cells, *this, c,
    reinterpret_cast<double(*)[2]>(this->HullPoints.data() + this->HullOffsets[slot]));
  if (this->SignOffsets[slot] >= 0)
  {
    const FacePlane* planes = cells.Planes(c);
    std::int8_t* signs = this->SignStore.data() + this->SignOffsets[slot];
    for (int f = 0; f < cells.NumberOfFaces(c); ++f)
    {
      const double facing = this->Facing(planes[f]);
      signs[f] = facing > 0 ? 1 : (facing < 0 ? -1 : 0);
    }
  }
}

//------------------------------------------------------------------------------
void ScreenView::ForgetCaches()
{
  this->HullSizes.clear();
  this->HullOffsets.clear();
  this->SignOffsets.clear();
}

//------------------------------------------------------------------------------
void ScreenView::ClearCaches()
{
  this->ForgetCaches();
  this->HullSizes.shrink_to_fit();
  this->HullOffsets.shrink_to_fit();
  this->HullPoints.clear();
  this->HullPoints.shrink_to_fit();
  this->SignOffsets.shrink_to_fit();
  this->SignStore.clear();
  this->SignStore.shrink_to_fit();
}

//------------------------------------------------------------------------------
size_t ScreenView::GetMemorySize() const
{
  return this->Screen.capacity() * sizeof(double) + this->Points.GetCopySize() +
    this->Extents.capacity() * sizeof(Extent) +
    (this->Slots.capacity() + this->Listed.capacity()) * sizeof(std::int32_t);
}

//------------------------------------------------------------------------------
double ScreenView::Facing(const FacePlane& plane) const
{
  if (this->Parallel)
  {
    return -vtkMath::Dot(plane.N, this->Direction);
  }
  return vtkMath::Dot(plane.N, this->Eye) + plane.D; // the plane's value at the eye
}

}
