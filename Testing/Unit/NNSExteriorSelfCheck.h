// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSExteriorSelfCheck.h
 * @brief The exterior space (vtkNNSExteriorSpace.h) against brute force, for the tests.
 *
 * Random points of the box must lie in a solid leaf exactly when some cell holds them, and
 * along random segments every change of region -- a cell or an empty leaf, one of them a leaf
 * -- must cross a piece of plane the exterior space lists between the two, each on its side.
 * The cells are found by brute force from their face planes, so every cell must have planes.
 */
#ifndef NNSExteriorSelfCheck_h
#define NNSExteriorSelfCheck_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSExteriorSpace.h"

namespace nnsexterior
{

/// What to check, and what the check found.
struct SelfCheck
{
  int Points = 2000;  // random points: is each one's leaf solid exactly when in a cell?
  int Segments = 100; // random segments, each walked in Steps steps: where the region
  int Steps = 1000;   // changes, do the two share a piece of plane, each on its side?
  long long WrongLeaves = 0, Changes = 0, Missing = 0, WrongSides = 0;
  long long SolidButEmpty = 0; // of WrongLeaves: a solid leaf where no cell is
};

/// Run `check` on `exterior`, built from `cells` with keepRegions (ExteriorSpace::Build).
void RunSelfCheck(
  const nnsvolume::ConvexCells& cells, const nnsvolume::ExteriorSpace& exterior, SelfCheck& check);

}

#endif
