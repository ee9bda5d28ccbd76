// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSScreenView.h
 * @brief  One view's screen space: every point taken there, each cell's screen extent, and
 *         the per-view hulls and facing signs the pair tests read (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm", stage 1: "applies all viewing
 * transformations on the vertices to obtain the screen coordinates with a perspective
 * corrected Z".  The extents are what the rough sort (stage 2) and tests 1 and 2 read.
 *
 * Screen space here is (x, y) normalised device coordinates and a perspective-corrected Z
 * that grows away from the eye: -1/w under perspective (affine along every projected line,
 * like the paper's Z), the eye-space depth under parallel projection.  A vertex on or
 * behind the eye plane has Z = -infinity and no screen position; tests in screen space
 * are not used for its cell.
 *
 * Not part of the public API, nor exported: the unit tests link the sort's private objects
 * (Testing/CMakeLists.txt).
 */

#ifndef vtkNNSScreenView_h
#define vtkNNSScreenView_h

#include "vtkNNSConvexCells.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

class vtkCamera;
class vtkDataSet;
class vtkMatrix4x4;

namespace nnsvolume
{

/// Is screen Z a nearer the eye than b, beyond round-off?  Z values closer than a relative
/// 1e-12 are equal: touching edges, shared vertices.
inline bool NearerThan(double a, double b)
{
  return a < b - 1e-12 * (std::abs(a) + std::abs(b)) - 1e-300;
}

/// Per-view data: screen-space points, the eye, per-cell screen extents.
class ScreenView
{
public:
  /// Stage 1: take every point of input to screen space for camera and model transform.
  void Transform(vtkDataSet* input, vtkCamera* camera, vtkMatrix4x4* model);

  /**
   * Screen extents of every cell (no list), or of the listed cells only: each listed cell's
   * per-view data then lies at its place in the list (its slot), so that the data of a few
   * thousand cells scattered through a large mesh lies together in memory.  With
   * `forPairTests`, also each cell's projected hull and the facing signs of its face planes
   * (Hull(), FacingSigns()), made once per view so that the pair tests, which meet a cell in
   * many pairs, do not make them per pair; without, forgets them (as Transform() and
   * ClearCaches() do).  Without `facingSigns`, no facing signs: for pairs with a kept plane
   * (CompareSeparated), which need them only where the eye lies in the plane (and
   * SeparatedByFace then evaluates the planes itself).
   */
  void ComputeExtents(const ConvexCells& cells, const std::vector<std::int32_t>* list,
    bool forPairTests = false, bool facingSigns = true);

  bool Parallel = false;
  bool AnyBehindEye = false; // has any point Z = -infinity (on or behind the eye plane)?
  /// +1 when a triangle turning counterclockwise on screen has the eye on the side its
  /// right-handed normal points to, -1 when on the other side (a mirroring transform).
  int ScreenTurn = 1;
  double Eye[3] = { 0, 0, 0 };        // perspective: the eye in model coordinates
  double Direction[3] = { 0, 0, -1 }; // parallel: the direction of projection, model coords
  /// The eye-space depth of a model point p, Depth . (p, 1): its distance in front of the
  /// eye along the view direction (any projection; grows away from the eye).
  double Depth[4] = { 0, 0, 1, 0 };
  std::vector<double> Screen; // 3 per point: x, y, Z
  /// 3 per point: the input's points, model coordinates (read in place or copied when they
  /// change, not every frame: ModelPoints).
  const double* Model = nullptr;
  ModelPoints Points;

  struct Extent
  {
    // Z[0]: frontmost, Z[1]: rearmost
    double X[2] = { Infinity, -Infinity }, Y[2] = { Infinity, -Infinity },
           Z[2] = { Infinity, -Infinity };
    bool BehindEye = false; // a vertex on or behind the eye plane (or not a number)

    /// Grow by screen point p.
    void Add(const double* p)
    {
      if (!(p[2] > -Infinity) || !std::isfinite(p[0]) || !std::isfinite(p[1]) || std::isnan(p[2]))
      {
        this->BehindEye = true;
      }
      this->X[0] = std::min(this->X[0], p[0]);
      this->X[1] = std::max(this->X[1], p[0]);
      this->Y[0] = std::min(this->Y[0], p[1]);
      this->Y[1] = std::max(this->Y[1], p[1]);
      this->Z[0] = std::min(this->Z[0], p[2]);
      this->Z[1] = std::max(this->Z[1], p[2]);
    }
  };
  /// Cell c's screen extent, made by ComputeExtents (empty for a cell it did not list).
  const Extent& GetExtent(vtkIdType c) const
  {
    if (this->Slots.empty())
    {
      return this->Extents[c];
    }
    const std::int32_t slot = this->Slots[c];
    return slot >= 0 ? this->Extents[slot] : this->NoExtent;
  }

  /// Cell c's hull (counterclockwise, HullSize(c) points of 2 doubles), or nullptr if none.
  const double (*Hull(vtkIdType c) const)[2]
  {
    const std::int32_t slot = this->HullOffsets.empty() ? -1 : this->Slot(c);
    if (slot < 0)
    {
      return nullptr;
    }
    return reinterpret_cast<const double(*)[2]>(this->HullPoints.data() + this->HullOffsets[slot]);
  }
  int HullSize(vtkIdType c) const { return this->HullSizes[this->Slot(c)]; }

  /// Cell c's facing signs (+1, -1, 0: edge-on or not a number), or nullptr if none.
  const std::int8_t* FacingSigns(vtkIdType c) const
  {
    const std::int32_t slot = this->SignOffsets.empty() ? -1 : this->Slot(c);
    if (slot < 0 || this->SignOffsets[slot] < 0)
    {
      return nullptr;
    }
    return this->SignStore.data() + this->SignOffsets[slot];
  }

  /// Free the hulls and facing signs (GraphOrder does, so that they cost little between
  /// frames).  The extents and slots keep their memory: made again each frame, a large
  /// allocation would cost its page faults every frame.
  void ClearCaches();

  const double* Point(vtkIdType id) const { return this->Screen.data() + 3 * id; }
  const double* ModelPoint(vtkIdType id) const { return this->Model + 3 * id; }

  /// Facing of a plane: > 0 front-facing (eye on its outer side), < 0 back-facing.
  double Facing(const FacePlane& plane) const;

  /// Bytes held between frames, for the memory benchmark.
  size_t GetMemorySize() const;

private:
  /// Cell c's slot: c itself when every cell has one, -1 when c was not listed.
  std::int32_t Slot(vtkIdType c) const
  {
    return this->Slots.empty() ? static_cast<std::int32_t>(c) : this->Slots[c];
  }
  void ForgetCaches();

  /// Transform's steps: the eye, the direction of projection and Depth, from the
  /// model-to-eye matrix.
  void PlaceEye(vtkMatrix4x4* toEye);

  /// ComputeExtents' steps: give each listed cell its slot (of n cells; no list: every cell
  /// its own); make room for the hull and facing signs of each of the slots; then one
  /// slot's extent and, `forPairTests`, its hull and facing signs.
  void AssignSlots(vtkIdType n, const std::vector<std::int32_t>* list);
  void ReserveCaches(const ConvexCells& cells, const std::vector<std::int32_t>* list,
    vtkIdType slots, bool facingSigns);
  void ComputeSlot(const ConvexCells& cells, vtkIdType slot, vtkIdType c, bool forPairTests);

  std::vector<Extent> Extents;        // per slot
  std::vector<std::int32_t> Slots;    // per cell: its slot, -1: none; empty: every cell its own
  std::vector<std::int32_t> Listed;   // per slot: its cell (empty: every cell its own)
  Extent NoExtent;                    // the extent of a cell not listed
  std::vector<int> HullSizes;         // per slot
  std::vector<vtkIdType> HullOffsets; // per slot: first double of its hull in HullPoints
  std::vector<double> HullPoints;
  std::vector<std::int32_t> SignOffsets; // per slot: first sign in SignStore, -1: no planes
  std::vector<std::int8_t> SignStore;
};

}

#endif
