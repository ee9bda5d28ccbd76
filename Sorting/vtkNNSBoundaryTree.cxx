// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSBoundaryTree.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>

namespace nnsvolume
{
namespace
{
// Each fragment ends up in a node's plane, so the tree has a node for each fragment and each
// split of one, and about as many empty leaves -- which, with their pieces of plane, are most
// of the order's graph in every view (vtkNNSExteriorGraphOrder.h).  So the splitter is
// chosen among many candidates, for fewer splits; each scored on fewer samples, so that the
// choice costs no more than that of a few candidates on many samples.
constexpr size_t SplitterCandidates = 16;
constexpr size_t SplitterSamples = 24;
// Above this many fragments a region is halved first.  Halving keeps leaves from spanning
// far (fewer cycles through them), but each halving plane also splits fragments and adds
// leaves.
constexpr size_t HalvingAbove = 64;
}

//------------------------------------------------------------------------------
size_t BoundaryTree::ChooseSplitter(const std::vector<Fragment>& list, double eps)
{
  const size_t candidates = std::min(list.size(), SplitterCandidates);
  const size_t samples = std::min(list.size(), SplitterSamples);
  size_t best = 0;
  double bestScore = Infinity;
  for (size_t c = 0; c < candidates; ++c)
  {
    const size_t index = c * list.size() / candidates;
    const Plane& plane = list[index].Plane;
    double splits = 0, front = 0, back = 0;
    for (size_t s = 0; s < samples; ++s)
    {
      switch (list[s * list.size() / samples].Points.Classify(plane, eps))
      {
        case ConvexPolygon::Both:
          ++splits;
          break;
        case ConvexPolygon::Front:
          ++front;
          break;
        case ConvexPolygon::Back:
          ++back;
          break;
        default:
          break;
      }
    }
    const double score = 8 * splits + std::abs(front - back);
    if (score < bestScore)
    {
      bestScore = score;
      best = index;
    }
  }
  return best;
}

//------------------------------------------------------------------------------
BoundaryTree::Plane BoundaryTree::ChoosePlane(const Task& task, Task sides[2]) const
{
  if (task.List.size() > HalvingAbove && task.Halvings < 24)
  {
    // Many faces: halve the region across its longest side first, so that no leaf spans far
    // (a large leaf touching faces far apart closes cycles with the cells between them).
    int axis = 0;
    for (int i = 1; i < 3; ++i)
    {
      if (task.Box[2 * i + 1] - task.Box[2 * i] > task.Box[2 * axis + 1] - task.Box[2 * axis])
      {
        axis = i;
      }
    }
    const double middle = (task.Box[2 * axis] + task.Box[2 * axis + 1]) / 2;
    Plane plane = { { 0, 0, 0 }, -middle };
    plane.N[axis] = 1;
    sides[ConvexPolygon::Back].Box[2 * axis + 1] = middle;
    sides[ConvexPolygon::Front].Box[2 * axis] = middle;
    ++sides[ConvexPolygon::Back].Halvings;
    ++sides[ConvexPolygon::Front].Halvings;
    return plane;
  }
  return task.List[ChooseSplitter(task.List, this->Eps)].Plane;
}

//------------------------------------------------------------------------------
void BoundaryTree::Distribute(
  std::vector<Fragment>& list, const Plane& plane, Node& node, Task sides[2], size_t& count)
{
  for (Fragment& f : list)
  {
    const ConvexPolygon::Side side = f.Points.Classify(plane, this->Eps);
    if (side == ConvexPolygon::On)
    {
      this->Orientation.push_back(vtkMath::Dot(f.Plane.N, plane.N) > 0 ? 1 : -1);
      this->Coplanar.push_back(std::move(f));
      ++node.NumberOfCoplanar;
    }
    else if (side == ConvexPolygon::Both)
    {
      for (int s = ConvexPolygon::Back; s <= ConvexPolygon::Front; ++s)
      {
        ConvexPolygon piece = f.Points.Clip(plane, this->Eps, s);
        if (!piece.empty())
        {
          sides[s].List.push_back({ std::move(piece), f.Cell, f.Plane });
        }
      }
      ++count;
    }
    else
    {
      sides[side].List.push_back(std::move(f));
    }
  }
}

//------------------------------------------------------------------------------
bool BoundaryTree::Build(std::vector<Fragment> fragments, size_t limit, const double bounds[6])
{
  std::vector<Task> tasks;
  std::array<double, 6> box;
  std::copy(bounds, bounds + 6, box.begin());
  tasks.push_back({ std::move(fragments), -1, ConvexPolygon::Front, box, 0 });
  size_t count = tasks.back().List.size();
  while (!tasks.empty())
  {
    Task task = std::move(tasks.back());
    tasks.pop_back();
    std::int32_t id;
    if (task.List.empty())
    {
      id = ~this->Leaves++;
    }
    else
    {
      id = static_cast<std::int32_t>(this->Nodes.size());
      Task sides[2] = { { {}, id, ConvexPolygon::Back, task.Box, task.Halvings },
        { {}, id, ConvexPolygon::Front, task.Box, task.Halvings } };
      const Plane plane = this->ChoosePlane(task, sides);
      Node node{ { 0, 0 }, task.Parent, task.Side, static_cast<std::int32_t>(this->Coplanar.size()),
        0 };
      this->Distribute(task.List, plane, node, sides, count);
      if (count > limit)
      {
        return false;
      }
      this->Nodes.push_back(node);
      this->Planes.push_back(plane);
      tasks.push_back(std::move(sides[ConvexPolygon::Back]));
      tasks.push_back(std::move(sides[ConvexPolygon::Front]));
    }
    if (task.Parent >= 0)
    {
      this->Nodes[task.Parent].Child[task.Side] = id;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
ConvexPolygon BoundaryTree::PlaneInRegion(std::int32_t k, const double bounds[6], double r) const
{
  const Plane& plane = this->Planes[k];
  double u[3], v[3];
  vtkMath::Perpendiculars(plane.N, u, v, 0);
  const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
    (bounds[4] + bounds[5]) / 2 };
  const double s = vtkMath::Dot(plane.N, centre) + plane.D;
  Point c{ centre[0] - s * plane.N[0], centre[1] - s * plane.N[1], centre[2] - s * plane.N[2] };
  ConvexPolygon cap;
  const double corners[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  for (const auto& corner : corners)
  {
    cap.push_back({ c[0] + r * (corner[0] * u[0] + corner[1] * v[0]),
      c[1] + r * (corner[0] * u[1] + corner[1] * v[1]),
      c[2] + r * (corner[0] * u[2] + corner[1] * v[2]) });
  }
  for (int i = 0; i < 6 && !cap.empty(); ++i)
  {
    Plane wall{ { 0, 0, 0 }, 0 };
    wall.N[i / 2] = i % 2 ? -1.0 : 1.0;
    wall.D = i % 2 ? bounds[i] : -bounds[i];
    cap = cap.Clip(wall, 0, ConvexPolygon::Front);
  }
  for (std::int32_t child = k; child >= 0 && !cap.empty();)
  {
    const Node& node = this->Nodes[child];
    if (node.Parent >= 0)
    {
      cap = cap.Clip(this->Planes[node.Parent], 0, node.Side);
    }
    child = node.Parent;
  }
  return cap;
}

//------------------------------------------------------------------------------
BoundaryTree BoundaryTree::Skeleton() const
{
  BoundaryTree skeleton;
  skeleton.Nodes = this->Nodes;
  skeleton.Planes = this->Planes;
  skeleton.Leaves = this->Leaves;
  skeleton.Eps = this->Eps;
  return skeleton;
}

}
