// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSOrderings.h"

#include "vtkNNSComponentWalker.h"
#include "vtkNNSCompressedRows.h"
#include "vtkNNSCycleBreaking.h"
#include "vtkNNSExteriorSpace.h"
#include "vtkNNSNearestFirst.h"
#include "vtkNNSPhaseTimer.h"
#include "vtkNNSRelationThenDepth.h"
#include "vtkNNSScreenDepth.h"

#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace nnsvolume
{

//------------------------------------------------------------------------------
void RoughOrder(const ConvexCells& cells, const ScreenView& view, std::vector<vtkIdType>& order)
{
  const vtkIdType n = cells.GetNumberOfCells();
  std::vector<double> rear(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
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
  auto unlink = [&](vtkIdType c)
  {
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
  auto pushFront = [&](vtkIdType c)
  {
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
  auto clearTags = [&]()
  {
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
  auto pairKey = [n](vtkIdType p, vtkIdType q)
  {
    return static_cast<std::uint64_t>(p) * static_cast<std::uint64_t>(n) +
      static_cast<std::uint64_t>(q);
  };

  std::vector<vtkIdType> result;
  result.reserve(n);
  while (head != end)
  {
    const vtkIdType p = head;
    const double pFront = view.GetExtent(p).Z[0];
    vtkIdType failed = end;
    passedNow.clear();
    for (vtkIdType q = next[p]; q != end; q = next[q])
    {
      const double qRear = view.GetExtent(q).Z[1];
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
      const vtkIdType first = view.GetExtent(q).Z[0] > pFront ? q : p;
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

namespace
{
// GraphOrder's phases.  Each frees what the next does not need, in the order that keeps the
// sort's memory peak where docs/benchmarks.md ("Sort memory") says it is.
using CellPair = std::pair<std::int32_t, std::int32_t>; // indices into the boundary cells

/**
 * Face neighbours: the shared face's plane separates them; the one on the eye's side is in
 * front (+1: B in front, A drawn first; -1: the other way; 0: no relation).  A face seen
 * edge-on orders nothing.  Nor does a face wholly behind the eye (perspective, the eye
 * inside the grid): no viewing ray crosses it, and the relation across such faces -- the
 * order along rays pointing backwards -- can close cycles with the one in front that would
 * cost a visible pair its order when broken.  Returns the number of relations.  A byte per
 * shared face is kept until the edges are made, after the pair tests, instead of an edge
 * (the sort's memory peak).
 */
size_t SharedFaceDirections(
  const ConvexCells& cells, const ScreenView& view, std::vector<std::int8_t>& direction)
{
  const std::vector<SharedFace>& shared = cells.GetSharedFaces();
  direction.assign(shared.size(), 0);
  const double* model = view.Model;
  // A face's float plane (GetSharedPlanes()) decides where the eye lies farther from it than
  // the plane's rounding (each coefficient within 2^-24 of its own size: off by at most
  // 2^-24 (|e|_1 + |d|) at the eye e) could move it, with a factor 4 to spare; the points decide
  // the rest, and every face when some point is behind the eye.  Where both decide they agree:
  // a triangle in front of the eye turns on screen as the eye's side of its plane says, and
  // another face's plane is the one the points give below (SharedFaceNormal).
  const std::vector<std::array<float, 4>>& planes = cells.GetSharedPlanes();
  const bool fast = !view.AnyBehindEye && planes.size() == shared.size();
  double eye[4];
  for (int k = 0; k < 3; ++k)
  {
    eye[k] = view.Parallel ? -view.Direction[k] : view.Eye[k];
  }
  eye[3] = view.Parallel ? 0 : 1; // (parallel: the direction towards the eye, no offset)
  const double reach = 4 * std::ldexp(1.0, -24);
  const double eyeSize = std::abs(eye[0]) + std::abs(eye[1]) + std::abs(eye[2]);
  vtkSMPTools::For(0, static_cast<vtkIdType>(shared.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (fast)
        {
          const std::array<float, 4>& p = planes[i];
          const double side = p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3] * eye[3];
          const double error = reach * (eyeSize + std::abs(p[3]) * eye[3]);
          // (No branch on the side: it goes either way as often.)
          direction[i] = static_cast<std::int8_t>((side > error) - (side < -error));
          if (direction[i] != 0)
          {
            continue;
          }
        }
        if (view.AnyBehindEye)
        {
          const int* local;
          const int nv = cells.FaceVertices(shared[i].A, shared[i].FaceOfA, local);
          const auto* ids = cells.Points(shared[i].A);
          if (std::none_of(local, local + nv, [&](int k) { return InFront(view, ids[k]); }))
          {
            continue;
          }
        }
        double normal[3], centroid[3];
        const int* local;
        const int nv = cells.FaceVertices(shared[i].A, shared[i].FaceOfA, local);
        if (nv == 3 && !view.AnyBehindEye)
        {
          // A triangle in front of the eye: which way it turns on screen.
          const auto* ids = cells.Points(shared[i].A);
          const double* a = view.Point(ids[local[0]]);
          const double* b = view.Point(ids[local[1]]);
          const double* c = view.Point(ids[local[2]]);
          const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
          const double turn = (ux * vy - uy * vx) * (shared[i].Sign * view.ScreenTurn);
          const double size =
            std::max(std::max(std::abs(ux), std::abs(uy)), std::max(std::abs(vx), std::abs(vy)));
          if (std::abs(turn) > 1e-12 * size * size)
          {
            direction[i] = turn > 0 ? 1 : -1;
          }
          continue;
        }
        if (nv == 3)
        {
          // A triangle is flat: its normal by one cross product, through a vertex.
          const auto* ids = cells.Points(shared[i].A);
          const double* a = model + 3 * static_cast<vtkIdType>(ids[local[0]]);
          const double* b = model + 3 * static_cast<vtkIdType>(ids[local[1]]);
          const double* c = model + 3 * static_cast<vtkIdType>(ids[local[2]]);
          double u[3], v[3];
          vtkMath::Subtract(b, a, u);
          vtkMath::Subtract(c, a, v);
          vtkMath::Cross(u, v, normal);
          for (int k = 0; k < 3; ++k)
          {
            normal[k] *= shared[i].Sign;
            centroid[k] = a[k];
          }
        }
        else if (!cells.SharedFaceNormal(shared[i], model, normal, centroid))
        {
          continue;
        }
        double toEye[3];
        if (view.Parallel)
        {
          toEye[0] = -view.Direction[0];
          toEye[1] = -view.Direction[1];
          toEye[2] = -view.Direction[2];
        }
        else
        {
          vtkMath::Subtract(view.Eye, centroid, toEye);
        }
        // |facing| beyond 1e-12 |normal| |toEye|, compared squared (no square roots).
        const double facing = vtkMath::Dot(normal, toEye);
        if (facing * facing > 1e-24 * vtkMath::Dot(normal, normal) * vtkMath::Dot(toEye, toEye))
        {
          direction[i] = facing > 0 ? 1 : -1;
        }
      }
    });
  return static_cast<size_t>(
    std::count_if(direction.begin(), direction.end(), [](std::int8_t d) { return d != 0; }));
}

/// A boundary face's screen box, and whether rays may leave (Exit) or enter (Entry) by it.
struct BoundaryFace : ScreenView::Extent
{
  std::int32_t Cell = -1; // index of the face's cell in the boundary cells
  std::uint8_t Exit = 1, Entry = 1;
};

/**
 * Boundary cells.  A ray leaves a cell A through one of its back-facing boundary faces (an
 * exit) and, past a cavity or across a sliding interface, enters a cell B through one of
 * B's front-facing boundary faces (an entry) lying behind the exit.  So the paper's tests
 * are needed only on the cell pairs of an exit and an entry whose screen boxes overlap, the
 * entry reaching behind the exit (ScreenBins).  A face with a vertex behind the eye has no
 * screen box: its cell is "unboxed", compared with every other boundary cell, and its faces
 * are left out of `faces`.
 */
void CollectBoundaryFaces(const ConvexCells& cells, const ScreenView& view,
  std::vector<BoundaryFace>& faces, std::vector<std::int32_t>& boundaryCells,
  std::vector<std::uint8_t>& isUnboxed, const std::vector<std::int32_t>* only = nullptr)
{
  const vtkIdType n = only ? static_cast<vtkIdType>(only->size()) : cells.GetNumberOfCells();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType c = only ? (*only)[i] : i;
    if (!cells.IsBoundary(c))
    {
      continue;
    }
    // A cell wholly behind the eye is not seen: any order will do.
    const ConvexCells::PointId* ids = cells.Points(c);
    if (!view.Parallel &&
      std::none_of(
        ids, ids + cells.NumberOfPoints(c), [&](vtkIdType p) { return InFront(view, p); }))
    {
      continue;
    }
    const auto index = static_cast<std::int32_t>(boundaryCells.size());
    boundaryCells.push_back(static_cast<std::int32_t>(c));
    const size_t firstFace = faces.size();
    const FacePlane* planes = cells.Planes(c);
    bool behind = view.GetExtent(c).BehindEye;
    for (int f = 0; f < cells.NumberOfFaces(c); ++f)
    {
      if (!cells.IsBoundaryFace(c, f))
      {
        continue;
      }
      BoundaryFace face;
      face.Cell = index;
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
    isUnboxed.push_back(behind ? 1 : 0);
    if (behind)
    {
      faces.resize(firstFace); // the cell meets everybody anyway
    }
  }
}

/**
 * A uniform grid of screen bins over the boundary faces, one set of bins for the exits and
 * one for the entries (a face seen edge-on, or without a plane, is both), in compressed
 * rows.  Each bin holds copies of what the pairing reads -- the box, the exit's frontmost or
 * the entry's rearmost Z, the cell -- one after the other: no indirection in the inner loop.
 */
class ScreenBins
{
public:
  explicit ScreenBins(const std::vector<BoundaryFace>& faces);

  /// Each pair of an exit u and an entry v of another cell, boxes overlapping and v reaching
  /// behind u, once, into the thread-local lists.
  void FindPairs(vtkSMPThreadLocal<std::vector<CellPair>>& pairs) const;

private:
  struct BinnedFace
  {
    double X[2], Y[2], Z;
    std::int32_t Cell;
  };

  int Column(double x) const
  {
    return std::min(
      this->NX - 1, std::max(0, static_cast<int>((x - this->Low[0]) / this->Width * this->NX)));
  }
  int Row(double y) const
  {
    return std::min(
      this->NY - 1, std::max(0, static_cast<int>((y - this->Low[1]) / this->Height * this->NY)));
  }
  template <typename Visit>
  void ForBins(const BoundaryFace& f, Visit&& visit) const
  {
    for (int j = this->Row(f.Y[0]); j <= this->Row(f.Y[1]); ++j)
    {
      for (int i = this->Column(f.X[0]); i <= this->Column(f.X[1]); ++i)
      {
        visit(static_cast<size_t>(j) * this->NX + i);
      }
    }
  }

  double Low[2] = { Infinity, Infinity };
  double Width = 1, Height = 1;
  int NX = 1, NY = 1;
  std::vector<std::int32_t> ExitOffsets, EntryOffsets;
  std::vector<BinnedFace> Exits, Entries;
};

ScreenBins::ScreenBins(const std::vector<BoundaryFace>& faces)
{
  // About two faces across a bin, at most 1024 bins a side and 4 per face.
  double high[2] = { -Infinity, -Infinity };
  double meanWidth = 0, meanHeight = 0;
  for (const BoundaryFace& f : faces)
  {
    this->Low[0] = std::min(this->Low[0], f.X[0]);
    high[0] = std::max(high[0], f.X[1]);
    this->Low[1] = std::min(this->Low[1], f.Y[0]);
    high[1] = std::max(high[1], f.Y[1]);
    meanWidth += (f.X[1] - f.X[0]) / faces.size();
    meanHeight += (f.Y[1] - f.Y[0]) / faces.size();
  }
  this->Width = std::max(high[0] - this->Low[0], 1e-300);
  this->Height = std::max(high[1] - this->Low[1], 1e-300);
  auto bins = [](double extent, double mean)
  {
    const double count = mean > 0 ? extent / (2 * mean) : 1.0;
    return static_cast<int>(std::max(1.0, std::min(1024.0, std::floor(count))));
  };
  this->NX = bins(this->Width, meanWidth);
  this->NY = bins(this->Height, meanHeight);
  while (static_cast<double>(this->NX) * this->NY > 4.0 * faces.size() + 16)
  {
    this->NX = std::max(1, this->NX / 2);
    this->NY = std::max(1, this->NY / 2);
  }

  // Count, then fill.
  const size_t binCount = static_cast<size_t>(this->NX) * this->NY;
  this->ExitOffsets.assign(binCount + 1, 0);
  this->EntryOffsets.assign(binCount + 1, 0);
  for (const BoundaryFace& f : faces)
  {
    this->ForBins(f,
      [&](size_t bin)
      {
        this->ExitOffsets[bin + 1] += f.Exit;
        this->EntryOffsets[bin + 1] += f.Entry;
      });
  }
  std::partial_sum(this->ExitOffsets.begin(), this->ExitOffsets.end(), this->ExitOffsets.begin());
  std::partial_sum(
    this->EntryOffsets.begin(), this->EntryOffsets.end(), this->EntryOffsets.begin());
  this->Exits.resize(this->ExitOffsets.back());
  this->Entries.resize(this->EntryOffsets.back());
  std::vector<std::int32_t> exitFill(this->ExitOffsets.begin(), this->ExitOffsets.end() - 1);
  std::vector<std::int32_t> entryFill(this->EntryOffsets.begin(), this->EntryOffsets.end() - 1);
  for (const BoundaryFace& f : faces)
  {
    this->ForBins(f,
      [&](size_t bin)
      {
        if (f.Exit)
        {
          this->Exits[exitFill[bin]++] = { { f.X[0], f.X[1] }, { f.Y[0], f.Y[1] }, f.Z[0], f.Cell };
        }
        if (f.Entry)
        {
          this->Entries[entryFill[bin]++] = { { f.X[0], f.X[1] }, { f.Y[0], f.Y[1] }, f.Z[1],
            f.Cell };
        }
      });
  }
  // Each bin's entries by their rearmost Z, so that an exit skips at once those wholly in
  // front of it.
  vtkSMPTools::For(0, static_cast<vtkIdType>(binCount),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType bin = begin; bin < end; ++bin)
      {
        std::sort(this->Entries.begin() + this->EntryOffsets[bin],
          this->Entries.begin() + this->EntryOffsets[bin + 1],
          [](const BinnedFace& a, const BinnedFace& b) { return a.Z < b.Z; });
      }
    });
}

void ScreenBins::FindPairs(vtkSMPThreadLocal<std::vector<CellPair>>& pairs) const
{
  const vtkIdType binCount = static_cast<vtkIdType>(this->ExitOffsets.size()) - 1;
  vtkSMPTools::For(0, binCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<CellPair>& local = pairs.Local();
      for (vtkIdType bin = begin; bin < end; ++bin)
      {
        const int i = static_cast<int>(bin % this->NX), j = static_cast<int>(bin / this->NX);
        const BinnedFace* entries = this->Entries.data() + this->EntryOffsets[bin];
        const BinnedFace* entriesEnd = this->Entries.data() + this->EntryOffsets[bin + 1];
        for (std::int32_t a = this->ExitOffsets[bin]; a < this->ExitOffsets[bin + 1]; ++a)
        {
          const BinnedFace& u = this->Exits[a];
          // An entry whose Z is below u's by more than this is nearer than u for NearerThan
          // too (whatever its size), and is not reached.
          const double skip = u.Z - (1e-9 * std::abs(u.Z) + 1e-290);
          const BinnedFace* first = std::lower_bound(
            entries, entriesEnd, skip, [](const BinnedFace& f, double z) { return f.Z < z; });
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
            if (this->Column(std::max(u.X[0], v->X[0])) != i ||
              this->Row(std::max(u.Y[0], v->Y[0])) != j)
            {
              continue;
            }
            local.emplace_back(std::min(u.Cell, v->Cell), std::max(u.Cell, v->Cell));
          }
        }
      }
    });
}

/// Every unboxed boundary cell with every other boundary cell (each such pair once).
void AddUnboxedPairs(
  const std::vector<std::uint8_t>& isUnboxed, vtkSMPThreadLocal<std::vector<CellPair>>& pairs)
{
  std::vector<CellPair>& local = pairs.Local();
  const auto count = static_cast<std::int32_t>(isUnboxed.size());
  for (std::int32_t u = 0; u < count; ++u)
  {
    for (std::int32_t b = 0; isUnboxed[u] && b < count; ++b)
    {
      if (b != u && !(isUnboxed[b] && b < u))
      {
        local.emplace_back(std::min(u, b), std::max(u, b));
      }
    }
  }
}

/**
 * Each cell pair once, in (first, second) order and in cell ids: the pairs, in indices into
 * boundaryCells (which is in cell order), are gathered by their first cell (a counting
 * sort), and each cell's few partners sorted and made unique -- cheaper than sorting all
 * face pairs.  The thread-local lists are emptied.  `facePairs`: how many pairs the lists
 * held.
 */
std::vector<CellPair> UniqueCellPairs(vtkSMPThreadLocal<std::vector<CellPair>>& found,
  const std::vector<std::int32_t>& boundaryCells, size_t& facePairs)
{
  const auto boundaryCount = static_cast<vtkIdType>(boundaryCells.size());
  std::vector<vtkIdType> firstOffsets(boundaryCount + 1, 0);
  facePairs = 0;
  for (const std::vector<CellPair>& local : found)
  {
    facePairs += local.size();
    for (const CellPair& pair : local)
    {
      ++firstOffsets[pair.first + 1];
    }
  }
  std::partial_sum(firstOffsets.begin(), firstOffsets.end(), firstOffsets.begin());
  std::vector<std::int32_t> partners(facePairs);
  {
    std::vector<vtkIdType> fill(firstOffsets.begin(), firstOffsets.end() - 1);
    for (std::vector<CellPair>& local : found)
    {
      for (const CellPair& pair : local)
      {
        partners[fill[pair.first]++] = pair.second;
      }
      std::vector<CellPair>().swap(local);
    }
  }
  std::vector<vtkIdType> uniqueOffsets(boundaryCount + 1, 0);
  vtkSMPTools::For(0, boundaryCount,
    [&](vtkIdType begin, vtkIdType end)
    {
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
  vtkSMPTools::For(0, boundaryCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        for (vtkIdType k = uniqueOffsets[b]; k < uniqueOffsets[b + 1]; ++k)
        {
          pairs[k] = CellPair(
            boundaryCells[b], boundaryCells[partners[firstOffsets[b] + k - uniqueOffsets[b]]]);
        }
      }
    });
  return pairs;
}

/**
 * The paper's tests on each pair (CompareCells): +1 when the first is behind, -1 when the
 * second is, 0 when neither must be.  Each verdict goes to its own slot, and the edges are
 * later gathered from the slots in pair order: the graph, and so the order, must not depend
 * on how the threads split the pairs (thread-local edge lists, concatenated, did: the
 * Tarjan walk follows the predecessors in the order they were added).  With `planes` (one
 * per pair: ExteriorSpace::GetSeparatingPlanes()), a pair with a plane is compared by it
 * (CompareSeparated), or by it alone where `overlap` (one per pair:
 * ExteriorSpace::GetPairsOverlap()) says its cells overlap for certain (CompareOverlapping).
 */
std::vector<std::int8_t> TestPairs(const ConvexCells& cells, const ScreenView& view,
  const std::vector<CellPair>& pairs, PairStatistics& statistics,
  const std::vector<std::array<double, 4>>* planes = nullptr,
  const std::vector<std::uint8_t>* overlap = nullptr)
{
  std::vector<std::int8_t> verdict(pairs.size(), 0);
  vtkSMPThreadLocal<PairStatistics> locals;
  vtkSMPTools::For(0, static_cast<vtkIdType>(pairs.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      PairStatistics& local = locals.Local();
      for (vtkIdType k = begin; k < end; ++k)
      {
        // The tests need both cells' planes.  (A cell folded over a neighbour across a face
        // that a third cell orders is no boundary cell and has none: no relation.)
        if (!cells.HasPlanes(pairs[k].first) || !cells.HasPlanes(pairs[k].second))
        {
          continue;
        }
        const double* plane = planes ? (*planes)[k].data() : nullptr;
        const Order order = plane && overlap && (*overlap)[k]
          ? CompareOverlapping(view, plane, &local)
          : plane && !std::isnan(plane[0])
          ? CompareSeparated(cells, view, pairs[k].first, pairs[k].second, plane, &local)
          : CompareCells(cells, view, pairs[k].first, pairs[k].second, &local);
        switch (order)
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
  for (const PairStatistics& local : locals)
  {
    statistics.Add(local);
  }
  return verdict;
}

/**
 * The relation's edges: the face relations, then the pairs' in pair order (one allocation,
 * not a doubling).  `uncertain`: the pair edges with a cell reaching behind the eye, sorted
 * (BreakCycles prefers them).
 */
std::vector<Edge> MakeEdges(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int8_t>& direction, size_t faceEdges, const std::vector<CellPair>& pairs,
  const std::vector<std::int8_t>& verdict, std::vector<Edge>& uncertain)
{
  const std::vector<SharedFace>& shared = cells.GetSharedFaces();
  std::vector<Edge> edges;
  edges.reserve(faceEdges +
    static_cast<size_t>(
      std::count_if(verdict.begin(), verdict.end(), [](std::int8_t v) { return v != 0; })));
  for (size_t i = 0; i < shared.size(); ++i)
  {
    if (direction[i] != 0)
    {
      edges.push_back(
        direction[i] > 0 ? Edge(shared[i].A, shared[i].B) : Edge(shared[i].B, shared[i].A));
    }
  }
  for (size_t k = 0; k < pairs.size(); ++k)
  {
    if (verdict[k] == 0)
    {
      continue;
    }
    const std::int32_t a = pairs[k].first, b = pairs[k].second;
    edges.push_back(verdict[k] > 0 ? Edge(a, b) : Edge(b, a));
    if (view.GetExtent(a).BehindEye || view.GetExtent(b).BehindEye)
    {
      uncertain.push_back(edges.back());
    }
  }
  std::sort(uncertain.begin(), uncertain.end());
  return edges;
}

/// A topological order of the relation (freed on the way), cycles broken by the paper's rule.
void OrderComponents(const ConvexCells& cells, const ScreenView& view, std::vector<Edge>& edges,
  const std::vector<Edge>& uncertain, std::vector<vtkIdType>& order, OrderingStatistics& statistics,
  PhaseTimer& timer)
{
  const vtkIdType n = cells.GetNumberOfCells();
  CompressedRows graph;
  graph.Build(n, edges);
  std::vector<Edge>().swap(edges);
  std::vector<std::int32_t> roots(n);
  std::iota(roots.begin(), roots.end(), 0);
  timer.Mark("graph-build");
  ComponentWalker walker(n);
  std::unique_ptr<ComponentWalker> inner; // for the cycles, made when one is met
  std::vector<std::int32_t> stamps;
  std::int32_t nextStamp = 1;
  order.clear();
  order.reserve(n);
  walker.Walk(graph, roots, nullptr, 0,
    [&](const std::vector<std::int32_t>& component)
    {
      if (component.size() == 1)
      {
        order.push_back(component[0]);
        return;
      }
      if (!inner)
      {
        inner.reset(new ComponentWalker(n));
        stamps.assign(n, -1);
      }
      BreakCycles(
        cells, view, graph, uncertain, component, *inner, stamps, nextStamp, order, statistics);
    });
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  timer.Mark("components");
}

/// What a search for overlapping boundary pairs met, for the profile.
struct PairSearch
{
  size_t BoundaryCells = 0, BoundaryFaces = 0, FacePairs = 0;
};

/// The pairs of boundary cells -- all, or those among `subset` (ascending cell ids) --
/// whose exit and entry faces' screen boxes overlap, each once (the candidates of the
/// paper's tests), less the face neighbours: their shared face orders them exactly, and a
/// test's verdict beside it could only repeat that or close a cycle with it.  (A repeated
/// relation of cells reaching behind the eye also made BreakCycles give up the face's
/// relation with the test's.)  The faces are freed once binned (the sort's memory peak).
std::vector<CellPair> OverlappingBoundaryPairs(const ConvexCells& cells, const ScreenView& view,
  const std::vector<std::int32_t>* subset, PhaseTimer* timer = nullptr,
  PairSearch* search = nullptr)
{
  auto mark = [timer](const char* phase)
  {
    if (timer)
    {
      timer->Mark(phase);
    }
  };
  std::vector<BoundaryFace> faces;
  std::vector<std::int32_t> boundaryCells;
  std::vector<std::uint8_t> isUnboxed;
  CollectBoundaryFaces(cells, view, faces, boundaryCells, isUnboxed, subset);
  mark("boundary-faces");
  vtkSMPThreadLocal<std::vector<CellPair>> found;
  const size_t boundaryFaces = faces.size();
  if (!faces.empty())
  {
    const ScreenBins bins(faces);
    std::vector<BoundaryFace>().swap(faces);
    mark("binning");
    bins.FindPairs(found);
  }
  AddUnboxedPairs(isUnboxed, found);
  mark("face-pairs");
  size_t facePairs = 0;
  std::vector<CellPair> pairs = UniqueCellPairs(found, boundaryCells, facePairs);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                [&cells](const CellPair& p) { return cells.AreFaceNeighbours(p.first, p.second); }),
    pairs.end());
  mark("cell-pairs");
  if (search)
  {
    *search = { boundaryCells.size(), boundaryFaces, facePairs };
  }
  return pairs;
}

/**
 * Can the exterior space order this view?  Not when a point is on or behind the eye plane
 * (the eye inside the grid: the relations of faces behind the eye are given up there, see
 * SharedFaceDirections), nor when a perspective eye is inside the box the leaves fill: the
 * leaf around it would hold relations along rays behind the eye too.
 */
bool ExteriorOrders(const ExteriorSpace* exterior, const ScreenView& view)
{
  if (!exterior || !exterior->IsBuilt() || view.AnyBehindEye)
  {
    return false;
  }
  if (view.Parallel)
  {
    return true;
  }
  const double* b = exterior->GetBounds();
  return !(view.Eye[0] >= b[0] && view.Eye[0] <= b[1] && view.Eye[1] >= b[2] &&
    view.Eye[1] <= b[3] && view.Eye[2] >= b[4] && view.Eye[2] <= b[5]);
}

/**
 * The side of each plane of the exterior space's pieces of plane the eye is on: +1, the
 * front side (a piece's Back drawn first), -1 the back side, 0 in the plane.  (Per plane, not
 * per piece: the relation reads a piece's through its plane.)
 */
std::vector<std::int8_t> ExteriorPlaneSides(const ExteriorSpace& exterior, const ScreenView& view)
{
  const std::vector<ExteriorSpace::Plane>& planes = exterior.GetPlanes();
  std::vector<std::int8_t> planeSide(planes.size());
  const double scale =
    view.Parallel ? 1.0 : vtkMath::Norm(view.Eye) + vtkMath::Norm(exterior.GetBounds(), 6);
  for (size_t k = 0; k < planes.size(); ++k)
  {
    const ExteriorSpace::Plane& p = planes[k];
    const double s =
      view.Parallel ? -vtkMath::Dot(p.N, view.Direction) : vtkMath::Dot(p.N, view.Eye) + p.D;
    planeSide[k] = s > 1e-12 * scale ? 1 : s < -1e-12 * scale ? -1 : 0;
  }
  return planeSide;
}

/**
 * Order the exterior graph's strongly connected components of more than one node, each in
 * its own small graph (local indices).  One of cells only is a cycle of the mesh itself,
 * broken by the paper's rule as GraphOrder does.  One that holds a leaf -- the convex
 * leaves, unlike the cells of a good mesh, can close cycles with the cells around them --
 * is first tried with its leaves' relations contracted into relations between its cells
 * (paths through leaves only): if they are acyclic, their order is the component's.  Else
 * it is ordered without its leaves as GraphOrder orders a whole mesh: its cells' own
 * relations (shared faces, interfaces) plus the paper's tests on its boundary cells whose
 * screen boxes overlap.  That is exact: every ray's relation between two of its cells runs
 * through the component.  Except in a component that holds cells which overlap (or may: a
 * cell of a tested pair, `overlappingCells`): no exact order exists there, and its boundary
 * pairs can be many (the decomposed flange tetrahedralised, before the relations through
 * the leaves of cells that overlap for certain were left out: one component of 235,108 cells
 * with 445,316 boundary pairs) -- it is ordered by its cells' own relations and, where they
 * say nothing, by depth (OrderByRelationThenDepth, walked on the graph's own rows with
 * `graphWalker`, the graph's).  `graph` holds each node's successors.  Returns each component's
 * cells in order (no leaves).
 */
std::vector<std::vector<vtkIdType>> OrderExteriorCycles(const ConvexCells& cells, ScreenView& view,
  const CompressedRows& graph, ComponentWalker& graphWalker, vtkIdType n,
  std::vector<std::vector<std::int32_t>>& components, const std::vector<CellPair>& testedPairs,
  const std::vector<std::int32_t>& overlappingCells, OrderingStatistics& statistics)
{
  std::vector<std::vector<vtkIdType>> ordered(components.size());
  constexpr size_t ContractionLimit = 4096; // nodes of a component
  std::vector<std::uint8_t> tested(components.size(), 0);
  // A node's position in the component being worked on, -1 for other nodes (made when a
  // component is met; reset after each).
  std::vector<std::int32_t> position;
  std::vector<std::int32_t> stamps;
  std::int32_t nextStamp = 1;
  // A component's cells' own relation in local indices (into `members`, its cells): the
  // graph's edges among them, straight from their rows of successors through one
  // cell-to-index map (an edge may repeat: no harm to an order).
  std::vector<std::int32_t> local; // a cell's index in the component being ordered, or -1
  auto cellRelation = [&](const std::vector<std::int32_t>& members)
  {
    if (local.empty())
    {
      local.assign(n, -1);
    }
    for (size_t i = 0; i < members.size(); ++i)
    {
      local[members[i]] = static_cast<std::int32_t>(i);
    }
    std::vector<Edge> edges;
    for (size_t i = 0; i < members.size(); ++i)
    {
      const std::int32_t v = members[i];
      for (std::int32_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
      {
        const std::int32_t w = graph.Cells[e];
        if (w < n && local[w] >= 0)
        {
          edges.emplace_back(static_cast<std::int32_t>(i), local[w]);
        }
      }
    }
    for (std::int32_t c : members)
    {
      local[c] = -1;
    }
    return edges;
  };
  // A component's relation in local indices (into `kept`, its cells) with the paths through
  // its leaves contracted: an edge between two cells wherever one reaches the other directly
  // or through leaves only (along the rows of successors).
  auto contractedRelation =
    [&](const std::vector<std::int32_t>& nodes, const std::vector<std::int32_t>& kept)
  {
    if (position.empty())
    {
      position.assign(graph.Offsets.size() - 1, -1);
    }
    std::vector<std::int32_t> keptIndex(nodes.size(), -1); // by position: index in kept
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      position[nodes[i]] = static_cast<std::int32_t>(i);
    }
    for (size_t i = 0; i < kept.size(); ++i)
    {
      keptIndex[position[kept[i]]] = static_cast<std::int32_t>(i);
    }
    std::vector<Edge> edges;
    std::vector<std::int32_t> stack;
    std::vector<std::int32_t> seen(nodes.size(), -1); // by position: the last cell it was met from
    for (size_t i = 0; i < kept.size(); ++i)
    {
      const auto c = static_cast<std::int32_t>(i);
      stack.assign(1, kept[i]);
      while (!stack.empty())
      {
        const std::int32_t v = stack.back();
        stack.pop_back();
        for (std::int32_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
        {
          const std::int32_t w = graph.Cells[e];
          const std::int32_t p = position[w];
          if (p < 0 || seen[p] == c)
          {
            continue;
          }
          seen[p] = c;
          if (keptIndex[p] >= 0)
          {
            edges.emplace_back(c, keptIndex[p]);
          }
          else
          {
            stack.push_back(w);
          }
        }
      }
    }
    for (std::int32_t v : nodes)
    {
      position[v] = -1;
    }
    return edges;
  };
  // Its order: components of the relation, each cycle broken by the paper's rule.
  auto orderLocal = [&](const std::vector<std::int32_t>& kept, const std::vector<Edge>& edges,
                      std::vector<vtkIdType>& out)
  {
    const auto m = static_cast<vtkIdType>(kept.size());
    CompressedRows relation;
    relation.Build(m, edges);
    ComponentWalker walker(m);
    stamps.assign(m, -1);
    std::vector<std::int32_t> roots(m);
    std::iota(roots.begin(), roots.end(), 0);
    std::vector<std::vector<std::int32_t>> parts;
    walker.Walk(relation, roots, nullptr, 0,
      [&parts](const std::vector<std::int32_t>& part) { parts.push_back(part); });
    const std::vector<Edge> noUncertain;
    for (const std::vector<std::int32_t>& part : parts)
    {
      if (part.size() == 1)
      {
        out.push_back(kept[part[0]]);
      }
      else
      {
        BreakCycles(cells, view, relation, noUncertain, part, walker, stamps, nextStamp, out,
          statistics, &kept);
      }
    }
  };

  std::vector<std::vector<std::int32_t>> kept(components.size());
  for (size_t k = 0; k < components.size(); ++k)
  {
    const std::vector<std::int32_t>& component = components[k];
    kept[k] = component;
    std::vector<std::int32_t>& cellsOnly = kept[k];
    cellsOnly.erase(
      std::remove_if(cellsOnly.begin(), cellsOnly.end(), [n](std::int32_t v) { return v >= n; }),
      cellsOnly.end());
    auto overlapping = [&overlappingCells](std::int32_t c)
    { return std::binary_search(overlappingCells.begin(), overlappingCells.end(), c); };
    if (cellsOnly.size() < component.size() &&
      std::any_of(cellsOnly.begin(), cellsOnly.end(), overlapping))
    {
      // (In the walk's order: this order needs no sorted cells.)  Walked on the graph's rows
      // by the graph's walker, which has finished every node: a walk from the component's
      // cells sees only them, their own relation with no leaf.
      if (position.empty())
      {
        position.assign(graph.Offsets.size() - 1, -1);
      }
      ordered[k].reserve(cellsOnly.size());
      RelationThenDepth(
        cells, view, cellsOnly, graph, graphWalker, nullptr, position, ordered[k], statistics);
      continue;
    }
    std::sort(cellsOnly.begin(), cellsOnly.end());
    if (cellsOnly.size() == component.size())
    {
      // Cells only: a cycle of the mesh itself.
      orderLocal(cellsOnly, cellRelation(cellsOnly), ordered[k]);
      continue;
    }
    if (component.size() <= ContractionLimit)
    {
      const std::vector<Edge> contracted = contractedRelation(component, cellsOnly);
      CompressedRows relation;
      relation.Build(static_cast<vtkIdType>(cellsOnly.size()), contracted);
      ComponentWalker walker(static_cast<vtkIdType>(cellsOnly.size()));
      std::vector<std::int32_t> roots(cellsOnly.size());
      std::iota(roots.begin(), roots.end(), 0);
      bool acyclic = true;
      walker.Walk(relation, roots, nullptr, 0,
        [&](const std::vector<std::int32_t>& part)
        {
          acyclic = acyclic && part.size() == 1;
          ordered[k].push_back(cellsOnly[part[0]]);
        });
      if (acyclic)
      {
        continue;
      }
      ordered[k].clear();
    }
    tested[k] = 1;
  }
  if (std::find(tested.begin(), tested.end(), 1) == tested.end())
  {
    return ordered;
  }

  // The tested components: their cells' own relations and the pair tests.
  // The pairs of all tested components found and tested at once (one parallel pass, not
  // one per component), each kept when both cells are in one component.
  std::vector<std::int32_t> componentOf(n, -1); // the tested component a cell is in
  std::vector<std::int32_t> testedCells;
  for (size_t k = 0; k < components.size(); ++k)
  {
    if (!tested[k])
    {
      continue;
    }
    for (std::int32_t c : kept[k])
    {
      componentOf[c] = static_cast<std::int32_t>(k);
      testedCells.push_back(c);
    }
  }
  std::sort(testedCells.begin(), testedCells.end());
  std::vector<std::int32_t> compared; // the boundary cells among them
  std::copy_if(testedCells.begin(), testedCells.end(), std::back_inserter(compared),
    [&cells](std::int32_t c) { return cells.IsBoundary(c) && cells.HasPlanes(c); });
  view.ComputeExtents(cells, &compared, true);
  std::vector<std::int32_t>().swap(compared);
  // (A pair the exterior space has the tests decide already is not tested again.)
  std::vector<CellPair> pairs = OverlappingBoundaryPairs(cells, view, &testedCells);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                [&](const CellPair& p)
                {
                  return componentOf[p.first] != componentOf[p.second] ||
                    std::binary_search(testedPairs.begin(), testedPairs.end(), p);
                }),
    pairs.end());
  const std::vector<std::int8_t> verdict = TestPairs(cells, view, pairs, statistics.Pairs);
  statistics.CandidatePairs += static_cast<long long>(pairs.size());
  std::vector<std::vector<Edge>> edges(components.size());
  for (size_t k = 0; k < components.size(); ++k)
  {
    if (tested[k])
    {
      edges[k] = cellRelation(kept[k]);
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p)
  {
    if (verdict[p] == 0)
    {
      continue;
    }
    const std::int32_t k = componentOf[pairs[p].first];
    const std::vector<std::int32_t>& members = kept[k];
    auto index = [&members](std::int32_t c)
    {
      return static_cast<std::int32_t>(
        std::lower_bound(members.begin(), members.end(), c) - members.begin());
    };
    const std::int32_t a = index(pairs[p].first), b = index(pairs[p].second);
    edges[k].push_back(verdict[p] > 0 ? Edge(a, b) : Edge(b, a));
    ++statistics.PairRelations;
  }
  for (size_t k = 0; k < components.size(); ++k)
  {
    if (tested[k])
    {
      orderLocal(kept[k], edges[k], ordered[k]);
    }
  }
  view.ClearCaches();
  return ordered;
}

/**
 * GraphOrder with the exterior space: the shared-face relations, the relations across the
 * pieces of plane between cells and empty leaves, and the paper's tests only on the pairs
 * of the cells the exterior space cannot order (overlapping cells, folded faces).
 */
void ExteriorGraphOrder(const ConvexCells& cells, ScreenView& view, const ExteriorSpace& exterior,
  std::vector<vtkIdType>& order, OrderingStatistics& statistics)
{
  PhaseTimer timer(statistics);
  const vtkIdType n = cells.GetNumberOfCells();
  std::vector<std::int8_t> direction;
  const size_t faceEdges = SharedFaceDirections(cells, view, direction);
  statistics.FaceRelations = static_cast<long long>(faceEdges);
  timer.Mark("shared-faces");

  std::vector<std::int8_t> planeSide = ExteriorPlaneSides(exterior, view);
  timer.Mark("exterior-space");

  // The paper's tests on the pairs the exterior space cannot order.
  const std::vector<std::int32_t>& tested = exterior.GetTestedCells();
  const std::vector<CellPair>& pairs = exterior.GetTestedPairs();
  const std::vector<std::uint8_t>& overlap = exterior.GetPairsOverlap();
  std::vector<std::int8_t> verdict;
  if (!pairs.empty())
  {
    // The screen data of the cells of the pairs that may not overlap (a pair that does for
    // certain needs none: CompareOverlapping).  (Every pair has its plane but where a cell
    // has no planes or its points are not numbers: no facing signs, CompareCells makes them
    // where it needs them.)
    view.ComputeExtents(cells, &exterior.GetScreenTestedCells(), true, false);
    timer.Mark("pair-data");
    verdict =
      TestPairs(cells, view, pairs, statistics.Pairs, &exterior.GetSeparatingPlanes(), &overlap);
    view.ClearCaches();
  }
  statistics.CandidatePairs = static_cast<long long>(pairs.size());
  timer.Mark("pair-tests");

  // The relation, straight into compressed rows (no list of edges in between): the face
  // relations, the pairs' in pair order, the pieces of plane's.  (No relation is uncertain:
  // no cell reaches behind the eye, see ExteriorOrders.)
  const std::vector<SharedFace>& shared = cells.GetSharedFaces();
  // (Not the pieces of plane between a leaf and a cell that overlaps another for certain:
  // see ExteriorSpace::Build.)
  const std::vector<ExteriorSpace::Adjacency>& adjacencies = exterior.GetAdjacencies();
  const size_t orderingAdjacencies = exterior.GetNumberOfOrderingAdjacencies();
  // (An edge's way round by a select, not a branch: the faces and pieces of plane face the eye
  // or away from it about as often, and a branch on it missed half the time.)
  auto orient = [](std::int8_t side, std::int32_t back, std::int32_t front, auto&& add)
  {
    if (side != 0)
    {
      const bool forward = side > 0;
      add(forward ? back : front, forward ? front : back);
    }
  };
  auto forEachEdge = [&](auto&& add)
  {
    for (size_t i = 0; i < shared.size(); ++i)
    {
      orient(direction[i], shared[i].A, shared[i].B, add);
    }
    for (size_t k = 0; k < pairs.size(); ++k)
    {
      orient(verdict[k], pairs[k].first, pairs[k].second, add);
    }
    for (size_t k = 0; k < orderingAdjacencies; ++k)
    {
      const ExteriorSpace::Adjacency& adjacency = adjacencies[k];
      orient(planeSide[adjacency.Plane], adjacency.Back, adjacency.Front, add);
    }
  };
  statistics.PairRelations += static_cast<long long>(
    std::count_if(verdict.begin(), verdict.end(), [](std::int8_t v) { return v != 0; }));
  const vtkIdType total = n + exterior.GetNumberOfLeaves();
  // (Rows of successors, the nodes to be drawn after each: the components of overlapping
  // cells are then walked on these rows, OrderByRelationThenDepth's, with no relation of
  // their own gathered.)
  CompressedRows graph;
  graph.BuildFrom(total,
    [&forEachEdge](auto&& add)
    { forEachEdge([&add](std::int32_t first, std::int32_t second) { add(second, first); }); });
  std::vector<std::int8_t>().swap(direction);
  std::vector<std::int8_t>().swap(planeSide);
  timer.Mark("graph-build");
  // The components, front to back (a walk of the successors), then back to front: a single
  // cell or leaf as itself, a larger one as ~k (components[k]).
  std::vector<std::int32_t> sequence;
  std::vector<std::vector<std::int32_t>> components;
  ComponentWalker walker(total);
  {
    // The walk's roots: the nodes in their order (the cells' spatial order, then the leaves)
    // -- or, where the overlapping cells' relations through leaves are left out
    // (ExteriorSpace::LeavesLeftOut), the cells nearest first, then the leaves.  Without those
    // relations the overlapping cells, and the cells around them, are partly unordered; from
    // roots nearest first the walk gives them their depth order wherever the relation allows
    // it (as OrderByRelationThenDepth does within a component).  With the nodes in order they
    // came out in the walk's order: the oracle's violations on TestNNSRealMeshes' decomposed
    // flange tetrahedralised were 1,115 and 1,810 (in a first form) instead of 37 and 20.
    // Every other mesh keeps the walk in order, which reads the graph in order.
    std::vector<std::int32_t> roots(total);
    std::iota(roots.begin(), roots.end(), 0);
    if (exterior.LeavesLeftOut())
    {
      const std::vector<std::array<float, 3>>& centres = exterior.GetCellCentres();
      // Each cell's depth: its centre's, along the view direction.
      const double* o = exterior.GetCentreOrigin();
      const double* d = view.Depth;
      const double offset = d[0] * o[0] + d[1] * o[1] + d[2] * o[2] + d[3];
      std::vector<double> depth(n);
      for (vtkIdType c = 0; c < n; ++c)
      {
        depth[c] = d[0] * centres[c][0] + d[1] * centres[c][1] + d[2] * centres[c][2] + offset;
      }
      const std::vector<std::int32_t> nearestFirst = NearestFirst(depth);
      std::copy(nearestFirst.begin(), nearestFirst.end(), roots.begin());
      timer.Mark("depth-roots");
    }
    walker.Walk(graph, roots, nullptr, 0,
      [&](const std::vector<std::int32_t>& component)
      {
        if (component.size() == 1)
        {
          sequence.push_back(component[0]);
        }
        else
        {
          sequence.push_back(~static_cast<std::int32_t>(components.size()));
          components.push_back(component);
        }
      });
  }
  std::reverse(sequence.begin(), sequence.end());
  timer.Mark("components");
  size_t inComponents = 0;
  for (const auto& component : components)
  {
    inComponents += component.size();
  }
  std::vector<std::vector<vtkIdType>> ordered =
    OrderExteriorCycles(cells, view, graph, walker, n, components, pairs, tested, statistics);
  timer.Mark("exterior-cycles");
  graph = CompressedRows(); // freed before the order is made (the sort's memory peak)
  walker = ComponentWalker(0);
  order.clear();
  order.reserve(n);
  for (std::int32_t entry : sequence)
  {
    if (entry < 0)
    {
      order.insert(order.end(), ordered[~entry].begin(), ordered[~entry].end());
    }
    else if (entry < n)
    {
      order.push_back(entry);
    }
  }
  std::sort(statistics.CycleCells.begin(), statistics.CycleCells.end());
  timer.Mark("cycles");
  statistics.Counters = { { "exterior fragments", exterior.Fragments },
    { "exterior tree nodes", exterior.Nodes }, { "exterior leaves", exterior.AllLeaves },
    { "exterior empty leaves", exterior.GetNumberOfLeaves() },
    { "exterior conflicts", exterior.Conflicts }, { "exterior facing pairs", exterior.FacingPairs },
    { "adjacencies", static_cast<long long>(adjacencies.size()) },
    { "tested pairs", static_cast<long long>(tested.size()) },
    { "cells with screen data", static_cast<long long>(exterior.GetScreenTestedCells().size()) },
    { "candidate pairs", static_cast<long long>(pairs.size()) },
    { "overlapping pairs", static_cast<long long>(std::count(overlap.begin(), overlap.end(), 1)) },
    { "overlapping cells", static_cast<long long>(exterior.GetOverlappingCells().size()) },
    { "leaves' pieces left out", static_cast<long long>(adjacencies.size() - orderingAdjacencies) },
    { "components", static_cast<long long>(components.size()) },
    { "nodes in components", static_cast<long long>(inComponents) } };
}
}

//------------------------------------------------------------------------------
void GraphOrder(const ConvexCells& cells, ScreenView& view, std::vector<vtkIdType>& order,
  OrderingStatistics& statistics, const ExteriorSpace* exterior)
{
  if (ExteriorOrders(exterior, view))
  {
    ExteriorGraphOrder(cells, view, *exterior, order, statistics);
    return;
  }
  PhaseTimer timer(statistics);
  {
    std::vector<std::int32_t> boundary;
    for (vtkIdType c = 0; c < cells.GetNumberOfCells(); ++c)
    {
      if (cells.IsBoundary(c))
      {
        boundary.push_back(static_cast<std::int32_t>(c));
      }
    }
    view.ComputeExtents(cells, &boundary, true);
  }
  timer.Mark("extents");
  std::vector<std::int8_t> direction;
  const size_t faceEdges = SharedFaceDirections(cells, view, direction);
  statistics.FaceRelations = static_cast<long long>(faceEdges);
  timer.Mark("shared-faces");

  PairSearch search;
  std::vector<CellPair> pairs = OverlappingBoundaryPairs(cells, view, nullptr, &timer, &search);
  statistics.CandidatePairs = static_cast<long long>(pairs.size());

  std::vector<std::int8_t> verdict = TestPairs(cells, view, pairs, statistics.Pairs);
  view.ClearCaches(); // the hulls and facing signs: nothing kept between frames
  timer.Mark("pair-tests");

  std::vector<Edge> uncertain;
  std::vector<Edge> edges = MakeEdges(cells, view, direction, faceEdges, pairs, verdict, uncertain);
  statistics.PairRelations += static_cast<long long>(edges.size() - faceEdges);
  std::vector<std::int8_t>().swap(direction);
  std::vector<CellPair>().swap(pairs);
  std::vector<std::int8_t>().swap(verdict);
  OrderComponents(cells, view, edges, uncertain, order, statistics, timer);
  statistics.Counters = { { "shared faces", static_cast<long long>(cells.GetSharedFaces().size()) },
    { "boundary cells", static_cast<long long>(search.BoundaryCells) },
    { "boundary faces", static_cast<long long>(search.BoundaryFaces) },
    { "boundary face pairs", static_cast<long long>(search.FacePairs) },
    { "candidate pairs", statistics.CandidatePairs },
    { "pair relations", statistics.PairRelations }, { "cycles", statistics.CyclesBroken } };
}

}