// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSBoundaryTree.h
 * @brief  The BSP tree of the mesh's boundary faces, whose leaves cut the box around the
 *         mesh into convex regions (private).
 *
 * As in BSP-XMPVO (Comba, Klosowski, Max, Mitchell, Silva and Williams 1999, "Fast polyhedral
 * cell sorting for interactive rendering of unstructured grids"), the tree splits space by the
 * planes of the boundary faces (vtkNNSBoundaryFaces.h), and by halving planes of the box where
 * many faces are left, until no fragment is left in a region: each leaf is then a convex region
 * that lies wholly inside or wholly outside the mesh.  The exterior space
 * (vtkNNSExteriorSpace.h) finds which leaves are empty and what they touch by sending polygons
 * down the tree (Push).
 */

#ifndef vtkNNSBoundaryTree_h
#define vtkNNSBoundaryTree_h

#include "vtkNNSBoundaryFaces.h"
#include "vtkNNSConvexPolygon.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace nnsvolume
{

/// The BSP tree of the fragments: node k splits by Planes[k]; a child >= 0 is a node,
/// < 0 the leaf ~child.
class BoundaryTree
{
public:
  using Point = ConvexPolygon::Point;
  using Plane = ConvexPolygon::Plane;
  using Fragment = BoundaryFaces::Fragment;

  struct Node
  {
    std::int32_t Child[2]; // [Back], [Front]
    std::int32_t Parent;
    std::int8_t Side; // which child of Parent this node is
    std::int32_t FirstCoplanar, NumberOfCoplanar;
  };
  std::vector<Node> Nodes;
  std::vector<Plane> Planes;
  // The fragments lying in each node's plane, and +1 when a fragment's outward normal is
  // the node's normal, -1 when opposite.
  std::vector<Fragment> Coplanar;
  std::vector<std::int8_t> Orientation;
  std::int32_t Leaves = 0;
  /// The tolerance of every classification and clip.
  double Eps = 0;

  /// Build the tree of `fragments` in the box `bounds` (xmin, xmax, ymin, ...); false when
  /// the fragments, split, grow past `limit`.
  bool Build(std::vector<Fragment> fragments, size_t limit, const double bounds[6]);

  /// The leaf holding point x.
  std::int32_t LeafOf(const Point& x) const
  {
    std::int32_t child = 0;
    while (child >= 0)
    {
      child = this->Nodes[child]
                .Child[ConvexPolygon::Evaluate(this->Planes[child], x) > 0 ? ConvexPolygon::Front
                                                                           : ConvexPolygon::Back];
    }
    return ~child;
  }

  /// Send polygon p down from `child`; visit(leaf, piece) for each leaf it reaches.  A
  /// piece lying in a node's plane goes to both sides.
  template <typename Visit>
  void Push(ConvexPolygon p, std::int32_t child, Visit&& visit) const;

  /// Node k's plane within its region: a square of half-side r about the point of the plane
  /// nearest the centre of `bounds`, clipped by the box and by the planes of k's ancestors
  /// (to their sides on the way down to k).  Empty where nothing is left.
  ConvexPolygon PlaneInRegion(std::int32_t k, const double bounds[6], double r) const;

  /// The nodes and their planes alone: enough to find the leaf of a point (LeafOf).
  BoundaryTree Skeleton() const;

private:
  /// A region still to split: its fragments, where it hangs in the tree, its box, and how
  /// many times the box has been halved on the way down.
  struct Task
  {
    std::vector<Fragment> List;
    std::int32_t Parent;
    std::int8_t Side;
    std::array<double, 6> Box;
    int Halvings;
  };

  /// The splitting fragment among a few of `list`: fewest splits, then balance.
  static size_t ChooseSplitter(const std::vector<Fragment>& list, double eps);
  /// The plane that splits task's region; sides[Back] and sides[Front] get their boxes.
  Plane ChoosePlane(const Task& task, Task sides[2]) const;
  /// Task's fragments into node's plane (coplanar) or to sides, split where they cross it;
  /// `count` counts the fragments made.
  void Distribute(
    std::vector<Fragment>& list, const Plane& plane, Node& node, Task sides[2], size_t& count);
};

//------------------------------------------------------------------------------
template <typename Visit>
void BoundaryTree::Push(ConvexPolygon p, std::int32_t child, Visit&& visit) const
{
  std::vector<std::pair<ConvexPolygon, std::int32_t>> stack;
  stack.emplace_back(std::move(p), child);
  while (!stack.empty())
  {
    std::pair<ConvexPolygon, std::int32_t> top = std::move(stack.back());
    stack.pop_back();
    if (top.second < 0)
    {
      visit(~top.second, top.first);
      continue;
    }
    const Node& node = this->Nodes[top.second];
    const Plane& plane = this->Planes[top.second];
    switch (top.first.Classify(plane, this->Eps))
    {
      case ConvexPolygon::Back:
        stack.emplace_back(std::move(top.first), node.Child[ConvexPolygon::Back]);
        break;
      case ConvexPolygon::Front:
        stack.emplace_back(std::move(top.first), node.Child[ConvexPolygon::Front]);
        break;
      case ConvexPolygon::On:
        stack.emplace_back(top.first, node.Child[ConvexPolygon::Back]);
        stack.emplace_back(std::move(top.first), node.Child[ConvexPolygon::Front]);
        break;
      default:
        for (int s = ConvexPolygon::Back; s <= ConvexPolygon::Front; ++s)
        {
          ConvexPolygon piece = top.first.Clip(plane, this->Eps, s);
          if (!piece.empty())
          {
            stack.emplace_back(std::move(piece), node.Child[s]);
          }
        }
        break;
    }
  }
}

}

#endif
