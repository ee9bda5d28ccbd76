// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer harness of vtkNNSVisibilitySort (make test-fuzz; docs/testing.md, "Fuzzing").
//
// Each input becomes an unstructured grid and a view, and the grid is sorted by every
// method.  The harness checks what the sort promises whatever its input: every order is a
// permutation of the input's renderable 3-D cells -- no id twice, none out of range, no
// cell the sort may not return, every plainly good cell present, the same cells for every
// method -- and the pair-test statistics stay within what the algorithms can do.  Which
// cells may and must be sorted is decided here from the class documentation, independently
// of the sort's own code (vtkNNSConvexCells.cxx, ConvexCells::Build).  ASan and
// UBSan (the fuzz build instruments all of our code) report memory errors and undefined
// behaviour; a broken promise is reported by abort() with a message.
//
// Byte format (Testing/Fuzz/make_corpus.py writes seeds in it).  Bytes are read from the
// front; past the end every byte reads as 0, so any input is valid.
//   mode byte:  % 3 == 0  cell soup; 1: .vtu, the rest wrapped in a VTKFile/UnstructuredGrid
//               prefix and suffix; 2: .vtu, the rest fed raw to the reader
//   view:       flags, 5 selector bytes, position/direction, focal point, view up, model
//               transform, batch size and clipping bytes (ReadView)
//   soup:       point count, points (Coordinate), cell count, cells (ReadSoup), the form of
//               the face arrays (SpoilFaces)
//   .vtu:       the remaining bytes
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
// Small enough that each input sorts in milliseconds: NNS_LIST is quadratic or worse.
constexpr vtkIdType MaxSoupPoints = 64;
constexpr vtkIdType MaxSoupCells = 48;
constexpr vtkIdType MaxListCells = 48;   // NNS_LIST only up to this many cells
constexpr vtkIdType MaxSortCells = 4096; // .vtu grids larger than this are not sorted

// NNSVOLUME_FUZZ_VERBOSE=1: one line per method and input (to check what seeds reach).
bool Verbose()
{
  static const bool verbose = std::getenv("NNSVOLUME_FUZZ_VERBOSE") != nullptr;
  return verbose;
}

[[noreturn]] void Fail(const char* method, const std::string& what)
{
  std::fprintf(stderr, "FuzzSort: %s: %s\n", method, what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Reads the input from the front; past its end every byte is 0.
class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }

  std::uint8_t Byte() { return this->Position < this->Size ? this->Data[this->Position++] : 0; }

  template <typename T>
  T Raw()
  {
    std::uint8_t bytes[sizeof(T)];
    for (auto& b : bytes)
    {
      b = this->Byte();
    }
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  // A coordinate, scale or direction component.  Most tags are points of a coarse lattice,
  // so that coincident, collinear and coplanar points (degenerate and touching cells) are
  // common; the others are the hostile values and any double or float.
  double Coordinate()
  {
    static const double special[] = { std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 1e30,
      -1e30, 1e-30, -1e-30, std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::max(), -0.0, 1e15, -1e15, 1e-15, 1.0 + 1e-15, 1e300, -1e300 };
    const std::uint8_t tag = this->Byte();
    if (tag < 128)
    {
      return (tag % 16) - 8.0; // integers -8 .. 7
    }
    if (tag < 224)
    {
      return (tag - 176) / 8.0; // eighths -6 .. 5.875
    }
    if (tag < 240)
    {
      return special[tag - 224];
    }
    if (tag < 248)
    {
      return this->Raw<double>();
    }
    return static_cast<double>(this->Raw<float>());
  }

  std::string Rest()
  {
    std::string rest(
      reinterpret_cast<const char*>(this->Data) + this->Position, this->Size - this->Position);
    this->Position = this->Size;
    return rest;
  }

private:
  const std::uint8_t* Data;
  size_t Size;
  size_t Position = 0;
};

//------------------------------------------------------------------------------
// The view, read before the grid and resolved against it afterwards.
struct View
{
  std::uint8_t Flags = 0;
  std::uint8_t Select[5] = { 0, 0, 0, 0, 0 };
  double Vector[3] = { 0, 0, 0 };
  double Focal[3] = { 0, 0, 0 };
  double Up[3] = { 0, 1, 0 };
  double Angle = 0;
  double Axis[3] = { 0, 0, 1 };
  double Scale[3] = { 1, 1, 1 };
  std::uint8_t Batch = 0;
  std::uint8_t Clipping = 0;
};

// flags: bit 0 parallel projection; bits 1-3 where the camera is (PlaceCamera); bit 4 focal
// point given (else the grid's centre); bit 5 view up given; bit 6 a model transform;
// bit 7 front to back.
View ReadView(ByteReader& in)
{
  View view;
  view.Flags = in.Byte();
  for (auto& s : view.Select)
  {
    s = in.Byte();
  }
  for (auto& v : view.Vector)
  {
    v = in.Coordinate();
  }
  if (view.Flags & 0x10)
  {
    for (auto& v : view.Focal)
    {
      v = in.Coordinate();
    }
  }
  if (view.Flags & 0x20)
  {
    for (auto& v : view.Up)
    {
      v = in.Coordinate();
    }
  }
  if (view.Flags & 0x40)
  {
    view.Angle = in.Byte() * (360.0 / 256.0);
    for (auto& v : view.Axis)
    {
      v = in.Coordinate();
    }
    for (auto& v : view.Scale)
    {
      v = in.Coordinate();
    }
  }
  view.Batch = in.Byte();
  view.Clipping = in.Byte();
  return view;
}

//------------------------------------------------------------------------------
// Point ids: mostly in range, sometimes just outside it or far outside.
vtkIdType ReadPointId(ByteReader& in, vtkIdType numberOfPoints)
{
  const std::uint8_t b = in.Byte();
  if (b < 240)
  {
    return numberOfPoints > 0 ? b % numberOfPoints : 0;
  }
  switch (b)
  {
    case 240:
      return -1;
    case 241:
      return std::numeric_limits<vtkIdType>::max();
    case 242:
      return std::numeric_limits<vtkIdType>::min();
    case 243:
      return -(vtkIdType(1) << 31);
    case 244:
      return vtkIdType(1) << 31;
    default:
      return numberOfPoints + (b - 245); // just past the end
  }
}

// Cell types of the soup: every linear 3-D type, the polyhedron, and cells the sort must
// skip (0-, 1- and 2-D cells, higher-order 3-D cells, the empty cell).
const int SoupTypes[] = { VTK_TETRA, VTK_HEXAHEDRON, VTK_VOXEL, VTK_WEDGE, VTK_PYRAMID,
  VTK_PENTAGONAL_PRISM, VTK_HEXAGONAL_PRISM, VTK_POLYHEDRON, VTK_TETRA, VTK_HEXAHEDRON,
  VTK_POLYHEDRON, VTK_VERTEX, VTK_POLY_VERTEX, VTK_LINE, VTK_POLY_LINE, VTK_TRIANGLE,
  VTK_TRIANGLE_STRIP, VTK_POLYGON, VTK_PIXEL, VTK_QUAD, VTK_QUADRATIC_TETRA,
  VTK_QUADRATIC_HEXAHEDRON, VTK_TRIQUADRATIC_HEXAHEDRON, VTK_LAGRANGE_TETRAHEDRON,
  VTK_CONVEX_POINT_SET, VTK_EMPTY_CELL };

// The number of points of the fixed-topology types (0: any number).
int NaturalPoints(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return 1;
    case VTK_LINE:
      return 2;
    case VTK_TRIANGLE:
      return 3;
    case VTK_PIXEL:
    case VTK_QUAD:
    case VTK_TETRA:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
      return 6;
    case VTK_HEXAHEDRON:
    case VTK_VOXEL:
      return 8;
    case VTK_QUADRATIC_TETRA:
    case VTK_PENTAGONAL_PRISM:
      return 10;
    case VTK_HEXAGONAL_PRISM:
      return 12;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    case VTK_EMPTY_CELL:
      return 0;
    default:
      return -1; // variable
  }
}

// Face templates for polyhedra, in local point indices: a tetrahedron, a hexahedron, a
// wedge (each face list closed when the cell has that many distinct points).
const std::vector<std::vector<int>> TetraTemplate = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 },
  { 0, 3, 2 } };
const std::vector<std::vector<int>> HexTemplate = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 },
  { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };
const std::vector<std::vector<int>> WedgeTemplate = { { 0, 1, 2 }, { 3, 5, 4 }, { 0, 3, 4, 1 },
  { 1, 4, 5, 2 }, { 2, 5, 3, 0 } };

// The polyhedra's face streams as a grid may hold them but InsertNextCell() never makes
// them (form byte after the cells): 0 as built; 1 no face arrays at all; 2 one polyhedron
// without a face stream (location -1) while others have one; 3 the face array cut short,
// later polyhedra's locations past its end; 4 one location moved into the middle of another
// cell's stream.
void SpoilFaces(ByteReader& in, vtkUnstructuredGrid* grid)
{
  const int form = in.Byte() % 5;
  const std::uint8_t which = in.Byte();
  if (form == 0 || !grid->GetFaces() || !grid->GetFaceLocations())
  {
    return;
  }
  vtkNew<vtkUnsignedCharArray> types;
  types->DeepCopy(grid->GetCellTypesArray());
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(grid->GetCells());
  vtkNew<vtkIdTypeArray> locations;
  locations->DeepCopy(grid->GetFaceLocations());
  vtkNew<vtkIdTypeArray> faces;
  faces->DeepCopy(grid->GetFaces());
  std::vector<vtkIdType> polyhedra;
  for (vtkIdType c = 0; c < locations->GetNumberOfValues(); ++c)
  {
    if (locations->GetValue(c) >= 0)
    {
      polyhedra.push_back(c);
    }
  }
  if (polyhedra.empty())
  {
    return;
  }
  const vtkIdType picked = polyhedra[which % polyhedra.size()];
  switch (form)
  {
    case 1:
      grid->SetCells(types, cells, nullptr, nullptr);
      return;
    case 2:
      locations->SetValue(picked, -1);
      break;
    case 3:
      faces->SetNumberOfValues(which % (faces->GetNumberOfValues() + 1));
      break;
    default:
      locations->SetValue(picked, locations->GetValue(picked) + 1 + which % 4);
      break;
  }
  grid->SetCells(types, cells, locations, faces);
}

// cells: type byte (bit 7: a point count byte follows, else the type's own count),
// point ids; polyhedra then a face mode byte (0: explicit faces, 1-3: a template).
vtkSmartPointer<vtkUnstructuredGrid> ReadSoup(ByteReader& in)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType numberOfPoints = in.Byte() % (MaxSoupPoints + 1);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const double x = in.Coordinate();
    const double y = in.Coordinate();
    const double z = in.Coordinate();
    points->InsertNextPoint(x, y, z);
  }
  grid->SetPoints(points);

  const vtkIdType numberOfCells = in.Byte() % (MaxSoupCells + 1);
  grid->Allocate(numberOfCells);
  std::vector<vtkIdType> ids, faces;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const std::uint8_t kind = in.Byte();
    const int type = SoupTypes[(kind & 0x7f) % (sizeof(SoupTypes) / sizeof(SoupTypes[0]))];
    const int natural = NaturalPoints(type);
    const vtkIdType npts = (kind & 0x80) || natural < 0 ? in.Byte() % 16 : natural;
    ids.resize(npts);
    for (auto& id : ids)
    {
      id = ReadPointId(in, numberOfPoints);
    }
    if (type != VTK_POLYHEDRON)
    {
      grid->InsertNextCell(type, npts, ids.data());
      continue;
    }
    // A local index into this cell's points, or (byte >= 240) any point id.
    auto vertex = [&](std::uint8_t b) -> vtkIdType
    {
      if (b >= 240 || npts == 0)
      {
        return ReadPointId(in, numberOfPoints);
      }
      return ids[b % npts];
    };
    faces.clear();
    vtkIdType nfaces = 0;
    const std::uint8_t faceMode = in.Byte() % 4;
    if (faceMode == 0)
    {
      nfaces = in.Byte() % 16;
      for (vtkIdType f = 0; f < nfaces; ++f)
      {
        const int nv = in.Byte() % 9;
        faces.push_back(nv);
        for (int k = 0; k < nv; ++k)
        {
          faces.push_back(vertex(in.Byte()));
        }
      }
    }
    else
    {
      const auto& shape =
        faceMode == 1 ? TetraTemplate : (faceMode == 2 ? HexTemplate : WedgeTemplate);
      nfaces = static_cast<vtkIdType>(shape.size());
      for (const auto& face : shape)
      {
        faces.push_back(static_cast<vtkIdType>(face.size()));
        for (int k : face)
        {
          faces.push_back(vertex(static_cast<std::uint8_t>(k)));
        }
      }
    }
    // Always the face-stream overload: the plain InsertNextCell() reads ids as a face
    // stream for VTK_POLYHEDRON and would walk off hostile ids inside VTK.
    grid->InsertNextCell(type, npts, ids.data(), nfaces, faces.data());
  }
  SpoilFaces(in, grid);
  return grid;
}

//------------------------------------------------------------------------------
// The .vtu modes.  The reader parses whatever it is given; inputs it cannot read give an
// empty output.
//
// VTK's reader (9.1 to 9.7) walks a polyhedron's face stream without bounds checks
// (vtkXMLUnstructuredDataReader::ReadFaceArray): a "faces" array whose counts run past its
// end is read out of bounds and may crash it.  That is VTK's bug, not the sort's; the
// command line guards against it by reading such files in a child process first
// (nnsvolume/cli.py, _read_in_child), and so does the harness: a text with a
// "faceoffsets" array is read in a child first, and not sorted if the child dies.
bool ReaderSurvives(const std::string& text)
{
  if (text.find("faceoffsets") == std::string::npos)
  {
    return true;
  }
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child == 0)
  {
    // The child's crash is an answer, not a finding: no sanitizer report, no artifact.
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 2);
    struct sigaction crashed = {};
    crashed.sa_handler = [](int) { _exit(2); };
    for (int signal : { SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT })
    {
      sigaction(signal, &crashed, nullptr);
    }
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->ReadFromInputStringOn();
    reader->SetInputString(text);
    reader->Update();
    _exit(0);
  }
  int status = 0;
  return child > 0 && waitpid(child, &status, 0) == child && WIFEXITED(status) &&
    WEXITSTATUS(status) == 0;
}

vtkSmartPointer<vtkUnstructuredGrid> ReadVTU(const std::string& text)
{
  if (!ReaderSurvives(text))
  {
    if (Verbose())
    {
      std::fprintf(stderr, "VTK's reader crashed on this text (in a child): not sorted\n");
    }
    return nullptr;
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(text);
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

const char VTUPrefix[] = "<?xml version=\"1.0\"?>\n"
                         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
                         "<UnstructuredGrid>\n";
const char VTUSuffix[] = "\n</UnstructuredGrid>\n</VTKFile>\n";

// The sort may assume what every vtkUnstructuredGrid keeps whatever its contents: one type
// per cell, offsets rising from 0 within the connectivity.  Grids the reader hands out that
// break it are not sorted (docs/testing.md, "Fuzzing").  Face streams are not checked here: a bad
// face list is the sort's to skip.
bool WellFormed(vtkUnstructuredGrid* grid)
{
  vtkCellArray* cells = grid->GetCells();
  const vtkIdType n = grid->GetNumberOfCells();
  if (!cells || n == 0)
  {
    return true;
  }
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  if (!types || types->GetNumberOfTuples() != n || types->GetNumberOfComponents() != 1)
  {
    return false;
  }
  const vtkIdType connectivity = cells->GetNumberOfConnectivityIds();
  vtkIdType previous = 0;
  for (vtkIdType c = 0; c <= n; ++c)
  {
    const vtkIdType offset = cells->GetOffset(c);
    if (offset < previous || offset > connectivity)
    {
      return false;
    }
    previous = offset;
  }
  if (cells->GetOffset(0) != 0)
  {
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Which cells the sort may and must return, decided from the class documentation without
// the sort's code.  It may return only the linear 3-D cells with their type's number of
// points, all in range, and polyhedra with at least 4 points, all in range, whose faces
// (3 to 255 vertices each, 4 to 254 faces, inside the face array) use only the cell's
// points and form a closed surface (every edge in exactly two faces, no edge from a point
// to itself).  Of those it skips cells with bad geometry (NaN/Inf or huge coordinates, zero
// volume) and sorts those whose faces fold over by their tetrahedra; where those lines lie
// is the sort's own choice, so the harness only insists on cells plainly good: tetrahedra of
// clearly non-zero volume and hexahedra and voxels that are boxes, with moderate finite
// coordinates.
enum class Verdict
{
  Never,
  May,
  Must
};

// Moderate finite coordinates, their extent not tiny (lo, hi: the bounding box).
bool Moderate(
  vtkUnstructuredGrid* grid, const vtkIdType* pts, vtkIdType npts, double lo[3], double hi[3])
{
  for (vtkIdType k = 0; k < npts; ++k)
  {
    double p[3];
    grid->GetPoint(pts[k], p);
    for (int j = 0; j < 3; ++j)
    {
      if (!std::isfinite(p[j]) || std::abs(p[j]) > 1e50)
      {
        return false;
      }
      lo[j] = k ? std::min(lo[j], p[j]) : p[j];
      hi[j] = k ? std::max(hi[j], p[j]) : p[j];
    }
  }
  return std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] }) > 1e-50;
}

bool PlainlyGood(vtkUnstructuredGrid* grid, int type, const vtkIdType* pts, vtkIdType npts)
{
  double lo[3], hi[3];
  if (!Moderate(grid, pts, npts, lo, hi))
  {
    return false;
  }
  if (type == VTK_TETRA)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(pts[k], p[k]);
    }
    const double size = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        e[k][j] = (p[k + 1][j] - p[0][j]) / size;
      }
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    return std::abs(det) > 1e-6;
  }
  if (type == VTK_HEXAHEDRON || type == VTK_VOXEL)
  {
    // Corner k of a box in VTK's order: bit 0 x, bit 1 y, bit 2 z; hexahedra walk each
    // square round (0, 1, 3, 2), voxels by bits.
    static const int hexCorner[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
    double first[3], last[3];
    grid->GetPoint(pts[0], first);
    grid->GetPoint(pts[type == VTK_VOXEL ? 7 : 6], last);
    for (int j = 0; j < 3; ++j)
    {
      if (first[j] == last[j])
      {
        return false;
      }
    }
    for (int k = 0; k < 8; ++k)
    {
      const int bits = type == VTK_VOXEL ? k : hexCorner[k];
      double p[3];
      grid->GetPoint(pts[k], p);
      for (int j = 0; j < 3; ++j)
      {
        if (p[j] != ((bits >> j) & 1 ? last[j] : first[j]))
        {
          return false;
        }
      }
    }
    return true;
  }
  return false;
}

Verdict Sortable(vtkUnstructuredGrid* grid, vtkIdType cellId)
{
  const int type = grid->GetCellType(cellId);
  switch (type)
  {
    case VTK_TETRA:
    case VTK_HEXAHEDRON:
    case VTK_VOXEL:
    case VTK_WEDGE:
    case VTK_PYRAMID:
    case VTK_PENTAGONAL_PRISM:
    case VTK_HEXAGONAL_PRISM:
    case VTK_POLYHEDRON:
      break;
    default:
      return Verdict::Never;
  }
  const vtkIdType numberOfPoints = grid->GetNumberOfPoints();
  vtkIdType npts;
  const vtkIdType* pts;
  grid->GetCellPoints(cellId, npts, pts);
  for (vtkIdType k = 0; k < npts; ++k)
  {
    if (pts[k] < 0 || pts[k] >= numberOfPoints)
    {
      return Verdict::Never;
    }
  }
  if (type != VTK_POLYHEDRON)
  {
    if (npts != NaturalPoints(type))
    {
      return Verdict::Never;
    }
    return PlainlyGood(grid, type, pts, npts) ? Verdict::Must : Verdict::May;
  }
  if (npts < 4)
  {
    return Verdict::Never;
  }
  // A polyhedron without a face stream inside the face array has no faces to sort by.
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  vtkIdTypeArray* faces = grid->GetFaces();
  if (!locations || !faces || locations->GetNumberOfValues() <= cellId)
  {
    return Verdict::Never;
  }
  const vtkIdType size = faces->GetNumberOfValues();
  vtkIdType at = locations->GetValue(cellId);
  if (at < 0 || at >= size)
  {
    return Verdict::Never;
  }
  const vtkIdType nfaces = faces->GetValue(at++);
  if (nfaces < 4 || nfaces >= 255)
  {
    return Verdict::Never;
  }
  const std::set<vtkIdType> cellPoints(pts, pts + npts);
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUses;
  for (vtkIdType f = 0; f < nfaces; ++f)
  {
    const vtkIdType nv = at < size ? faces->GetValue(at++) : 0;
    if (nv < 3 || nv > 255 || nv > size - at)
    {
      return Verdict::Never;
    }
    for (vtkIdType k = 0; k < nv; ++k)
    {
      const vtkIdType a = faces->GetValue(at + k);
      const vtkIdType b = faces->GetValue(at + (k + 1) % nv);
      if (!cellPoints.count(a) || a == b)
      {
        return Verdict::Never;
      }
      ++edgeUses[std::minmax(a, b)];
    }
    at += nv;
  }
  return std::all_of(
           edgeUses.begin(), edgeUses.end(), [](const auto& use) { return use.second == 2; })
    ? Verdict::May
    : Verdict::Never;
}

//------------------------------------------------------------------------------
// A point of the grid chosen by a selector byte; the origin when there is none.
void GridPoint(vtkUnstructuredGrid* grid, std::uint8_t select, double p[3])
{
  const vtkIdType n = grid->GetNumberOfPoints();
  p[0] = p[1] = p[2] = 0;
  if (n > 0)
  {
    grid->GetPoint(select % n, p);
  }
}

// bits 1-3 of the flags: 0, 1 outside the grid along Vector; 2 at a grid point; 3 at the
// centroid of a cell's points; 4 on the plane of three grid points (a face plane when they
// are a face's); 5 at Vector itself (NaN, Inf, anywhere); 6 at the middle of two grid
// points (on an edge); 7 outside along a coordinate axis (faces seen edge-on).
void PlaceCamera(vtkUnstructuredGrid* grid, const View& view, vtkCamera* camera)
{
  // Centre and size of the finite points, for the places outside the grid.
  double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  bool any = false;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = any ? std::min(lo[k], p[k]) : p[k];
      hi[k] = any ? std::max(hi[k], p[k]) : p[k];
    }
    any = true;
  }
  const double centre[3] = { (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2 };
  double radius = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                    (hi[2] - lo[2]) * (hi[2] - lo[2])) /
    2;
  if (!(radius > 0) || !std::isfinite(radius))
  {
    radius = 1;
  }

  double position[3];
  const int where = (view.Flags >> 1) & 7;
  switch (where)
  {
    case 2:
      GridPoint(grid, view.Select[0], position);
      break;
    case 3:
    {
      position[0] = position[1] = position[2] = 0;
      const vtkIdType n = grid->GetNumberOfCells();
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      if (n > 0)
      {
        grid->GetCellPoints(view.Select[0] % n, npts, pts);
      }
      vtkIdType used = 0;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        if (pts[k] >= 0 && pts[k] < grid->GetNumberOfPoints())
        {
          double p[3];
          grid->GetPoint(pts[k], p);
          for (int j = 0; j < 3; ++j)
          {
            position[j] += p[j];
          }
          ++used;
        }
      }
      for (int j = 0; used > 0 && j < 3; ++j)
      {
        position[j] /= used;
      }
      break;
    }
    case 4:
    {
      double a[3], b[3], c[3];
      GridPoint(grid, view.Select[0], a);
      GridPoint(grid, view.Select[1], b);
      GridPoint(grid, view.Select[2], c);
      const double s = (view.Select[3] - 128) / 16.0, t = (view.Select[4] - 128) / 16.0;
      for (int j = 0; j < 3; ++j)
      {
        position[j] = a[j] + s * (b[j] - a[j]) + t * (c[j] - a[j]);
      }
      break;
    }
    case 5:
      std::copy(view.Vector, view.Vector + 3, position);
      break;
    case 6:
    {
      double a[3], b[3];
      GridPoint(grid, view.Select[0], a);
      GridPoint(grid, view.Select[1], b);
      for (int j = 0; j < 3; ++j)
      {
        position[j] = (a[j] + b[j]) / 2;
      }
      break;
    }
    case 7:
    {
      const int axis = view.Select[0] % 3;
      std::copy(centre, centre + 3, position);
      position[axis] += (view.Select[0] & 0x80 ? -1 : 1) * radius * (2 + view.Select[1] % 8);
      break;
    }
    default:
    {
      double d[3] = { view.Vector[0], view.Vector[1], view.Vector[2] };
      double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (!(length > 0) || !std::isfinite(length))
      {
        d[0] = d[1] = 0;
        d[2] = length = 1;
      }
      const double distance = radius * (1.5 + view.Select[1] % 16);
      for (int j = 0; j < 3; ++j)
      {
        position[j] = centre[j] + d[j] / length * distance;
      }
      break;
    }
  }
  camera->SetPosition(position);
  if (view.Flags & 0x10)
  {
    camera->SetFocalPoint(view.Focal[0], view.Focal[1], view.Focal[2]);
  }
  else
  {
    camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  }
  camera->SetViewUp(view.Up[0], view.Up[1], view.Up[2]);
  camera->SetParallelProjection(view.Flags & 1);
  camera->SetParallelScale(radius);
  if (view.Clipping)
  {
    const double near = radius * view.Clipping / 64.0;
    camera->SetClippingRange(near, near + radius * (1 + view.Clipping % 8));
  }
}

//------------------------------------------------------------------------------
const char* MethodName(int method)
{
  return method == vtkNNSVisibilitySort::EXACT
    ? "EXACT"
    : (method == vtkNNSVisibilitySort::NNS_LIST ? "NNS_LIST" : "ROUGH");
}

// The order as traversed: each cell once, at its first place (a cell that is not convex
// comes back once per tetrahedron, each with its piece index, and no piece twice).
std::vector<vtkIdType> Traverse(vtkNNSVisibilitySort* sort)
{
  std::vector<vtkIdType> order;
  std::set<std::pair<vtkIdType, vtkIdType>> entries;
  std::set<vtkIdType> split;
  sort->InitTraversal();
  for (vtkIdTypeArray* ids = sort->GetNextCells(); ids; ids = sort->GetNextCells())
  {
    if (ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() < 1 ||
      ids->GetNumberOfTuples() > sort->GetMaxCellsReturned())
    {
      Fail(sort->GetMethodAsString(),
        "a batch of " + std::to_string(ids->GetNumberOfTuples()) + " ids, " +
          std::to_string(sort->GetMaxCellsReturned()) + " at most");
    }
    vtkIdTypeArray* pieces = sort->GetLastCellPieces();
    if (!pieces || pieces->GetNumberOfTuples() != ids->GetNumberOfTuples())
    {
      Fail(sort->GetMethodAsString(), "no piece for every id of the batch");
    }
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      const vtkIdType id = ids->GetValue(i), piece = pieces->GetValue(i);
      if (piece < -1 || !entries.insert({ id, piece }).second)
      {
        Fail(sort->GetMethodAsString(),
          "cell " + std::to_string(id) + " piece " + std::to_string(piece) + " returned twice");
      }
      const bool seen = std::find(order.begin(), order.end(), id) != order.end();
      if (seen && (piece < 0 || !split.count(id)))
      {
        Fail(sort->GetMethodAsString(), "cell " + std::to_string(id) + " returned twice");
      }
      if (!seen)
      {
        order.push_back(id);
        if (piece >= 0)
        {
          split.insert(id);
        }
      }
    }
    if (static_cast<vtkIdType>(entries.size()) > sort->GetNumberOfSortedEntries())
    {
      Fail(sort->GetMethodAsString(), "more ids than the sort's entries");
    }
  }
  return order;
}

// The order holds each cell at most once, only cells that may be sorted, every cell that
// must be, and as many as the sort says it sorted (the cells less those it skipped).
void CheckOrder(const char* method, vtkUnstructuredGrid* grid, const std::vector<Verdict>& verdicts,
  const std::vector<vtkIdType>& order, vtkNNSVisibilitySort* sort)
{
  const vtkIdType n = grid->GetNumberOfCells();
  std::vector<bool> seen(n, false);
  for (vtkIdType id : order)
  {
    if (id < 0 || id >= n)
    {
      Fail(
        method, "cell id " + std::to_string(id) + " out of range [0, " + std::to_string(n) + ")");
    }
    if (seen[id])
    {
      Fail(method, "cell " + std::to_string(id) + " returned twice");
    }
    if (verdicts[id] == Verdict::Never)
    {
      Fail(method,
        "cell " + std::to_string(id) + " of type " + std::to_string(grid->GetCellType(id)) +
          " returned, which cannot be sorted");
    }
    seen[id] = true;
  }
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (verdicts[c] == Verdict::Must && !seen[c])
    {
      Fail(method,
        "cell " + std::to_string(c) + " of type " + std::to_string(grid->GetCellType(c)) +
          ", plainly sortable, missing from the order");
    }
  }
  const vtkIdType sorted = static_cast<vtkIdType>(order.size());
  if (sort->GetNumberOfSortedCells() != sorted || sort->GetNumberOfSkippedCells() != n - sorted)
  {
    Fail(method,
      std::to_string(sorted) + " cells returned, " +
        std::to_string(sort->GetNumberOfSortedCells()) + " sorted and " +
        std::to_string(sort->GetNumberOfSkippedCells()) + " skipped of " + std::to_string(n));
  }
}

// What the statistics can be.  Pairs reaching test k + 1 reached test k (tests 1 to 6 of
// either method); test 7, EXACT's silhouettes, is reached only by EXACT and only after
// test 2; no test decides more pairs than reach it.
// EXACT compares each candidate cell pair once (the pairs are made unique before the tests):
// at most n(n-1)/2 reach test 1.
// NNS_LIST: every pass over the list tests its head P against cells behind it; a pass
// ships a cell or moves a tagged Q to the head, so at most n moves per shipped cell, at
// most n(n+1)/2 in all.  The pairs P passed before failing are remembered and not tested
// again, so each ordered pair passes at most once (n(n-1) tests), and each pass ends in at
// most one failing test, followed by a move or a broken cycle: at most n(n-1) + moves +
// cycles pairs reach test 1.  (A failing pair can be tested again: P fails at Q, Q moves
// to the head, fails at P, P moves, and P fails at Q once more, a cycle.)
void CheckStatistics(const char* method, int m, vtkNNSVisibilitySort* sort, vtkIdType n)
{
  auto reached = [sort](int t) { return static_cast<long long>(sort->GetNumberOfPairsTested(t)); };
  auto decided = [sort](int t) { return static_cast<long long>(sort->GetNumberOfPairsDecided(t)); };
  for (int t = 1; t <= 7; ++t)
  {
    if (decided(t) < 0 || decided(t) > reached(t))
    {
      Fail(method,
        "test " + std::to_string(t) + " decided " + std::to_string(decided(t)) + " of " +
          std::to_string(reached(t)) + " pairs");
    }
  }
  for (int t = 2; t <= 6; ++t)
  {
    if (reached(t) > reached(t - 1))
    {
      Fail(method,
        "more pairs reached test " + std::to_string(t) + " (" + std::to_string(reached(t)) +
          ") than test " + std::to_string(t - 1) + " (" + std::to_string(reached(t - 1)) + ")");
    }
  }
  if (reached(7) > (m == vtkNNSVisibilitySort::EXACT ? reached(2) : 0))
  {
    Fail(method, std::to_string(reached(7)) + " pairs reached test 7");
  }
  const long long cells = n;
  const long long moves = sort->GetNumberOfMoves();
  long long bound = 0;
  switch (m)
  {
    case vtkNNSVisibilitySort::EXACT:
      bound = cells * (cells - 1) / 2;
      if (sort->GetNumberOfCandidatePairs() > bound)
      {
        Fail(method,
          std::to_string(sort->GetNumberOfCandidatePairs()) + " candidate pairs of " +
            std::to_string(cells) + " cells");
      }
      break;
    case vtkNNSVisibilitySort::NNS_LIST:
      if (moves < 0 || moves > cells * (cells + 1) / 2)
      {
        Fail(method, std::to_string(moves) + " moves of " + std::to_string(cells) + " cells");
      }
      bound = cells * std::max(cells - 1, 0LL) + moves + sort->GetNumberOfCyclesBroken();
      break;
    default:
      bound = 0; // ROUGH tests no pairs
      break;
  }
  if (reached(1) > bound)
  {
    Fail(method,
      std::to_string(reached(1)) + " pairs tested, at most " + std::to_string(bound) + " for " +
        std::to_string(cells) + " cells");
  }
  if (sort->GetNumberOfCyclesBroken() < 0 || sort->GetNumberOfCyclesBroken() > cells)
  {
    Fail(method, std::to_string(sort->GetNumberOfCyclesBroken()) + " cycles broken");
  }
}

//------------------------------------------------------------------------------
void SortAndCheck(vtkUnstructuredGrid* grid, const View& view)
{
  const vtkIdType n = grid->GetNumberOfCells();
  std::vector<Verdict> verdicts(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    verdicts[c] = Sortable(grid, c);
  }
  std::vector<vtkIdType> first; // the first method's order, as a set

  vtkNew<vtkCamera> camera;
  PlaceCamera(grid, view, camera);
  vtkNew<vtkNNSVisibilitySort> sort;
  sort->SetInput(grid);
  sort->SetCamera(camera);
  if (view.Flags & 0x40)
  {
    vtkNew<vtkTransform> model;
    model->RotateWXYZ(view.Angle, view.Axis);
    model->Scale(view.Scale);
    sort->SetModelTransform(model->GetMatrix());
  }
  if (view.Flags & 0x80)
  {
    sort->SetDirectionToFrontToBack();
  }
  else
  {
    sort->SetDirectionToBackToFront();
  }
  if (view.Batch)
  {
    sort->SetMaxCellsReturned(view.Batch);
  }

  // One sort object for all methods, in an order picked by the input: switching methods
  // on a prepared input (planes for all cells or the boundary only) is exercised too.
  static const int orders[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  const int* methods = orders[view.Select[4] % 6];
  for (int k = 0; k < 3; ++k)
  {
    const int m = methods[k];
    if (m == vtkNNSVisibilitySort::NNS_LIST && n > MaxListCells)
    {
      continue;
    }
    const char* name = MethodName(m);
    sort->SetMethod(m);
    const std::vector<vtkIdType> order = Traverse(sort);
    CheckOrder(name, grid, verdicts, order, sort);
    // The pair bounds count what the sort ordered: cells, and pieces of split cells.
    CheckStatistics(name, m, sort, sort->GetNumberOfSortedEntries());
    // Which cells are sorted does not depend on the method.
    std::vector<vtkIdType> cells = order;
    std::sort(cells.begin(), cells.end());
    if (k == 0)
    {
      first = cells;
    }
    else if (cells != first)
    {
      Fail(name, "another set of cells than " + std::string(MethodName(methods[0])) + " sorted");
    }
    if (Verbose())
    {
      std::fprintf(stderr,
        "%s: %lld cells, %lld sorted, %lld skipped, %lld pairs tested, "
        "%lld cycles broken\n",
        name, static_cast<long long>(n), static_cast<long long>(order.size()),
        static_cast<long long>(sort->GetNumberOfSkippedCells()),
        static_cast<long long>(sort->GetNumberOfPairsTested(1)),
        static_cast<long long>(sort->GetNumberOfCyclesBroken()));
    }
    // Nothing changed: the same order again, not sorted anew.
    if (k == 0 && Traverse(sort) != order)
    {
      Fail(name, "a second traversal of the same view gave another order");
    }
  }
}
}

//------------------------------------------------------------------------------
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  static const bool quiet = []()
  {
    // Skipped cells and unreadable .vtu bytes are the point of most inputs: no output.
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)quiet;

  ByteReader in(data, size);
  const int mode = in.Byte() % 3;
  const View view = ReadView(in);
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (mode == 0)
  {
    grid = ReadSoup(in);
  }
  else
  {
    std::string text = in.Rest();
    if (mode == 1)
    {
      text = VTUPrefix + text + VTUSuffix;
    }
    grid = ReadVTU(text);
    if (!grid || grid->GetNumberOfCells() > MaxSortCells)
    {
      return 0;
    }
    if (!WellFormed(grid))
    {
      if (Verbose())
      {
        std::fprintf(stderr, "the reader's grid breaks vtkUnstructuredGrid's invariants\n");
      }
      return 0;
    }
  }
  SortAndCheck(grid, view);
  return 0;
}
