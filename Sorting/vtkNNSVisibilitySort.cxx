// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSVisibilitySort.h"

#include "vtkArrayDispatch.h"
#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace
{
// The cells the paper sorts: linear 3-D cells, each a convex polyhedron when well formed.
// Higher-order cells are not polyhedra and are left to a tessellating filter.
bool IsSortableCellType(int type)
{
  switch (type)
  {
    case VTK_TETRA:
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
    case VTK_WEDGE:
    case VTK_PYRAMID:
    case VTK_PENTAGONAL_PRISM:
    case VTK_HEXAGONAL_PRISM:
    case VTK_POLYHEDRON:
      return true;
    default:
      return false;
  }
}

// Stage 1 of the paper ("The Sorting Algorithm"): apply every viewing transformation to the
// vertices to obtain screen coordinates with a perspective-corrected Z.  A point on or
// behind the eye plane (w <= 0) has no screen position; its Z is set nearer than any point
// in front of the eye, which is where the perspective-corrected Z tends as w -> 0+.
struct TransformToScreen
{
  const double* M; // row-major 4x4: projection * view * model
  double* Screen;

  template <typename ArrayT>
  void operator()(ArrayT* points)
  {
    const auto range = vtk::DataArrayTupleRange<3>(points);
    vtkSMPTools::For(0, range.size(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto p = range[i];
        this->Apply(static_cast<double>(p[0]), static_cast<double>(p[1]),
          static_cast<double>(p[2]), this->Screen + 3 * i);
      }
    });
  }

  void Apply(double x, double y, double z, double* out) const
  {
    const double* m = this->M;
    const double sx = m[0] * x + m[1] * y + m[2] * z + m[3];
    const double sy = m[4] * x + m[5] * y + m[6] * z + m[7];
    const double sz = m[8] * x + m[9] * y + m[10] * z + m[11];
    const double sw = m[12] * x + m[13] * y + m[14] * z + m[15];
    if (sw > 0.0)
    {
      out[0] = sx / sw;
      out[1] = sy / sw;
      out[2] = sz / sw;
    }
    else
    {
      out[0] = sx;
      out[1] = sy;
      out[2] = -std::numeric_limits<double>::infinity();
    }
  }
};
}

//------------------------------------------------------------------------------
struct vtkNNSVisibilitySort::vtkInternals
{
  // Cells to sort, gathered by PrepareCells() when the input changes.
  vtkDataSet* PreparedInput = nullptr;
  vtkTimeStamp PreparedTime;
  std::vector<vtkIdType> CellIds;      // input cell id of each sorted cell
  std::vector<vtkIdType> PointOffsets; // CSR offsets into PointIds, CellIds.size() + 1
  std::vector<vtkIdType> PointIds;     // the points of each sorted cell
  vtkIdType NumberOfSkipped = 0;

  // Per view.
  std::vector<double> Screen; // 3 per input point: x, y, perspective-corrected Z
  std::vector<double> RearZ;  // per sorted cell: Z of its rearmost vertex
  std::vector<vtkIdType> Order; // indices into CellIds, back to front
  bool HaveOrder = false;

  // Traversal.
  vtkNew<vtkIdTypeArray> Batch;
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
vtkIdType vtkNNSVisibilitySort::GetNumberOfSortedCells() const
{
  return this->Internals->HaveOrder ? static_cast<vtkIdType>(this->Internals->Order.size()) : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSVisibilitySort::GetNumberOfSkippedCells() const
{
  return this->Internals->NumberOfSkipped;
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
  vtkDataSet* input = this->Input;
  if (internals.PreparedInput == input && internals.PreparedTime > input->GetMTime())
  {
    return !internals.CellIds.empty();
  }

  internals.CellIds.clear();
  internals.PointOffsets.assign(1, 0);
  internals.PointIds.clear();
  internals.NumberOfSkipped = 0;

  const vtkIdType numberOfCells = input->GetNumberOfCells();
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(input);
  vtkNew<vtkIdList> idList;
  internals.CellIds.reserve(numberOfCells);
  internals.PointIds.reserve(4 * numberOfCells);
  for (vtkIdType cellId = 0; cellId < numberOfCells; ++cellId)
  {
    if (!IsSortableCellType(input->GetCellType(cellId)))
    {
      ++internals.NumberOfSkipped;
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    if (grid)
    {
      grid->GetCellPoints(cellId, npts, pts);
    }
    else
    {
      input->GetCellPoints(cellId, idList);
      npts = idList->GetNumberOfIds();
      pts = idList->GetPointer(0);
    }
    // A bad id must be caught here, before any point is read through it.
    const bool valid = npts > 0 &&
      std::all_of(pts, pts + npts, [=](vtkIdType id) { return id >= 0 && id < numberOfPoints; });
    if (!valid)
    {
      ++internals.NumberOfSkipped;
      continue;
    }
    internals.CellIds.push_back(cellId);
    internals.PointIds.insert(internals.PointIds.end(), pts, pts + npts);
    internals.PointOffsets.push_back(static_cast<vtkIdType>(internals.PointIds.size()));
  }

  if (internals.NumberOfSkipped > 0)
  {
    vtkWarningMacro(<< "Skipped " << internals.NumberOfSkipped << " of " << numberOfCells
                    << " cells that are not linear 3-D cells or have point ids out of range.");
  }

  internals.PreparedInput = input;
  internals.PreparedTime.Modified();
  return !internals.CellIds.empty();
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::TransformPoints()
{
  vtkInternals& internals = *this->Internals;
  vtkDataSet* input = this->Input;

  // The aspect ratio only scales screen X, which changes no visibility relation, so the
  // sort needs no renderer.
  vtkNew<vtkMatrix4x4> toScreen;
  vtkMatrix4x4::Multiply4x4(
    this->Camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0), this->ModelTransform,
    toScreen);

  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  internals.Screen.resize(3 * static_cast<size_t>(numberOfPoints));
  TransformToScreen worker{ toScreen->GetData(), internals.Screen.data() };

  vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
  vtkDataArray* points =
    pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
  if (!points || !vtkArrayDispatch::Dispatch::Execute(points, worker))
  {
    // vtkDataSet::GetPoint is not thread safe for every data set; stay serial here.
    double p[3];
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      input->GetPoint(i, p);
      worker.Apply(p[0], p[1], p[2], internals.Screen.data() + 3 * i);
    }
  }
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::RoughSort()
{
  vtkInternals& internals = *this->Internals;
  const vtkIdType numberOfCells = static_cast<vtkIdType>(internals.CellIds.size());
  internals.RearZ.resize(numberOfCells);
  internals.Order.resize(numberOfCells);

  // Stage 2 of the paper: the Z of each cell's rearmost vertex.  A NaN Z never wins the
  // comparison, so the key stays a number and the ordering below stays strict and weak.
  const double* screen = internals.Screen.data();
  const vtkIdType* offsets = internals.PointOffsets.data();
  const vtkIdType* ids = internals.PointIds.data();
  double* rear = internals.RearZ.data();
  vtkSMPTools::For(0, numberOfCells, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      double z = -std::numeric_limits<double>::infinity();
      for (vtkIdType k = offsets[c]; k < offsets[c + 1]; ++k)
      {
        const double pz = screen[3 * ids[k] + 2];
        if (pz > z)
        {
          z = pz;
        }
      }
      rear[c] = z;
    }
  });

  // Farthest rearmost vertex first; equal keys keep the input order so the result is
  // deterministic.
  std::iota(internals.Order.begin(), internals.Order.end(), vtkIdType(0));
  vtkSMPTools::Sort(internals.Order.begin(), internals.Order.end(),
    [rear](vtkIdType a, vtkIdType b) { return rear[a] > rear[b] || (rear[a] == rear[b] && a < b); });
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

  if (this->NeedsSort())
  {
    internals.HaveOrder = false;
    if (!this->PrepareCells())
    {
      internals.Order.clear();
      internals.HaveOrder = true;
      this->LastSortTime.Modified();
      internals.Traversing = true;
      return;
    }
    this->TransformPoints();
    this->RoughSort();
    internals.HaveOrder = true;
    this->LastSortTime.Modified();
  }
  internals.Traversing = true;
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
  const bool backToFront = this->Direction == vtkVisibilitySort::BACK_TO_FRONT;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const vtkIdType position = internals.Cursor + i;
    const vtkIdType index = backToFront ? position : total - 1 - position;
    out[i] = internals.CellIds[internals.Order[index]];
  }
  internals.Cursor += count;
  return internals.Batch;
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::GetSortedCellIds(vtkIdTypeArray* ids) const
{
  const vtkInternals& internals = *this->Internals;
  const vtkIdType total = this->GetNumberOfSortedCells();
  ids->SetNumberOfComponents(1);
  ids->SetNumberOfTuples(total);
  const bool backToFront = this->Direction == vtkVisibilitySort::BACK_TO_FRONT;
  for (vtkIdType i = 0; i < total; ++i)
  {
    const vtkIdType index = backToFront ? i : total - 1 - i;
    ids->SetValue(i, internals.CellIds[internals.Order[index]]);
  }
}

//------------------------------------------------------------------------------
void vtkNNSVisibilitySort::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSortedCells: " << this->GetNumberOfSortedCells() << "\n";
  os << indent << "NumberOfSkippedCells: " << this->GetNumberOfSkippedCells() << "\n";
}
