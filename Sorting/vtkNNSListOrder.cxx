// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSListOrder.h"

#include "vtkNNSScreenDepth.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_set>

namespace nnsvolume
{
namespace
{

/**
 * The paper's list algorithm on the list H, kept as a doubly linked list over cell indices.
 * Cells moved to the head stay in front of the unmoved ones, which keep their rough order; so
 * the scan for the Q's behind P's frontmost Z may stop at the first unmoved Q in front of it.
 *
 * Termination and the O(n^2) bound.  Every pass over the loop either draws a cell or tags a
 * cell not yet tagged (a tagged one failing again is a cycle, and one is drawn), and tags are
 * cleared only when a cell is drawn: so at most n passes between two cells drawn.  A pass may
 * re-test pairs, though: a head P that passed Q1..Qk and then failed at Q comes back to the
 * head once Q is drawn and would test Q1..Qk again -- up to O(n^3) pairs on adversarial
 * input.  The cells behind P only ever leave (drawn, or moved to the head in front of P), and
 * a pair's test result is fixed for the view, so the pairs P passed before it failed are
 * remembered and not tested again.  Each ordered pair then passes at most once, and each pass
 * fails at most once (then a move or a cycle broken): at most n (n - 1) + moves + cycles
 * tests in all.  A failing pair may be tested again (P fails at Q, Q at P, P at Q: a cycle),
 * so n (n - 1) alone is no bound.
 */
class ListAlgorithm
{
public:
  ListAlgorithm(const ConvexCells& cells, const ScreenView& view,
    const std::vector<vtkIdType>& order, OrderingStatistics& statistics);

  /// The cells in the order drawn.
  std::vector<vtkIdType> Run();

private:
  /// The first Q behind P that P may not be drawn before, or End where there is none.  The Q's
  /// P passes on the way are in PassedNow.
  vtkIdType FirstFailure(vtkIdType p, double pFront);
  /// Remembers the pairs P passed before it failed.
  void RememberPassed(vtkIdType p);
  void Draw(vtkIdType c);
  void Unlink(vtkIdType c);
  void PushFront(vtkIdType c);
  void ClearTags();
  std::uint64_t PairKey(vtkIdType p, vtkIdType q) const
  {
    return static_cast<std::uint64_t>(p) * static_cast<std::uint64_t>(this->N) +
      static_cast<std::uint64_t>(q);
  }

  const ConvexCells& Cells;
  const ScreenView& View;
  OrderingStatistics& Statistics;
  const vtkIdType N;
  const vtkIdType End; // the list's sentinel
  vtkIdType Head;
  std::vector<vtkIdType> Next, Previous;
  std::vector<std::uint8_t> Moved, Tagged;
  std::vector<vtkIdType> Tags; // the cells tagged since the last cell was drawn
  std::unordered_set<std::uint64_t> PassedBefore;
  std::vector<std::uint8_t> Remembers; // has the head any pair in PassedBefore?
  std::vector<vtkIdType> PassedNow;
  std::vector<vtkIdType> Result;
};

ListAlgorithm::ListAlgorithm(const ConvexCells& cells, const ScreenView& view,
  const std::vector<vtkIdType>& order, OrderingStatistics& statistics)
  : Cells(cells)
  , View(view)
  , Statistics(statistics)
  , N(static_cast<vtkIdType>(order.size()))
  , End(N)
  , Head(N > 0 ? order[0] : N)
  , Next(N + 1)
  , Previous(N + 1)
  , Moved(N, 0)
  , Tagged(N, 0)
  , Remembers(N, 0)
{
  for (vtkIdType i = 0; i < this->N; ++i)
  {
    this->Previous[order[i]] = i > 0 ? order[i - 1] : this->End;
    this->Next[order[i]] = i + 1 < this->N ? order[i + 1] : this->End;
  }
  this->Result.reserve(this->N);
}

std::vector<vtkIdType> ListAlgorithm::Run()
{
  while (this->Head != this->End)
  {
    const vtkIdType p = this->Head;
    const double pFront = this->View.GetExtent(p).Z[0];
    const vtkIdType failed = this->FirstFailure(p, pFront);
    if (failed != this->End && !this->PassedNow.empty())
    {
      this->RememberPassed(p);
    }
    if (failed == this->End)
    {
      // P obscures nothing behind it: ship it to the renderer.
      this->Draw(p);
      continue;
    }
    const vtkIdType q = failed;
    if (this->Tagged[q])
    {
      // A cycle: draw first whichever of P and Q has its nearest vertex farther away.
      ++this->Statistics.CyclesBroken;
      std::vector<vtkIdType>& cycleCells = this->Statistics.CycleCells;
      cycleCells.insert(cycleCells.end(), this->Tags.begin(), this->Tags.end());
      cycleCells.push_back(p);
      this->Draw(this->View.GetExtent(q).Z[0] > pFront ? q : p);
      continue;
    }
    this->Tagged[q] = 1;
    this->Tags.push_back(q);
    this->Moved[q] = 1;
    this->Unlink(q);
    this->PushFront(q);
    ++this->Statistics.Moves;
  }
  return std::move(this->Result);
}

vtkIdType ListAlgorithm::FirstFailure(vtkIdType p, double pFront)
{
  this->PassedNow.clear();
  for (vtkIdType q = this->Next[p]; q != this->End; q = this->Next[q])
  {
    const double qRear = this->View.GetExtent(q).Z[1];
    if (!(qRear > pFront))
    {
      if (this->Moved[q])
      {
        continue;
      }
      break; // unmoved and wholly in front of P: so are all after it
    }
    if (this->Remembers[p] && this->PassedBefore.count(this->PairKey(p, q)))
    {
      continue;
    }
    if (!TestPolyhedra(this->Cells, this->View, p, q, &this->Statistics.Pairs))
    {
      return q;
    }
    this->PassedNow.push_back(q);
  }
  return this->End;
}

void ListAlgorithm::RememberPassed(vtkIdType p)
{
  this->Remembers[p] = 1;
  for (vtkIdType q : this->PassedNow)
  {
    this->PassedBefore.insert(this->PairKey(p, q));
  }
}

void ListAlgorithm::Draw(vtkIdType c)
{
  this->Unlink(c);
  this->Result.push_back(c);
  this->ClearTags();
}

void ListAlgorithm::Unlink(vtkIdType c)
{
  if (this->Previous[c] != this->End)
  {
    this->Next[this->Previous[c]] = this->Next[c];
  }
  else
  {
    this->Head = this->Next[c];
  }
  if (this->Next[c] != this->End)
  {
    this->Previous[this->Next[c]] = this->Previous[c];
  }
}

void ListAlgorithm::PushFront(vtkIdType c)
{
  this->Previous[c] = this->End;
  this->Next[c] = this->Head;
  if (this->Head != this->End)
  {
    this->Previous[this->Head] = c;
  }
  this->Head = c;
}

void ListAlgorithm::ClearTags()
{
  for (vtkIdType c : this->Tags)
  {
    this->Tagged[c] = 0;
  }
  this->Tags.clear();
}

}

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
  std::vector<vtkIdType> result = ListAlgorithm(cells, view, order, statistics).Run();
  std::vector<vtkIdType>& cycleCells = statistics.CycleCells;
  std::sort(cycleCells.begin(), cycleCells.end());
  cycleCells.erase(std::unique(cycleCells.begin(), cycleCells.end()), cycleCells.end());
  order.swap(result);
}

}
