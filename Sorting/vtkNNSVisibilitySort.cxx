// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSVisibilitySort.h"

#include "vtkNNSConvexCells.h"
#include "vtkNNSExteriorSpace.h"
#include "vtkNNSOrderings.h"
#include "vtkNNSPairTests.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkIdTypeArray.h"
#include "vtkLogger.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
struct vtkNNSVisibilitySort::vtkInternals
{
  // View-independent, rebuilt when the input changes.
  nnsvolume::ConvexCells Cells;
  // EXACT's exterior space, built (after the planes) on the first exact sort of an input.
  nnsvolume::ExteriorSpace Exterior;
  bool HaveExterior = false;
  vtkDataSet* PreparedInput = nullptr;
  vtkTimeStamp PreparedTime;
  bool PlanesForAll = false;
  double PlanesFloor = -1;
  bool HavePlanes = false;

  // Per view.
  nnsvolume::ScreenView View;
  std::vector<vtkIdType> Order; // cell indices, back to front
  bool HaveOrder = false;
  nnsvolume::OrderingStatistics Statistics;
  double PreparationTime = 0, TransformTime = 0, RoughTime = 0, FineTime = 0;
  double PendingPreparationTime = 0; // cells prepared for GetCellDefects, before a sort

  // Traversal.
  vtkNew<vtkIdTypeArray> Batch;
  vtkNew<vtkIdTypeArray> Pieces; // parallel to Batch
  vtkIdType Cursor = 0;
  bool Traversing = false;
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkNNSVisibilitySort);

//------------------------------------------------------------------------------
vtkNNSVisibilitySort::vtkNNSVisibilitySort()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkNNSVisibilitySort::~vtkNNSVisibilitySort() = default;

//------------------------------------------------------------------------------
const char* vtkNNSVisibilitySort::GetMethodAsString()
{
  switch (this->Method)
  {
    case NNS_LIST:
      return "NNS_LIST";
    case ROUGH:
      return "ROUGH";
    default:
      return "EXACT";
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfSortedCells() const
{
  return this->Internals->HaveOrder ? this->Internals->Cells.GetNumberOfInputCells() : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfSortedEntries() const
{
  return this->Internals->HaveOrder ? static_cast<vtkIdType>(this->Internals->Order.size()) : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfSplitCells() const
{
  return this->Internals->Cells.GetNumberOfNonConvex();
}

//------------------------------------------------------------------------------
vtkIdTypeArray* vtkNNSVisibilitySort::GetLastCellPieces()
{
  return this->Internals->Pieces;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfSkippedCells() const
{
  return this->Internals->Cells.GetNumberOfSkipped();
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfCyclesBroken() const
{
  return this->Internals->Statistics.CyclesBroken;
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::GetCycleCellIds(vtkIdTypeArray* ids) const
{
  const auto& cycle = this->Internals->Statistics.CycleCells;
  std::vector<vtkIdType> inputIds;
  inputIds.reserve(cycle.size());
  for (vtkIdType c : cycle)
  {
    inputIds.push_back(this->Internals->Cells.InputId(c));
  }
  std::sort(inputIds.begin(), inputIds.end());
  inputIds.erase(std::unique(inputIds.begin(), inputIds.end()), inputIds.end());
  ids->SetNumberOfComponents(1);
  ids->SetNumberOfTuples(static_cast<vtkIdType>(inputIds.size()));
  std::copy(inputIds.begin(), inputIds.end(), ids->GetPointer(0));
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfPairsTested(int test) const
{
  return test >= 1 && test <= nnsvolume::PairStatistics::Stages
    ? this->Internals->Statistics.Pairs.Reached[test - 1]
    : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfPairsDecided(int test) const
{
  return test >= 1 && test <= nnsvolume::PairStatistics::Stages
    ? this->Internals->Statistics.Pairs.Decided[test - 1]
    : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfMoves() const
{
  return this->Internals->Statistics.Moves;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfFaceRelations() const
{
  return this->Internals->Statistics.FaceRelations;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfCandidatePairs() const
{
  return this->Internals->Statistics.CandidatePairs;
}

//------------------------------------------------------------------------------
double vtkNNSVisibilitySort::GetPreparationTime() const
{
  return this->Internals->PreparationTime;
}

//------------------------------------------------------------------------------
double vtkNNSVisibilitySort::GetTransformTime() const
{
  return this->Internals->TransformTime;
}

//------------------------------------------------------------------------------
double vtkNNSVisibilitySort::GetRoughSortTime() const
{
  return this->Internals->RoughTime;
}

//------------------------------------------------------------------------------
double vtkNNSVisibilitySort::GetFineSortTime() const
{
  return this->Internals->FineTime;
}

//------------------------------------------------------------------------------
int vtkNNSVisibilitySort::GetNumberOfPhases() const
{
  return static_cast<int>(this->Internals->Statistics.Phases.size());
}

//------------------------------------------------------------------------------
const char* vtkNNSVisibilitySort::GetPhaseName(int phase) const
{
  return phase >= 0 && phase < this->GetNumberOfPhases()
    ? this->Internals->Statistics.Phases[phase].first
    : nullptr;
}

//------------------------------------------------------------------------------
double vtkNNSVisibilitySort::GetPhaseTime(int phase) const
{
  return phase >= 0 && phase < this->GetNumberOfPhases()
    ? this->Internals->Statistics.Phases[phase].second
    : 0;
}

//------------------------------------------------------------------------------
int vtkNNSVisibilitySort::GetNumberOfCounters() const
{
  return static_cast<int>(this->Internals->Statistics.Counters.size());
}

//------------------------------------------------------------------------------
const char* vtkNNSVisibilitySort::GetCounterName(int counter) const
{
  return counter >= 0 && counter < this->GetNumberOfCounters()
    ? this->Internals->Statistics.Counters[counter].first
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetCounterValue(int counter) const
{
  return counter >= 0 && counter < this->GetNumberOfCounters()
    ? static_cast<vtkIdType>(this->Internals->Statistics.Counters[counter].second)
    : 0;
}

//------------------------------------------------------------------------------
size_t vtkNNSVisibilitySort::GetMemorySize() const
{
  const vtkInternals& internals = *this->Internals;
  return internals.Cells.GetMemorySize() + internals.Exterior.GetMemorySize() +
    internals.View.GetMemorySize() + internals.Order.capacity() * sizeof(vtkIdType) +
    internals.Statistics.CycleCells.capacity() * sizeof(vtkIdType);
}

//------------------------------------------------------------------------------
bool vtkNNSVisibilitySort::NeedsSort()
{
  const vtkInternals& internals = *this->Internals;
  if (!internals.HaveOrder || internals.PreparedInput != this->Input ||
    internals.PreparedTime < this->Input->GetMTime())
  {
    return true;
  }
  const vtkMTimeType sorted = this->LastSortTime.GetMTime();
  return sorted < this->GetMTime() || sorted < this->Camera->GetMTime() ||
    sorted < this->ModelTransform->GetMTime() || sorted < this->Input->GetMTime();
}

//------------------------------------------------------------------------------
bool vtkNNSVisibilitySort::PrepareCells()
{
  vtkInternals& internals = *this->Internals;
  if (internals.PreparedInput == this->Input && internals.PreparedTime >= this->Input->GetMTime())
  {
    return false;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  internals.Cells.Build(this->Input);
  internals.HavePlanes = false;
  internals.HaveExterior = false;
  internals.Exterior.Clear();
  if (internals.Cells.GetNumberOfSkipped() > 0)
  {
    vtkWarningMacro(<< "Skipped " << internals.Cells.GetNumberOfSkipped() << " of "
                    << this->Input->GetNumberOfCells()
                    << " cells: " << internals.Cells.GetSkipReason() << ".");
  }
  const vtkIdType nonConvex = internals.Cells.GetNumberOfNonConvex();
  if (nonConvex > 0)
  {
    vtkWarningMacro(<< nonConvex << " of " << this->Input->GetNumberOfCells()
                    << " cells are not convex (faces fold over): they are sorted and drawn "
                       "by their tetrahedra.");
  }
  if (internals.Cells.GetNumberOfWarped() > 0)
  {
    vtkWarningMacro(<< internals.Cells.GetNumberOfWarped()
                    << " cells have faces far from planar (up to "
                    << std::round(100 * internals.Cells.GetLargestWarp())
                    << "% of the cell's size off their plane): they are sorted with a "
                       "tolerance that large and their order may be approximate.");
  }
  internals.PreparedInput = this->Input;
  internals.PreparedTime.Modified();
  internals.PendingPreparationTime += vtkTimerLog::GetUniversalTime() - start;
  return true;
}

//------------------------------------------------------------------------------
const unsigned char* vtkNNSVisibilitySort::GetCellDefects(vtkDataSet* input)
{
  if (!input)
  {
    return nullptr;
  }
  this->SetInput(input);
  this->PrepareCells();
  const std::vector<std::uint8_t>& defects = this->Internals->Cells.GetDefects();
  return static_cast<vtkIdType>(defects.size()) == input->GetNumberOfCells() ? defects.data()
                                                                             : nullptr;
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::InitTraversal()
{
  vtkInternals& internals = *this->Internals;
  internals.Traversing = false;
  internals.Cursor = 0;

  if (!this->Input)
  {
    vtkErrorMacro(<< "No input to sort: call SetInput() first.");
    internals.HaveOrder = false;
    return;
  }
  if (!this->Camera)
  {
    vtkErrorMacro(<< "No camera to sort for: call SetCamera() first.");
    internals.HaveOrder = false;
    return;
  }
  if (!this->NeedsSort())
  {
    internals.Traversing = true;
    return;
  }

  internals.HaveOrder = false;
  internals.Statistics = nnsvolume::OrderingStatistics();
  internals.PreparationTime = internals.TransformTime = 0;
  internals.RoughTime = internals.FineTime = 0;
  double start = vtkTimerLog::GetUniversalTime();

  // Preparation, when the input changed (or done already for GetCellDefects()), then the
  // planes the method needs.
  this->PrepareCells();
  double preparation = internals.PendingPreparationTime;
  internals.PendingPreparationTime = 0;
  const bool planesForAll = this->Method == NNS_LIST;
  if (this->Method != ROUGH &&
    (!internals.HavePlanes || (planesForAll && !internals.PlanesForAll) ||
      internals.PlanesFloor != this->ToleranceFloor))
  {
    const double planesStart = vtkTimerLog::GetUniversalTime();
    internals.Cells.ComputePlanes(this->Input, planesForAll, this->ToleranceFloor);
    preparation += vtkTimerLog::GetUniversalTime() - planesStart;
    internals.HavePlanes = true;
    internals.HaveExterior = false;
    internals.PlanesForAll = planesForAll;
    internals.PlanesFloor = this->ToleranceFloor;
  }
  internals.PreparationTime = preparation; // exactly 0 when nothing was prepared
  double now = vtkTimerLog::GetUniversalTime();
  start = now;

  if (internals.Cells.GetNumberOfCells() > 0)
  {
    // Stage 1.
    internals.View.Transform(this->Input, this->Camera, this->ModelTransform);
    now = vtkTimerLog::GetUniversalTime();
    internals.TransformTime = now - start;
    start = now;
    vtkLogF(TRACE, "vtkNNSVisibilitySort transform: %.6f s", internals.TransformTime);

    switch (this->Method)
    {
      case ROUGH:
        nnsvolume::RoughOrder(internals.Cells, internals.View, internals.Order);
        internals.RoughTime = vtkTimerLog::GetUniversalTime() - start;
        break;
      case NNS_LIST:
        internals.View.ComputeExtents(internals.Cells, nullptr);
        nnsvolume::RoughOrder(internals.Cells, internals.View, internals.Order);
        now = vtkTimerLog::GetUniversalTime();
        internals.RoughTime = now - start;
        start = now;
        nnsvolume::ListOrder(
          internals.Cells, internals.View, internals.Order, internals.Statistics);
        internals.FineTime = vtkTimerLog::GetUniversalTime() - start;
        break;
      default:
        if (this->UseExteriorSpace && !internals.HaveExterior)
        {
          const double exteriorStart = vtkTimerLog::GetUniversalTime();
          internals.Exterior.Build(internals.Cells, internals.View.Model);
          internals.HaveExterior = true;
          const double seconds = vtkTimerLog::GetUniversalTime() - exteriorStart;
          internals.PreparationTime += seconds;
          start += seconds;
        }
        nnsvolume::GraphOrder(internals.Cells, internals.View, internals.Order,
          internals.Statistics,
          this->UseExteriorSpace && internals.HaveExterior ? &internals.Exterior : nullptr);
        internals.FineTime = vtkTimerLog::GetUniversalTime() - start;
        break;
    }
  }
  else
  {
    internals.Order.clear();
  }
  internals.HaveOrder = true;
  internals.Traversing = true;
  this->LastSortTime.Modified();
}

//------------------------------------------------------------------------------
vtkIdTypeArray* vtkNNSVisibilitySort::GetNextCells()
{
  vtkInternals& internals = *this->Internals;
  const vtkIdType total = static_cast<vtkIdType>(internals.Order.size());
  if (!internals.Traversing || internals.Cursor >= total)
  {
    return nullptr;
  }

  const vtkIdType count = std::min<vtkIdType>(this->MaxCellsReturned, total - internals.Cursor);
  internals.Batch->SetNumberOfComponents(1);
  internals.Batch->SetNumberOfTuples(count);
  vtkIdType* out = internals.Batch->GetPointer(0);
  internals.Pieces->SetNumberOfComponents(1);
  internals.Pieces->SetNumberOfTuples(count);
  vtkIdType* pieces = internals.Pieces->GetPointer(0);
  const bool backToFront = this->Direction == vtkVisibilitySort::BACK_TO_FRONT;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const vtkIdType position = internals.Cursor + i;
    const vtkIdType index = backToFront ? position : total - 1 - position;
    out[i] = internals.Cells.InputId(internals.Order[index]);
    pieces[i] = internals.Cells.Piece(internals.Order[index]);
  }
  internals.Cursor += count;
  return internals.Batch;
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::GetSortedCellIds(vtkIdTypeArray* ids) const
{
  const vtkInternals& internals = *this->Internals;
  const vtkIdType total = this->GetNumberOfSortedEntries();
  ids->SetNumberOfComponents(1);
  ids->SetNumberOfTuples(0);
  const bool backToFront = this->Direction == vtkVisibilitySort::BACK_TO_FRONT;
  std::vector<bool> seen;
  for (vtkIdType i = 0; i < total; ++i)
  {
    const vtkIdType c = internals.Order[backToFront ? i : total - 1 - i];
    const vtkIdType id = internals.Cells.InputId(c);
    if (internals.Cells.Piece(c) >= 0)
    {
      // A split cell at the place of its first piece in this direction.
      seen.resize(std::max<size_t>(seen.size(), id + 1), false);
      if (seen[id])
      {
        continue;
      }
      seen[id] = true;
    }
    ids->InsertNextValue(id);
  }
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::GetSortedEntries(vtkIdTypeArray* ids, vtkIdTypeArray* pieces) const
{
  const vtkInternals& internals = *this->Internals;
  const vtkIdType total = this->GetNumberOfSortedEntries();
  ids->SetNumberOfComponents(1);
  ids->SetNumberOfTuples(total);
  pieces->SetNumberOfComponents(1);
  pieces->SetNumberOfTuples(total);
  const bool backToFront = this->Direction == vtkVisibilitySort::BACK_TO_FRONT;
  for (vtkIdType i = 0; i < total; ++i)
  {
    const vtkIdType c = internals.Order[backToFront ? i : total - 1 - i];
    ids->SetValue(i, internals.Cells.InputId(c));
    pieces->SetValue(i, internals.Cells.Piece(c));
  }
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "ToleranceFloor: " << this->ToleranceFloor << "\n";
  os << indent << "UseExteriorSpace: " << (this->UseExteriorSpace ? "On" : "Off") << "\n";
  os << indent << "NumberOfSortedCells: " << this->GetNumberOfSortedCells() << "\n";
  os << indent << "NumberOfSkippedCells: " << this->GetNumberOfSkippedCells() << "\n";
  os << indent << "NumberOfSplitCells: " << this->GetNumberOfSplitCells() << "\n";
  os << indent << "NumberOfSortedEntries: " << this->GetNumberOfSortedEntries() << "\n";
  os << indent << "NumberOfCyclesBroken: " << this->GetNumberOfCyclesBroken() << "\n";
  os << indent << "NumberOfMoves: " << this->GetNumberOfMoves() << "\n";
  os << indent << "NumberOfFaceRelations: " << this->GetNumberOfFaceRelations() << "\n";
  os << indent << "NumberOfCandidatePairs: " << this->GetNumberOfCandidatePairs() << "\n";
  static const char* names[nnsvolume::PairStatistics::Stages] = { "1 X extents", "2 Y extents",
    "3 behind a back plane", "4 in front of a front plane", "5 edge intersection", "6 ray probe",
    "7 silhouettes", "8 separating plane kept" };
  for (int t = 1; t <= nnsvolume::PairStatistics::Stages; ++t)
  {
    os << indent << "Test " << names[t - 1] << ": " << this->GetNumberOfPairsTested(t)
       << " pairs tested, " << this->GetNumberOfPairsDecided(t) << " decided\n";
  }
  os << indent << "PreparationTime: " << this->GetPreparationTime() << " s\n";
  os << indent << "TransformTime: " << this->GetTransformTime() << " s\n";
  os << indent << "RoughSortTime: " << this->GetRoughSortTime() << " s\n";
  os << indent << "FineSortTime: " << this->GetFineSortTime() << " s\n";
  for (int p = 0; p < this->GetNumberOfPhases(); ++p)
  {
    os << indent << "Phase " << this->GetPhaseName(p) << ": " << this->GetPhaseTime(p) << " s\n";
  }
  for (int c = 0; c < this->GetNumberOfCounters(); ++c)
  {
    os << indent << "Counter " << this->GetCounterName(c) << ": " << this->GetCounterValue(c)
       << "\n";
  }
  os << indent << "MemorySize: " << this->GetMemorySize() << " bytes\n";
}
