// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSOrderings.h
 * @brief  The three ways vtkNNSVisibilitySort orders cells for one view (private).
 *
 * - RoughOrder: stage 2 of Stein, Becker & Max (1994), "The Sorting Algorithm": by the Z
 *   of each cell's rearmost vertex, farthest first (the paper's "QuickSort only" mode).
 * - ListOrder: stage 3, the paper's own fine tuning of the rough list: the head P is
 *   drawn once Test_Polyhedra(P, Q) holds for every Q behind P's frontmost Z; a failing Q
 *   is tagged and moved to the head; meeting a tagged Q again is a cycle, broken by
 *   drawing first whichever of P and Q has its nearest vertex farther from the eye.
 *   Both: vtkNNSListOrder.h.
 * - GraphOrder: as exact, and fast.  Along any viewing ray the cells met one after the
 *   other either share the face the ray crosses -- and that face's plane says which is in
 *   front, with no test at all -- or both have a face no other cell shares (a boundary:
 *   the mesh's outside, a cavity, a sliding interface).  So the "must be drawn before"
 *   relation on face neighbours plus the paper's tests on the pairs of boundary cells
 *   whose projections overlap orders every pair of cells on every ray, by transitivity.
 *   A topological order of that relation is therefore exact; its strongly connected
 *   components are the cycles, broken by the paper's rule.  With an ExteriorSpace
 *   (vtkNNSExteriorSpace.h) the boundary pairs are not compared: the empty space's convex
 *   leaves become nodes of the relation too, each piece of plane between two regions an
 *   edge, and only what the leaves cannot order is compared.  vtkNNSGraphOrder.h, and for
 *   its parts:
 *   - vtkNNSFaceRelations.h: the order of face neighbours;
 *   - vtkNNSCandidatePairs.h, vtkNNSScreenBins.h, vtkNNSPairVerdicts.h: the boundary pairs
 *     whose screen boxes overlap, and the paper's tests on them;
 *   - vtkNNSCompressedRows.h, vtkNNSComponentWalker.h, vtkNNSCycleBreaking.h: the relation,
 *     its strongly connected components, and their cycles broken;
 *   - vtkNNSExteriorGraphOrder.h, vtkNNSExteriorCycles.h: the order through the exterior
 *     space's leaves, and within its cycles;
 *   - vtkNNSRelationThenDepth.h, vtkNNSNearestFirst.h: the relation, then depth, where cells
 *     overlap.
 *
 * This header includes the three orderings, their statistics and OrderByRelationThenDepth,
 * for callers.  Not part of the public API, nor exported: the unit tests link the sort's
 * private objects (Testing/CMakeLists.txt).
 */

#ifndef vtkNNSOrderings_h
#define vtkNNSOrderings_h

#include "vtkNNSGraphOrder.h"
#include "vtkNNSListOrder.h"
#include "vtkNNSOrderingStatistics.h"
#include "vtkNNSRelationThenDepth.h"

#endif
