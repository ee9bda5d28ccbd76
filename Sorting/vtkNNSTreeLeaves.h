// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSTreeLeaves.h
 * @brief  The leaves of the boundary tree: the pieces of plane each shares with a cell or
 *         another leaf, and which of them are empty space (private).
 *
 * Every boundary fragment in a node's plane (vtkNNSBoundaryTree.h) is sent down both sides
 * of its node: the leaves it reaches on its outer side touch its cell across a piece of a
 * boundary face and are empty space (a vote out); those on its inner side lie in the mesh (a
 * vote in).  Every node's plane within its region, sent down both sides, gives the pieces of
 * splitting plane between two leaves.  A leaf no face touches takes the state of a neighbour
 * across such a piece.  These are the pieces of plane of the exterior space
 * (vtkNNSExteriorSpace.h), as BSP-XMPVO finds them (Comba et al. 1999).
 */

#ifndef vtkNNSTreeLeaves_h
#define vtkNNSTreeLeaves_h

#include "vtkNNSBoundaryTree.h"

#include <cstdint>
#include <vector>

namespace nnsvolume
{

class TreeLeaves
{
public:
  /// What a leaf of the tree is: not yet known, empty space, or inside the mesh.
  enum State : std::int8_t
  {
    Unknown,
    Empty,
    Solid
  };
  /// A piece of a boundary face of Cell, in the plane of Node, reaching Leaf.
  struct Touch
  {
    std::int32_t Cell, Leaf, Node;
    std::int8_t Outward; // +1: the leaf is on the node's front side
  };
  /// A piece of the plane of Node between two leaves.
  struct LeafPair
  {
    std::int32_t BackLeaf, FrontLeaf, Node;
  };

  /// Find the touches, the pairs of leaves and the leaves' states of `tree`, whose box is
  /// `bounds`; `diagonal` sizes the planes sent down (PlaneInRegion's r is twice it).
  void Find(const BoundaryTree& tree, const double bounds[6], double diagonal);

  /// Number the leaves that are not solid as regions first, first + 1, ... in leaf order
  /// (Regions; -1 for a solid leaf); returns how many.
  std::int32_t NumberRegions(std::int32_t first);

  std::vector<Touch> Outer, Inner; // pieces reached on the outer, the inner side of a face
  std::vector<std::int32_t> OutVotes, InVotes; // per leaf: how many of Outer, Inner reach it
  std::vector<LeafPair> Pairs;
  std::vector<std::int8_t> States;   // per leaf
  std::vector<std::int32_t> Regions; // per leaf, after NumberRegions
  long long Conflicts = 0;           // leaves voted both in and out

private:
  void FindTouches(const BoundaryTree& tree);
  void FindPairs(const BoundaryTree& tree, const double bounds[6], double diagonal);
  void Classify();
  void SpreadStates();
};

}

#endif
