// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSComponentWalker.h
 * @brief  The strongly connected components of a graph in compressed rows, in Tarjan's
 *         order, by an iterative walk (private).
 *
 * A topological order of the graph sort's relation is a visibility order; its strongly
 * connected components are the cycles that Stein, Becker & Max (1994), "The Sorting
 * Algorithm", break by drawing first the cell whose nearest vertex is farthest from the eye
 * (vtkNNSCycleBreaking.h).  Tarjan's algorithm gives both at once: the components come out
 * in a topological order of the graph of components.
 */

#ifndef vtkNNSComponentWalker_h
#define vtkNNSComponentWalker_h

#include "vtkNNSCompressedRows.h"

#include "vtkType.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace nnsvolume
{

/**
 * Strongly connected components of a graph in compressed rows, iteratively, by Pearce's
 * space-efficient form of Tarjan's algorithm (D. J. Pearce, "A space-efficient algorithm for
 * finding strongly connected components", Inf. Process. Lett. 116, 2016): one number per
 * node -- 0 unvisited, then its depth-first index lowered to the least index it reaches on
 * the stack, then, once its component is emitted, a component number above every index --
 * instead of Tarjan's index, low link and on-stack flag.
 *
 * The components come out in Tarjan's order: each after every component its row's nodes
 * reach -- on rows of predecessors, after every component to be drawn before it, so back to
 * front; on rows of successors, front to back.  Components that do not reach each other come
 * in the order of the roots they were first reached from, and a node's row is followed in
 * its order.  Within a component emitted, the node the walk entered it by comes last.
 *
 * A walk visits its roots, first marked unvisited, and what they reach; `member` limits it
 * to one subset (the nodes whose member stamp equals `stamp`, which must be the roots), and
 * nodes from `limit` on are passed over, as are the edges (w, v) in `skip` (sorted) from a
 * node v to a node w of its row.  A node an earlier walk on the same walker finished keeps
 * its component number, which no later walk's index reaches: a later walk passes over it as
 * done unless it is one of the roots.  So a walk from the nodes of one component an earlier
 * walk found sees only them.  A walk must not be started from inside another walk's emit on
 * the same walker.
 */
class ComponentWalker
{
public:
  /// A walker for graphs of `n` nodes.
  explicit ComponentWalker(vtkIdType n)
    : Rindex(n, 0)
  {
  }

  /// emit(component) for each strongly connected component reached from `roots`, in
  /// Tarjan's order (the component a std::vector<std::int32_t> of nodes, valid during the
  /// call only).
  template <typename Emit>
  void Walk(const CompressedRows& graph, const std::vector<std::int32_t>& roots,
    const std::vector<std::int32_t>* member, std::int32_t stamp, Emit&& emit,
    const std::vector<Edge>* skip = nullptr,
    std::int32_t limit = std::numeric_limits<std::int32_t>::max())
  {
    for (std::int32_t root : roots)
    {
      this->Rindex[root] = 0;
    }
    this->Index = 1;
    this->Assigned = std::numeric_limits<std::int32_t>::max();
    for (std::int32_t root : roots)
    {
      if (this->Rindex[root] != 0)
      {
        continue;
      }
      this->Open(root, graph);
      while (!this->Calls.empty())
      {
        const std::int32_t down = this->ScanTop(graph, member, stamp, skip, limit);
        if (down >= 0)
        {
          this->Open(down, graph);
        }
        else
        {
          this->CloseTop(emit);
        }
      }
    }
  }

private:
  struct Frame
  {
    std::int32_t Cell;
    std::int32_t Next;
    bool Root;
  };

  void Open(std::int32_t v, const CompressedRows& graph)
  {
    this->Rindex[v] = this->Index++;
    this->Calls.push_back({ v, graph.Offsets[v], true });
  }

  /// The top node's row, scanned in registers up to the first node not yet visited (the
  /// loads of its row's numbers then overlap; the frame is written back once, when the walk
  /// goes down or the row ends).  Returns the node to go down to, or -1 at the row's end.
  std::int32_t ScanTop(const CompressedRows& graph, const std::vector<std::int32_t>* member,
    std::int32_t stamp, const std::vector<Edge>* skip, std::int32_t limit)
  {
    Frame& top = this->Calls.back();
    const std::int32_t v = top.Cell;
    const std::int32_t end = graph.Offsets[v + 1];
    std::int32_t next = top.Next;
    std::int32_t lowest = this->Rindex[v];
    bool isRoot = top.Root;
    std::int32_t down = -1;
    while (next < end)
    {
      const std::int32_t w = graph.Cells[next++];
      if (w >= limit || (member && (*member)[w] != stamp))
      {
        continue;
      }
      if (skip && !skip->empty() &&
        std::binary_search(skip->begin(), skip->end(), std::make_pair(w, v)))
      {
        continue;
      }
      const std::int32_t rw = this->Rindex[w];
      if (rw == 0)
      {
        down = w;
        break;
      }
      if (rw < lowest)
      {
        lowest = rw;
        isRoot = false;
      }
    }
    this->Rindex[v] = lowest;
    top.Next = next;
    top.Root = isRoot;
    return down;
  }

  /// The top node's row is done: it ends a component (emitted) or waits on the stack, and
  /// its parent's number comes down to its own.
  template <typename Emit>
  void CloseTop(Emit&& emit)
  {
    const std::int32_t v = this->Calls.back().Cell;
    const bool root = this->Calls.back().Root;
    this->Calls.pop_back();
    if (root)
    {
      // v and the nodes above it on the stack that reach no lower index: a component.
      --this->Index;
      this->Component.clear();
      while (!this->Stack.empty() && this->Rindex[v] <= this->Rindex[this->Stack.back()])
      {
        const std::int32_t w = this->Stack.back();
        this->Stack.pop_back();
        this->Rindex[w] = this->Assigned;
        --this->Index;
        this->Component.push_back(w);
      }
      this->Rindex[v] = this->Assigned--;
      this->Component.push_back(v);
      emit(this->Component);
    }
    else
    {
      this->Stack.push_back(v);
    }
    if (!this->Calls.empty())
    {
      Frame& parent = this->Calls.back();
      if (this->Rindex[v] < this->Rindex[parent.Cell])
      {
        this->Rindex[parent.Cell] = this->Rindex[v];
        parent.Root = false;
      }
    }
  }

  std::vector<std::int32_t> Rindex;
  std::vector<std::int32_t> Stack;
  std::vector<Frame> Calls;
  std::vector<std::int32_t> Component;
  std::int32_t Index = 1;
  std::int32_t Assigned = 0;
};

}

#endif
