// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSOrderings.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numeric>
#include <unordered_set>
#include <utility>

namespace nnsvolume
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// Seconds per phase of GraphOrder, printed to stderr when NNSVOLUME_PROFILE is set (for
// profiling by hand: README, "Benchmarks"; nothing else reads it).
class PhaseTimer
{
public:
  PhaseTimer()
    : Enabled(std::getenv("NNSVOLUME_PROFILE") != nullptr)
  {
    this->Last = this->Enabled ? vtkTimerLog::GetUniversalTime() : 0;
  }
  void Mark(const char* phase)
  {
    if (this->Enabled)
    {
      const double now = vtkTimerLog::GetUniversalTime();
      std::fprintf(stderr, "NNSVOLUME_PROFILE %s %.6f\n", phase, now - this->Last);
      this->Last = now;
    }
  }
  bool Enabled;

private:
  double Last;
};

// The Z extent (nearest, rearmost) of one cell: the rough key and the cycle-breaking key.
void ZExtent(const ConvexCells& cells, const ScreenView& view, vtkIdType c, double& front,
  double& rear)
{
  front = Infinity;
  rear = -Infinity;
  const ConvexCells::PointId* ids = cells.Points(c);
  for (int i = 0; i < cells.NumberOfPoints(c); ++i)
  {
    const double z = view.Point(ids[i])[2];
    // A NaN Z never wins a comparison, so the keys stay numbers.
    if (z < front)
    {
      front = z;
    }
    if (z > rear)
    {
      rear = z;
    }
  }
  if (front > rear)
  {
    front = rear = -Infinity;
  }
}

// "Must be drawn before" edges in compressed rows: for each cell, the cells to draw first.
struct Predecessors
{
  std::vector<std::int32_t> Offsets;
  std::vector<std::int32_t> Cells;

  void Build(vtkIdType n, const std::vector<std::pair<std::int32_t, std::int32_t>>& edges)
  {
    this->Offsets.assign(n + 1, 0);
    for (const auto& e : edges)
    {
      ++this->Offsets[e.second + 1];
    }
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    this->Cells.resize(edges.size());
    std::vector<std::int32_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (const auto& e : edges)
    {
      this->Cells[fill[e.second]++] = e.first;
    }
  }
};

// Tarjan's strongly connected components over the predecessor graph, iteratively.  A
// component is emitted after every component of cells that must be drawn before it, so
// the components come out back to front.  `member` limits the walk to one subset (the
// cells whose member stamp equals `stamp`); each walk has its own stamp.  A walk must not
// be started from inside another walk's emit on the same walker.
class ComponentWalker
{
public:
  explicit ComponentWalker(vtkIdType n)
    : Index(n, -1)
    , Low(n, 0)
    , OnStack(n, 0)
    , Epoch(n, -1)
  {
  }

  template <typename Emit>
  void Walk(const Predecessors& graph, const std::vector<std::int32_t>& roots,
    const std::vector<std::int32_t>* member, std::int32_t stamp, Emit&& emit,
    const std::vector<std::pair<std::int32_t, std::int32_t>>* skip = nullptr)
  {
    this->Counter = 0;
    for (std::int32_t root : roots)
    {
      if (this->Visited(root, stamp))
      {
        continue;
      }
      this->Open(root, graph, stamp);
      while (!this->Calls.empty())
      {
        Frame& top = this->Calls.back();
        const std::int32_t v = top.Cell;
        if (top.Next < graph.Offsets[v + 1])
        {
          const std::int32_t w = graph.Cells[top.Next++];
          if (member && (*member)[w] != stamp)
          {
            continue;
          }
          if (skip && !skip->empty() &&
            std::binary_search(skip->begin(), skip->end(), std::make_pair(w, v)))
          {
            continue;
          }
          if (!this->Visited(w, stamp))
          {
            this->Open(w, graph, stamp);
          }
          else if (this->OnStack[w])
          {
            this->Low[v] = std::min(this->Low[v], this->Index[w]);
          }
          continue;
        }
        this->Calls.pop_back();
        if (this->Low[v] == this->Index[v])
        {
          this->Component.clear();
          std::int32_t w;
          do
          {
            w = this->Stack.back();
            this->Stack.pop_back();
            this->OnStack[w] = 0;
            this->Component.push_back(w);
          } while (w != v);
          emit(this->Component);
        }
        if (!this->Calls.empty())
        {
          const std::int32_t u = this->Calls.back().Cell;
          this->Low[u] = std::min(this->Low[u], this->Low[v]);
        }
      }
    }
  }

private:
  struct Frame
  {
    std::int32_t Cell;
    std::int32_t Next;
  };

  bool Visited(std::int32_t v, std::int32_t stamp) const { return this->Epoch[v] == stamp; }

  void Open(std::int32_t v, const Predecessors& graph, std::int32_t stamp)
  {
    this->Epoch[v] = stamp;
    this->Index[v] = this->Low[v] = this->Counter++;
    this->Stack.push_back(v);
    this->OnStack[v] = 1;
    this->Calls.push_back({ v, graph.Offsets[v] });
  }

  std::vector<std::int32_t> Index;
  std::vector<std::int32_t> Low;
  std::vector<std::uint8_t> OnStack;
  std::vector<std::int32_t> Epoch;
  std::vector<std::int32_t> Stack;
  std::vector<Frame> Calls;
  std::vector<std::int32_t> Component;
  std::int32_t Counter = 0;
};

// Order one strongly connected component of more than one cell.  First the uncertain
// edges (sorted; relations of cells reaching behind the eye, which hold along the whole
// line through the eye and so may not be needed by any viewing ray) are given up: if that
// splits the component, its parts are ordered as they come.  Otherwise the paper's rule
// takes out first the cell whose nearest vertex is farthest from the eye, and what is left
// is ordered again (it may still hold smaller cycles).
void BreakCycles(const ConvexCells& cells, const ScreenView& view, const Predecessors& graph,
  const std::vector<std::pair<std::int32_t, std::int32_t>>& uncertain,
  const std::vector<std::int32_t>& component, ComponentWalker& walker,
  std::vector<std::int32_t>& stamps, std::int32_t& nextStamp, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics)
{
  std::vector<std::vector<std::int32_t>> pending;
  pending.push_back(component);
  statistics.CycleCells.insert(statistics.CycleCells.end(), component.begin(), component.end());
  auto split = [&](const std::vector<std::int32_t>& cellsLeft) {
    const std::int32_t stamp = nextStamp++;
    for (std::int32_t c : cellsLeft)
    {
      stamps[c] = stamp;
    }
    std::vector<std::vector<std::int32_t>> parts;
    walker.Walk(
      graph, cellsLeft, &stamps, stamp,
      [&parts](const std::vector<std::int32_t>& part) { parts.push_back(part); }, &uncertain);
    return parts;
  };
  bool uncertainKept = !uncertain.empty();
  while (!pending.empty())
  {
    std::vector<std::int32_t> current = std::move(pending.back());
    pending.pop_back();
    if (current.size() == 1)
    {
      order.push_back(current[0]);
      continue;
    }
    if (uncertainKept)
    {
      // The first component still holds its uncertain edges: split it without them.
      uncertainKept = false;
      auto parts = split(current);
      if (parts.size() > 1)
      {
        for (auto it = parts.rbegin(); it != parts.rend(); ++it)
        {
          pending.push_back(std::move(*it));
        }
        continue;
      }
    }
    size_t pick = 0;
    double pickFront = -Infinity;
    for (size_t i = 0; i < current.size(); ++i)
    {
      double front, rear;
      ZExtent(cells, view, current[i], front, rear);
      if (front > pickFront || (front == pickFront && current[i] < current[pick]))
      {
        pick = i;
        pickFront = front;
      }
    }
    order.push_back(current[pick]);
    ++statistics.CyclesBroken;
    current.erase(current.begin() + pick);

    auto parts = split(current);
    // Draw the parts in the order they came out: push them so the first is taken next.
    for (auto it = parts.rbegin(); it != parts.rend(); ++it)
    {
      pending.push_back(std::move(*it));
    }
  }
}
}

//------------------------------------------------------------------------------
void RoughOrder(const ConvexCells& cells, const ScreenView& view, std::vector<vtkIdType>& order)
{
  const vtkIdType n = cells.GetNumberOfCells();
  std::vector<double> rear(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      double front;
      ZExtent(cells, view, c, front, rear[c]);
    }
  });
  order.resize(n);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  const double* key = rear.data();
  vtkSMPTools::Sort(order.begin(), order.end(),
    [key](vtkIdType a, vtkIdType b) { return key[a] > key[b] || (key[a] == key[b] && a < b); });
}

//------------------------------------------------------------------------------
void ListOrder(const ConvexCells& cells, const ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics)
{
  // The list H of the paper, as a doubly linked list over cell indices.  Cells moved to
  // the head stay in front of the unmoved ones, which keep their rough order; so the scan
  // for the Q's behind P's frontmost Z may stop at the first unmoved Q in front of it.
  const vtkIdType n = static_cast<vtkIdType>(order.size());
  std::vector<vtkIdType> next(n + 1), previous(n + 1);
  const vtkIdType end = n; // sentinel
  vtkIdType head = n > 0 ? order[0] : end;
  for (vtkIdType i = 0; i < n; ++i)
  {
    previous[order[i]] = i > 0 ? order[i - 1] : end;
    next[order[i]] = i + 1 < n ? order[i + 1] : end;
  }
  auto unlink = [&](vtkIdType c) {
    if (previous[c] != end)
    {
      next[previous[c]] = next[c];
    }
    else
    {
      head = next[c];
    }
    if (next[c] != end)
    {
      previous[next[c]] = previous[c];
    }
  };
  auto pushFront = [&](vtkIdType c) {
    previous[c] = end;
    next[c] = head;
    if (head != end)
    {
      previous[head] = c;
    }
    head = c;
  };

  std::vector<std::uint8_t> moved(n, 0), tagged(n, 0);
  std::vector<vtkIdType> tags;
  auto clearTags = [&]() {
    for (vtkIdType c : tags)
    {
      tagged[c] = 0;
    }
    tags.clear();
  };

  // Termination and the O(n^2) bound.  Every pass over the loop either draws a cell or
  // tags a cell not yet tagged (a tagged one failing again is a cycle, and one is drawn),
  // and tags are cleared only when a cell is drawn: so at most n passes between two cells
  // drawn.  A pass may re-test pairs, though: a head P that passed Q1..Qk and then failed
  // at Q comes back to the head once Q is drawn and would test Q1..Qk again -- up to
  // O(n^3) pairs on adversarial input.  The cells behind P only ever leave (drawn, or moved to
  // the head in front of P), and a pair's test result is fixed for the view, so the pairs
  // P passed before it failed are remembered and not tested again.  Each ordered pair then
  // passes at most once, and each pass fails at most once (then a move or a cycle broken):
  // at most n (n - 1) + moves + cycles tests in all.  A failing pair may be tested again
  // (P fails at Q, Q at P, P at Q: a cycle); the fuzzer found the n (n - 1) once stated here
  // exceeded that way.
  std::unordered_set<std::uint64_t> passedBefore;
  std::vector<std::uint8_t> remembers(n, 0); // has the head any pair in passedBefore?
  std::vector<vtkIdType> passedNow;
  auto pairKey = [n](vtkIdType p, vtkIdType q) {
    return static_cast<std::uint64_t>(p) * static_cast<std::uint64_t>(n) +
      static_cast<std::uint64_t>(q);
  };

  std::vector<vtkIdType> result;
  result.reserve(n);
  while (head != end)
  {
    const vtkIdType p = head;
    const double pFront = view.Extents[p].Z[0];
    vtkIdType failed = end;
    passedNow.clear();
    for (vtkIdType q = next[p]; q != end; q = next[q])
    {
      const double qRear = view.Extents[q].Z[1];
      if (!(qRear > pFront))
      {
        if (moved[q])
        {
          continue;
        }
        break; // unmoved and wholly in front of P: so are all after it
      }
      if (remembers[p] && passedBefore.count(pairKey(p, q)))
      {
        continue;
      }
      if (!TestPolyhedra(cells, view, p, q, &statistics.Pairs))
      {
        failed = q;
        break;
      }
      passedNow.push_back(q);
    }
    if (failed != end && !passedNow.empty())
    {
      remembers[p] = 1;
      for (vtkIdType q : passedNow)
      {
        passedBefore.insert(pairKey(p, q));
      }
    }
    if (failed == end)
    {
      // P obscures nothing behind it: ship it to the renderer.
      unlink(p);
      result.push_back(p);
      clearTags();
      continue;
    }
    const vtkIdType q = failed;
    if (tagged[q])
    {
      // A cycle: draw first whichever of P and Q has its nearest vertex farther away.
      ++statistics.CyclesBroken;
      statistics.CycleCells.insert(statistics.CycleCells.end(), tags.begin(), tags.end());
      statistics.CycleCells.push_back(p);
      const vtkIdType first = view.Extents[q].Z[0] > pFront ? q : p;
      unlink(first);
      result.push_back(first);
      clearTags();
      continue;
    }
    tagged[q] = 1;
    tags.push_back(q);
    moved[q] = 1;
    unlink(q);
    pushFront(q);
    ++statistics.Moves;
  }
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  statistics.CycleCells.erase(
    std::unique(statistics.CycleCells.begin(), statistics.CycleCells.end()),
    statistics.CycleCells.end());
  order.swap(result);
}

//------------------------------------------------------------------------------
void GraphOrder(const ConvexCells& cells, ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics)
{
  const vtkIdType n = cells.GetNumberOfCells();
  using Edge = std::pair<std::int32_t, std::int32_t>; // first must be drawn before second
  PhaseTimer timer;

  // Face neighbours: the shared face's plane separates them; the one on the eye's side is
  // in front.  A face seen edge-on orders nothing.  Nor does a face wholly behind the eye
  // (perspective, the eye inside the grid): no viewing ray crosses it, and the relation
  // across such faces -- the order along rays pointing backwards -- can close cycles with
  // the one in front that would cost a visible pair its order when broken.
  const std::vector<SharedFace>& shared = cells.GetSharedFaces();
  std::vector<std::int8_t> direction(shared.size(), 0);
  const double* model = view.Model.data();
  auto inFront = [&view](vtkIdType point) { return view.Point(point)[2] > -HUGE_VAL; };
  vtkSMPTools::For(0, static_cast<vtkIdType>(shared.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (view.AnyBehindEye)
      {
        const int* local;
        const int nv = cells.FaceVertices(shared[i].A, shared[i].FaceOfA, local);
        const auto* ids = cells.Points(shared[i].A);
        if (std::none_of(local, local + nv, [&](int k) { return inFront(ids[k]); }))
        {
          continue;
        }
      }
      double normal[3], centroid[3];
      if (!cells.SharedFaceNormal(shared[i], model, normal, centroid))
      {
        continue;
      }
      double facing, scale;
      if (view.Parallel)
      {
        facing = -(normal[0] * view.Direction[0] + normal[1] * view.Direction[1] +
          normal[2] * view.Direction[2]);
        scale = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]) *
          std::sqrt(view.Direction[0] * view.Direction[0] + view.Direction[1] * view.Direction[1] +
            view.Direction[2] * view.Direction[2]);
      }
      else
      {
        const double v[3] = { view.Eye[0] - centroid[0], view.Eye[1] - centroid[1],
          view.Eye[2] - centroid[2] };
        facing = normal[0] * v[0] + normal[1] * v[1] + normal[2] * v[2];
        scale = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]) *
          std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      }
      if (facing > 1e-12 * scale)
      {
        direction[i] = 1; // the eye is on B's side: B in front, A first
      }
      else if (facing < -1e-12 * scale)
      {
        direction[i] = -1;
      }
    }
  });
  // The face relations become edges after the pair tests, in one allocation with theirs:
  // meanwhile a byte per shared face is kept instead of an edge (the sort's memory peak).
  const size_t faceEdges = static_cast<size_t>(
    std::count_if(direction.begin(), direction.end(), [](std::int8_t d) { return d != 0; }));
  statistics.FaceRelations = static_cast<long long>(faceEdges);
  timer.Mark("shared-faces");

  // Boundary cells.  A ray leaves a cell A through one of its back-facing boundary faces
  // (an exit) and, past a cavity or across a sliding interface, enters a cell B through
  // one of B's front-facing boundary faces (an entry) lying behind the exit.  So the
  // paper's tests are needed only on the cell pairs of an exit and an entry whose screen
  // boxes overlap, the entry reaching behind the exit; they are found through a uniform
  // grid of screen bins.  A face with a vertex behind the eye has no screen box: its cell
  // is compared with every other boundary cell.
  struct BoundaryFace : ScreenView::Extent
  {
    std::int32_t Cell = -1;
    std::int32_t Index = -1; // of Cell in boundaryCells
    std::uint8_t Exit = 1, Entry = 1;
  };
  std::vector<BoundaryFace> faces;
  std::vector<std::int32_t> unboxed;
  std::vector<std::int32_t> boundaryCells;
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (!cells.IsBoundary(c))
    {
      continue;
    }
    // A cell wholly behind the eye is not seen: any order will do.
    if (!view.Parallel &&
      std::none_of(cells.Points(c), cells.Points(c) + cells.NumberOfPoints(c), inFront))
    {
      continue;
    }
    boundaryCells.push_back(static_cast<std::int32_t>(c));
    const FacePlane* planes = cells.Planes(c);
    const ConvexCells::PointId* ids = cells.Points(c);
    bool behind = false;
    for (int f = 0; f < cells.NumberOfFaces(c); ++f)
    {
      if (!cells.IsBoundaryFace(c, f))
      {
        continue;
      }
      BoundaryFace face;
      face.Cell = static_cast<std::int32_t>(c);
      face.Index = static_cast<std::int32_t>(boundaryCells.size() - 1);
      if (planes[f].Delta >= 0)
      {
        const double facing = view.Facing(planes[f]);
        face.Exit = facing <= 0;
        face.Entry = facing >= 0;
      }
      const int* local;
      const int nv = cells.FaceVertices(c, f, local);
      for (int k = 0; k < nv; ++k)
      {
        face.Add(view.Point(ids[local[k]]));
      }
      behind = behind || face.BehindEye;
      faces.push_back(face);
    }
    if (behind || view.Extents[c].BehindEye)
    {
      unboxed.push_back(static_cast<std::int32_t>(boundaryCells.size() - 1));
    }
  }
  // Faces of unboxed cells are left out of the grid (their cells meet everybody anyway).
  {
    std::vector<std::uint8_t> isUnboxed(boundaryCells.size(), 0);
    for (std::int32_t b : unboxed)
    {
      isUnboxed[b] = 1;
    }
    faces.erase(std::remove_if(faces.begin(), faces.end(),
                  [&](const BoundaryFace& f) { return isUnboxed[f.Index] != 0; }),
      faces.end());
  }
  view.ComputeHulls(cells, cells.GetBoundaryFlags());
  view.ComputeFacingSigns(cells, cells.GetBoundaryFlags());
  timer.Mark("boundary-faces");
  const size_t boundaryFaces = faces.size();

  using CellPair = std::pair<std::int32_t, std::int32_t>;
  struct Local
  {
    std::vector<CellPair> Pairs;
    PairStatistics Statistics;
  };
  vtkSMPThreadLocal<Local> locals;

  if (!faces.empty())
  {
    double lo[2] = { Infinity, Infinity }, hi[2] = { -Infinity, -Infinity };
    double meanWidth = 0, meanHeight = 0;
    for (const BoundaryFace& f : faces)
    {
      lo[0] = std::min(lo[0], f.X[0]);
      hi[0] = std::max(hi[0], f.X[1]);
      lo[1] = std::min(lo[1], f.Y[0]);
      hi[1] = std::max(hi[1], f.Y[1]);
      meanWidth += (f.X[1] - f.X[0]) / faces.size();
      meanHeight += (f.Y[1] - f.Y[0]) / faces.size();
    }
    const double width = std::max(hi[0] - lo[0], 1e-300);
    const double height = std::max(hi[1] - lo[1], 1e-300);
    auto bins = [](double extent, double mean) {
      const double count = mean > 0 ? extent / (2 * mean) : 1.0;
      return static_cast<int>(std::max(1.0, std::min(1024.0, std::floor(count))));
    };
    int nx = bins(width, meanWidth), ny = bins(height, meanHeight);
    while (static_cast<double>(nx) * ny > 4.0 * faces.size() + 16)
    {
      nx = std::max(1, nx / 2);
      ny = std::max(1, ny / 2);
    }
    auto column = [&](double x) {
      return std::min(nx - 1, std::max(0, static_cast<int>((x - lo[0]) / width * nx)));
    };
    auto row = [&](double y) {
      return std::min(ny - 1, std::max(0, static_cast<int>((y - lo[1]) / height * ny)));
    };
    // Bins in compressed rows, one set for the exits and one for the entries (a face seen
    // edge-on, or without a plane, is both): count, then fill.
    const size_t binCount = static_cast<size_t>(nx) * ny;
    std::vector<std::int32_t> exitOffsets(binCount + 1, 0), entryOffsets(binCount + 1, 0);
    auto forBins = [&](const BoundaryFace& f, auto&& visit) {
      for (int j = row(f.Y[0]); j <= row(f.Y[1]); ++j)
      {
        for (int i = column(f.X[0]); i <= column(f.X[1]); ++i)
        {
          visit(static_cast<size_t>(j) * nx + i);
        }
      }
    };
    for (const BoundaryFace& f : faces)
    {
      forBins(f, [&](size_t bin) {
        exitOffsets[bin + 1] += f.Exit;
        entryOffsets[bin + 1] += f.Entry;
      });
    }
    std::partial_sum(exitOffsets.begin(), exitOffsets.end(), exitOffsets.begin());
    std::partial_sum(entryOffsets.begin(), entryOffsets.end(), entryOffsets.begin());
    // The bins hold copies of what the pairing reads (the box, the exit's frontmost or the
    // entry's rearmost Z, the cell's index in boundaryCells), one after the other: no
    // indirection in the inner loop.
    struct BinnedFace
    {
      double X[2], Y[2], Z;
      std::int32_t Cell;
    };
    std::vector<BinnedFace> exitFaces(exitOffsets.back()), entryFaces(entryOffsets.back());
    {
      std::vector<std::int32_t> exitFill(exitOffsets.begin(), exitOffsets.end() - 1);
      std::vector<std::int32_t> entryFill(entryOffsets.begin(), entryOffsets.end() - 1);
      for (const BoundaryFace& f : faces)
      {
        forBins(f, [&](size_t bin) {
          if (f.Exit)
          {
            exitFaces[exitFill[bin]++] = { { f.X[0], f.X[1] }, { f.Y[0], f.Y[1] }, f.Z[0],
              f.Index };
          }
          if (f.Entry)
          {
            entryFaces[entryFill[bin]++] = { { f.X[0], f.X[1] }, { f.Y[0], f.Y[1] }, f.Z[1],
              f.Index };
          }
        });
      }
    }
    // Each bin's entries by their rearmost Z, so that an exit skips at once those wholly in
    // front of it.
    vtkSMPTools::For(0, static_cast<vtkIdType>(binCount), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType bin = begin; bin < end; ++bin)
      {
        std::sort(entryFaces.begin() + entryOffsets[bin],
          entryFaces.begin() + entryOffsets[bin + 1],
          [](const BinnedFace& a, const BinnedFace& b) { return a.Z < b.Z; });
      }
    });
    timer.Mark("binning");

    // An exit u and an entry v of another cell, boxes overlapping, v reaching behind u.
    vtkSMPTools::For(0, static_cast<vtkIdType>(binCount), [&](vtkIdType begin, vtkIdType end) {
      Local& local = locals.Local();
      for (vtkIdType bin = begin; bin < end; ++bin)
      {
        const int i = static_cast<int>(bin % nx), j = static_cast<int>(bin / nx);
        const BinnedFace* entries = entryFaces.data() + entryOffsets[bin];
        const BinnedFace* entriesEnd = entryFaces.data() + entryOffsets[bin + 1];
        for (std::int32_t a = exitOffsets[bin]; a < exitOffsets[bin + 1]; ++a)
        {
          const BinnedFace& u = exitFaces[a];
          // An entry whose Z is below u's by more than this is nearer than u for NearerThan
          // too (whatever its size), and is not reached.
          const double skip = u.Z - (1e-9 * std::abs(u.Z) + 1e-290);
          const BinnedFace* first = std::lower_bound(entries, entriesEnd, skip,
            [](const BinnedFace& f, double z) { return f.Z < z; });
          for (const BinnedFace* v = first; v != entriesEnd; ++v)
          {
            if (u.X[1] < v->X[0] || v->X[1] < u.X[0] || u.Y[1] < v->Y[0] || v->Y[1] < u.Y[0])
            {
              continue;
            }
            if (u.Cell == v->Cell || NearerThan(v->Z, u.Z))
            {
              continue;
            }
            // Each overlapping pair is found in one bin only: the one holding the lower
            // corner of the boxes' intersection.
            if (column(std::max(u.X[0], v->X[0])) != i || row(std::max(u.Y[0], v->Y[0])) != j)
            {
              continue;
            }
            local.Pairs.emplace_back(std::min(u.Cell, v->Cell), std::max(u.Cell, v->Cell));
          }
        }
      }
    });
  }
  {
    Local& local = locals.Local();
    std::vector<std::uint8_t> isUnboxed(boundaryCells.size(), 0);
    for (std::int32_t b : unboxed)
    {
      isUnboxed[b] = 1;
    }
    const std::int32_t count = static_cast<std::int32_t>(boundaryCells.size());
    for (std::int32_t u : unboxed)
    {
      for (std::int32_t b = 0; b < count; ++b)
      {
        if (b != u && !(isUnboxed[b] && b < u))
        {
          local.Pairs.emplace_back(std::min(u, b), std::max(u, b));
        }
      }
    }
  }

  // Each cell pair once, in (first, second) order, then the paper's tests on it.  The pairs,
  // in indices into boundaryCells (which is in cell order), are gathered by their first cell
  // (a counting sort), and each cell's few partners sorted and made unique: cheaper than
  // sorting all face pairs.
  const vtkIdType boundaryCount = static_cast<vtkIdType>(boundaryCells.size());
  std::vector<vtkIdType> firstOffsets(boundaryCount + 1, 0);
  size_t facePairs = 0;
  for (Local& local : locals)
  {
    facePairs += local.Pairs.size();
    for (const CellPair& pair : local.Pairs)
    {
      ++firstOffsets[pair.first + 1];
    }
  }
  timer.Mark("face-pairs");
  std::partial_sum(firstOffsets.begin(), firstOffsets.end(), firstOffsets.begin());
  std::vector<std::int32_t> partners(facePairs);
  {
    std::vector<vtkIdType> fill(firstOffsets.begin(), firstOffsets.end() - 1);
    for (Local& local : locals)
    {
      for (const CellPair& pair : local.Pairs)
      {
        partners[fill[pair.first]++] = pair.second;
      }
      local.Pairs.clear();
      local.Pairs.shrink_to_fit();
    }
  }
  std::vector<vtkIdType> uniqueOffsets(boundaryCount + 1, 0);
  vtkSMPTools::For(0, boundaryCount, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType b = begin; b < end; ++b)
    {
      auto first = partners.begin() + firstOffsets[b];
      auto last = partners.begin() + firstOffsets[b + 1];
      std::sort(first, last);
      uniqueOffsets[b + 1] = std::unique(first, last) - first;
    }
  });
  std::partial_sum(uniqueOffsets.begin(), uniqueOffsets.end(), uniqueOffsets.begin());
  std::vector<CellPair> pairs(uniqueOffsets[boundaryCount]);
  vtkSMPTools::For(0, boundaryCount, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType b = begin; b < end; ++b)
    {
      for (vtkIdType k = uniqueOffsets[b]; k < uniqueOffsets[b + 1]; ++k)
      {
        pairs[k] = CellPair(
          boundaryCells[b], boundaryCells[partners[firstOffsets[b] + k - uniqueOffsets[b]]]);
      }
    }
  });
  partners.clear();
  partners.shrink_to_fit();
  statistics.CandidatePairs = static_cast<long long>(pairs.size());
  timer.Mark("cell-pairs");
  // Each pair's verdict goes to its own slot, and the edges are gathered from the slots in
  // pair order: the graph, and so the order, must not depend on how the threads split the
  // pairs (thread-local edge lists, concatenated, did: the Tarjan walk follows the
  // predecessors in the order they were added).
  std::vector<std::int8_t> verdict(pairs.size(), 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(pairs.size()), [&](vtkIdType begin, vtkIdType end) {
    Local& local = locals.Local();
    for (vtkIdType k = begin; k < end; ++k)
    {
      switch (CompareCells(cells, view, pairs[k].first, pairs[k].second, &local.Statistics))
      {
        case Order::FirstBehind:
          verdict[k] = 1;
          break;
        case Order::SecondBehind:
          verdict[k] = -1;
          break;
        case Order::None:
          break;
      }
    }
  });
  for (Local& local : locals)
  {
    statistics.Pairs.Add(local.Statistics);
  }
  view.ClearCaches(); // the hulls and facing signs: nothing kept between frames
  timer.Mark("pair-tests");
  std::vector<Edge> edges;
  edges.reserve(faceEdges +
    static_cast<size_t>(std::count_if(verdict.begin(), verdict.end(), [](std::int8_t v) {
      return v != 0;
    }))); // one allocation, not a doubling
  for (size_t i = 0; i < shared.size(); ++i)
  {
    if (direction[i] > 0)
    {
      edges.emplace_back(shared[i].A, shared[i].B);
    }
    else if (direction[i] < 0)
    {
      edges.emplace_back(shared[i].B, shared[i].A);
    }
  }
  direction.clear();
  direction.shrink_to_fit();
  std::vector<Edge> uncertain;
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    if (verdict[k] == 0)
    {
      continue;
    }
    const std::int32_t a = pairs[k].first, b = pairs[k].second;
    edges.push_back(verdict[k] > 0 ? Edge(a, b) : Edge(b, a));
    if (view.Extents[a].BehindEye || view.Extents[b].BehindEye)
    {
      uncertain.push_back(edges.back());
    }
  }
  statistics.PairRelations += static_cast<long long>(edges.size() - faceEdges);
  pairs.clear();
  pairs.shrink_to_fit();
  verdict.clear();
  verdict.shrink_to_fit();

  std::sort(uncertain.begin(), uncertain.end());

  // A topological order of the relation, cycles broken by the paper's rule.
  Predecessors graph;
  graph.Build(n, edges);
  edges.clear();
  edges.shrink_to_fit();
  std::vector<std::int32_t> roots(n);
  std::iota(roots.begin(), roots.end(), 0);
  timer.Mark("graph-build");
  ComponentWalker walker(n);
  std::unique_ptr<ComponentWalker> inner; // for the cycles, made when one is met
  std::vector<std::int32_t> stamps;
  std::int32_t nextStamp = 1;
  order.clear();
  order.reserve(n);
  walker.Walk(graph, roots, nullptr, 0, [&](const std::vector<std::int32_t>& component) {
    if (component.size() == 1)
    {
      order.push_back(component[0]);
    }
    else
    {
      if (!inner)
      {
        inner.reset(new ComponentWalker(n));
        stamps.assign(n, -1);
      }
      BreakCycles(
        cells, view, graph, uncertain, component, *inner, stamps, nextStamp, order, statistics);
    }
  });
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  timer.Mark("components");
  if (timer.Enabled)
  {
    std::fprintf(stderr,
      "NNSVOLUME_PROFILE counts shared %zu boundary-cells %zu boundary-faces %zu face-pairs %zu "
      "candidates %lld relations %lld cycles %lld\n",
      shared.size(), boundaryCells.size(), boundaryFaces, facePairs, statistics.CandidatePairs,
      statistics.PairRelations, statistics.CyclesBroken);
    std::fprintf(stderr, "NNSVOLUME_PROFILE stages");
    for (int i = 0; i < PairStatistics::Stages; ++i)
    {
      std::fprintf(stderr, " %lld/%lld", statistics.Pairs.Decided[i], statistics.Pairs.Reached[i]);
    }
    std::fprintf(stderr, "\n");
  }
}

}
