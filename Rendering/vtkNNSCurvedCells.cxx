// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCurvedCells.h"
#include "vtkNNSCellChecks.h" // For Orientation
#include "vtkNNSLatticeDomain.h"

#include "vtkBoundingBox.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

namespace
{
using nnsvolume::lattice::Domain;
using nnsvolume::lattice::DomainsOf;
using nnsvolume::lattice::LatticePieces;
using nnsvolume::lattice::Name;
using nnsvolume::lattice::Parents;
using nnsvolume::lattice::PointNames;
using nnsvolume::lattice::Shape;
using nnsvolume::lattice::ShapeOf;

// Why a curved cell is left out.
enum Reason
{
  Fine,
  BadCount,
  NoDegrees,
  BadIds,
  NonFinite,
  ShortArray,
  Unknown,
  ReasonCount
};

// The nodes of a quadratic cell type (0: not one).
int FixedCount(int type)
{
  switch (type)
  {
    case VTK_QUADRATIC_TETRA:
      return 10;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_QUADRATIC_WEDGE:
      return 15;
    case VTK_QUADRATIC_PYRAMID:
      return 13;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    case VTK_QUADRATIC_LINEAR_WEDGE:
      return 12;
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
      return 18;
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      return 24;
    case VTK_TRIQUADRATIC_PYRAMID:
      return 19;
    default:
      return 0;
  }
}

// Whether some order m >= 1 gives count(m) == n (count increasing in m).
template <typename Count>
bool SomeOrderGives(vtkIdType n, Count count)
{
  for (vtkIdType m = 1; count(m) <= n; ++m)
  {
    if (count(m) == n)
    {
      return true;
    }
  }
  return false;
}

// A Lagrange or Bézier cell's point count against its order: HigherOrderDegrees when given
// (VTK reads the order from it), else the uniform order VTK infers from the count.
Reason CheckOrder(Shape shape, vtkIdType n, vtkDataArray* degrees, vtkIdType cellId)
{
  if (shape == Shape::Tetra)
  {
    return n == 15 || SomeOrderGives(n, [](vtkIdType m) { return (m + 1) * (m + 2) * (m + 3) / 6; })
      ? Fine
      : BadCount;
  }
  if (shape == Shape::Pyramid) // a VTK that has Lagrange pyramids reads their order itself
  {
    return n >= 5 ? Fine : BadCount;
  }
  if (degrees && degrees->GetNumberOfComponents() >= 3)
  {
    double d[3] = { degrees->GetComponent(cellId, 0), degrees->GetComponent(cellId, 1),
      degrees->GetComponent(cellId, 2) };
    if (!(d[0] >= 1 && d[1] >= 1 && d[2] >= 1 && d[0] <= 64 && d[1] <= 64 && d[2] <= 64))
    {
      return BadCount;
    }
    const vtkIdType p = static_cast<vtkIdType>(d[0]), q = static_cast<vtkIdType>(d[1]),
                    r = static_cast<vtkIdType>(d[2]);
    const vtkIdType expected =
      shape == Shape::Hexahedron ? (p + 1) * (q + 1) * (r + 1) : (p + 1) * (p + 2) / 2 * (r + 1);
    return expected == n && (shape == Shape::Hexahedron || p == q) ? Fine : BadCount;
  }
  if (shape == Shape::Hexahedron)
  {
    return SomeOrderGives(n, [](vtkIdType m) { return (m + 1) * (m + 1) * (m + 1); }) ? Fine
                                                                                      : NoDegrees;
  }
  return n == 21 || SomeOrderGives(n, [](vtkIdType m) { return (m + 1) * (m + 1) * (m + 2) / 2; })
    ? Fine
    : NoDegrees;
}

// Whether VTK can evaluate cell `cellId` (Fine) or why not.
Reason CheckCell(vtkUnstructuredGridBase* input, vtkIdType cellId, int type, vtkIdList* ids)
{
  const vtkIdType n = ids->GetNumberOfIds();
  const int fixed = FixedCount(type);
  // vtkDataSet::GetCell reads these arrays at the cell and at its points, unchecked.
  vtkDataArray* degrees = input->GetCellData()->GetHigherOrderDegrees();
  vtkDataArray* rational = input->GetPointData()->GetRationalWeights();
  if ((degrees &&
        (degrees->GetNumberOfTuples() <= cellId || degrees->GetNumberOfComponents() < 3)) ||
    (rational && type >= VTK_BEZIER_CURVE &&
      rational->GetNumberOfTuples() < input->GetNumberOfPoints()))
  {
    return ShortArray;
  }
  const Reason order =
    fixed ? (n == fixed ? Fine : BadCount) : CheckOrder(ShapeOf(type), n, degrees, cellId);
  if (order != Fine)
  {
    return order;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType id = ids->GetId(i);
    if (id < 0 || id >= numberOfPoints)
    {
      return BadIds;
    }
    double x[3];
    input->GetPoint(id, x);
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
    {
      return NonFinite;
    }
  }
  return Fine;
}

// Whether this VTK has a cell class for `type` (VTK 9.2 has no Lagrange or Bézier pyramid).
bool Evaluable(int type)
{
  vtkSmartPointer<vtkCell> cell =
    vtkSmartPointer<vtkCell>::Take(vtkGenericCell::InstantiateCell(type));
  return cell != nullptr;
}

std::string DescribeReasons(const vtkIdType counts[ReasonCount])
{
  static const char* const what[ReasonCount] = { "",
    "with the wrong number of points for their type or order",
    "with no HigherOrderDegrees to give their order", "with point ids out of range",
    "with NaN or infinite points",
    "with no entry (of 3 degrees) in HigherOrderDegrees, or in RationalWeights",
    "of a type this VTK cannot evaluate" };
  std::string words;
  for (int r = BadCount; r < ReasonCount; ++r)
  {
    if (counts[r] > 0)
    {
      words += (words.empty() ? "" : ", ") + std::to_string(counts[r]) + " " + what[r];
    }
  }
  return words;
}

//------------------------------------------------------------------------------
// One curved cell being subdivided: its nodes, scalars, and the map's values on a lattice.
class CellLattice
{
public:
  CellLattice(vtkGenericCell* cell, vtkDataArray* scalars, int component)
    : Cell(cell)
    , Scalars(scalars)
    , Component(component)
  {
  }

  // Read the cell (already GetCell'd, of `type` and HigherOrderDegrees `degrees`) and its
  // nodes' scalars; the size and the range scale.  `rational`: its functions are its own.
  void Begin(vtkIdList* ids, double range, int type, const double degrees[3], bool rational)
  {
    this->Type = type;
    for (int a = 0; a < 3; ++a)
    {
      this->Degrees[a] = static_cast<long long>(degrees[a]);
    }
    if (rational)
    {
      this->Tables.clear();
    }
    const vtkIdType n = ids->GetNumberOfIds();
    this->Nodes.resize(3 * n);
    this->NodeScalars.assign(n, 0.0);
    vtkBoundingBox box;
    for (vtkIdType i = 0; i < n; ++i)
    {
      this->Cell->GetPoints()->GetPoint(i, &this->Nodes[3 * i]);
      box.AddPoint(&this->Nodes[3 * i]);
      this->NodeScalars[i] = this->Scalars ? this->ScalarAt(ids->GetId(i)) : 0.0;
    }
    this->Size = box.GetDiagonalLength();
    this->Range = range;
    const double* p = this->Cell->GetParametricCoords();
    this->CornerCoords.assign(p, p + 3 * std::min<vtkIdType>(n, 8));
  }

  // The map at every point of domain d's lattice.
  void Evaluate(const Domain& d)
  {
    const int n = static_cast<int>(this->NodeScalars.size());
    this->Current = &this->Table(d);
    this->X.assign(3 * d.Size(), 0.0);
    this->S.assign(d.Size(), 0.0);
    for (int k = 0; k <= d.N; ++k)
      for (int j = 0; j <= d.N; ++j)
        for (int i = 0; i <= d.N; ++i)
        {
          if (!d.Inside(i, j, k))
          {
            continue;
          }
          const int index = d.Index(i, j, k);
          const double* w = this->Weights(index);
          double* x = &this->X[3 * index];
          for (int q = 0; q < n; ++q)
          {
            x[0] += w[q] * this->Nodes[3 * q];
            x[1] += w[q] * this->Nodes[3 * q + 1];
            x[2] += w[q] * this->Nodes[3 * q + 2];
            this->S[index] += w[q] * this->NodeScalars[q];
          }
        }
  }

  // The largest error of domain d's lattice-point pairs (see the header), relative.
  double Error(const Domain& d)
  {
    double error = 0.0;
    std::vector<std::array<int, 3>> parents;
    for (int k = 0; k <= d.N; ++k)
      for (int j = 0; j <= d.N; ++j)
        for (int i = 0; i <= d.N; ++i)
        {
          if (!d.Inside(i, j, k) || (i % 2 == 0 && j % 2 == 0 && k % 2 == 0))
          {
            continue;
          }
          Parents(d, i, j, k, parents);
          if (parents.size() < 2)
          {
            continue;
          }
          error = std::max(error, this->PointError(d, d.Index(i, j, k), parents));
        }
    return error;
  }

  const double* X0(int index) const { return &this->X[3 * index]; }
  const double* GetCornerCoords() const { return this->CornerCoords.data(); }

  // Whether a pyramid's parametric domain is the unit cube with its top face at the apex
  // (apex (0, 0, 1), corner 2 at (1, 1, 0)), not a pyramid.
  bool IsCubePyramid() const
  {
    const double* c = this->CornerCoords.data();
    return this->CornerCoords.size() >= 15 && c[6] == 1 && c[7] == 1 && c[8] == 0 && c[12] == 0 &&
      c[13] == 0 && c[14] == 1;
  }
  const double* Weights(int index) const
  {
    return &(*this->Current)[index * this->NodeScalars.size()];
  }

private:
  double ScalarAt(vtkIdType id) const
  {
    if (this->Component >= 0)
    {
      return this->Scalars->GetComponent(id, this->Component);
    }
    double sum = 0.0;
    for (int c = 0; c < this->Scalars->GetNumberOfComponents(); ++c)
    {
      const double v = this->Scalars->GetComponent(id, c);
      sum += v * v;
    }
    return std::sqrt(sum);
  }

  // The cell's interpolation functions at every point of d's lattice, kept per cell type,
  // order and domain (they do not depend on the nodes, but for rational Bézier cells).
  const std::vector<double>& Table(const Domain& d)
  {
    const int n = static_cast<int>(this->NodeScalars.size());
    std::vector<long long> key = { this->Type, n, this->Degrees[0], this->Degrees[1],
      this->Degrees[2], d.N, static_cast<int>(d.Kind) };
    key.insert(key.end(), d.Corner.begin(), d.Corner.end());
    auto found = this->Tables.find(key);
    if (found != this->Tables.end())
    {
      return found->second;
    }
    std::vector<double>& table = this->Tables[key];
    table.assign(static_cast<std::size_t>(d.Size()) * n, 0.0);
    for (int k = 0; k <= d.N; ++k)
      for (int j = 0; j <= d.N; ++j)
        for (int i = 0; i <= d.N; ++i)
          if (d.Inside(i, j, k))
          {
            this->Interpolate(d, i, j, k, &table[static_cast<std::size_t>(d.Index(i, j, k)) * n]);
          }
    return table;
  }

  void Interpolate(const Domain& d, int i, int j, int k, double* weights)
  {
    long long w[8];
    d.Weights(i, j, k, w);
    double pcoords[3] = { 0, 0, 0 };
    int corner = -1, nonzero = 0;
    for (int c = 0; c < d.Corners(); ++c)
    {
      if (w[c] > 0)
      {
        corner = d.Corner[c], ++nonzero;
        for (int a = 0; a < 3; ++a)
        {
          pcoords[a] += static_cast<double>(w[c]) / d.Denominator() * d.Coords[c][a];
        }
      }
    }
    const bool apex = d.Kind == Shape::Hexahedron && d.Corner[4] == d.Corner[7] && k == d.N;
    if (nonzero == 1 || apex)
    {
      // A corner is its node (every family interpolates its corners); so is the apex.
      weights[apex ? d.Corner[4] : corner] = 1.0;
      return;
    }
    this->Cell->InterpolateFunctions(pcoords, weights);
  }

  double PointError(const Domain& d, int index, const std::vector<std::array<int, 3>>& parents)
  {
    double mean[4] = { 0, 0, 0, 0 };
    for (const auto& p : parents)
    {
      const int q = d.Index(p[0], p[1], p[2]);
      for (int a = 0; a < 3; ++a)
      {
        mean[a] += this->X[3 * q + a] / parents.size();
      }
      mean[3] += this->S[q] / parents.size();
    }
    const double chord = std::sqrt(vtkMath::Distance2BetweenPoints(mean, &this->X[3 * index]));
    double error = this->Size > 0 ? chord / this->Size : 0.0;
    if (this->Range > 0)
    {
      error = std::max(error, std::abs(mean[3] - this->S[index]) / this->Range);
    }
    return std::isfinite(error) ? error : 0.0;
  }

  vtkGenericCell* Cell;
  vtkDataArray* Scalars;
  int Component;
  double Size = 0.0;
  double Range = 0.0;
  std::vector<double> Nodes, NodeScalars, CornerCoords;
  std::vector<double> X, S;
  int Type = 0;
  long long Degrees[3] = { 0, 0, 0 };
  std::map<std::vector<long long>, std::vector<double>> Tables;
  const std::vector<double>* Current = nullptr;
};
}

namespace
{
//------------------------------------------------------------------------------
// The output being built: the input's points and point data first, then lattice points.
struct Output
{
  vtkUnstructuredGridBase* Input = nullptr;
  vtkUnstructuredGrid* Grid = nullptr;
  PointNames Names;
  std::vector<vtkIdType> Key;
  std::vector<std::vector<std::array<int, 3>>> Pieces;

  void Begin(vtkUnstructuredGridBase* input, vtkUnstructuredGrid* grid)
  {
    this->Input = input;
    this->Grid = grid;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const vtkIdType n = input->GetNumberOfPoints();
    points->SetNumberOfPoints(n);
    vtkPointData* in = input->GetPointData();
    vtkPointData* out = grid->GetPointData();
    out->InterpolateAllocate(in, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      input->GetPoint(i, x);
      points->SetPoint(i, x);
      out->CopyData(in, i, i);
    }
    grid->SetPoints(points);
    grid->GetFieldData()->ShallowCopy(input->GetFieldData());
    grid->GetCellData()->CopyAllocate(input->GetCellData(), input->GetNumberOfCells());
    grid->AllocateEstimate(input->GetNumberOfCells(), 8);
    this->Names.clear();
  }

  // A linear cell, as it is.
  void CopyCell(vtkIdType cellId, int type, vtkIdList* ids, vtkGenericCell* cell)
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(this->Input);
    if (type == VTK_POLYHEDRON)
    {
      if (grid)
      {
        grid->GetFaceStream(cellId, ids);
      }
      else
      {
        this->Input->GetCell(cellId, cell);
        const vtkIdType* faces = cell->GetFaces();
        ids->Reset();
        for (vtkIdType f = 0, at = 1; faces && f < faces[0]; ++f, at += faces[at] + 1)
        {
          ids->InsertNextId(faces[at]);
          for (vtkIdType v = 1; v <= faces[at]; ++v)
          {
            ids->InsertNextId(faces[at + v]);
          }
        }
        ids->InsertId(0, faces ? faces[0] : 0);
      }
    }
    const vtkIdType out = this->Grid->InsertNextCell(type, ids);
    this->Grid->GetCellData()->CopyData(this->Input->GetCellData(), cellId, out);
  }

  // The output point of lattice point p of d: a corner's own point, one made already by a
  // cell that shares it, or a new one.
  vtkIdType Point(
    const Domain& d, const std::array<int, 3>& p, const CellLattice& lattice, vtkIdList* ids)
  {
    const vtkIdType corner = Name(d, p[0], p[1], p[2], ids->GetPointer(0), this->Key);
    if (corner >= 0)
    {
      return corner;
    }
    auto found = this->Names.find(this->Key);
    if (found != this->Names.end())
    {
      return found->second;
    }
    const int index = d.Index(p[0], p[1], p[2]);
    const vtkIdType id = this->Grid->GetPoints()->InsertNextPoint(lattice.X0(index));
    this->Grid->GetPointData()->InterpolatePoint(
      this->Input->GetPointData(), id, ids, const_cast<double*>(lattice.Weights(index)));
    this->Names.emplace(this->Key, id);
    return id;
  }

  // The pieces of domain d at `level`, each with the cell data of cell `cellId`.  Counts in
  // signs[0] and signs[1] the pieces that the map turns inside out and those it does not (the
  // sign of the Jacobian's determinant over each: a corner's edges in space against the same
  // edges in the lattice).
  vtkIdType Emit(const Domain& d, int level, const CellLattice& lattice, vtkIdType cellId,
    vtkIdList* ids, vtkIdType signs[2])
  {
    LatticePieces(d, level, this->Pieces);
    const int type = d.Kind == Shape::Tetra ? VTK_TETRA
      : d.Kind == Shape::Wedge              ? VTK_WEDGE
                                            : VTK_HEXAHEDRON;
    vtkIdType corners[8];
    for (const auto& piece : this->Pieces)
    {
      for (std::size_t v = 0; v < piece.size(); ++v)
      {
        corners[v] = this->Point(d, piece[v], lattice, ids);
      }
      this->CountSign(d, piece, lattice, signs);
      int kind = type;
      vtkIdType count = static_cast<vtkIdType>(piece.size());
      if (type == VTK_TETRA && this->Volume(corners) < 0)
      {
        std::swap(corners[2], corners[3]);
      }
      if (type == VTK_HEXAHEDRON && corners[4] == corners[5] && corners[4] == corners[6] &&
        corners[4] == corners[7])
      {
        kind = VTK_PYRAMID, count = 5; // the top of a cube pyramid's lattice
      }
      const vtkIdType out = this->Grid->InsertNextCell(kind, count, corners);
      this->Grid->GetCellData()->CopyData(this->Input->GetCellData(), cellId, out);
    }
    return static_cast<vtkIdType>(this->Pieces.size());
  }

  // A corner of a piece and its three neighbours: 0 1 2 3 of a tetrahedron and of a wedge,
  // 0 1 3 4 of a hexahedron.
  void CountSign(const Domain& d, const std::vector<std::array<int, 3>>& piece,
    const CellLattice& lattice, vtkIdType signs[2]) const
  {
    const int corners[4] = { 0, 1, d.Kind == Shape::Hexahedron ? 3 : 2,
      d.Kind == Shape::Hexahedron ? 4 : 3 };
    double space[3][3], lattice3[3][3];
    const double* origin = lattice.X0(d.Index(piece[0][0], piece[0][1], piece[0][2]));
    for (int e = 0; e < 3; ++e)
    {
      const std::array<int, 3>& p = piece[corners[e + 1]];
      const double* x = lattice.X0(d.Index(p[0], p[1], p[2]));
      for (int a = 0; a < 3; ++a)
      {
        space[e][a] = x[a] - origin[a];
        lattice3[e][a] = p[a] - piece[0][a];
      }
    }
    const double volume = vtkMath::Determinant3x3(space);
    const double scale =
      vtkMath::Norm(space[0]) * vtkMath::Norm(space[1]) * vtkMath::Norm(space[2]);
    if (std::abs(volume) > 1e-9 * scale) // a piece of no volume has no orientation
    {
      ++signs[volume * vtkMath::Determinant3x3(lattice3) > 0 ? 1 : 0];
    }
  }

  double Volume(const vtkIdType t[4]) const
  {
    double p[4][3];
    for (int v = 0; v < 4; ++v)
    {
      this->Grid->GetPoints()->GetPoint(t[v], p[v]);
    }
    return nnsvolume::Orientation(p[0], p[1], p[2], p[3]);
  }
};

// The sub-domains of the cell in `lattice` (see vtkNNSLatticeDomain.h).
std::vector<Domain> Domains(const CellLattice& lattice, Shape shape, vtkIdList* ids)
{
  const bool cube = shape == Shape::Pyramid && lattice.IsCubePyramid();
  return DomainsOf(shape, ids->GetPointer(0), lattice.GetCornerCoords(), cube);
}

// The divisions per edge (1, 2, 3, 4, 6 or MaximumLevel: the error falls as their square) at
// which the cell in `lattice` is within `tolerance` of its map.
int RequiredLevel(CellLattice& lattice, std::vector<Domain>& domains, double tolerance)
{
  static const int levels[] = { 1, 2, 3, 4, 6, nnsvolume::CurvedCells::MaximumLevel };
  for (const int level : levels)
  {
    double error = 0.0;
    for (Domain& d : domains)
    {
      d.N = 2 * level;
      lattice.Evaluate(d);
      error = std::max(error, lattice.Error(d));
    }
    if (error <= tolerance)
    {
      return level;
    }
  }
  return nnsvolume::CurvedCells::MaximumLevel;
}

// Cut curved cell `cellId` (in `lattice`, point ids `ids`) at `level` divisions per edge:
// returns its pieces; `folded` says whether the map turns some of them inside out and not
// others.
vtkIdType Subdivide(Output& output, CellLattice& lattice, vtkIdType cellId,
  std::vector<Domain>& domains, vtkIdList* ids, int level, bool& folded)
{
  vtkIdType pieces = 0;
  vtkIdType signs[2] = { 0, 0 };
  for (Domain& d : domains)
  {
    d.N = 2 * level;
    lattice.Evaluate(d);
    pieces += output.Emit(d, level, lattice, cellId, ids, signs);
  }
  folded = signs[0] > 0 && signs[1] > 0;
  return pieces;
}
}

namespace nnsvolume
{
//------------------------------------------------------------------------------
bool CurvedCells::IsCurved(int cellType)
{
  return ShapeOf(cellType) != Shape::None;
}

//------------------------------------------------------------------------------
bool CurvedCells::HasCurvedCells(vtkUnstructuredGridBase* input)
{
  if (!input)
  {
    return false;
  }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0) // VTK 9.1 has no distinct-types array
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
    for (vtkIdType t = 0; types && t < types->GetNumberOfValues(); ++t)
    {
      if (CurvedCells::IsCurved(types->GetValue(t)))
      {
        return true;
      }
    }
    return false;
  }
#endif
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (CurvedCells::IsCurved(input->GetCellType(c)))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool CurvedCells::Update(
  vtkUnstructuredGridBase* input, vtkDataArray* scalars, int component, double tolerance)
{
  const bool sameInput = input == this->Input && input && input->GetMTime() == this->InputTime;
  if (sameInput &&
    (this->NumberOfCurved == 0 ||
      (scalars == this->Scalars && component == this->Component && tolerance == this->Tolerance)))
  {
    return false;
  }
  this->Warning.clear();
  this->Input = input;
  this->InputTime = input ? input->GetMTime() : 0;
  this->Scalars = scalars;
  this->Component = component;
  this->Tolerance = tolerance;
  if (!CurvedCells::HasCurvedCells(input))
  {
    this->Output = nullptr;
    this->NumberOfCurved = this->NumberOfPieces = this->NumberOfFolded = 0;
    this->NumberOfSkipped = 0;
    this->SkipReason.clear();
    return true;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  this->Build(input, scalars, component, tolerance);
  this->BuildTime = vtkTimerLog::GetUniversalTime() - start;
  vtkLogF(TRACE, "%lld curved cells subdivided into %lld linear cells in %.6f s",
    static_cast<long long>(this->NumberOfCurved), static_cast<long long>(this->NumberOfPieces),
    this->BuildTime);
  if (this->NumberOfSkipped > 0)
  {
    this->Warning = "Left out " + std::to_string(this->NumberOfSkipped) + " of " +
      std::to_string(this->NumberOfCurved) + " curved cells: " + this->SkipReason + ".";
  }
  if (this->NumberOfFolded > 0)
  {
    this->Warning += (this->Warning.empty() ? "" : " ") + std::to_string(this->NumberOfFolded) +
      " of " + std::to_string(this->NumberOfCurved) +
      " curved cells fold (their map turns some of their pieces inside out): drawn as their "
      "pieces fall.";
  }
  return true;
}

//------------------------------------------------------------------------------
void CurvedCells::Build(
  vtkUnstructuredGridBase* input, vtkDataArray* scalars, int component, double tolerance, int level)
{
  this->Output = vtkSmartPointer<vtkUnstructuredGrid>::New();
  this->NumberOfCurved = this->NumberOfPieces = this->NumberOfFolded = 0;
  this->NumberOfSkipped = 0;
  this->SkipReason.clear();
  if (!input)
  {
    return;
  }
  if (scalars &&
    (scalars->GetNumberOfTuples() != input->GetNumberOfPoints() ||
      component >= scalars->GetNumberOfComponents()))
  {
    scalars = nullptr;
  }
  double range[2] = { 0, 0 };
  if (scalars)
  {
    scalars->GetRange(range, component);
  }
  const double span = std::isfinite(range[1] - range[0]) ? range[1] - range[0] : 0.0;

  ::Output output;
  output.Begin(input, this->Output);
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids;
  CellLattice lattice(cell, scalars, component);
  const bool rational = input->GetPointData()->GetRationalWeights() != nullptr;
  vtkIdType skipped[ReasonCount] = {};
  std::vector<signed char> evaluable(VTK_NUMBER_OF_CELL_TYPES, -1);
  std::vector<signed char> reasons(input->GetNumberOfCells(), -1); // -1: a linear cell
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    if (ShapeOf(type) != Shape::None)
    {
      input->GetCellPoints(c, ids);
      evaluable[type] = evaluable[type] < 0 ? Evaluable(type) : evaluable[type];
      reasons[c] =
        static_cast<signed char>(evaluable[type] ? CheckCell(input, c, type, ids) : Unknown);
      ++skipped[reasons[c]];
    }
  }
  // Read cell c into the lattice; its sub-domains.
  auto read = [&](vtkIdType c)
  {
    input->GetCell(c, cell);
    input->GetCellPoints(c, ids);
    const int type = input->GetCellType(c);
    double degrees[3] = { 0, 0, 0 };
    if (vtkDataArray* orders = input->GetCellData()->GetHigherOrderDegrees())
    {
      orders->GetTuple(c, degrees);
    }
    lattice.Begin(ids, span, type, degrees, rational && type >= VTK_BEZIER_CURVE);
    return Domains(lattice, ShapeOf(type), ids);
  };
  // Every curved cell at the level the finest of them needs, so that neighbours meet face to
  // face (the sort sees one mesh, with no seams where levels would change).
  if (level <= 0)
  {
    level = 1;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      if (reasons[c] == Fine)
      {
        std::vector<Domain> domains = read(c);
        level = std::max(level, RequiredLevel(lattice, domains, std::max(tolerance, 1e-6)));
      }
    }
  }
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (reasons[c] < 0)
    {
      input->GetCellPoints(c, ids);
      output.CopyCell(c, input->GetCellType(c), ids, cell);
    }
    else if (reasons[c] == Fine)
    {
      std::vector<Domain> domains = read(c);
      bool folded = false;
      this->NumberOfPieces += Subdivide(output, lattice, c, domains, ids, level, folded);
      this->NumberOfFolded += folded ? 1 : 0;
    }
  }
  this->NumberOfCurved = std::accumulate(skipped, skipped + ReasonCount, vtkIdType(0));
  this->Level = level;
  skipped[Fine] = 0;
  this->Output->Squeeze();
  this->SkipReason = DescribeReasons(skipped);
  this->NumberOfSkipped = std::accumulate(skipped, skipped + ReasonCount, vtkIdType(0));
}

}
