// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSScreenBins.h"

#include "vtkSMPTools.h"

#include <cmath>
#include <numeric>

namespace nnsvolume
{

//------------------------------------------------------------------------------
ScreenBins::ScreenBins(const std::vector<BoundaryFaceBox>& faces)
{
  this->SizeGrid(faces);
  this->Fill(faces);
  this->SortEntries();
}

//------------------------------------------------------------------------------
void ScreenBins::SizeGrid(const std::vector<BoundaryFaceBox>& faces)
{
  // About two faces across a bin, at most 1024 bins a side and 4 per face.
  double high[2] = { -Infinity, -Infinity };
  double meanWidth = 0, meanHeight = 0;
  for (const BoundaryFaceBox& f : faces)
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
}

//------------------------------------------------------------------------------
void ScreenBins::Fill(const std::vector<BoundaryFaceBox>& faces)
{
  // Count, then fill.
  const size_t binCount = static_cast<size_t>(this->NX) * this->NY;
  this->ExitOffsets.assign(binCount + 1, 0);
  this->EntryOffsets.assign(binCount + 1, 0);
  for (const BoundaryFaceBox& f : faces)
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
  for (const BoundaryFaceBox& f : faces)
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
}

//------------------------------------------------------------------------------
void ScreenBins::SortEntries()
{
  // Each bin's entries by their rearmost Z, so that an exit skips at once those wholly in
  // front of it.
  const auto binCount = static_cast<vtkIdType>(this->EntryOffsets.size()) - 1;
  vtkSMPTools::For(0, binCount,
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

//------------------------------------------------------------------------------
void ScreenBins::FindPairs(vtkSMPThreadLocal<std::vector<CellPair>>& pairs) const
{
  const vtkIdType binCount = static_cast<vtkIdType>(this->ExitOffsets.size()) - 1;
  vtkSMPTools::For(0, binCount,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<CellPair>& local = pairs.Local();
      for (vtkIdType bin = begin; bin < end; ++bin)
      {
        this->FindPairsInBin(bin, local);
      }
    });
}

//------------------------------------------------------------------------------
void ScreenBins::FindPairsInBin(vtkIdType bin, std::vector<CellPair>& pairs) const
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
      if (this->Column(std::max(u.X[0], v->X[0])) != i || this->Row(std::max(u.Y[0], v->Y[0])) != j)
      {
        continue;
      }
      pairs.emplace_back(std::min(u.Cell, v->Cell), std::max(u.Cell, v->Cell));
    }
  }
}

}
