// SPDX-License-Identifier: BSD-3-Clause
// Inputs that must end well in vtkNNSProjectedTetrahedraMapper: where nothing can be drawn,
// one error and a blank picture; otherwise a warning naming what was skipped and a correct
// picture of the rest -- the same picture as the grid without the bad cells.  The messages
// are caught by observers on the mapper and on its vtkNNSVisibilitySort.
#include "NNSPictureScene.h"
#include "NNSTestCheck.h"
#include "NNSTestGeometry.h"

#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSProjectedTetrahedraMapper.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using nnsrenderscenes::Covered;
using nnsrenderscenes::PictureScene;
using nnsrenderscenes::RMS;

using nnstest::Check;

namespace
{
constexpr int Size = 160;
const double Background[3] = { 0, 0, 0 };
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

// Scalar 0 is black and transparent, so a point drawn "transparent" looks like scalar 0.
vtkSmartPointer<vtkVolumeProperty> Property(double unitDistance = 0.6)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(0.3, 0.1, 0.5, 0.9);
  color->AddRGBPoint(1.0, 1.0, 0.7, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 1.0);
  return nnsrenderscenes::MakeProperty(color, opacity, unitDistance);
}

// Messages from the mapper and its sort.
struct Messages
{
  std::vector<std::string> Errors, Warnings;
  vtkNew<vtkCallbackCommand> Catch;
  explicit Messages(vtkNNSProjectedTetrahedraMapper* mapper)
  {
    this->Catch->SetClientData(this);
    this->Catch->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* text)
      {
        auto* messages = static_cast<Messages*>(self);
        (event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings)
          .emplace_back(text ? static_cast<const char*>(text) : "");
      });
    for (vtkObject* object :
      { static_cast<vtkObject*>(mapper), static_cast<vtkObject*>(mapper->GetVisibilitySort()) })
    {
      object->AddObserver(vtkCommand::ErrorEvent, this->Catch);
      object->AddObserver(vtkCommand::WarningEvent, this->Catch);
    }
  }
  static bool Has(const std::vector<std::string>& list, const std::string& text)
  {
    for (const std::string& message : list)
    {
      if (message.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};

struct Result
{
  std::vector<double> Picture;
  std::vector<std::string> Errors, Warnings;
  vtkIdType Sorted = -1;
};

// Renders grid twice (the second frame must not repeat the messages) with camera.
Result Render(vtkUnstructuredGrid* grid, vtkCamera* camera, vtkVolumeProperty* property,
  const std::function<void(vtkNNSProjectedTetrahedraMapper*)>& setUp = nullptr)
{
  PictureScene scene(Size, Background);
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  if (setUp)
  {
    setUp(mapper);
  }
  Messages messages(mapper);
  scene.Add(grid, property, mapper.Get());
  scene.Renderer->GetActiveCamera()->DeepCopy(camera);
  Result result;
  result.Picture = scene.Picture(false);
  const size_t errors = messages.Errors.size(), warnings = messages.Warnings.size();
  const auto again = scene.Picture(false);
  Check(messages.Errors.size() == errors && messages.Warnings.size() == warnings,
    "a second frame of the same input repeats no message");
  Check(RMS(again, result.Picture) == 0, "a second frame draws the same picture");
  result.Errors = messages.Errors;
  result.Warnings = messages.Warnings;
  result.Sorted =
    vtkNNSVisibilitySort::SafeDownCast(mapper->GetVisibilitySort())->GetNumberOfSortedCells();
  return result;
}

// Extra cells: their own points (Points), and point ids that are either ids of the grid's
// points (>= 0, or bad ones) or P(k) for extra point k.
struct Extra
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::pair<int, std::vector<vtkIdType>>> Cells;
};

// A deep copy of grid with points appended (scalar 0.8 each).
vtkSmartPointer<vtkUnstructuredGrid> WithPoints(
  vtkUnstructuredGrid* grid, const std::vector<std::array<double, 3>>& points)
{
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->DeepCopy(grid);
  vtkDataArray* scalars = out->GetPointData()->GetScalars();
  for (const auto& p : points)
  {
    out->GetPoints()->InsertNextPoint(p.data());
    scalars->InsertNextTuple1(0.8);
  }
  return out;
}

// A mapper set-up choosing the colour method.
std::function<void(vtkNNSProjectedTetrahedraMapper*)> WithColorMethod(int method)
{
  return [method](vtkNNSProjectedTetrahedraMapper* mapper) { mapper->SetColorMethod(method); };
}

// Extra point k, as a point id in Extra::Cells.
// The mapper's split with the sort's checks of the cells (what the mapper does with the NNS
// sort: vtkNNSVisibilitySort::GetCellDefects) is the split with its own checks: the same
// tetrahedra for every cell and the same cells left out.
bool SplitWithSortChecksIsTheSame(vtkUnstructuredGrid* grid)
{
  nnsvolume::CellTetrahedra own, shared;
  own.Build(grid);
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->AddObserver(vtkCommand::WarningEvent, vtkNew<vtkCallbackCommand>().GetPointer());
  const unsigned char* defects = sort->GetCellDefects(grid);
  shared.Build(grid, defects);
  bool same = defects != nullptr && own.GetSkipReason() == shared.GetSkipReason() &&
    own.GetNumberOfTetrahedra() == shared.GetNumberOfTetrahedra();
  for (vtkIdType c = 0; same && c <= grid->GetNumberOfCells(); ++c)
  {
    same = own.First(c) == shared.First(c);
  }
  for (vtkIdType t = 0; same && t < own.GetNumberOfTetrahedra(); ++t)
  {
    same = own.Tetrahedron(t) == shared.Tetrahedron(t);
  }
  return same;
}

constexpr vtkIdType P(int k)
{
  return -1000 - k;
}
}

int TestNNSBadInput(int, char*[])
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = nnsrenderscenes::CubeArray(3);
  const vtkIdType cells = grid->GetNumberOfCells();
  auto camera = nnsrenderscenes::SceneCamera(grid, 25, 20, false);
  auto property = Property();
  const Result clean = Render(grid, camera, property);
  std::printf("clean grid: %lld cells, covers %.3f of the picture\n", static_cast<long long>(cells),
    Covered(clean.Picture));
  Check(Covered(clean.Picture) > 0.2, "the clean grid is drawn");
  Check(clean.Errors.empty() && clean.Warnings.empty(), "the clean grid draws without messages");

  // Nothing to draw: one error, a blank picture, the process goes on.
  {
    const std::vector<double> blank(clean.Picture.size(), 0.0);
    vtkNew<vtkUnstructuredGrid> empty;
    vtkNew<vtkUnstructuredGrid> pointsOnly;
    pointsOnly->SetPoints(grid->GetPoints());
    pointsOnly->GetPointData()->ShallowCopy(grid->GetPointData());
    auto flat = vtkSmartPointer<vtkUnstructuredGrid>::New();
    flat->SetPoints(grid->GetPoints());
    flat->GetPointData()->ShallowCopy(grid->GetPointData());
    const vtkIdType triangle[3] = { 0, 1, 5 }, quad[4] = { 0, 1, 5, 4 }, line[2] = { 0, 21 };
    flat->InsertNextCell(VTK_TRIANGLE, 3, triangle);
    flat->InsertNextCell(VTK_QUAD, 4, quad);
    flat->InsertNextCell(VTK_LINE, 2, line);
    flat->InsertNextCell(VTK_POLY_VERTEX, 3, triangle);
    auto noScalars = vtkSmartPointer<vtkUnstructuredGrid>::New();
    noScalars->DeepCopy(grid);
    noScalars->GetPointData()->Initialize();
    struct Case
    {
      const char* Name;
      vtkUnstructuredGrid* Grid;
      const char* Error;
      std::function<void(vtkNNSProjectedTetrahedraMapper*)> SetUp;
    };
    const Case cases[] = {
      { "an empty grid", empty, "The input has no cells to render.", nullptr },
      { "points but no cells", pointsOnly, "The input has no cells to render.", nullptr },
      { "only 2-D cells, lines and a polyvertex", flat,
        "no 3-D cells to render: all its 4 cells are left out (4 not linear 3-D cells)", nullptr },
      { "no scalars", noScalars, "without scalars", nullptr },
      { "a missing named array", grid, "No point array named 'Nope'",
        [](vtkNNSProjectedTetrahedraMapper* mapper)
        {
          mapper->SetScalarModeToUsePointFieldData();
          mapper->SelectScalarArray("Nope");
        } },
    };
    for (const Case& c : cases)
    {
      const Result r = Render(c.Grid, camera, property, c.SetUp);
      std::printf("%s: %zu error(s)%s%s\n", c.Name, r.Errors.size(), r.Errors.empty() ? "" : ": ",
        r.Errors.empty() ? "" : r.Errors[0].c_str());
      Check(r.Errors.size() == 1 && Messages::Has(r.Errors, c.Error),
        std::string(c.Name) + ": one error saying '" + c.Error + "'");
      Check(RMS(r.Picture, blank) == 0, std::string(c.Name) + ": a blank picture");
    }
  }

  // Bad cells among good ones: skipped with a warning that names them; the rest is drawn
  // exactly as without them.  The bad cells lie inside the view, so drawing one would show.
  {
    struct Case
    {
      const char* Name;
      Extra Cells;
      const char* Warning;
    };
    const double c = 1.5; // the grid is [0, 3]^3
    const std::vector<Case> cases = {
      { "2-D cells, a line and a polyvertex",
        { {},
          { { VTK_TRIANGLE, { 0, 1, 5 } }, { VTK_QUAD, { 0, 1, 5, 4 } }, { VTK_LINE, { 0, 21 } },
            { VTK_POLY_VERTEX, { 0, 5, 21 } } } },
        "4 not linear 3-D cells" },
      { "a tetrahedron with a repeated point", { {}, { { VTK_TETRA, { 0, 5, 5, 21 } } } },
        "1 of zero volume" },
      { "a flat tetrahedron (coplanar points)",
        { { { 0, 0, c }, { 3, 0, c }, { 0, 3, c }, { 3, 3, c } },
          { { VTK_TETRA, { P(0), P(1), P(2), P(3) } } } },
        "1 of zero volume" },
      { "point ids out of range",
        { {},
          { { VTK_TETRA, { 0, 1, 5, 1000000 } }, { VTK_TETRA, { 0, 1, 5, -3 } },
            { VTK_HEXAHEDRON, { 0, 1, 5, 4, 16, 17, 21, 20000 } } } },
        "3 with point ids out of range" },
      { "NaN and infinite coordinates",
        { { { NaN, c, c }, { c, Inf, c }, { c, c, -Inf } },
          { { VTK_TETRA, { 0, 1, 5, P(0) } }, { VTK_TETRA, { 0, 1, 5, P(1) } },
            { VTK_TETRA, { 0, 1, 5, P(2) } } } },
        "3 with NaN or infinite coordinates" },
      { "coordinates beyond 1e100", { { { c, c, 1e200 } }, { { VTK_TETRA, { 0, 1, 5, P(0) } } } },
        "beyond 1e100" },
      { "a polyhedron with a bad face list",
        { {}, { { VTK_POLYHEDRON, { 4, 3, 0, 1, 5, 3, 0, 1, 21, 3, 1, 5, 21, 3, 0, 5, 22 } } } },
        "1 polyhedra with a bad face list" },
    };
    // The cases one at a time, then all together.
    Extra all;
    for (const Case& k : cases)
    {
      const vtkIdType base = static_cast<vtkIdType>(all.Points.size());
      for (const auto& p : k.Cells.Points)
      {
        all.Points.push_back(p);
      }
      for (auto cell : k.Cells.Cells)
      {
        for (vtkIdType& id : cell.second)
        {
          id = id <= -1000 ? P(static_cast<int>(base + (-1000 - id))) : id;
        }
        all.Cells.push_back(cell);
      }
    }
    std::vector<Case> runs = cases;
    runs.push_back({ "all of them together", all, "Skipped 14 of" });
    for (const Case& k : runs)
    {
      // A polyhedron needs its face stream: InsertNextCell(VTK_POLYHEDRON, ...) takes it as
      // the cell's "points"; build it the VTK way.
      auto bad = WithPoints(grid, k.Cells.Points);
      for (const auto& cell : k.Cells.Cells)
      {
        std::vector<vtkIdType> ids;
        for (vtkIdType id : cell.second)
        {
          ids.push_back(id <= -1000 ? grid->GetNumberOfPoints() + (-1000 - id) : id);
        }
        if (cell.first == VTK_POLYHEDRON)
        {
          // Face stream: count, then per face its size and points.  The points of the cell:
          // those the faces use.
          std::vector<vtkIdType> points;
          for (size_t i = 1; i < ids.size();)
          {
            const vtkIdType n = ids[i];
            for (vtkIdType j = 1; j <= n; ++j)
            {
              if (std::find(points.begin(), points.end(), ids[i + j]) == points.end())
              {
                points.push_back(ids[i + j]);
              }
            }
            i += n + 1;
          }
          bad->InsertNextCell(VTK_POLYHEDRON, static_cast<vtkIdType>(points.size()), points.data(),
            ids[0], ids.data() + 1);
        }
        else
        {
          bad->InsertNextCell(cell.first, static_cast<vtkIdType>(ids.size()), ids.data());
        }
      }
      const Result r = Render(bad, camera, property);
      const double rms = RMS(r.Picture, clean.Picture);
      std::printf("%s: RMS %.3f against the clean grid, %zu warning(s)%s%s\n", k.Name, rms,
        r.Warnings.size(), r.Warnings.empty() ? "" : ": ",
        r.Warnings.empty() ? "" : r.Warnings[0].c_str());
      Check(r.Errors.empty(), std::string(k.Name) + ": no error");
      Check(r.Warnings.size() == 1 && Messages::Has(r.Warnings, k.Warning),
        std::string(k.Name) + ": one warning saying '" + k.Warning + "'");
      Check(r.Sorted == cells, std::string(k.Name) + ": every good cell is sorted");
      Check(rms == 0, std::string(k.Name) + ": the rest is drawn as without the bad cells");
      Check(SplitWithSortChecksIsTheSame(bad),
        std::string(k.Name) + ": the split with the sort's checks is the split with the mapper's");
    }
  }

  // A cell that is not convex (a bow-tie hexahedron: faces that fold over) is not dropped:
  // drawn by its tetrahedra, the sort ordering them, with one warning saying so.
  {
    auto bowTie = WithPoints(grid,
      { { 0.5, 0.5, 0.5 }, { 2.5, 0.5, 0.5 }, { 2.5, 2.5, 0.5 }, { 0.5, 2.5, 0.5 },
        { 0.5, 0.5, 2.5 }, { 2.5, 0.5, 2.5 }, { 2.5, 2.5, 2.5 }, { 0.5, 2.5, 2.5 } });
    const vtkIdType n = grid->GetNumberOfPoints();
    const vtkIdType ids[8] = { n, n + 1, n + 3, n + 2, n + 4, n + 5, n + 6, n + 7 };
    bowTie->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
    const Result r = Render(bowTie, camera, property);
    const double rms = RMS(r.Picture, clean.Picture);
    std::printf("a bow-tie hexahedron: RMS %.3f against the clean grid, %zu warning(s)%s%s\n", rms,
      r.Warnings.size(), r.Warnings.empty() ? "" : ": ",
      r.Warnings.empty() ? "" : r.Warnings[0].c_str());
    Check(r.Errors.empty(), "a bow-tie hexahedron: no error");
    Check(r.Warnings.size() == 1 &&
        Messages::Has(r.Warnings,
          "1 of " + std::to_string(cells + 1) +
            " cells are not convex (faces fold over): they are sorted and drawn by their "
            "tetrahedra"),
      "a bow-tie hexahedron: one warning saying it is drawn by its tetrahedra");
    Check(r.Sorted == cells + 1, "a bow-tie hexahedron: sorted with the rest");
    Check(rms > 0, "a bow-tie hexahedron: drawn");
    Check(SplitWithSortChecksIsTheSame(bowTie),
      "a bow-tie hexahedron: the split with the sort's checks is the split with the mapper's");
  }

  // Inverted cells (negative orientation) draw as the positive ones.
  {
    auto inverted = vtkSmartPointer<vtkUnstructuredGrid>::New();
    inverted->SetPoints(grid->GetPoints());
    inverted->GetPointData()->ShallowCopy(grid->GetPointData());
    for (vtkIdType id = 0; id < cells; ++id)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      grid->GetCellPoints(id, npts, pts);
      const vtkIdType swapped[4] = { pts[0], pts[2], pts[1], pts[3] };
      inverted->InsertNextCell(VTK_TETRA, 4, swapped);
    }
    const Result r = Render(inverted, camera, property);
    const double rms = RMS(r.Picture, clean.Picture);
    std::printf("inverted cells: RMS %.3f\n", rms);
    Check(r.Errors.empty() && r.Warnings.empty(), "inverted cells: no message");
    Check(rms < 0.05, "inverted cells draw as the positive ones");
  }

  // NaN and infinite scalars: transparent there, with a warning; the same picture as
  // scalar 0 (black, transparent) at those points.
  {
    auto nan = vtkSmartPointer<vtkUnstructuredGrid>::New();
    nan->DeepCopy(grid);
    auto zero = vtkSmartPointer<vtkUnstructuredGrid>::New();
    zero->DeepCopy(grid);
    const vtkIdType marked[] = { 5, 21, 22, 37, 42 };
    for (size_t i = 0; i < sizeof(marked) / sizeof(marked[0]); ++i)
    {
      nan->GetPointData()->GetScalars()->SetTuple1(marked[i], i % 2 ? Inf : NaN);
      zero->GetPointData()->GetScalars()->SetTuple1(marked[i], 0.0);
    }
    nan->GetPointData()->GetScalars()->SetTuple1(10, -Inf);
    zero->GetPointData()->GetScalars()->SetTuple1(10, 0.0);
    for (int method = 0; method < 3; ++method)
    {
      const auto setUp = WithColorMethod(method);
      const Result r = Render(nan, camera, property, setUp);
      const Result expected = Render(zero, camera, property, setUp);
      const double rms = RMS(r.Picture, expected.Picture);
      std::printf("NaN/Inf scalars, colour method %d: RMS %.3f against scalar 0 there%s%s\n",
        method, rms, r.Warnings.empty() ? "" : ": ",
        r.Warnings.empty() ? "" : r.Warnings[0].c_str());
      Check(Messages::Has(r.Warnings, "6 of 64 points have NaN or infinite scalars"),
        "NaN/Inf scalars: a warning with their count");
      Check(rms < 0.05, "NaN/Inf scalars are drawn transparent");
      Check(RMS(r.Picture, clean.Picture) > 0.5, "the marked points do change the picture");
    }
  }

  // Huge and tiny coordinates: the grid and the camera scaled by 1e30 and by 1e-30, the
  // unit distance too, give the same picture, with every method.
  for (double scale : { 1e30, 1e-30 })
  {
    auto scaled = nnstest::ScaledGrid(grid, scale);
    auto far = nnstest::ScaledCamera(camera, scale);
    auto scaledProperty = Property(0.6 * scale);
    for (int method = 0; method < 3; ++method)
    {
      const auto setUp = WithColorMethod(method);
      const Result expected = Render(grid, camera, property, setUp);
      const Result r = Render(scaled, far, scaledProperty, setUp);
      const double rms = RMS(r.Picture, expected.Picture);
      std::printf("coordinates x %g, colour method %d: RMS %.3f\n", scale, method, rms);
      Check(r.Errors.empty() && r.Warnings.empty(), "scaled coordinates: no message");
      Check(rms < 0.5, "scaled coordinates give the same picture");
    }
  }

  return nnstest::Result();
}
