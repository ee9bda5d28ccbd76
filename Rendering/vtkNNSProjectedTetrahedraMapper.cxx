// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "vtkNNSCellChecks.h" // For ModelPoints
#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSRayIntegral.h"
#include "vtkNNSTetrahedronProjection.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGridBase.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK 9.4 and later load OpenGL through glad
#else
#include "vtk_glew.h"
#endif

// The shaders, from Rendering/glsl/ (vtk_encode_string).
#include "vtkNNSAverageTransparency.h"
#include "vtkNNSFragmentFS.h"
#include "vtkNNSFragmentVS.h"
#include "vtkNNSLinearSegment.h"
#include "vtkNNSPaperFS.h"
#include "vtkNNSPaperVS.h"
#include "vtkNNSPreIntegratedFS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace
{
using Corner = nnsvolume::ProjectedCorner;

// Where and how the vertices go: `Stride` floats each (vtkInternals::Stride), the method's
// attributes, `LengthScale` the grid's longest edge and, for PRE_INTEGRATED, `Walk` 2 + the
// piece of the node table holding the tetrahedron's lowest scalar (the shader walks from there).
struct VertexLayout
{
  int Stride;
  bool PerFragment, PreIntegrated;
  double LengthScale;
  int Walk;
};

// How the tetrahedra become triangles: the vertices, the thick vertex's values, the camera's
// projection (for the near plane's pieces) and whether colors are per cell.
struct FanSettings
{
  VertexLayout Layout;
  nnsvolume::ThickColor Thick;
  bool LinearOpacity, Parallel, CellColors;
};

// One vertex of a tetrahedron's fan: a thin vertex (front = back) or the thick one.
void AppendVertex(std::vector<float>& vertices, const VertexLayout& layout, const Corner& front,
  const Corner& back, const double color[3], const double opacity[3])
{
  const size_t base = vertices.size();
  vertices.resize(base + layout.Stride);
  float* v = vertices.data() + base;
  // Normalised device coordinates with w = 1: every varying is then interpolated linearly
  // in screen space, also where OpenGL clips a triangle to the viewport (Mesa's clipper
  // gets noperspective varyings wrong there); the per-fragment method divides by the
  // interpolated 1 / w itself.
  const double inverse = 1.0 / front.Clip[3];
  v[0] = static_cast<float>(front.Clip[0] * inverse);
  v[1] = static_cast<float>(front.Clip[1] * inverse);
  v[2] = static_cast<float>(front.Clip[2] * inverse);
  v[3] = 1.0f;
  if (!layout.PerFragment)
  {
    for (int k = 0; k < 3; ++k)
    {
      v[4 + k] = static_cast<float>(color[k]);
      v[7 + k] = static_cast<float>(opacity[k]);
    }
    return;
  }
  // In units of the longest edge (LengthScale): eye coordinates over it, extinctions times
  // it, and the 1 / w times it, so that every attribute is of order one in float whatever
  // the scale of the grid (1e30 as well as 1e-30); the shader divides by 1 / w.
  const double wf = layout.LengthScale / front.Clip[3], wb = layout.LengthScale / back.Clip[3];
  if (layout.PreIntegrated)
  {
    // No colours: the front and back points, 1 / w, the scalars and the start piece.
    for (int k = 0; k < 3; ++k)
    {
      v[4 + k] = static_cast<float>(front.Eye[k] / layout.LengthScale * wf);
      v[7 + k] = static_cast<float>(back.Eye[k] / layout.LengthScale * wb);
    }
    v[10] = static_cast<float>(wf);
    v[11] = static_cast<float>(wb);
    v[12] = static_cast<float>(front.Scalar * wf);
    v[13] = static_cast<float>(back.Scalar * wb);
    v[14] = static_cast<float>(layout.Walk);
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    v[4 + k] = static_cast<float>(front.Color[k] * wf);
    v[8 + k] = static_cast<float>(back.Color[k] * wb);
    v[12 + k] = static_cast<float>(front.Eye[k] / layout.LengthScale * wf);
    v[15 + k] = static_cast<float>(back.Eye[k] / layout.LengthScale * wb);
  }
  v[7] = static_cast<float>(front.Tau * layout.LengthScale * wf);
  v[11] = static_cast<float>(back.Tau * layout.LengthScale * wb);
  v[18] = static_cast<float>(wf);
  v[19] = static_cast<float>(wb);
}

// The vector's magnitude or one of its components, as a scalar.
vtkSmartPointer<vtkDataArray> SingleComponent(vtkDataArray* scalars, bool magnitude, int component)
{
  const int components = scalars->GetNumberOfComponents();
  const int which = std::max(0, std::min(component, components - 1));
  vtkNew<vtkDoubleArray> single;
  single->SetNumberOfTuples(scalars->GetNumberOfTuples());
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    double value = 0;
    if (magnitude)
    {
      for (int k = 0; k < components; ++k)
      {
        const double x = scalars->GetComponent(i, k);
        value += x * x;
      }
      value = std::sqrt(value);
    }
    else
    {
      value = scalars->GetComponent(i, which);
    }
    single->SetValue(i, value);
  }
  return single;
}

// A function's values just below and just above x: its own nodes at x where it has them
// (the first and the last of two at one scalar), else its value there.
void ColorAt(vtkColorTransferFunction* color, const std::vector<double>& colorX, double x,
  bool above, double rgb[3])
{
  int found = -1;
  for (int i = 0; i < color->GetSize(); ++i)
  {
    if (colorX[i] == x && (found < 0 || above))
    {
      found = i;
    }
  }
  if (found < 0)
  {
    color->GetColor(x, rgb);
    return;
  }
  double node[6];
  color->GetNodeValue(found, node);
  std::copy(node + 1, node + 4, rgb);
}

double OpacityAt(
  vtkPiecewiseFunction* opacity, const std::vector<double>& opacityX, double x, bool above)
{
  int found = -1;
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    if (opacityX[i] == x && (found < 0 || above))
    {
      found = i;
    }
  }
  if (found < 0)
  {
    return opacity->GetValue(x);
  }
  double node[4];
  opacity->GetNodeValue(found, node);
  return node[1];
}

// Equally spaced scalars in each interval of the sorted xs, as many as maximumNodes allow
// (at most 32 to an interval).
void SampleIntervals(std::vector<double>& xs, int maximumNodes)
{
  const int parts =
    static_cast<int>(std::max<size_t>(1, std::min<size_t>(32, maximumNodes / (2 * xs.size()))));
  std::vector<double> sampled;
  for (size_t i = 0; i + 1 < xs.size(); ++i)
  {
    for (int p = 0; p < parts; ++p)
    {
      sampled.push_back(xs[i] + (xs[i + 1] - xs[i]) * p / parts);
    }
  }
  sampled.push_back(xs.back());
  xs.swap(sampled);
}

// Both transfer functions' control points merged into one sorted table of scalars with the
// colour and extinction there (see vtkNNSProjectedTetrahedraMapper.h); 5 doubles per node:
// scalar, R, G, B, extinction per world unit.
std::vector<double> MergeTransferFunctions(vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, double unitDistance, const double dataRange[2])
{
  constexpr int maximumNodes = 4096;
  std::vector<double> colorX, opacityX;
  bool linear = color->GetColorSpace() == VTK_CTF_RGB && color->GetScale() == VTK_CTF_LINEAR;
  for (int i = 0; i < color->GetSize(); ++i)
  {
    double node[6];
    color->GetNodeValue(i, node);
    colorX.push_back(node[0]);
    linear = linear && node[4] == 0.5 && node[5] == 0.0;
  }
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    opacityX.push_back(node[0]);
    linear = linear && node[2] == 0.5 && node[3] == 0.0;
  }
  std::vector<double> xs = colorX;
  xs.insert(xs.end(), opacityX.begin(), opacityX.end());
  for (int k = 0; k < 2; ++k)
  {
    if (std::isfinite(dataRange[k]))
    {
      xs.push_back(dataRange[k]);
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  if (!linear && xs.size() > 1)
  {
    // Not linear between the points: sample each interval.
    SampleIntervals(xs, maximumNodes);
  }
  std::vector<double> nodes;
  for (double x : xs)
  {
    if (nodes.size() / 5 + 2 > static_cast<size_t>(maximumNodes))
    {
      break;
    }
    double below[5] = { x, 0, 0, 0, 0 }, above[5] = { x, 0, 0, 0, 0 };
    ColorAt(color, colorX, x, false, below + 1);
    ColorAt(color, colorX, x, true, above + 1);
    below[4] = std::max(0.0, OpacityAt(opacity, opacityX, x, false)) / unitDistance;
    above[4] = std::max(0.0, OpacityAt(opacity, opacityX, x, true)) / unitDistance;
    nodes.insert(nodes.end(), below, below + 5);
    if (!std::equal(below, below + 5, above))
    {
      nodes.insert(nodes.end(), above, above + 5);
    }
  }
  return nodes;
}

}

//------------------------------------------------------------------------------
struct vtkNNSProjectedTetrahedraMapper::vtkInternals
{
  nnsvolume::CellTetrahedra Tetrahedra;
  // The input's points, 3 doubles each (read in place or copied: ModelPoints).
  nnsvolume::ModelPoints Points;
  const double* ModelPoints = nullptr;
  vtkIdType NumberOfPoints = 0;
  vtkNew<vtkFloatArray> Colors; // RGBA per point or cell; A = scalar opacity
  std::vector<double> Tau;      // extinction per point or cell
  double TauScale = 1;

  // Per frame.
  std::vector<double> EyePoints;  // 3 per point
  std::vector<double> ClipPoints; // 4 per point
  std::vector<float> Vertices;
  std::vector<unsigned int> Indices;
  vtkIdType Rendered = 0, Clipped = 0;

  // Opacity tables.
  vtkNew<vtkTextureObject> Table1D;
  vtkNew<vtkTextureObject> Table2D;
  int TableSize = 0;
  double TableRange = 0, TableTau = 0, TableLength = 0;

  // PRE_INTEGRATED_COLOR: the merged transfer functions (5 doubles per node: scalar, RGB,
  // extinction), the point scalars in the table's units (s - NodeOffset) / NodeScale, and the
  // table as a texture of NodeCount x 2 texels.
  std::vector<double> Nodes;
  std::vector<double> NodeScalars; // in the table's units
  std::vector<double> Scalars;
  double NodeOffset = 0, NodeScale = 1;
  std::vector<float> NodeValues;   // RGB, extinction per unit of the longest edge
  std::vector<float> NodeScalars4; // the scalars, four to a vec4
  int NodesVersion = 0, NodesUploaded = -1;
  double NodesLength = 0;
  bool WarnedTooManyNodes = false;
  bool WarnedFallback = false; // cell scalars or direct colours with PRE_INTEGRATED_COLOR
  void PrepareNodes(vtkDataArray* scalars, vtkVolumeProperty* property, double unit);
  int NodeCapacity(vtkNNSProjectedTetrahedraMapper* self, int& colorMethod);
  void UploadNodes(vtkShaderProgram* program, int nodeCapacity, double lengthScale);

  vtkShaderProgram* ReadyProgram(vtkNNSProjectedTetrahedraMapper* self,
    vtkOpenGLRenderWindow* window, int colorMethod, int nodeCapacity);
  void UpdateOpacityTables(vtkOpenGLRenderWindow* window, int size, double range, double tauScale,
    double lengthScale, int size2);
  void Draw(
    vtkNNSProjectedTetrahedraMapper* self, vtkShaderProgram* program, const VertexLayout& layout);
  void TransformPoints(
    vtkRenderer* renderer, vtkMatrix4x4* model, double eye[3], double direction[3]);
  void AppendTetrahedron(vtkIdType cell, const std::array<vtkIdType, 4>& tet, FanSettings& fan);
  void AppendFan(const Corner* const c[4], bool constantTau, const FanSettings& fan);
  void DrawSortedCells(vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window,
    vtkShaderProgram* program, FanSettings& fan, const double eye[3], const double direction[3]);
  bool BeginFramebuffer(vtkNNSProjectedTetrahedraMapper* self, vtkRenderer* renderer,
    vtkOpenGLRenderWindow* window, vtkOpenGLFramebufferObject*& framebuffer);
  void EndFramebuffer(vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window,
    vtkOpenGLFramebufferObject* framebuffer);
  void SetTableUniforms(
    vtkShaderProgram* program, double range, double tauScale, double lengthScale, int size2);
  std::vector<Corner> CutCorners; // a tetrahedron's pieces in front of the near plane
  std::vector<std::array<int, 4>> CutPieces;
  vtkDataArray* FindScalars(vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input,
    vtkVolumeProperty* property);
  void MapColors(vtkNNSProjectedTetrahedraMapper* self, vtkDataArray* scalars, vtkDataArray* mapped,
    vtkVolumeProperty* property, double unit);
  void ChooseColorMethod(vtkNNSProjectedTetrahedraMapper* self, vtkDataArray* mapped,
    vtkVolumeProperty* property, double unit);

  int ColorMethod = WILLIAMS_MAX_COLOR; // the one drawn: PRE_INTEGRATED may fall back
  int ProgramKey = -1;
  bool WarnedNoCells = false;
  vtkTimeStamp NoScalarsReported;
  vtkUnstructuredGridBase* AnalyzedInput = nullptr; // compared only, never dereferenced

  int Stride() const
  {
    const int method = this->ProgramKey % 4;
    return method == PRE_INTEGRATED_COLOR ? 15 : (method == PER_FRAGMENT_COLOR ? 20 : 10);
  }
};

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::vtkInternals::PrepareNodes(
  vtkDataArray* scalars, vtkVolumeProperty* property, double unit)
{
  const vtkIdType n = scalars->GetNumberOfTuples();
  double range[2] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double value = scalars->GetComponent(i, 0);
    if (std::isfinite(value))
    {
      range[0] = std::min(range[0], value);
      range[1] = std::max(range[1], value);
    }
  }
  vtkSmartPointer<vtkColorTransferFunction> color = property->GetRGBTransferFunction(0);
  if (property->GetColorChannels(0) == 1)
  {
    // A grey transfer function, as an RGB one.
    vtkPiecewiseFunction* grey = property->GetGrayTransferFunction(0);
    color = vtkSmartPointer<vtkColorTransferFunction>::New();
    color->AllowDuplicateScalarsOn();
    color->SetClamping(grey->GetClamping());
    for (int i = 0; i < grey->GetSize(); ++i)
    {
      double node[4];
      grey->GetNodeValue(i, node);
      color->AddRGBPoint(node[0], node[1], node[1], node[1], node[2], node[3]);
    }
  }
  std::vector<double> nodes =
    MergeTransferFunctions(color, property->GetScalarOpacity(0), unit, range);
  // Warned once per table: the same table again (the data or the mapper changed, not the
  // functions) keeps the warning given.
  const bool changed = nodes != this->Nodes;
  this->Nodes.swap(nodes);
  const size_t count = this->Nodes.size() / 5;
  this->NodeOffset = count > 0 ? this->Nodes[0] : 0.0;
  const double width = count > 0 ? this->Nodes[5 * (count - 1)] - this->NodeOffset : 0.0;
  this->NodeScale = width > 0 && std::isfinite(width) ? width : 1.0;
  this->Scalars.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double value = scalars->GetComponent(i, 0);
    this->Scalars[i] = std::isfinite(value) ? (value - this->NodeOffset) / this->NodeScale
                                            : std::numeric_limits<double>::quiet_NaN();
  }
  this->NodeScalars.resize(count);
  for (size_t k = 0; k < count; ++k)
  {
    this->NodeScalars[k] = (this->Nodes[5 * k] - this->NodeOffset) / this->NodeScale;
  }
  ++this->NodesVersion;
  this->WarnedTooManyNodes = this->WarnedTooManyNodes && !changed;
}

//------------------------------------------------------------------------------
// PRE_INTEGRATED: the node table's uniform arrays, a power of two of nodes (a program for
// each), within the fragment shader's uniforms (at least 1024 components by OpenGL 3.2).
// A table too large for them falls back to PER_FRAGMENT_COLOR (colorMethod is changed).
int vtkNNSProjectedTetrahedraMapper::vtkInternals::NodeCapacity(
  vtkNNSProjectedTetrahedraMapper* self, int& colorMethod)
{
  int nodeCapacity = 16;
  if (colorMethod != PRE_INTEGRATED_COLOR)
  {
    return nodeCapacity;
  }
  while (nodeCapacity < static_cast<int>(this->Nodes.size() / 5))
  {
    nodeCapacity *= 2;
  }
  GLint components = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &components);
  if (4 * (nodeCapacity + nodeCapacity / 4 + 32) > components)
  {
    if (!this->WarnedTooManyNodes)
    {
      vtkWarningWithObjectMacro(
        self, << "PRE_INTEGRATED_COLOR: " << this->Nodes.size() / 5
              << " transfer function nodes are more than this OpenGL's fragment "
                 "shader holds; drawing with PER_FRAGMENT_COLOR.");
      this->WarnedTooManyNodes = true;
    }
    colorMethod = PER_FRAGMENT_COLOR;
  }
  return nodeCapacity;
}

//------------------------------------------------------------------------------
// The node table in the uniform arrays, extinctions per unit of lengthScale (the shader's
// lengths are in those units); recomputed when the table or the scale changes.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::UploadNodes(
  vtkShaderProgram* program, int nodeCapacity, double lengthScale)
{
  const int count = static_cast<int>(this->Nodes.size() / 5);
  if (this->NodesUploaded != this->NodesVersion || this->NodesLength != lengthScale)
  {
    this->NodeValues.assign(4 * static_cast<size_t>(nodeCapacity), 0.0f);
    this->NodeScalars4.assign(static_cast<size_t>(nodeCapacity), 0.0f);
    for (int k = 0; k < count; ++k)
    {
      const double* node = this->Nodes.data() + 5 * k;
      this->NodeScalars4[k] = static_cast<float>((node[0] - this->NodeOffset) / this->NodeScale);
      for (int c = 0; c < 3; ++c)
      {
        this->NodeValues[4 * k + c] = static_cast<float>(node[1 + c]);
      }
      this->NodeValues[4 * k + 3] = static_cast<float>(std::min(node[4] * lengthScale, 1e30));
    }
    this->NodesUploaded = this->NodesVersion;
    this->NodesLength = lengthScale;
  }
  program->SetUniform4fv("nodeValues", nodeCapacity, this->NodeValues.data());
  program->SetUniform4fv("nodeScalars", nodeCapacity / 4, this->NodeScalars4.data());
  program->SetUniformi("nodeCount", count);
}

//------------------------------------------------------------------------------
// The program of the methods (shaders from Rendering/glsl/), built when they change.
vtkShaderProgram* vtkNNSProjectedTetrahedraMapper::vtkInternals::ReadyProgram(
  vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window, int colorMethod,
  int nodeCapacity)
{
  const bool perFragment = colorMethod >= PER_FRAGMENT_COLOR;
  const bool preIntegrated = colorMethod == PRE_INTEGRATED_COLOR;
  int capacityIndex = 0;
  while ((16 << capacityIndex) < nodeCapacity)
  {
    ++capacityIndex;
  }
  const int key = 4 * (3 * capacityIndex + self->OpacityMethod) + colorMethod;
  if (self->Tris.Program && this->ProgramKey == key)
  {
    window->GetShaderCache()->ReadyShaderProgram(self->Tris.Program);
    return self->Tris.Program;
  }
  std::string vs = perFragment ? vtkNNSFragmentVS : vtkNNSPaperVS;
  std::string fs =
    preIntegrated ? vtkNNSPreIntegratedFS : (perFragment ? vtkNNSFragmentFS : vtkNNSPaperFS);
  vtkShaderProgram::Substitute(fs, "//VTK::AverageTransparency::Impl", vtkNNSAverageTransparency);
  vtkShaderProgram::Substitute(fs, "//VTK::LinearSegment::Impl", vtkNNSLinearSegment);
  if (preIntegrated)
  {
    vtkShaderProgram::Substitute(
      vs, "//VTK::Scalars::Dec", "in vec3 vertexScalars;\nout vec3 fScalars;");
    vtkShaderProgram::Substitute(vs, "//VTK::Scalars::Impl", "fScalars = vertexScalars;");
  }
  vtkShaderProgram::Substitute(fs, "//VTK::Defines::Dec",
    "#define NNS_OPACITY " + std::to_string(self->OpacityMethod) + "\n#define NNS_NODES " +
      std::to_string(nodeCapacity));
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (program != self->Tris.Program)
  {
    self->Tris.Program = program;
    self->Tris.VAO->ShaderProgramChanged();
  }
  self->Tris.ShaderSourceTime.Modified();
  this->ProgramKey = key;
  return program;
}

//------------------------------------------------------------------------------
// The opacity tables, covering every optical depth (entry t at u = R t / (1 - t)): the 1-D
// table of 1 - exp(-u) and the 2-D one of 1 - exp(-tau l); rebuilt when their scales change.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::UpdateOpacityTables(
  vtkOpenGLRenderWindow* window, int size, double range, double tauScale, double lengthScale,
  int size2)
{
  if (this->TableSize == size && this->TableRange == range && this->TableTau == tauScale &&
    this->TableLength == lengthScale)
  {
    return;
  }
  std::vector<float> table(size);
  for (int i = 0; i < size; ++i)
  {
    const double t = static_cast<double>(i) / (size - 1);
    table[i] = t >= 1 ? 1.0f : static_cast<float>(-std::expm1(-range * t / (1 - t)));
  }
  std::vector<float> table2(static_cast<size_t>(size2) * size2);
  for (int j = 0; j < size2; ++j)
  {
    const double tl = static_cast<double>(j) / (size2 - 1);
    for (int i = 0; i < size2; ++i)
    {
      const double tt = static_cast<double>(i) / (size2 - 1);
      const double tau = tt >= 1 ? VTK_DOUBLE_MAX : tauScale * tt / (1 - tt);
      const double l = tl >= 1 ? VTK_DOUBLE_MAX : lengthScale * tl / (1 - tl);
      const double u = (tt <= 0 || tl <= 0) ? 0.0 : tau * l;
      table2[static_cast<size_t>(j) * size2 + i] =
        std::isfinite(u) ? static_cast<float>(-std::expm1(-u)) : 1.0f;
    }
  }
  for (vtkTextureObject* texture : { this->Table1D.Get(), this->Table2D.Get() })
  {
    texture->SetContext(window);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    // Nearest entries: bilinear filtering costs llvmpipe more than the whole exponential.
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  }
  this->Table1D->Create2DFromRaw(size, 1, 1, VTK_FLOAT, table.data());
  this->Table2D->Create2DFromRaw(size2, size2, 1, VTK_FLOAT, table2.data());
  this->TableSize = size;
  this->TableRange = range;
  this->TableTau = tauScale;
  this->TableLength = lengthScale;
}

//------------------------------------------------------------------------------
// The triangles gathered so far, drawn and emptied.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::Draw(
  vtkNNSProjectedTetrahedraMapper* self, vtkShaderProgram* program, const VertexLayout& layout)
{
  if (this->Indices.empty())
  {
    this->Vertices.clear();
    return;
  }
  self->VBO->Upload(this->Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  self->VBO->Bind();
  self->Tris.VAO->Bind();
  if (self->Tris.ShaderSourceTime > self->Tris.AttributeUpdateTime)
  {
    const int bytes = static_cast<int>(layout.Stride * sizeof(float));
    struct Attribute
    {
      const char* Name;
      int Offset, Components;
    };
    const std::vector<Attribute> attributes = layout.PreIntegrated
      ? std::vector<Attribute>{ { "vertexClip", 0, 4 }, { "vertexFrontEye", 4, 3 },
          { "vertexBackEye", 7, 3 }, { "vertexInverseW", 10, 2 }, { "vertexScalars", 12, 3 } }
      : layout.PerFragment ? std::vector<Attribute>{ { "vertexClip", 0, 4 },
          { "vertexFront", 4, 4 }, { "vertexBack", 8, 4 }, { "vertexFrontEye", 12, 3 },
          { "vertexBackEye", 15, 3 }, { "vertexInverseW", 18, 2 } }
                           : std::vector<Attribute>{ { "vertexClip", 0, 4 },
                               { "vertexColor", 4, 3 }, { "vertexOpacity", 7, 3 } };
    for (const Attribute& a : attributes)
    {
      if (!self->Tris.VAO->AddAttributeArray(program, self->VBO, a.Name,
            static_cast<int>(a.Offset * sizeof(float)), bytes, VTK_FLOAT, a.Components, false))
      {
        vtkErrorWithObjectMacro(
          self, << "Error setting '" << a.Name << "' in the shader's vertex array.");
      }
    }
    self->Tris.AttributeUpdateTime.Modified();
  }
  self->Tris.IBO->Upload(this->Indices, vtkOpenGLBufferObject::ElementArrayBuffer);
  self->Tris.IBO->IndexCount = this->Indices.size();
  self->Tris.IBO->Bind();
  const auto last = static_cast<GLuint>(this->Vertices.size() / layout.Stride - 1);
  glDrawRangeElements(
    GL_TRIANGLES, 0, last, static_cast<GLsizei>(this->Indices.size()), GL_UNSIGNED_INT, nullptr);
  self->Tris.IBO->Release();
  self->Tris.VAO->Release();
  self->VBO->Release();
  this->Vertices.clear();
  this->Indices.clear();
}

//------------------------------------------------------------------------------
// Eye and clip coordinates of every point (EyePoints, ClipPoints); the eye and the view
// direction in model coordinates (for the order of a cell's tetrahedra).
void vtkNNSProjectedTetrahedraMapper::vtkInternals::TransformPoints(
  vtkRenderer* renderer, vtkMatrix4x4* model, double eye[3], double direction[3])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> toEye, toClip, fromEye;
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), model, toEye);
  int width, height, left, bottom;
  renderer->GetTiledSizeAndOrigin(&width, &height, &left, &bottom);
  const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
  vtkMatrix4x4::Multiply4x4(camera->GetProjectionTransformMatrix(aspect, -1, 1), toEye, toClip);
  vtkMatrix4x4::Invert(toEye, fromEye);
  {
    const double origin[4] = { 0, 0, 0, 1 }, forward[4] = { 0, 0, -1, 0 };
    double e[4], d[4];
    fromEye->MultiplyPoint(origin, e);
    fromEye->MultiplyPoint(forward, d);
    for (int k = 0; k < 3; ++k)
    {
      eye[k] = e[3] != 0 ? e[k] / e[3] : e[k];
      direction[k] = d[k];
    }
  }
  const vtkIdType numberOfPoints = this->NumberOfPoints;
  this->EyePoints.resize(3 * static_cast<size_t>(numberOfPoints));
  this->ClipPoints.resize(4 * static_cast<size_t>(numberOfPoints));
  {
    const double* e = toEye->GetData();
    const double* m = toClip->GetData();
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      const double* p = this->ModelPoints + 3 * i;
      double* eo = this->EyePoints.data() + 3 * i;
      double* co = this->ClipPoints.data() + 4 * i;
      for (int r = 0; r < 3; ++r)
      {
        eo[r] = e[4 * r] * p[0] + e[4 * r + 1] * p[1] + e[4 * r + 2] * p[2] + e[4 * r + 3];
      }
      for (int r = 0; r < 4; ++r)
      {
        co[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
      }
    }
  }
}

//------------------------------------------------------------------------------
// The scalars to render, or null (reported once until the input, the mapper or the property
// changes, not every frame).
vtkDataArray* vtkNNSProjectedTetrahedraMapper::vtkInternals::FindScalars(
  vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input,
  vtkVolumeProperty* property)
{
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, self->ScalarMode,
    self->ArrayAccessMode, self->ArrayId, self->ArrayName, self->UsingCellColors);
  if (scalars)
  {
    return scalars;
  }
  // Reported once until the input, the mapper or the property changes, not every frame.
  const bool report = this->NoScalarsReported < self->MTime ||
    this->NoScalarsReported < input->GetMTime() || this->NoScalarsReported < property->GetMTime();
  if (!report)
  {
    return nullptr;
  }
  this->NoScalarsReported.Modified();
  const bool byName = self->ArrayAccessMode == VTK_GET_ARRAY_BY_NAME &&
    (self->ScalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA ||
      self->ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
  if (byName)
  {
    const bool cells = self->ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
    vtkErrorWithObjectMacro(self, << "No " << (cells ? "cell" : "point") << " array named '"
                                  << (self->ArrayName ? self->ArrayName : "") << "' to render.");
  }
  else
  {
    vtkErrorWithObjectMacro(self, << "Can't use projected tetrahedra without scalars!");
  }
  return nullptr;
}

//------------------------------------------------------------------------------
// Colors and extinctions per point or cell, in floating point.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::MapColors(vtkNNSProjectedTetrahedraMapper* self,
  vtkDataArray* scalars, vtkDataArray* mapped, vtkVolumeProperty* property, double unit)
{
  vtkProjectedTetrahedraMapper::MapScalarsToColors(this->Colors, property, mapped);
  // Four dependent unsigned char components are colours in 0..255.
  const bool bytes = !property->GetIndependentComponents() &&
    scalars->GetNumberOfComponents() == 4 && scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  const vtkIdType count = this->Colors->GetNumberOfTuples();
  float* c = this->Colors->GetPointer(0);
  this->Tau.resize(count);
  this->TauScale = 0;
  // A NaN or infinite scalar has no colour or opacity: the point is drawn transparent
  // (black, no extinction) rather than with whatever the transfer functions make of it.
  vtkIdType nonFinite = 0;
  const int components = scalars->GetNumberOfComponents();
  for (vtkIdType i = 0; i < count && i < scalars->GetNumberOfTuples(); ++i)
  {
    bool finite = true;
    for (int k = 0; k < components; ++k)
    {
      finite = finite && std::isfinite(scalars->GetComponent(i, k));
    }
    for (int k = 0; k < 4; ++k)
    {
      finite = finite && std::isfinite(c[4 * i + k]);
    }
    if (!finite)
    {
      c[4 * i] = c[4 * i + 1] = c[4 * i + 2] = c[4 * i + 3] = 0.0f;
      ++nonFinite;
    }
  }
  if (nonFinite > 0)
  {
    vtkWarningWithObjectMacro(self, << nonFinite << " of " << count
                                    << (self->UsingCellColors ? " cells" : " points")
                                    << " have NaN or infinite scalars: drawn transparent there.");
  }
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (bytes)
    {
      for (int k = 0; k < 4; ++k)
      {
        c[4 * i + k] /= 255.0f;
      }
    }
    const double tau = std::max(0.0, static_cast<double>(c[4 * i + 3])) / unit;
    this->Tau[i] = std::isfinite(tau) ? tau : 0.0;
    this->TauScale = std::max(this->TauScale, this->Tau[i]);
  }
}

//------------------------------------------------------------------------------
// The color method drawn: PRE_INTEGRATED_COLOR falls back where there is nothing to
// pre-integrate.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::ChooseColorMethod(
  vtkNNSProjectedTetrahedraMapper* self, vtkDataArray* mapped, vtkVolumeProperty* property,
  double unit)
{
  this->ColorMethod = self->ColorMethod;
  if (self->ColorMethod == PRE_INTEGRATED_COLOR)
  {
    if (self->UsingCellColors || !property->GetIndependentComponents())
    {
      if (!this->WarnedFallback)
      {
        vtkWarningWithObjectMacro(
          self, << "PRE_INTEGRATED_COLOR: with "
                << (self->UsingCellColors ? "cell scalars (constant in each cell)"
                                          : "colours given directly (dependent components)")
                << " there is nothing to pre-integrate; drawing with "
                   "PER_FRAGMENT_COLOR.");
        this->WarnedFallback = true; // once, until pre-integration is possible again
      }
      this->ColorMethod = PER_FRAGMENT_COLOR;
    }
    else
    {
      this->WarnedFallback = false;
      this->PrepareNodes(mapped, property, unit);
    }
  }
}

//------------------------------------------------------------------------------
// One tetrahedron in front of the near plane: the fan of Shirley and Tuckman's triangles
// around the thick vertex, appended to the vertex and index lists.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::AppendFan(
  const Corner* const c[4], bool constantTau, const FanSettings& fan)
{
  const nnsvolume::TetrahedronProjection projection = nnsvolume::ProjectTetrahedron(c);
  if (projection.Class == 0)
  {
    return; // seen edge-on: no area
  }
  double thickColor[3] = { 0, 0, 0 }, thickOpacity[3];
  nnsvolume::ThickVertexValues(
    projection, fan.Thick, fan.LinearOpacity, constantTau, thickColor, thickOpacity);
  const auto base = static_cast<unsigned int>(this->Vertices.size() / fan.Layout.Stride);
  AppendVertex(
    this->Vertices, fan.Layout, projection.Front, projection.Back, thickColor, thickOpacity);
  for (int i = 0; i < projection.ThinCount; ++i)
  {
    const Corner& v = *c[projection.Thin[i]];
    const double opacity[3] = { fan.LinearOpacity ? 0.0 : v.Tau, 0.0,
      !fan.LinearOpacity && constantTau ? 1.0 : 0.0 };
    AppendVertex(this->Vertices, fan.Layout, v, v, v.Color, opacity);
  }
  for (int i = 0; i < projection.ThinCount; ++i)
  {
    this->Indices.push_back(base);
    this->Indices.push_back(base + 1 + i);
    this->Indices.push_back(base + 1 + (i + 1) % projection.ThinCount);
  }
  ++this->Rendered;
}

//------------------------------------------------------------------------------
// Tetrahedron `tet` of `cell`: its corners' coordinates and values, and its fan, or the fans
// of its pieces in front of the near plane when it crosses that.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::AppendTetrahedron(
  vtkIdType cell, const std::array<vtkIdType, 4>& tet, FanSettings& fan)
{
  const float* colors = this->Colors->GetPointer(0);
  Corner corners[4];
  const Corner* c[4];
  for (int i = 0; i < 4; ++i)
  {
    Corner& k = corners[i];
    const vtkIdType p = tet[i];
    const vtkIdType colorIndex = fan.CellColors ? cell : p;
    std::copy_n(this->EyePoints.data() + 3 * p, 3, k.Eye);
    std::copy_n(this->ClipPoints.data() + 4 * p, 4, k.Clip);
    for (int j = 0; j < 3; ++j)
    {
      k.Color[j] = colors[4 * colorIndex + j];
    }
    k.Tau = this->Tau[colorIndex];
    k.Scalar = fan.Layout.PreIntegrated ? this->Scalars[p] : 0.0;
    c[i] = &k;
  }
  if (fan.Layout.PreIntegrated)
  {
    if (!(std::isfinite(c[0]->Scalar) && std::isfinite(c[1]->Scalar) &&
          std::isfinite(c[2]->Scalar) && std::isfinite(c[3]->Scalar)))
    {
      return; // no scalar to integrate through
    }
    const double low =
      std::min(std::min(c[0]->Scalar, c[1]->Scalar), std::min(c[2]->Scalar, c[3]->Scalar));
    fan.Layout.Walk = 2 +
      static_cast<int>(std::upper_bound(this->NodeScalars.begin(), this->NodeScalars.end(), low) -
        this->NodeScalars.begin()) -
      1;
  }
  const bool constantTau =
    c[0]->Tau == c[1]->Tau && c[0]->Tau == c[2]->Tau && c[0]->Tau == c[3]->Tau;
  const int inside = nnsvolume::ClipToNearPlane(c, fan.Parallel, this->CutCorners, this->CutPieces);
  if (inside == 4)
  {
    this->AppendFan(c, constantTau, fan);
    return;
  }
  this->Clipped += inside > 0 ? 1 : 0;
  for (const auto& p : this->CutPieces)
  {
    const Corner* piece[4] = { &this->CutCorners[p[0]], &this->CutCorners[p[1]],
      &this->CutCorners[p[2]], &this->CutCorners[p[3]] };
    this->AppendFan(piece, constantTau, fan);
  }
}

//------------------------------------------------------------------------------
// Draw into the floating-point framebuffer when it can, over a copy of the scene so far.
// Not in a multisampled window: there the multisampled float framebuffer came out about
// 10% too dark on llvmpipe (VTK 9.2, Mesa 22.3) while the window's own buffer is right.
// framebuffer: the one drawn into, or null for the current one; false: nothing can be drawn.
bool vtkNNSProjectedTetrahedraMapper::vtkInternals::BeginFramebuffer(
  vtkNNSProjectedTetrahedraMapper* self, vtkRenderer* renderer, vtkOpenGLRenderWindow* window,
  vtkOpenGLFramebufferObject*& framebuffer)
{
  framebuffer = nullptr;
  GLint sampleBuffers = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
  const bool floatBuffer = self->UseFloatingPointFrameBuffer && sampleBuffers == 0;
  if (floatBuffer)
  {
    self->AllocateFOResources(renderer);
  }
  if (!floatBuffer || !self->CanDoFloatingPointFrameBuffer)
  {
    return true;
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  self->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  self->Framebuffer->ActivateDrawBuffer(0);
  const char* problem = nullptr;
  if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, problem))
  {
    vtkErrorWithObjectMacro(self, << "The floating-point framebuffer is not complete (" << problem
                                  << "): nothing drawn.");
    state->PopFramebufferBindings();
    return false;
  }
  framebuffer = self->Framebuffer;
  state->vtkglBlitFramebuffer(0, 0, self->CurrentFBOWidth, self->CurrentFBOHeight, 0, 0,
    self->CurrentFBOWidth, self->CurrentFBOHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  window->TextureDepthBlit(window->GetRenderFramebuffer()->GetDepthAttachmentAsTextureObject());
  return true;
}

//------------------------------------------------------------------------------
// The floating-point framebuffer's picture copied into the one drawn to before.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::EndFramebuffer(
  vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window,
  vtkOpenGLFramebufferObject* framebuffer)
{
  if (!framebuffer)
  {
    return;
  }
  vtkOpenGLState* state = window->GetState();
  framebuffer->Bind(vtkOpenGLFramebufferObject::GetReadMode());
  state->PopDrawFramebufferBinding();
  state->vtkglBlitFramebuffer(0, 0, self->CurrentFBOWidth, self->CurrentFBOHeight, 0, 0,
    self->CurrentFBOWidth, self->CurrentFBOHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopReadFramebufferBinding();
}

//------------------------------------------------------------------------------
// TEXTURE_OPACITY's tables and their scales, for the paper's fragment shader.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::SetTableUniforms(
  vtkShaderProgram* program, double range, double tauScale, double lengthScale, int size2)
{
  program->SetUniformi("table1D", this->Table1D->GetTextureUnit());
  program->SetUniformi("table2D", this->Table2D->GetTextureUnit());
  const float scales[4] = { static_cast<float>(range), static_cast<float>(tauScale),
    static_cast<float>(lengthScale), 0.0f };
  program->SetUniform4f("tableScales", scales);
  const float sizes[2] = { static_cast<float>(this->TableSize), static_cast<float>(size2) };
  program->SetUniform2f("tableSizes", sizes);
}

//------------------------------------------------------------------------------
// The cells in the visibility sort's order, back to front, drawn a batch at a time.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::DrawSortedCells(
  vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window, vtkShaderProgram* program,
  FanSettings& fan, const double eye[3], const double direction[3])
{
  std::vector<vtkIdType> pieces;
  auto nnsSort = vtkNNSVisibilitySort::SafeDownCast(self->VisibilitySort);
  const vtkIdType totalCells = self->GetInput()->GetNumberOfCells();
  vtkIdType cellsDone = 0;
  double nextProgress = 0;
  for (vtkIdTypeArray* ids = self->VisibilitySort->GetNextCells(); ids;
       ids = self->VisibilitySort->GetNextCells())
  {
    if (window->CheckAbortStatus())
    {
      break;
    }
    const double progress = static_cast<double>(cellsDone) / std::max<vtkIdType>(totalCells, 1);
    if (progress >= nextProgress)
    {
      self->ReportProgress(progress, window);
      nextProgress += 0.1;
    }
    const vtkIdType count = ids->GetNumberOfTuples();
    // The NNS sort orders cells it cannot take whole by their tetrahedra, one at a time.
    vtkIdTypeArray* cellPieces = nnsSort ? nnsSort->GetLastCellPieces() : nullptr;
    for (vtkIdType n = 0; n < count; ++n)
    {
      const vtkIdType cell = ids->GetValue(n);
      this->Tetrahedra.OrderPiece(cell, cellPieces ? cellPieces->GetValue(n) : -1,
        this->ModelPoints, fan.Parallel, eye, direction, pieces);
      for (vtkIdType t : pieces)
      {
        this->AppendTetrahedron(cell, this->Tetrahedra.Tetrahedron(t), fan);
      }
    }
    cellsDone += count;
    this->Draw(self, program, fan.Layout);
  }
  this->Draw(self, program, fan.Layout);
}

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkNNSProjectedTetrahedraMapper);

//------------------------------------------------------------------------------
vtkNNSProjectedTetrahedraMapper::vtkNNSProjectedTetrahedraMapper()
  : Internals(new vtkInternals)
{
  vtkNew<vtkNNSVisibilitySort> sort;
  this->SetVisibilitySort(sort);
}

//------------------------------------------------------------------------------
vtkNNSProjectedTetrahedraMapper::~vtkNNSProjectedTetrahedraMapper()
{
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkNNSProjectedTetrahedraMapper::GetOpacityMethodAsString()
{
  switch (this->OpacityMethod)
  {
    case LINEAR_OPACITY:
      return "LINEAR_OPACITY";
    case EXACT_OPACITY:
      return "EXACT_OPACITY";
    default:
      return "TEXTURE_OPACITY";
  }
}

//------------------------------------------------------------------------------
const char* vtkNNSProjectedTetrahedraMapper::GetColorMethodAsString()
{
  switch (this->ColorMethod)
  {
    case AVERAGE_COLOR:
      return "AVERAGE_COLOR";
    case PER_FRAGMENT_COLOR:
      return "PER_FRAGMENT_COLOR";
    case PRE_INTEGRATED_COLOR:
      return "PRE_INTEGRATED_COLOR";
    default:
      return "WILLIAMS_MAX_COLOR";
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSProjectedTetrahedraMapper::GetNumberOfRenderedTetrahedra() const
{
  return this->Internals->Rendered;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSProjectedTetrahedraMapper::GetNumberOfClippedTetrahedra() const
{
  return this->Internals->Clipped;
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Internals)
  {
    this->Internals->Table1D->ReleaseGraphicsResources(window);
    this->Internals->Table2D->ReleaseGraphicsResources(window);
    this->Internals->NodesUploaded = -1;
    this->Internals->TableSize = 0;
    this->Internals->ProgramKey = -1;
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::AnalyzeInput()
{
  vtkInternals& internals = *this->Internals;
  vtkUnstructuredGridBase* input = this->GetInput();
  // The split depends on the input alone: changing a method or the array does not redo it.
  if (!input || (internals.AnalyzedInput == input && this->InputAnalyzedTime > input->GetMTime()))
  {
    return;
  }
  // With the NNS sort, its checks of the cells serve the split too (they are the same).
  auto* nnsSort = vtkNNSVisibilitySort::SafeDownCast(this->VisibilitySort);
  const unsigned char* defects = nnsSort ? nnsSort->GetCellDefects(input) : nullptr;
  const double start = vtkTimerLog::GetUniversalTime();
  internals.Tetrahedra.Build(input, defects);
  if (std::getenv("NNSVOLUME_PROFILE"))
  {
    std::fprintf(
      stderr, "NNSVOLUME_PROFILE mapper-split %.6f\n", vtkTimerLog::GetUniversalTime() - start);
  }
  internals.NumberOfPoints = input->GetNumberOfPoints();
  internals.ModelPoints = internals.Points.Read(input);
  internals.WarnedNoCells = false;
  internals.AnalyzedInput = input;
  this->InputAnalyzedTime.Modified();
}

//------------------------------------------------------------------------------
double* vtkNNSProjectedTetrahedraMapper::GetBounds()
{
  vtkInternals& internals = *this->Internals;
  vtkMath::UninitializeBounds(this->Bounds);
  if (!this->GetInput())
  {
    return this->Bounds;
  }
  this->Update();
  this->AnalyzeInput();
  internals.Tetrahedra.GetBounds(this->Bounds);
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals& internals = *this->Internals;
  this->Initialize(renderer);
  if (!this->HasHardwareSupport)
  {
    return;
  }
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkUnstructuredGridBase* input = this->GetInput();
  vtkVolumeProperty* property = volume->GetProperty();
  if (!window || !input || !property)
  {
    vtkErrorMacro(<< "Nothing to render: no OpenGL window, input or volume property.");
    return;
  }

  this->AnalyzeInput();
  if (internals.Tetrahedra.GetNumberOfTetrahedra() == 0)
  {
    if (!internals.WarnedNoCells)
    {
      if (input->GetNumberOfCells() == 0)
      {
        vtkErrorMacro(<< "The input has no cells to render.");
      }
      else
      {
        vtkErrorMacro(<< "The input has no 3-D cells to render: all its "
                      << input->GetNumberOfCells() << " cells are left out ("
                      << internals.Tetrahedra.GetSkipReason() << ").");
      }
      internals.WarnedNoCells = true;
    }
    return;
  }

  // Colours and extinctions, in floating point, when the data or the transfer functions
  // change.
  if (this->ColorsMappedTime < this->MTime || this->ColorsMappedTime < input->GetMTime() ||
    this->LastProperty != property || this->ColorsMappedTime < property->GetMTime())
  {
    vtkDataArray* scalars = internals.FindScalars(this, input, property);
    if (!scalars)
    {
      return;
    }
    vtkSmartPointer<vtkDataArray> mapped = scalars;
    if (this->VectorMode != FIRST_COMPONENT && scalars->GetNumberOfComponents() > 1 &&
      property->GetIndependentComponents())
    {
      mapped = SingleComponent(scalars, this->VectorMode == MAGNITUDE, this->VectorComponent);
    }
    const double unit =
      property->GetScalarOpacityUnitDistance() > 0 ? property->GetScalarOpacityUnitDistance() : 1.0;
    internals.MapColors(this, scalars, mapped, property, unit);
    internals.ChooseColorMethod(this, mapped, property, unit);
    this->ColorsMappedTime.Modified();
    this->LastProperty = property;
  }
  if (window->CheckAbortStatus())
  {
    return;
  }

  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->ProjectTetrahedra(renderer, volume, window);
  timer->StopTimer();
  this->TimeToDraw = timer->GetElapsedTime();
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::ProjectTetrahedra(
  vtkRenderer* renderer, vtkVolume* volume, vtkOpenGLRenderWindow* window)
{
  vtkInternals& internals = *this->Internals;
  vtkUnstructuredGridBase* input = this->GetInput();
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLClearErrorMacro();

  vtkOpenGLFramebufferObject* framebuffer = nullptr;
  if (!internals.BeginFramebuffer(this, renderer, window, framebuffer))
  {
    return;
  }

  // The shader program of the methods.
  int colorMethod = internals.ColorMethod;
  const int nodeCapacity = internals.NodeCapacity(this, colorMethod);
  const bool perFragment = colorMethod >= PER_FRAGMENT_COLOR;
  const bool preIntegrated = colorMethod == PRE_INTEGRATED_COLOR;
  vtkShaderProgram* program = internals.ReadyProgram(this, window, colorMethod, nodeCapacity);
  if (!program)
  {
    vtkErrorMacro(<< "The projected-tetrahedra shaders did not compile.");
    if (framebuffer)
    {
      state->PopFramebufferBindings();
    }
    return;
  }

  // The opacity tables, covering every optical depth (entry t at u = R t / (1 - t)).
  // The tables are bound for every method: without textures bound while drawing into the
  // floating-point framebuffer, Mesa's llvmpipe draws nothing (seen with VTK 9.2 / Mesa
  // 22.3); binding them costs nothing.
  const bool sampled = this->OpacityMethod == TEXTURE_OPACITY && !perFragment;
  const double tauScale = internals.TauScale > 0 ? internals.TauScale : 1.0;
  const double lengthScale = internals.Tetrahedra.GetMaximumEdgeLength() > 0
    ? internals.Tetrahedra.GetMaximumEdgeLength()
    : 1.0;
  const int size2 = std::max(16, std::min(1024, this->OpacityTableSize));
  internals.UpdateOpacityTables(
    window, this->OpacityTableSize, this->OpacityTableRange, tauScale, lengthScale, size2);
  internals.Table1D->Activate();
  internals.Table2D->Activate();
  if (preIntegrated)
  {
    internals.UploadNodes(program, nodeCapacity, lengthScale);
  }
  if (sampled)
  {
    internals.SetTableUniforms(program, this->OpacityTableRange, tauScale, lengthScale, size2);
  }

  // The cells back to front.
  vtkMatrix4x4* model = volume->GetMatrix();
  this->VisibilitySort->SetInput(input);
  this->VisibilitySort->SetDirectionToBackToFront();
  this->VisibilitySort->SetModelTransform(model);
  this->VisibilitySort->SetCamera(renderer->GetActiveCamera());
  this->VisibilitySort->SetMaxCellsReturned(1000);
  this->VisibilitySort->InitTraversal();

  // Eye and clip coordinates of every point; the eye and view direction in model coordinates.
  const bool parallel = renderer->GetActiveCamera()->GetParallelProjection() != 0;
  double eye[3], direction[3];
  internals.TransformPoints(renderer, model, eye, direction);

  // Depth tested against the opaque geometry, not written; both faces; blended.  Whatever
  // the caller had is put back when this function returns.
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullFaceSaver(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  FanSettings fan;
  fan.Layout = VertexLayout{ internals.Stride(), perFragment, preIntegrated, lengthScale, 0 };
  fan.Thick = colorMethod == AVERAGE_COLOR
    ? nnsvolume::ThickColor::Average
    : (colorMethod == WILLIAMS_MAX_COLOR ? nnsvolume::ThickColor::WilliamsMax
                                         : nnsvolume::ThickColor::None);
  fan.LinearOpacity = this->OpacityMethod == LINEAR_OPACITY;
  fan.Parallel = parallel;
  fan.CellColors = this->UsingCellColors != 0;
  internals.Rendered = internals.Clipped = 0;

  internals.DrawSortedCells(this, window, program, fan, eye, direction);

  internals.Table1D->Deactivate();
  internals.Table2D->Deactivate();

  internals.EndFramebuffer(this, window, framebuffer);
  this->ReportProgress(1.0, window);
  vtkOpenGLCheckErrorMacro("failed after drawing the projected tetrahedra");
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::ReportProgress(double value, vtkOpenGLRenderWindow* window)
{
  // Observers may render or change the context: keep the framebuffer bindings and the
  // current context as they were.
  if (!this->HasObserver(vtkCommand::ProgressEvent))
  {
    return;
  }
  window->GetState()->PushFramebufferBindings();
  this->UpdateProgress(value);
  window->MakeCurrent();
  window->GetState()->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  // The superclass prints the visibility sort and the floating-point framebuffer flag.
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpacityMethod: " << this->GetOpacityMethodAsString() << "\n";
  os << indent << "ColorMethod: " << this->GetColorMethodAsString() << "\n";
  os << indent << "OpacityTableSize: " << this->OpacityTableSize << "\n";
  os << indent << "OpacityTableRange: " << this->OpacityTableRange << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "NumberOfRenderedTetrahedra: " << this->GetNumberOfRenderedTetrahedra() << "\n";
  os << indent << "NumberOfClippedTetrahedra: " << this->GetNumberOfClippedTetrahedra() << "\n";
}
