// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSPairTests.h
 * @brief  The paper's five tests between two convex cells, for one view (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": given P and Q, find a separating
 * plane that tells whether P may be drawn before Q, in tests of rising cost:
 *  1. no overlap of the X extents, 2. of the Y extents (screen space);
 *  3. P behind a back-facing face plane of Q; 4. Q in front of a front-facing face plane
 *     of P (both honouring each face's tolerance delta, section "Non-planar Faces");
 *  5. EdgeIntersection: where projected edges of P and Q cross, the nearer one is in front.
 *
 * The face planes are kept in model coordinates: a projective map keeps every point in
 * front of the eye on the same side of a plane, so tests 3 and 4 answer as they would in
 * the paper's screen space, and delta stays a length of the mesh.
 *
 * Screen space here is (x, y) normalised device coordinates and a perspective-corrected Z
 * that grows away from the eye: -1/w under perspective (affine along every projected line,
 * like the paper's Z), the eye-space depth under parallel projection.  A vertex on or
 * behind the eye plane has Z = -infinity and no screen position; tests in screen space
 * are not used for its cell.
 *
 * Not part of the public API, nor exported: the unit tests compile this file in
 * (Testing/CMakeLists.txt).
 */

#ifndef vtkNNSPairTests_h
#define vtkNNSPairTests_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkNNSConvexCells.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

class vtkCamera;
class vtkDataArray;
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

/// What the paper's tests count: how many pairs reached each test and were decided there.
struct PairStatistics
{
  // [0..4]: tests 1 to 5; [5]: the ray through the overlap of the projections; [6]: the exact
  // silhouette comparison of the graph sort; [7]: a pair's plane found once per mesh,
  // separating or of least overlap (CompareSeparated, CompareOverlapping).
  static constexpr int Stages = 8;
  long long Reached[Stages] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  long long Decided[Stages] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  void Add(const PairStatistics& o)
  {
    for (int i = 0; i < Stages; ++i)
    {
      this->Reached[i] += o.Reached[i];
      this->Decided[i] += o.Decided[i];
    }
  }
};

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
  /// allocation cost its page faults every frame.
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

/// The answer of an exact comparison of two cells.
enum class Order
{
  None,        // no common ray (or touching only): any order
  FirstBehind, // the first cell is behind: it must be drawn first
  SecondBehind // the second cell is behind
};

/**
 * The paper's Test_Polyhedra(P, Q): true when P may be drawn before Q.  Both cells need
 * planes (ConvexCells::ComputePlanes).  The paper's pseudo-code writes the fifth test as
 * "Q != EdgeIntersection(P, Q)" with EdgeIntersection returning the polyhedron in front;
 * drawn back to front, P may go first exactly when Q is the one in front, which is what
 * this function does.  Where no projected edges cross at different Z, the projections are
 * apart (any order), nested, or meet only along shared edges; one viewing ray through the
 * middle of their overlap then settles the order.  In the nested case the paper's argument
 * (Figure 5(b)) gives the same answer; the ray also covers the cases it does not.
 */
bool TestPolyhedra(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q,
  PairStatistics* statistics);

/**
 * The exact relation of two cells for the graph sort: which one must be drawn first, if
 * any ray meets both.  Silhouettes are compared exactly first, so a pair whose screen
 * boxes overlap but whose projections do not is given no order at all.
 */
Order CompareCells(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  PairStatistics* statistics);

/**
 * A plane n.x + d (plane[0..2] = n, unit, plane[3] = d) with all of cell p's vertices on its
 * negative side and all of q's on its positive side, within the smaller of the two cells'
 * smallest face delta (round-off): along a face normal of p or of q (the planes of tests 3
 * and 4), else along the cross product of an edge of each (where test 5 decides), the two
 * cells' spans of vertices are apart, and the plane lies halfway between them.  Two
 * disjoint convex cells always have such a direction (the separating axis theorem for
 * convex polyhedra); every ray that meets both then meets the one on the eye's side of the
 * plane first, whatever the view.  Found once per mesh for the pairs the sort compares in
 * every view (CompareSeparated).  False when there is none: the cells overlap (or do within
 * a face's deviation from its plane), or a cell has no planes; cells with more than 4,096
 * edge pairs are tried along their face normals only.  `model`: 3 doubles per point.
 *
 * With `least` (4 doubles), also the plane of least overlap: among the same directions, the
 * one along which the two spans overlap least (for two convex polyhedra, the direction of
 * their penetration depth), through the middle of that overlap, oriented as the smaller
 * of the two ways apart; NaN when no direction has numbers.  The separating plane itself
 * when there is one.  With `least` and `overlapping`, whether the two overlap for certain:
 * every direction was tried (not beyond 4,096 edge pairs) and along each the spans overlap
 * by more than the tolerance.  Their overlap then has volume, and their projections
 * overlap from every eye (CompareOverlapping).
 */
bool FindSeparatingPlane(const ConvexCells& cells, const double* model, vtkIdType p, vtkIdType q,
  double plane[4], double* least = nullptr, bool* overlapping = nullptr);

/**
 * CompareCells for cells a and b with a plane from FindSeparatingPlane(a, b) (separating, or
 * of least overlap): the screen tests as there (extents, silhouettes), then the eye's side
 * of the plane in place of tests 3 to 5 -- one evaluation instead of every face plane and
 * edge pair.  Where the eye lies in the plane, within round-off, or a vertex is behind the
 * eye, CompareCells.
 */
Order CompareSeparated(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  const double plane[4], PairStatistics* statistics);

/**
 * CompareSeparated for two cells that overlap for certain (FindSeparatingPlane's
 * `overlapping`), with their plane of least overlap: their projections overlap from every
 * eye, so no screen test and no cell data -- the eye's side of the plane alone, counted as
 * test 8.  No order (None) where the eye lies in the plane within round-off: no order of
 * overlapping cells is right there, and the paper's tests would need the cells' screen data.
 */
Order CompareOverlapping(const ScreenView& view, const double plane[4], PairStatistics* statistics);

/// Tests 3 and 4 alone: is P behind a back-plane of Q, or Q in front of a front-plane of P?
bool BehindBackPlane(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q);
bool InFrontOfFrontPlane(
  const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q);

/// Test 5 alone: +1 when Q is nearer where projected edges cross, -1 when P is, 0 if none.
int EdgeIntersection(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q);

/// Do the projections of two cells (in front of the eye) overlap with positive area?
bool SilhouettesOverlap(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b);

}

#endif
