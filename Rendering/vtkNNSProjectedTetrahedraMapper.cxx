// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSProjectedTetrahedraMapper.h"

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
#include "vtk_glew.h"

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
#include <limits>
#include <string>
#include <vector>

namespace
{
using Corner = nnsvolume::ProjectedCorner;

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
    const int parts = static_cast<int>(std::max<size_t>(1,
      std::min<size_t>(32, maximumNodes / (2 * xs.size()))));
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
  // A function's values just below and just above x: its own nodes at x where it has them
  // (the first and the last of two at one scalar), else its value there.
  auto colorAt = [&](double x, bool above, double rgb[3]) {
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
  };
  auto opacityAt = [&](double x, bool above) {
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
  };
  std::vector<double> nodes;
  for (double x : xs)
  {
    if (nodes.size() / 5 + 2 > static_cast<size_t>(maximumNodes))
    {
      break;
    }
    double below[5] = { x, 0, 0, 0, 0 }, above[5] = { x, 0, 0, 0, 0 };
    colorAt(x, false, below + 1);
    colorAt(x, true, above + 1);
    below[4] = std::max(0.0, opacityAt(x, false)) / unitDistance;
    above[4] = std::max(0.0, opacityAt(x, true)) / unitDistance;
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
  std::vector<double> ModelPoints; // the input's points, 3 doubles each
  vtkNew<vtkFloatArray> Colors;   // RGBA per point or cell; A = scalar opacity
  std::vector<double> Tau;         // extinction per point or cell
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
  std::vector<float> NodeValues;  // RGB, extinction per unit of the longest edge
  std::vector<float> NodeScalars4; // the scalars, four to a vec4
  int NodesVersion = 0, NodesUploaded = -1;
  double NodesLength = 0;
  bool WarnedTooManyNodes = false;
  bool WarnedFallback = false; // cell scalars or direct colours with PRE_INTEGRATED_COLOR
  void PrepareNodes(vtkDataArray* scalars, vtkVolumeProperty* property, double unit);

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
  internals.Tetrahedra.Build(input);
  const vtkIdType n = input->GetNumberOfPoints();
  internals.ModelPoints.resize(3 * static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, internals.ModelPoints.data() + 3 * i);
  }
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
  vtkOpenGLRenderWindow* window =
    vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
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
    vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, this->ScalarMode,
      this->ArrayAccessMode, this->ArrayId, this->ArrayName, this->UsingCellColors);
    // Reported once until the input, the mapper or the property changes, not every frame.
    const bool report = internals.NoScalarsReported < this->MTime ||
      internals.NoScalarsReported < input->GetMTime() ||
      internals.NoScalarsReported < property->GetMTime();
    if (!scalars && !report)
    {
      return;
    }
    if (!scalars)
    {
      internals.NoScalarsReported.Modified();
      const bool byName = this->ArrayAccessMode == VTK_GET_ARRAY_BY_NAME &&
        (this->ScalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA ||
          this->ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
      if (byName)
      {
        const bool cells = this->ScalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
        vtkErrorMacro(<< "No " << (cells ? "cell" : "point") << " array named '"
                      << (this->ArrayName ? this->ArrayName : "") << "' to render.");
      }
      else
      {
        vtkErrorMacro(<< "Can't use projected tetrahedra without scalars!");
      }
      return;
    }
    vtkSmartPointer<vtkDataArray> mapped = scalars;
    if (this->VectorMode != FIRST_COMPONENT && scalars->GetNumberOfComponents() > 1 &&
      property->GetIndependentComponents())
    {
      // The vector's magnitude or one component, as a scalar.
      const int components = scalars->GetNumberOfComponents();
      const int component = std::min(this->VectorComponent, components - 1);
      vtkNew<vtkDoubleArray> single;
      single->SetNumberOfTuples(scalars->GetNumberOfTuples());
      for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
      {
        double value = 0;
        if (this->VectorMode == MAGNITUDE)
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
          value = scalars->GetComponent(i, component);
        }
        single->SetValue(i, value);
      }
      mapped = single;
    }
    vtkProjectedTetrahedraMapper::MapScalarsToColors(internals.Colors, property, mapped);
    // Four dependent unsigned char components are colours in 0..255.
    const bool bytes = !property->GetIndependentComponents() &&
      scalars->GetNumberOfComponents() == 4 && scalars->GetDataType() == VTK_UNSIGNED_CHAR;
    const vtkIdType count = internals.Colors->GetNumberOfTuples();
    float* c = internals.Colors->GetPointer(0);
    const double unit = property->GetScalarOpacityUnitDistance() > 0
      ? property->GetScalarOpacityUnitDistance()
      : 1.0;
    internals.Tau.resize(count);
    internals.TauScale = 0;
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
      vtkWarningMacro(<< nonFinite << " of " << count
                      << (this->UsingCellColors ? " cells" : " points")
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
      internals.Tau[i] = std::isfinite(tau) ? tau : 0.0;
      internals.TauScale = std::max(internals.TauScale, internals.Tau[i]);
    }
    internals.ColorMethod = this->ColorMethod;
    if (this->ColorMethod == PRE_INTEGRATED_COLOR)
    {
      if (this->UsingCellColors || !property->GetIndependentComponents())
      {
        if (!internals.WarnedFallback)
        {
          vtkWarningMacro(<< "PRE_INTEGRATED_COLOR: with "
                          << (this->UsingCellColors
                                 ? "cell scalars (constant in each cell)"
                                 : "colours given directly (dependent components)")
                          << " there is nothing to pre-integrate; drawing with "
                             "PER_FRAGMENT_COLOR.");
          internals.WarnedFallback = true; // once, until pre-integration is possible again
        }
        internals.ColorMethod = PER_FRAGMENT_COLOR;
      }
      else
      {
        internals.WarnedFallback = false;
        internals.PrepareNodes(mapped, property, unit);
      }
    }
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

  // Draw into the floating-point framebuffer when it can, over a copy of the scene so far.
  // Not in a multisampled window: there the multisampled float framebuffer came out about
  // 10% too dark on llvmpipe (VTK 9.2, Mesa 22.3) while the window's own buffer is right.
  GLint sampleBuffers = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
  const bool floatBuffer = this->UseFloatingPointFrameBuffer && sampleBuffers == 0;
  if (floatBuffer)
  {
    this->AllocateFOResources(renderer);
  }
  vtkOpenGLFramebufferObject* framebuffer = nullptr;
  if (floatBuffer && this->CanDoFloatingPointFrameBuffer)
  {
    framebuffer = this->Framebuffer;
    state->PushFramebufferBindings();
    framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
    framebuffer->ActivateDrawBuffer(0);
    const char* problem = nullptr;
    if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, problem))
    {
      vtkErrorMacro(<< "The floating-point framebuffer is not complete (" << problem
                    << "): nothing drawn.");
      state->PopFramebufferBindings();
      return;
    }
    state->vtkglBlitFramebuffer(0, 0, this->CurrentFBOWidth, this->CurrentFBOHeight, 0, 0,
      this->CurrentFBOWidth, this->CurrentFBOHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    window->TextureDepthBlit(window->GetRenderFramebuffer()->GetDepthAttachmentAsTextureObject());
  }

  // The shader program of the methods.
  int colorMethod = internals.ColorMethod;
  // PRE_INTEGRATED: the node table's uniform arrays, a power of two of nodes (a program for
  // each), within the fragment shader's uniforms (at least 1024 components by OpenGL 3.2).
  int nodeCapacity = 16;
  if (colorMethod == PRE_INTEGRATED_COLOR)
  {
    while (nodeCapacity < static_cast<int>(internals.Nodes.size() / 5))
    {
      nodeCapacity *= 2;
    }
    GLint components = 0;
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &components);
    if (4 * (nodeCapacity + nodeCapacity / 4 + 32) > components)
    {
      if (!internals.WarnedTooManyNodes)
      {
        vtkWarningMacro(<< "PRE_INTEGRATED_COLOR: " << internals.Nodes.size() / 5
                        << " transfer function nodes are more than this OpenGL's fragment "
                           "shader holds; drawing with PER_FRAGMENT_COLOR.");
        internals.WarnedTooManyNodes = true;
      }
      colorMethod = PER_FRAGMENT_COLOR;
    }
  }
  const bool perFragment = colorMethod >= PER_FRAGMENT_COLOR;
  const bool preIntegrated = colorMethod == PRE_INTEGRATED_COLOR;
  int capacityIndex = 0;
  while ((16 << capacityIndex) < nodeCapacity)
  {
    ++capacityIndex;
  }
  const int key = 4 * (3 * capacityIndex + this->OpacityMethod) + colorMethod;
  if (!this->Tris.Program || internals.ProgramKey != key)
  {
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
      "#define NNS_OPACITY " + std::to_string(this->OpacityMethod) + "\n#define NNS_NODES " +
        std::to_string(nodeCapacity));
    vtkShaderProgram* program =
      window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
    if (program != this->Tris.Program)
    {
      this->Tris.Program = program;
      this->Tris.VAO->ShaderProgramChanged();
    }
    this->Tris.ShaderSourceTime.Modified();
    internals.ProgramKey = key;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Tris.Program);
  }
  vtkShaderProgram* program = this->Tris.Program;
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
  if (internals.TableSize != this->OpacityTableSize ||
    internals.TableRange != this->OpacityTableRange || internals.TableTau != tauScale ||
    internals.TableLength != lengthScale)
  {
    const int size = this->OpacityTableSize;
    std::vector<float> table(size);
    for (int i = 0; i < size; ++i)
    {
      const double t = static_cast<double>(i) / (size - 1);
      table[i] = t >= 1 ? 1.0f
                        : static_cast<float>(-std::expm1(-this->OpacityTableRange * t / (1 - t)));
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
    for (vtkTextureObject* texture : { internals.Table1D.Get(), internals.Table2D.Get() })
    {
      texture->SetContext(window);
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      // Nearest entries: bilinear filtering costs llvmpipe more than the whole exponential.
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    }
    internals.Table1D->Create2DFromRaw(size, 1, 1, VTK_FLOAT, table.data());
    internals.Table2D->Create2DFromRaw(size2, size2, 1, VTK_FLOAT, table2.data());
    internals.TableSize = size;
    internals.TableRange = this->OpacityTableRange;
    internals.TableTau = tauScale;
    internals.TableLength = lengthScale;
  }
  internals.Table1D->Activate();
  internals.Table2D->Activate();
  if (preIntegrated)
  {
    const int count = static_cast<int>(internals.Nodes.size() / 5);
    if (internals.NodesUploaded != internals.NodesVersion || internals.NodesLength != lengthScale)
    {
      // Extinctions per unit of lengthScale: the shader's lengths are in those units.
      internals.NodeValues.assign(4 * static_cast<size_t>(nodeCapacity), 0.0f);
      internals.NodeScalars4.assign(static_cast<size_t>(nodeCapacity), 0.0f);
      for (int k = 0; k < count; ++k)
      {
        const double* node = internals.Nodes.data() + 5 * k;
        internals.NodeScalars4[k] =
          static_cast<float>((node[0] - internals.NodeOffset) / internals.NodeScale);
        for (int c = 0; c < 3; ++c)
        {
          internals.NodeValues[4 * k + c] = static_cast<float>(node[1 + c]);
        }
        internals.NodeValues[4 * k + 3] = static_cast<float>(std::min(node[4] * lengthScale, 1e30));
      }
      internals.NodesUploaded = internals.NodesVersion;
      internals.NodesLength = lengthScale;
    }
    program->SetUniform4fv("nodeValues", nodeCapacity, internals.NodeValues.data());
    program->SetUniform4fv("nodeScalars", nodeCapacity / 4, internals.NodeScalars4.data());
    program->SetUniformi("nodeCount", count);
  }
  if (sampled)
  {
    program->SetUniformi("table1D", internals.Table1D->GetTextureUnit());
    program->SetUniformi("table2D", internals.Table2D->GetTextureUnit());
    const float scales[4] = { static_cast<float>(this->OpacityTableRange),
      static_cast<float>(tauScale), static_cast<float>(lengthScale), 0.0f };
    program->SetUniform4f("tableScales", scales);
    const float sizes[2] = { static_cast<float>(this->OpacityTableSize),
      static_cast<float>(size2) };
    program->SetUniform2f("tableSizes", sizes);
  }

  // The cells back to front.
  vtkMatrix4x4* model = volume->GetMatrix();
  this->VisibilitySort->SetInput(input);
  this->VisibilitySort->SetDirectionToBackToFront();
  this->VisibilitySort->SetModelTransform(model);
  this->VisibilitySort->SetCamera(renderer->GetActiveCamera());
  this->VisibilitySort->SetMaxCellsReturned(1000);
  this->VisibilitySort->InitTraversal();

  // Eye and clip coordinates of every point.
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> toEye, toClip, fromEye;
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), model, toEye);
  int width, height, left, bottom;
  renderer->GetTiledSizeAndOrigin(&width, &height, &left, &bottom);
  const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
  vtkMatrix4x4::Multiply4x4(
    camera->GetProjectionTransformMatrix(aspect, -1, 1), toEye, toClip);
  vtkMatrix4x4::Invert(toEye, fromEye);
  const bool parallel = camera->GetParallelProjection() != 0;
  double eye[3], direction[3];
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
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  internals.EyePoints.resize(3 * static_cast<size_t>(numberOfPoints));
  internals.ClipPoints.resize(4 * static_cast<size_t>(numberOfPoints));
  {
    const double* e = toEye->GetData();
    const double* m = toClip->GetData();
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      const double* p = internals.ModelPoints.data() + 3 * i;
      double* eo = internals.EyePoints.data() + 3 * i;
      double* co = internals.ClipPoints.data() + 4 * i;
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
  state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  const int stride = internals.Stride();
  const int opacityMethod = this->OpacityMethod;
  const float* colors = internals.Colors->GetPointer(0);
  const bool cellColors = this->UsingCellColors != 0;
  internals.Rendered = internals.Clipped = 0;

  // One tetrahedron's triangles (Shirley-Tuckman), appended to the vertex and index lists.
  std::vector<float>& vertices = internals.Vertices;
  std::vector<unsigned int>& indices = internals.Indices;
  // PRE_INTEGRATED: 2 + the piece of the table holding the lowest scalar of the tetrahedron
  // being drawn (the shader walks the table from there).
  int walk = 0;
  auto emitVertex = [&](const Corner& front, const Corner& back, const double color[3],
                      const double opacity[3]) {
    const size_t base = vertices.size();
    vertices.resize(base + stride);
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
    if (!perFragment)
    {
      for (int k = 0; k < 3; ++k)
      {
        v[4 + k] = static_cast<float>(color[k]);
        v[7 + k] = static_cast<float>(opacity[k]);
      }
      return;
    }
    // In units of the longest edge (lengthScale): eye coordinates over it, extinctions times
    // it, and the 1 / w times it, so that every attribute is of order one in float whatever
    // the scale of the grid (1e30 as well as 1e-30); the shader divides by 1 / w.
    const double wf = lengthScale / front.Clip[3], wb = lengthScale / back.Clip[3];
    if (preIntegrated)
    {
      // No colours: the front and back points, 1 / w, the scalars and the start piece.
      for (int k = 0; k < 3; ++k)
      {
        v[4 + k] = static_cast<float>(front.Eye[k] / lengthScale * wf);
        v[7 + k] = static_cast<float>(back.Eye[k] / lengthScale * wb);
      }
      v[10] = static_cast<float>(wf);
      v[11] = static_cast<float>(wb);
      v[12] = static_cast<float>(front.Scalar * wf);
      v[13] = static_cast<float>(back.Scalar * wb);
      v[14] = static_cast<float>(walk);
      return;
    }
    for (int k = 0; k < 3; ++k)
    {
      v[4 + k] = static_cast<float>(front.Color[k] * wf);
      v[8 + k] = static_cast<float>(back.Color[k] * wb);
      v[12 + k] = static_cast<float>(front.Eye[k] / lengthScale * wf);
      v[15 + k] = static_cast<float>(back.Eye[k] / lengthScale * wb);
    }
    v[7] = static_cast<float>(front.Tau * lengthScale * wf);
    v[11] = static_cast<float>(back.Tau * lengthScale * wb);
    v[18] = static_cast<float>(wf);
    v[19] = static_cast<float>(wb);
  };
  const nnsvolume::ThickColor thickMode = colorMethod == AVERAGE_COLOR
    ? nnsvolume::ThickColor::Average
    : (colorMethod == WILLIAMS_MAX_COLOR ? nnsvolume::ThickColor::WilliamsMax
                                         : nnsvolume::ThickColor::None);
  const bool linearOpacity = opacityMethod == LINEAR_OPACITY;
  // One tetrahedron in front of the near plane: the fan of Shirley and Tuckman's triangles
  // around the thick vertex.
  auto emitTetrahedron = [&](const Corner* const c[4], bool constantTau) {
    const nnsvolume::TetrahedronProjection projection = nnsvolume::ProjectTetrahedron(c);
    if (projection.Class == 0)
    {
      return; // seen edge-on: no area
    }
    double thickColor[3] = { 0, 0, 0 }, thickOpacity[3];
    nnsvolume::ThickVertexValues(
      projection, thickMode, linearOpacity, constantTau, thickColor, thickOpacity);
    const unsigned int base = static_cast<unsigned int>(vertices.size() / stride);
    emitVertex(projection.Front, projection.Back, thickColor, thickOpacity);
    for (int i = 0; i < projection.ThinCount; ++i)
    {
      const Corner& v = *c[projection.Thin[i]];
      const double opacity[3] = { linearOpacity ? 0.0 : v.Tau, 0.0,
        !linearOpacity && constantTau ? 1.0 : 0.0 };
      emitVertex(v, v, v.Color, opacity);
    }
    for (int i = 0; i < projection.ThinCount; ++i)
    {
      indices.push_back(base);
      indices.push_back(base + 1 + i);
      indices.push_back(base + 1 + (i + 1) % projection.ThinCount);
    }
    ++internals.Rendered;
  };

  // A tetrahedron crossing the near plane is drawn as its pieces in front of it.
  std::vector<Corner> cutCorners;
  std::vector<std::array<int, 4>> cutPieces;
  auto drawTetrahedron = [&](const Corner* const c[4]) {
    if (preIntegrated)
    {
      if (!(std::isfinite(c[0]->Scalar) && std::isfinite(c[1]->Scalar) &&
            std::isfinite(c[2]->Scalar) && std::isfinite(c[3]->Scalar)))
      {
        return; // no scalar to integrate through
      }
      const double low =
        std::min(std::min(c[0]->Scalar, c[1]->Scalar), std::min(c[2]->Scalar, c[3]->Scalar));
      walk = 2 + static_cast<int>(std::upper_bound(internals.NodeScalars.begin(),
                   internals.NodeScalars.end(), low) - internals.NodeScalars.begin()) - 1;
    }
    const bool constantTau =
      c[0]->Tau == c[1]->Tau && c[0]->Tau == c[2]->Tau && c[0]->Tau == c[3]->Tau;
    const int inside = nnsvolume::ClipToNearPlane(c, parallel, cutCorners, cutPieces);
    if (inside == 4)
    {
      emitTetrahedron(c, constantTau);
      return;
    }
    internals.Clipped += inside > 0 ? 1 : 0;
    for (const auto& p : cutPieces)
    {
      const Corner* piece[4] = { &cutCorners[p[0]], &cutCorners[p[1]], &cutCorners[p[2]],
        &cutCorners[p[3]] };
      emitTetrahedron(piece, constantTau);
    }
  };

  auto flush = [&]() {
    if (indices.empty())
    {
      vertices.clear();
      return;
    }
    this->VBO->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer);
    this->VBO->Bind();
    this->Tris.VAO->Bind();
    if (this->Tris.ShaderSourceTime > this->Tris.AttributeUpdateTime)
    {
      const int bytes = static_cast<int>(stride * sizeof(float));
      struct Attribute
      {
        const char* Name;
        int Offset, Components;
      };
      const std::vector<Attribute> attributes = preIntegrated
        ? std::vector<Attribute>{ { "vertexClip", 0, 4 }, { "vertexFrontEye", 4, 3 },
            { "vertexBackEye", 7, 3 }, { "vertexInverseW", 10, 2 }, { "vertexScalars", 12, 3 } }
        : perFragment
        ? std::vector<Attribute>{ { "vertexClip", 0, 4 }, { "vertexFront", 4, 4 },
            { "vertexBack", 8, 4 }, { "vertexFrontEye", 12, 3 }, { "vertexBackEye", 15, 3 },
            { "vertexInverseW", 18, 2 } }
        : std::vector<Attribute>{ { "vertexClip", 0, 4 }, { "vertexColor", 4, 3 },
            { "vertexOpacity", 7, 3 } };
      for (const Attribute& a : attributes)
      {
        if (!this->Tris.VAO->AddAttributeArray(program, this->VBO, a.Name,
              static_cast<int>(a.Offset * sizeof(float)), bytes, VTK_FLOAT, a.Components, false))
        {
          vtkErrorMacro(<< "Error setting '" << a.Name << "' in the shader's vertex array.");
        }
      }
      this->Tris.AttributeUpdateTime.Modified();
    }
    this->Tris.IBO->Upload(indices, vtkOpenGLBufferObject::ElementArrayBuffer);
    this->Tris.IBO->IndexCount = indices.size();
    this->Tris.IBO->Bind();
    glDrawRangeElements(GL_TRIANGLES, 0, static_cast<GLuint>(vertices.size() / stride - 1),
      static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
    this->Tris.IBO->Release();
    this->Tris.VAO->Release();
    this->VBO->Release();
    vertices.clear();
    indices.clear();
  };

  std::vector<vtkIdType> pieces;
  auto nnsSort = vtkNNSVisibilitySort::SafeDownCast(this->VisibilitySort);
  Corner corners[4];
  const vtkIdType totalCells = input->GetNumberOfCells();
  vtkIdType cellsDone = 0;
  double nextProgress = 0;
  for (vtkIdTypeArray* ids = this->VisibilitySort->GetNextCells(); ids;
       ids = this->VisibilitySort->GetNextCells())
  {
    if (window->CheckAbortStatus())
    {
      break;
    }
    const double progress = static_cast<double>(cellsDone) / std::max<vtkIdType>(totalCells, 1);
    if (progress >= nextProgress)
    {
      this->ReportProgress(progress, window);
      nextProgress += 0.1;
    }
    const vtkIdType count = ids->GetNumberOfTuples();
    // The NNS sort orders cells it cannot take whole by their tetrahedra, one at a time.
    vtkIdTypeArray* cellPieces = nnsSort ? nnsSort->GetLastCellPieces() : nullptr;
    for (vtkIdType n = 0; n < count; ++n)
    {
      const vtkIdType cell = ids->GetValue(n);
      internals.Tetrahedra.OrderPiece(cell, cellPieces ? cellPieces->GetValue(n) : -1,
        internals.ModelPoints.data(), parallel, eye, direction, pieces);
      for (vtkIdType t : pieces)
      {
        const auto& tet = internals.Tetrahedra.Tetrahedron(t);
        const Corner* c[4];
        for (int i = 0; i < 4; ++i)
        {
          Corner& k = corners[i];
          const vtkIdType p = tet[i];
          const vtkIdType colorIndex = cellColors ? cell : p;
          std::copy_n(internals.EyePoints.data() + 3 * p, 3, k.Eye);
          std::copy_n(internals.ClipPoints.data() + 4 * p, 4, k.Clip);
          for (int j = 0; j < 3; ++j)
          {
            k.Color[j] = colors[4 * colorIndex + j];
          }
          k.Tau = internals.Tau[colorIndex];
          k.Scalar = preIntegrated ? internals.Scalars[p] : 0.0;
          c[i] = &k;
        }
        drawTetrahedron(c);
      }
    }
    cellsDone += count;
    flush();
  }
  flush();

  internals.Table1D->Deactivate();
  internals.Table2D->Deactivate();

  if (framebuffer)
  {
    framebuffer->Bind(vtkOpenGLFramebufferObject::GetReadMode());
    state->PopDrawFramebufferBinding();
    state->vtkglBlitFramebuffer(0, 0, this->CurrentFBOWidth, this->CurrentFBOHeight, 0, 0,
      this->CurrentFBOWidth, this->CurrentFBOHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state->PopReadFramebufferBinding();
  }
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
