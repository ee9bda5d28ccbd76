// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSFanBuilder.h"

#include <algorithm>
#include <cmath>

namespace nnsvolume
{

//------------------------------------------------------------------------------
std::vector<VertexAttribute> FanBuilder::Attributes(const VertexLayout& layout)
{
  if (layout.PreIntegrated)
  {
    return { { "vertexClip", 0, 4 }, { "vertexFrontEye", 4, 3 }, { "vertexBackEye", 7, 3 },
      { "vertexInverseW", 10, 2 }, { "vertexScalars", 12, 2 } };
  }
  if (layout.PerFragment)
  {
    return { { "vertexClip", 0, 4 }, { "vertexFront", 4, 4 }, { "vertexBack", 8, 4 },
      { "vertexFrontEye", 12, 3 }, { "vertexBackEye", 15, 3 }, { "vertexInverseW", 18, 2 } };
  }
  return { { "vertexClip", 0, 4 }, { "vertexColor", 4, 3 }, { "vertexOpacity", 7, 2 } };
}

//------------------------------------------------------------------------------
void FanBuilder::Begin(const FanSettings& settings, const FanInputs& inputs)
{
  this->Settings = settings;
  this->Inputs = inputs;
  this->Clear();
  this->Rendered = this->Clipped = 0;
}

//------------------------------------------------------------------------------
void FanBuilder::Clear()
{
  this->Vertices.clear();
  this->Indices.clear();
}

//------------------------------------------------------------------------------
// One vertex of a tetrahedron's fan: a thin vertex (front = back) or the thick one.
void FanBuilder::AppendVertex(const ProjectedCorner& front, const ProjectedCorner& back,
  const double color[3], const double opacity[2])
{
  const VertexLayout& layout = this->Settings.Layout;
  const size_t base = this->Vertices.size();
  this->Vertices.resize(base + layout.Stride());
  float* v = this->Vertices.data() + base;
  // Normalised device coordinates with w = 1: every varying is then interpolated linearly
  // in screen space, also where OpenGL clips a triangle to the viewport (Mesa's clipper
  // gets noperspective varyings wrong there); the per-fragment method divides by the
  // interpolated 1 / w itself.
  const double inverse = 1.0 / front.Clip[3];
  v[0] = static_cast<float>(front.Clip[0] * inverse);
  v[1] = static_cast<float>(front.Clip[1] * inverse);
  v[2] = static_cast<float>(front.Clip[2] * inverse);
  v[3] = 1.0f;
  if (layout.PerFragment)
  {
    this->AppendPerFragment(v, front, back);
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    v[4 + k] = static_cast<float>(color[k]);
  }
  v[7] = static_cast<float>(opacity[0]);
  v[8] = static_cast<float>(opacity[1]);
}

//------------------------------------------------------------------------------
// The per-fragment methods' attributes of vertex v past its position.
void FanBuilder::AppendPerFragment(
  float* v, const ProjectedCorner& front, const ProjectedCorner& back) const
{
  const VertexLayout& layout = this->Settings.Layout;
  // In units of the longest edge (LengthScale): eye coordinates over it, extinctions times
  // it, and the 1 / w times it, so that every attribute is of order one in float whatever
  // the scale of the grid (1e30 as well as 1e-30); the shader divides by 1 / w.
  const double wf = layout.LengthScale / front.Clip[3], wb = layout.LengthScale / back.Clip[3];
  if (layout.PreIntegrated)
  {
    // No colours: the front and back points, 1 / w and the scalars.
    for (int k = 0; k < 3; ++k)
    {
      v[4 + k] = static_cast<float>(front.Eye[k] / layout.LengthScale * wf);
      v[7 + k] = static_cast<float>(back.Eye[k] / layout.LengthScale * wb);
    }
    v[10] = static_cast<float>(wf);
    v[11] = static_cast<float>(wb);
    v[12] = static_cast<float>(front.Scalar * wf);
    v[13] = static_cast<float>(back.Scalar * wb);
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

//------------------------------------------------------------------------------
// One tetrahedron in front of the near plane: the fan of Shirley and Tuckman's triangles
// around the thick vertex, appended to the vertex and index lists.
void FanBuilder::AppendFan(const ProjectedCorner* const c[4])
{
  const FanSettings& fan = this->Settings;
  const TetrahedronProjection projection = ProjectTetrahedron(c);
  if (projection.Class == 0)
  {
    return; // seen edge-on: no area
  }
  double thickColor[3] = { 0, 0, 0 }, thickOpacity[2];
  ThickVertexValues(projection, fan.Thick, fan.LinearOpacity, thickColor, thickOpacity);
  const auto base = static_cast<unsigned int>(this->Vertices.size() / fan.Layout.Stride());
  this->AppendVertex(projection.Front, projection.Back, thickColor, thickOpacity);
  for (int i = 0; i < projection.ThinCount; ++i)
  {
    const ProjectedCorner& v = *c[projection.Thin[i]];
    const double opacity[2] = { fan.LinearOpacity ? 0.0 : v.Tau, 0.0 };
    this->AppendVertex(v, v, v.Color, opacity);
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
void FanBuilder::AppendTetrahedron(vtkIdType cell, const std::array<vtkIdType, 4>& tet)
{
  const FanInputs& in = this->Inputs;
  const bool preIntegrated = this->Settings.Layout.PreIntegrated;
  ProjectedCorner corners[4];
  const ProjectedCorner* c[4];
  for (int i = 0; i < 4; ++i)
  {
    ProjectedCorner& k = corners[i];
    const vtkIdType p = tet[i];
    const vtkIdType colorIndex = this->Settings.CellColors ? cell : p;
    std::copy_n(in.EyePoints + 3 * p, 3, k.Eye);
    std::copy_n(in.ClipPoints + 4 * p, 4, k.Clip);
    for (int j = 0; j < 3; ++j)
    {
      k.Color[j] = in.Colors[4 * colorIndex + j];
    }
    k.Tau = in.Tau[colorIndex];
    k.Scalar = preIntegrated ? in.Scalars[p] : 0.0;
    c[i] = &k;
  }
  if (preIntegrated &&
    !(std::isfinite(c[0]->Scalar) && std::isfinite(c[1]->Scalar) && std::isfinite(c[2]->Scalar) &&
      std::isfinite(c[3]->Scalar)))
  {
    return; // no scalar to integrate through
  }
  const int inside = ClipToNearPlane(c, this->Settings.Parallel, this->CutCorners, this->CutPieces);
  if (inside == 4)
  {
    this->AppendFan(c);
    return;
  }
  this->Clipped += inside > 0 ? 1 : 0;
  for (const auto& p : this->CutPieces)
  {
    const ProjectedCorner* piece[4] = { &this->CutCorners[p[0]], &this->CutCorners[p[1]],
      &this->CutCorners[p[2]], &this->CutCorners[p[3]] };
    this->AppendFan(piece);
  }
}

}
