// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "vtkNNSCellChecks.h" // For ModelPoints
#include "vtkNNSCellTetrahedra.h"
#include "vtkNNSCurvedCells.h"
#include "vtkNNSFanBuilder.h"
#include "vtkNNSOpacityTable.h"
#include "vtkNNSPreIntegrationTable.h"
#include "vtkNNSScalarColors.h"
#include "vtkNNSSegmentTable.h"
#include "vtkNNSViewPoints.h"
#include "vtkNNSVisibilitySort.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkIdTypeArray.h"
#include "vtkLogger.h"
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
#include <string>
#include <vector>

namespace
{
// The GL state the tetrahedra are drawn in: depth tested against the opaque geometry, not
// written; both faces; blended.  Whatever the caller had is put back when this goes out of
// scope.
struct DrawState
{
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable CullFace;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;

  explicit DrawState(vtkOpenGLState* state)
    : DepthMask(state)
    , DepthTest(state, GL_DEPTH_TEST)
    , CullFace(state, GL_CULL_FACE)
    , Blend(state, GL_BLEND)
    , BlendFunc(state)
  {
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(
      GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
};
}

//------------------------------------------------------------------------------
// The mapper's state between renders: the split of the input, its colours and the node
// table (nnsvolume's GL-free classes), and the GL part: the opacity tables' textures, the
// program's key and the fans' buffers (the superclass's VBO and Tris).
struct vtkNNSProjectedTetrahedraMapper::vtkInternals
{
  // The input's curved cells subdivided, when it has any: the grid drawn instead of it.
  nnsvolume::CurvedCells Curved;
  bool DrawsCurved() const { return this->Curved.GetNumberOfCurvedCells() > 0; }
  nnsvolume::CellTetrahedra Tetrahedra;
  // The input's points, 3 doubles each (read in place or copied: ModelPoints).
  nnsvolume::ModelPoints Points;
  const double* ModelPoints = nullptr;
  vtkIdType NumberOfPoints = 0;
  double LastSplitTime = 0;
  nnsvolume::ScalarColors Colors;
  nnsvolume::PreIntegrationTable Nodes; // PRE_INTEGRATED_COLOR
  nnsvolume::SegmentTable Segments;     // and its tables, as textures:
  vtkNew<vtkTextureObject> SegmentColors;
  vtkNew<vtkTextureObject> SegmentDepths;
  nnsvolume::ViewPoints View;
  nnsvolume::FanBuilder Fans;

  // TEXTURE_OPACITY's table and its texture (bound for every method).
  nnsvolume::OpacityTable Opacity;
  vtkNew<vtkTextureObject> OpacityTexture;

  int ColorMethod = WILLIAMS_MAX_COLOR; // the one drawn: PRE_INTEGRATED may fall back
  int ProgramKey = -1;
  bool WarnedFallback = false; // cell scalars or direct colours with PRE_INTEGRATED_COLOR
  bool WarnedNoCells = false;
  vtkUnstructuredGridBase* AnalyzedInput = nullptr; // compared only, never dereferenced

  bool HasTetrahedra(vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input);
  vtkUnstructuredGridBase* Drawn(vtkUnstructuredGridBase* input) const
  {
    return this->DrawsCurved() ? static_cast<vtkUnstructuredGridBase*>(this->Curved.GetOutput())
                               : input;
  }
  bool SubdivideCurvedCells(vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input);
  bool MapScalars(vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input,
    vtkVolumeProperty* property);
  void ChooseColorMethod(vtkNNSProjectedTetrahedraMapper* self, vtkDataArray* mapped,
    vtkVolumeProperty* property, double unit);

  vtkShaderProgram* ReadyProgram(
    vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window, int colorMethod);
  void BindTables(vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window,
    vtkShaderProgram* program, int colorMethod, double lengthScale);
  void UpdateOpacityTable(vtkOpenGLRenderWindow* window, int size, double range);
  void SetTableUniforms(vtkShaderProgram* program, double range);
  void BindSegmentTables(
    vtkOpenGLRenderWindow* window, vtkShaderProgram* program, double lengthScale);
  void DeactivateTables();

  void TransformPoints(vtkRenderer* renderer, vtkMatrix4x4* model);
  void BeginFans(vtkNNSProjectedTetrahedraMapper* self, vtkRenderer* renderer, int colorMethod,
    double lengthScale);
  void DrawSortedCells(vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window,
    vtkShaderProgram* program);
  void Draw(vtkNNSProjectedTetrahedraMapper* self, vtkShaderProgram* program);

  bool BeginFramebuffer(vtkNNSProjectedTetrahedraMapper* self, vtkRenderer* renderer,
    vtkOpenGLRenderWindow* window, vtkOpenGLFramebufferObject*& framebuffer);
  void EndFramebuffer(vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window,
    vtkOpenGLFramebufferObject* framebuffer);

  // The grid's longest edge (1 for none): the scale of lengths in the shaders.
  double LengthScale() const
  {
    return this->Tetrahedra.GetMaximumEdgeLength() > 0 ? this->Tetrahedra.GetMaximumEdgeLength()
                                                       : 1.0;
  }
};

//------------------------------------------------------------------------------
// False (reported once per input) when the input has no tetrahedra to draw.
bool vtkNNSProjectedTetrahedraMapper::vtkInternals::HasTetrahedra(
  vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input)
{
  if (this->Tetrahedra.GetNumberOfTetrahedra() > 0)
  {
    return true;
  }
  if (!this->WarnedNoCells)
  {
    if (input->GetNumberOfCells() == 0)
    {
      vtkErrorWithObjectMacro(self, << "The input has no cells to render.");
    }
    else
    {
      std::string reason = this->DrawsCurved() ? this->Curved.GetSkipReason() : std::string();
      if (!this->Tetrahedra.GetSkipReason().empty())
      {
        reason += (reason.empty() ? "" : ", ") + this->Tetrahedra.GetSkipReason();
      }
      vtkErrorWithObjectMacro(self, << "The input has no 3-D cells to render: all its "
                                    << input->GetNumberOfCells() << " cells are left out ("
                                    << reason << ").");
    }
    this->WarnedNoCells = true;
  }
  return false;
}

//------------------------------------------------------------------------------
// Colours and extinctions per point or cell, in floating point (ScalarColors), and the color
// method drawn; false: no scalars to render.
bool vtkNNSProjectedTetrahedraMapper::vtkInternals::MapScalars(
  vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input,
  vtkVolumeProperty* property)
{
  vtkDataArray* scalars =
    this->Colors.Find(self, self->MTime, input, property, self->UsingCellColors);
  if (!scalars)
  {
    return false;
  }
  vtkSmartPointer<vtkDataArray> mapped = scalars;
  if (self->VectorMode != FIRST_COMPONENT && scalars->GetNumberOfComponents() > 1 &&
    property->GetIndependentComponents())
  {
    mapped = nnsvolume::ScalarColors::SingleComponent(
      scalars, self->VectorMode == MAGNITUDE, self->VectorComponent);
  }
  const double unit =
    property->GetScalarOpacityUnitDistance() > 0 ? property->GetScalarOpacityUnitDistance() : 1.0;
  const vtkIdType nonFinite = this->Colors.Map(scalars, mapped, property, unit);
  if (nonFinite > 0)
  {
    vtkWarningWithObjectMacro(self, << nonFinite << " of " << this->Colors.GetNumberOfColors()
                                    << (self->UsingCellColors ? " cells" : " points")
                                    << " have NaN or infinite scalars: drawn transparent there.");
  }
  this->ChooseColorMethod(self, mapped, property, unit);
  return true;
}

//------------------------------------------------------------------------------
// The color method drawn: PRE_INTEGRATED_COLOR falls back where there is nothing to
// pre-integrate.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::ChooseColorMethod(
  vtkNNSProjectedTetrahedraMapper* self, vtkDataArray* mapped, vtkVolumeProperty* property,
  double unit)
{
  this->ColorMethod = self->ColorMethod;
  if (self->ColorMethod != PRE_INTEGRATED_COLOR)
  {
    return;
  }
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
    return;
  }
  this->WarnedFallback = false;
  // Warned once per table: the same table again (the data or the mapper changed, not the
  // functions) keeps the warning given.
  if (this->Nodes.Build(mapped, property, unit) && this->Nodes.IsTruncated())
  {
    const std::vector<double>& nodes = this->Nodes.GetNodes();
    vtkWarningWithObjectMacro(
      self, << "PRE_INTEGRATED_COLOR: the transfer functions have more than "
            << nnsvolume::PreIntegrationTable::MaximumNodes << " nodes; above the scalar "
            << nodes[nodes.size() - 5] << " they are drawn as constant.");
  }
}

//------------------------------------------------------------------------------
// The program of the methods (shaders from Rendering/glsl/), built when they change.
vtkShaderProgram* vtkNNSProjectedTetrahedraMapper::vtkInternals::ReadyProgram(
  vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window, int colorMethod)
{
  const bool perFragment = colorMethod >= PER_FRAGMENT_COLOR;
  const bool preIntegrated = colorMethod == PRE_INTEGRATED_COLOR;
  const int key = 4 * self->OpacityMethod + colorMethod;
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
      vs, "//VTK::Scalars::Dec", "in vec2 vertexScalars;\nout vec2 fScalars;");
    vtkShaderProgram::Substitute(vs, "//VTK::Scalars::Impl", "fScalars = vertexScalars;");
  }
  vtkShaderProgram::Substitute(
    fs, "//VTK::Defines::Dec", "#define NNS_OPACITY " + std::to_string(self->OpacityMethod));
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
// The opacity table, covering every optical depth (entry t at u = R t / (1 - t)), bound,
// and the segment tables (PRE_INTEGRATED); the tables' uniforms set.  The opacity
// table is bound for every method: without textures bound while drawing into the
// floating-point framebuffer, Mesa's llvmpipe draws nothing (VTK 9.2 / Mesa 22.3); binding
// it costs nothing.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::BindTables(
  vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window, vtkShaderProgram* program,
  int colorMethod, double lengthScale)
{
  const bool perFragment = colorMethod >= PER_FRAGMENT_COLOR;
  const bool sampled = self->OpacityMethod == TEXTURE_OPACITY && !perFragment;
  this->UpdateOpacityTable(window, self->OpacityTableSize, self->OpacityTableRange);
  this->OpacityTexture->Activate();
  if (colorMethod == PRE_INTEGRATED_COLOR)
  {
    this->BindSegmentTables(window, program, lengthScale);
  }
  if (sampled)
  {
    this->SetTableUniforms(program, self->OpacityTableRange);
  }
}

//------------------------------------------------------------------------------
// The opacity table (OpacityTable) as a texture, uploaded when its size or range changes.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::UpdateOpacityTable(
  vtkOpenGLRenderWindow* window, int size, double range)
{
  if (!this->Opacity.Update(size, range))
  {
    return;
  }
  vtkTextureObject* texture = this->OpacityTexture;
  texture->SetContext(window);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  // Nearest entries: bilinear filtering costs llvmpipe more than the whole exponential.
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  // Create2DFromRaw takes a non-const pointer but only reads.
  texture->Create2DFromRaw(
    size, 1, 1, VTK_FLOAT, const_cast<float*>(this->Opacity.GetTable().data()));
}

//------------------------------------------------------------------------------
// TEXTURE_OPACITY's table, its range and size, for the paper's fragment shader.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::SetTableUniforms(
  vtkShaderProgram* program, double range)
{
  program->SetUniformi("table1D", this->OpacityTexture->GetTextureUnit());
  program->SetUniformf("tableRange", static_cast<float>(range));
  program->SetUniformf("tableSize", static_cast<float>(this->Opacity.GetSize()));
}

//------------------------------------------------------------------------------
// PRE_INTEGRATED_COLOR's tables (SegmentTable) as textures, uploaded when they are built again:
// the colours filtered bilinearly within a kappa layer, the optical depths read entry by
// entry (the shader interpolates them itself, in two floats).
void vtkNNSProjectedTetrahedraMapper::vtkInternals::BindSegmentTables(
  vtkOpenGLRenderWindow* window, vtkShaderProgram* program, double lengthScale)
{
  using Table = nnsvolume::SegmentTable;
  const bool built = this->Segments.Update(this->Nodes, lengthScale);
  if (built)
  {
    vtkLogF(TRACE, "pre-integration tables of %zu nodes built in %.4f s",
      this->Nodes.GetNumberOfNodes(), this->Segments.GetBuildTime());
  }
  if (built || this->SegmentColors->GetContext() != window || !this->SegmentColors->GetHandle())
  {
    for (vtkTextureObject* texture : { this->SegmentColors.Get(), this->SegmentDepths.Get() })
    {
      texture->SetContext(window);
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
    }
    this->SegmentColors->SetMinificationFilter(vtkTextureObject::Linear);
    this->SegmentColors->SetMagnificationFilter(vtkTextureObject::Linear);
    this->SegmentDepths->SetMinificationFilter(vtkTextureObject::Nearest);
    this->SegmentDepths->SetMagnificationFilter(vtkTextureObject::Nearest);
    // Create*FromRaw take a non-const pointer but only read.
    this->SegmentColors->Create2DFromRaw(Table::ColorWidth, Table::ColorHeight, 4, VTK_FLOAT,
      const_cast<float*>(this->Segments.GetColors().data()));
    this->SegmentDepths->Create2DFromRaw(
      Table::DepthSamples, 1, 4, VTK_FLOAT, const_cast<float*>(this->Segments.GetDepths().data()));
  }
  this->SegmentColors->Activate();
  this->SegmentDepths->Activate();
  program->SetUniformi("segmentColors", this->SegmentColors->GetTextureUnit());
  program->SetUniformi("segmentDepths", this->SegmentDepths->GetTextureUnit());
  const float sizes[4] = { static_cast<float>(Table::ScalarSamples),
    static_cast<float>(Table::KappaSamples), static_cast<float>(Table::TileColumns),
    static_cast<float>(Table::DepthSamples) };
  program->SetUniform4f("segmentSizes", sizes);
  const float kappa[2] = { static_cast<float>(this->Segments.GetLogKappaMin()),
    static_cast<float>(1.0 / (this->Segments.GetLogKappaMax() - this->Segments.GetLogKappaMin())) };
  program->SetUniform2f("segmentKappa", kappa);
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::vtkInternals::DeactivateTables()
{
  this->OpacityTexture->Deactivate();
  if (this->SegmentColors->GetHandle())
  {
    this->SegmentColors->Deactivate();
    this->SegmentDepths->Deactivate();
  }
}

//------------------------------------------------------------------------------
// Eye and clip coordinates of every point at the renderer's aspect ratio (ViewPoints).
void vtkNNSProjectedTetrahedraMapper::vtkInternals::TransformPoints(
  vtkRenderer* renderer, vtkMatrix4x4* model)
{
  int width, height, left, bottom;
  renderer->GetTiledSizeAndOrigin(&width, &height, &left, &bottom);
  const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
  this->View.Transform(
    renderer->GetActiveCamera(), aspect, model, this->ModelPoints, this->NumberOfPoints);
}

//------------------------------------------------------------------------------
// The fan builder started for this frame's methods and points.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::BeginFans(
  vtkNNSProjectedTetrahedraMapper* self, vtkRenderer* renderer, int colorMethod, double lengthScale)
{
  nnsvolume::FanSettings fan;
  fan.Layout.PerFragment = colorMethod >= PER_FRAGMENT_COLOR;
  fan.Layout.PreIntegrated = colorMethod == PRE_INTEGRATED_COLOR;
  fan.Layout.LengthScale = lengthScale;
  fan.Thick = colorMethod == AVERAGE_COLOR
    ? nnsvolume::ThickColor::Average
    : (colorMethod == WILLIAMS_MAX_COLOR ? nnsvolume::ThickColor::WilliamsMax
                                         : nnsvolume::ThickColor::None);
  fan.LinearOpacity = self->OpacityMethod == LINEAR_OPACITY;
  fan.Parallel = renderer->GetActiveCamera()->GetParallelProjection() != 0;
  fan.CellColors = self->UsingCellColors != 0;
  nnsvolume::FanInputs inputs;
  inputs.EyePoints = this->View.GetEyePoints();
  inputs.ClipPoints = this->View.GetClipPoints();
  inputs.Colors = this->Colors.GetColors();
  inputs.Tau = this->Colors.GetTau().data();
  inputs.Scalars = this->Nodes.GetScalars().data();
  this->Fans.Begin(fan, inputs);
}

//------------------------------------------------------------------------------
// The cells in the visibility sort's order, back to front, drawn a batch at a time.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::DrawSortedCells(
  vtkNNSProjectedTetrahedraMapper* self, vtkOpenGLRenderWindow* window, vtkShaderProgram* program)
{
  std::vector<vtkIdType> pieces;
  auto nnsSort = vtkNNSVisibilitySort::SafeDownCast(self->VisibilitySort);
  const bool parallel = this->Fans.GetSettings().Parallel;
  const double* eye = this->View.GetEye();
  const double* direction = this->View.GetDirection();
  const vtkIdType totalCells = this->Drawn(self->GetInput())->GetNumberOfCells();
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
        this->ModelPoints, parallel, eye, direction, pieces);
      for (vtkIdType t : pieces)
      {
        this->Fans.AppendTetrahedron(cell, this->Tetrahedra.Tetrahedron(t));
      }
    }
    cellsDone += count;
    this->Draw(self, program);
  }
  this->Draw(self, program);
}

//------------------------------------------------------------------------------
// The triangles gathered so far, drawn and emptied.
void vtkNNSProjectedTetrahedraMapper::vtkInternals::Draw(
  vtkNNSProjectedTetrahedraMapper* self, vtkShaderProgram* program)
{
  const std::vector<unsigned int>& indices = this->Fans.GetIndices();
  if (indices.empty())
  {
    this->Fans.Clear();
    return;
  }
  self->VBO->Upload(this->Fans.GetVertices(), vtkOpenGLBufferObject::ArrayBuffer);
  self->VBO->Bind();
  self->Tris.VAO->Bind();
  if (self->Tris.ShaderSourceTime > self->Tris.AttributeUpdateTime)
  {
    const nnsvolume::VertexLayout& layout = this->Fans.GetSettings().Layout;
    const int bytes = static_cast<int>(layout.Stride() * sizeof(float));
    for (const nnsvolume::VertexAttribute& a : nnsvolume::FanBuilder::Attributes(layout))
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
  self->Tris.IBO->Upload(indices, vtkOpenGLBufferObject::ElementArrayBuffer);
  self->Tris.IBO->IndexCount = indices.size();
  self->Tris.IBO->Bind();
  const auto last = static_cast<GLuint>(this->Fans.GetNumberOfVertices() - 1);
  glDrawRangeElements(
    GL_TRIANGLES, 0, last, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  self->Tris.IBO->Release();
  self->Tris.VAO->Release();
  self->VBO->Release();
  this->Fans.Clear();
}

//------------------------------------------------------------------------------
// Draw into the floating-point framebuffer when it can, over a copy of the scene so far.
// Not in a multisampled window: there the multisampled float framebuffer comes out about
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
  static const char* const names[] = { "LINEAR_OPACITY", "TEXTURE_OPACITY", "EXACT_OPACITY" };
  return names[std::min(std::max(this->OpacityMethod, 0), 2)];
}

//------------------------------------------------------------------------------
const char* vtkNNSProjectedTetrahedraMapper::GetColorMethodAsString()
{
  static const char* const names[] = { "AVERAGE_COLOR", "WILLIAMS_MAX_COLOR", "PER_FRAGMENT_COLOR",
    "PRE_INTEGRATED_COLOR" };
  return names[std::min(std::max(this->ColorMethod, 0), 3)];
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSProjectedTetrahedraMapper::GetNumberOfRenderedTetrahedra() const
{
  return this->Internals->Fans.GetNumberOfRendered();
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSProjectedTetrahedraMapper::GetNumberOfClippedTetrahedra() const
{
  return this->Internals->Fans.GetNumberOfClipped();
}

//------------------------------------------------------------------------------
double vtkNNSProjectedTetrahedraMapper::GetLastPreIntegrationTime() const
{
  return this->Internals->Segments.GetBuildTime();
}

//------------------------------------------------------------------------------
double vtkNNSProjectedTetrahedraMapper::GetLastSubdivisionTime() const
{
  return this->Internals->DrawsCurved() ? this->Internals->Curved.GetBuildTime() : 0.0;
}

//------------------------------------------------------------------------------
vtkIdType vtkNNSProjectedTetrahedraMapper::GetNumberOfCurvedPieces() const
{
  return this->Internals->DrawsCurved() ? this->Internals->Curved.GetNumberOfPieces() : 0;
}

//------------------------------------------------------------------------------
double vtkNNSProjectedTetrahedraMapper::GetLastSplitTime() const
{
  return this->Internals->LastSplitTime;
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Internals)
  {
    this->Internals->OpacityTexture->ReleaseGraphicsResources(window);
    this->Internals->SegmentColors->ReleaseGraphicsResources(window);
    this->Internals->SegmentDepths->ReleaseGraphicsResources(window);
    this->Internals->Opacity.Invalidate();
    this->Internals->ProgramKey = -1;
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
// Subdivide the input's curved cells (vtkNNSCurvedCells.h) when the input, the tolerance or
// the scalars that bound the field error changed; true when it did.
bool vtkNNSProjectedTetrahedraMapper::vtkInternals::SubdivideCurvedCells(
  vtkNNSProjectedTetrahedraMapper* self, vtkUnstructuredGridBase* input)
{
  int cellFlag = 0;
  vtkDataArray* scalars = input ? vtkAbstractMapper::GetScalars(input, self->ScalarMode,
                                    self->ArrayAccessMode, self->ArrayId, self->ArrayName, cellFlag)
                                : nullptr;
  scalars = cellFlag == 0 ? scalars : nullptr; // cell scalars are constant in a cell
  const int component = self->VectorMode == MAGNITUDE ? -1
    : self->VectorMode == COMPONENT && scalars
    ? std::min(self->VectorComponent, scalars->GetNumberOfComponents() - 1)
    : 0;
  if (!this->Curved.Update(input, scalars, component, self->CurvedTolerance))
  {
    return false;
  }
  if (!this->Curved.GetWarning().empty())
  {
    vtkWarningWithObjectMacro(self, << this->Curved.GetWarning());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkNNSProjectedTetrahedraMapper::AnalyzeInput()
{
  vtkInternals& internals = *this->Internals;
  vtkUnstructuredGridBase* given = this->GetInput();
  // The split depends on the input alone, and the subdivision of curved cells on the
  // tolerance and the scalars too: changing a method does not redo them.
  const bool subdivided = internals.SubdivideCurvedCells(this, given);
  if (!given ||
    (!subdivided && internals.AnalyzedInput == given &&
      this->InputAnalyzedTime > given->GetMTime()))
  {
    return;
  }
  vtkUnstructuredGridBase* input = internals.Drawn(given);
  // With the NNS sort, its checks of the cells serve the split too (they are the same).
  auto* nnsSort = vtkNNSVisibilitySort::SafeDownCast(this->VisibilitySort);
  const unsigned char* defects = nnsSort ? nnsSort->GetCellDefects(input) : nullptr;
  const double start = vtkTimerLog::GetUniversalTime();
  internals.Tetrahedra.Build(input, defects);
  internals.LastSplitTime = vtkTimerLog::GetUniversalTime() - start;
  vtkLogF(TRACE, "vtkNNSProjectedTetrahedraMapper: %lld cells split into %lld tetrahedra in %.6f s",
    static_cast<long long>(input->GetNumberOfCells()),
    static_cast<long long>(internals.Tetrahedra.GetNumberOfTetrahedra()), internals.LastSplitTime);
  internals.NumberOfPoints = input->GetNumberOfPoints();
  internals.ModelPoints = internals.Points.Read(input);
  internals.WarnedNoCells = false;
  internals.AnalyzedInput = given;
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
  if (!this->Internals->HasTetrahedra(this, input))
  {
    return;
  }
  input = this->Internals->Drawn(input);

  // Colours and extinctions, in floating point, when the data or the transfer functions
  // change.
  if (this->ColorsMappedTime < this->MTime || this->ColorsMappedTime < input->GetMTime() ||
    this->LastProperty != property || this->ColorsMappedTime < property->GetMTime())
  {
    if (!this->Internals->MapScalars(this, input, property))
    {
      return;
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
  vtkOpenGLClearErrorMacro();

  vtkOpenGLFramebufferObject* framebuffer = nullptr;
  if (!internals.BeginFramebuffer(this, renderer, window, framebuffer))
  {
    return;
  }

  // The shader program of the methods, and the tables it reads.
  const int colorMethod = internals.ColorMethod;
  vtkShaderProgram* program = internals.ReadyProgram(this, window, colorMethod);
  if (!program)
  {
    vtkErrorMacro(<< "The projected-tetrahedra shaders did not compile.");
    if (framebuffer)
    {
      window->GetState()->PopFramebufferBindings();
    }
    return;
  }
  const double lengthScale = internals.LengthScale();
  internals.BindTables(this, window, program, colorMethod, lengthScale);

  // The cells back to front; eye and clip coordinates of every point.
  vtkMatrix4x4* model = volume->GetMatrix();
  this->VisibilitySort->SetInput(internals.Drawn(this->GetInput()));
  this->VisibilitySort->SetDirectionToBackToFront();
  this->VisibilitySort->SetModelTransform(model);
  this->VisibilitySort->SetCamera(renderer->GetActiveCamera());
  this->VisibilitySort->SetMaxCellsReturned(1000);
  this->VisibilitySort->InitTraversal();
  internals.TransformPoints(renderer, model);

  const DrawState drawState(window->GetState());
  internals.BeginFans(this, renderer, colorMethod, lengthScale);
  internals.DrawSortedCells(this, window, program);
  internals.DeactivateTables();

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
  os << indent << "CurvedTolerance: " << this->CurvedTolerance << "\n";
  os << indent << "NumberOfCurvedPieces: " << this->GetNumberOfCurvedPieces() << "\n";
  os << indent << "LastSubdivisionTime: " << this->GetLastSubdivisionTime() << "\n";
  os << indent << "NumberOfRenderedTetrahedra: " << this->GetNumberOfRenderedTetrahedra() << "\n";
  os << indent << "NumberOfClippedTetrahedra: " << this->GetNumberOfClippedTetrahedra() << "\n";
  os << indent << "LastSplitTime: " << this->GetLastSplitTime() << "\n";
  os << indent << "LastPreIntegrationTime: " << this->GetLastPreIntegrationTime() << "\n";
}
