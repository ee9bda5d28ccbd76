// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSTreeLeaves.h"

#include <numeric>

namespace nnsvolume
{

//------------------------------------------------------------------------------
void TreeLeaves::Find(const BoundaryTree& tree, const double bounds[6], double diagonal)
{
  this->FindTouches(tree);
  this->FindPairs(tree, bounds, diagonal);
  this->Classify();
  this->SpreadStates();
}

//------------------------------------------------------------------------------
void TreeLeaves::FindTouches(const BoundaryTree& tree)
{
  const std::int32_t leaves = tree.Leaves;
  this->OutVotes.assign(leaves, 0);
  this->InVotes.assign(leaves, 0);
  const auto nodeCount = static_cast<std::int32_t>(tree.Nodes.size());
  for (std::int32_t k = 0; k < nodeCount; ++k)
  {
    const BoundaryTree::Node& node = tree.Nodes[k];
    for (std::int32_t i = node.FirstCoplanar; i < node.FirstCoplanar + node.NumberOfCoplanar; ++i)
    {
      const BoundaryTree::Fragment& f = tree.Coplanar[i];
      const int o = tree.Orientation[i];
      const std::int32_t outside = node.Child[o > 0 ? ConvexPolygon::Front : ConvexPolygon::Back];
      const std::int32_t inside = node.Child[o > 0 ? ConvexPolygon::Back : ConvexPolygon::Front];
      tree.Push(f.Points, outside,
        [&](std::int32_t leaf, const ConvexPolygon& piece)
        {
          if (piece.TwiceArea() > tree.Eps * tree.Eps)
          {
            ++this->OutVotes[leaf];
            this->Outer.push_back({ f.Cell, leaf, k, static_cast<std::int8_t>(o) });
          }
        });
      tree.Push(f.Points, inside,
        [&](std::int32_t leaf, const ConvexPolygon& piece)
        {
          if (piece.TwiceArea() > tree.Eps * tree.Eps)
          {
            ++this->InVotes[leaf];
            this->Inner.push_back({ f.Cell, leaf, k, static_cast<std::int8_t>(o) });
          }
        });
    }
  }
}

//------------------------------------------------------------------------------
void TreeLeaves::FindPairs(const BoundaryTree& tree, const double bounds[6], double diagonal)
{
  const auto nodeCount = static_cast<std::int32_t>(tree.Nodes.size());
  for (std::int32_t k = 0; k < nodeCount; ++k)
  {
    const ConvexPolygon cap = tree.PlaneInRegion(k, bounds, 2 * diagonal);
    if (cap.empty())
    {
      continue;
    }
    tree.Push(cap, tree.Nodes[k].Child[ConvexPolygon::Front],
      [&](std::int32_t frontLeaf, const ConvexPolygon& piece)
      {
        tree.Push(piece, tree.Nodes[k].Child[ConvexPolygon::Back],
          [&](std::int32_t backLeaf, const ConvexPolygon& last)
          {
            if (last.TwiceArea() > tree.Eps * tree.Eps)
            {
              this->Pairs.push_back({ backLeaf, frontLeaf, k });
            }
          });
      });
  }
}

//------------------------------------------------------------------------------
void TreeLeaves::Classify()
{
  // Empty space: voted out and never in.
  const auto leaves = static_cast<std::int32_t>(this->OutVotes.size());
  this->States.assign(leaves, Unknown);
  for (std::int32_t l = 0; l < leaves; ++l)
  {
    if (this->InVotes[l] > 0)
    {
      this->States[l] = Solid;
      this->Conflicts += this->OutVotes[l] > 0;
    }
    else if (this->OutVotes[l] > 0)
    {
      this->States[l] = Empty;
    }
  }
}

//------------------------------------------------------------------------------
void TreeLeaves::SpreadStates()
{
  // A leaf no face touches takes the state of a neighbour across a piece of splitting plane
  // (no face lies there): breadth first from the leaves that faces touch.
  std::vector<std::int8_t>& state = this->States;
  const auto leaves = static_cast<std::int32_t>(state.size());
  std::vector<std::int32_t> offsets(leaves + 1, 0), neighbours(2 * this->Pairs.size());
  for (const LeafPair& p : this->Pairs)
  {
    ++offsets[p.BackLeaf + 1];
    ++offsets[p.FrontLeaf + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
  for (const LeafPair& p : this->Pairs)
  {
    neighbours[fill[p.BackLeaf]++] = p.FrontLeaf;
    neighbours[fill[p.FrontLeaf]++] = p.BackLeaf;
  }
  std::vector<std::int32_t> queue;
  for (std::int32_t l = 0; l < leaves; ++l)
  {
    if (state[l] != Unknown)
    {
      queue.push_back(l);
    }
  }
  for (size_t q = 0; q < queue.size(); ++q)
  {
    const std::int32_t l = queue[q];
    for (std::int32_t i = offsets[l]; i < offsets[l + 1]; ++i)
    {
      if (state[neighbours[i]] == Unknown)
      {
        state[neighbours[i]] = state[l];
        queue.push_back(neighbours[i]);
      }
    }
  }
}

//------------------------------------------------------------------------------
std::int32_t TreeLeaves::NumberRegions(std::int32_t first)
{
  const auto leaves = static_cast<std::int32_t>(this->States.size());
  this->Regions.assign(leaves, -1);
  std::int32_t count = 0;
  for (std::int32_t l = 0; l < leaves; ++l)
  {
    if (this->States[l] != Solid)
    {
      this->Regions[l] = first + count++;
    }
  }
  return count;
}

}
