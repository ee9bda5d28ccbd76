// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSPairTests.h
 * @brief  The paper's five tests between two convex cells, for one view, and the exact
 *         comparison of the graph sort built on them (private).
 *
 * Stein, Becker & Max (1994), "The Sorting Algorithm": given P and Q, find a separating
 * plane that tells whether P may be drawn before Q, in tests of rising cost:
 *  1. no overlap of the X extents, 2. of the Y extents (screen space);
 *  3. P behind a back-facing face plane of Q; 4. Q in front of a front-facing face plane
 *     of P (both honouring each face's tolerance delta, section "Non-planar Faces");
 *  5. EdgeIntersection: where projected edges of P and Q cross, the nearer one is in front.
 * Where test 5 finds no crossing (Figure 5), test 6 follows one viewing ray through the
 * overlap of the projections; the graph sort's exact silhouette comparison (CompareCells)
 * counts as test 7, and a plane found once per mesh (vtkNNSSeparatingPlane.h) as test 8.
 *
 * The face planes are kept in model coordinates: a projective map keeps every point in
 * front of the eye on the same side of a plane, so tests 3 and 4 answer as they would in
 * the paper's screen space, and delta stays a length of the mesh.  Screen space is
 * ScreenView's (vtkNNSScreenView.h).
 *
 * This header also includes the screen view, the screen hulls and the separating planes,
 * for callers of the whole set of pair tests.
 */

#ifndef vtkNNSPairTests_h
#define vtkNNSPairTests_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSScreenHulls.h"
#include "vtkNNSScreenView.h"
#include "vtkNNSSeparatingPlane.h"

namespace nnsvolume
{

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
 * The graph sort's screen tests, counted as tests 1, 2 and 7 in `s`: are the projections of
 * a and b apart -- X extents, Y extents, then the hulls (HullsApart; with `exactArea`, also
 * an overlap of too little area, !SilhouettesOverlap)?  Without `screen` (a vertex behind
 * the eye) they do not apply: tests 1 and 2 are counted as reached only.
 */
bool ProjectionsApart(const ConvexCells& cells, const ScreenView& view, vtkIdType a, vtkIdType b,
  bool screen, bool exactArea, PairStatistics& s);

/// Tests 3 and 4 alone: is P behind a back-plane of Q, or Q in front of a front-plane of P?
bool BehindBackPlane(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q);
bool InFrontOfFrontPlane(
  const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q);

/// Test 5 alone: +1 when Q is nearer where projected edges cross, -1 when P is, 0 if none.
int EdgeIntersection(const ConvexCells& cells, const ScreenView& view, vtkIdType p, vtkIdType q);

}

#endif
