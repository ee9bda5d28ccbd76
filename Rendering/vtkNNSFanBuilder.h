// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSFanBuilder.h
 * @brief  The triangle fans of projected tetrahedra, the per-vertex arrays the mapper's
 * shaders read, with the cut at the near plane and no OpenGL in it (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering": each tetrahedron, back to front,
 * becomes Shirley and Tuckman's one to four triangles around its thick vertex
 * (vtkNNSTetrahedronProjection.h classifies it and gives the thick vertex's values); a
 * tetrahedron crossing the near plane is cut to its part in front, up to three tetrahedra,
 * each drawn so.  The fans go into one vertex array and one index array (three indices a
 * triangle) until the mapper draws and clears them.
 *
 * A vertex holds `Stride` floats, its position in normalised device coordinates with w = 1
 * first, then the colour method's attributes (Attributes()): the thick vertex's colour and
 * opacity terms for the paper's methods; the front and back colours, extinctions, eye points
 * and 1 / w for PER_FRAGMENT_COLOR; the front and back eye points, 1 / w and scalars for
 * PRE_INTEGRATED_COLOR.  Not part of the public API.
 */

#ifndef vtkNNSFanBuilder_h
#define vtkNNSFanBuilder_h

#include "vtkNNSTetrahedronProjection.h"
#include "vtkType.h"

#include <array>
#include <vector>

namespace nnsvolume
{

/// Which attributes the vertices hold, and the grid's scale for the per-fragment ones.
struct VertexLayout
{
  bool PerFragment = false;   ///< PER_FRAGMENT_COLOR or PRE_INTEGRATED_COLOR
  bool PreIntegrated = false; ///< PRE_INTEGRATED_COLOR
  double LengthScale = 1;     ///< the grid's longest edge: per-fragment lengths in its units

  /// Floats per vertex: 9 for the paper's methods, 20 per fragment, 14 pre-integrated.
  int Stride() const { return this->PreIntegrated ? 14 : (this->PerFragment ? 20 : 9); }
};

/// One attribute of the vertices: the shader's name, its first float and its floats.
struct VertexAttribute
{
  const char* Name;
  int Offset, Components;
};

/// How the tetrahedra of a frame become triangles.
struct FanSettings
{
  VertexLayout Layout;
  ThickColor Thick = ThickColor::WilliamsMax;
  bool LinearOpacity = false; ///< LINEAR_OPACITY: the thick vertex's opacity itself
  bool Parallel = false;      ///< the camera's projection, for the near plane's pieces
  bool CellColors = false;    ///< colours and extinctions per cell, not per point
};

/// The per-point (and per-cell) arrays the fans are made from.
struct FanInputs
{
  const double* EyePoints = nullptr;  ///< 3 per point (ViewPoints)
  const double* ClipPoints = nullptr; ///< 4 per point
  const float* Colors = nullptr;      ///< RGBA per point or cell (ScalarColors)
  const double* Tau = nullptr;        ///< extinction per point or cell
  /// PRE_INTEGRATED_COLOR: the point scalars in the node table's units (PreIntegrationTable).
  const double* Scalars = nullptr;
};

class FanBuilder
{
public:
  /// The attributes of a vertex of `layout` (the shaders' names), in order.
  static std::vector<VertexAttribute> Attributes(const VertexLayout& layout);

  /// Start a frame: the settings and arrays of the tetrahedra to come; no fans, counts 0.
  void Begin(const FanSettings& settings, const FanInputs& inputs);
  const FanSettings& GetSettings() const { return this->Settings; }

  /**
   * Tetrahedron `tet` (point ids) of `cell`: its fan, or the fans of its pieces in front of
   * the near plane when it crosses that, or nothing when it lies behind it (or, pre-integrated,
   * has a scalar that is not finite).
   */
  void AppendTetrahedron(vtkIdType cell, const std::array<vtkIdType, 4>& tet);

  /// The vertices gathered since the last Clear, Stride() floats each.
  const std::vector<float>& GetVertices() const { return this->Vertices; }
  /// Three vertex indices a triangle.
  const std::vector<unsigned int>& GetIndices() const { return this->Indices; }
  vtkIdType GetNumberOfVertices() const
  {
    return static_cast<vtkIdType>(this->Vertices.size() / this->Settings.Layout.Stride());
  }
  /// The fans drawn: vertices and indices emptied.
  void Clear();

  /// Tetrahedra (and pieces of them) given a fan since Begin, and how many the near plane cut.
  vtkIdType GetNumberOfRendered() const { return this->Rendered; }
  vtkIdType GetNumberOfClipped() const { return this->Clipped; }

private:
  void AppendFan(const ProjectedCorner* const c[4]);
  void AppendVertex(const ProjectedCorner& front, const ProjectedCorner& back,
    const double color[3], const double opacity[2]);
  void AppendPerFragment(float* v, const ProjectedCorner& front, const ProjectedCorner& back) const;

  FanSettings Settings;
  FanInputs Inputs;
  std::vector<float> Vertices;
  std::vector<unsigned int> Indices;
  vtkIdType Rendered = 0, Clipped = 0;
  std::vector<ProjectedCorner> CutCorners; // a tetrahedron's pieces in front of the near plane
  std::vector<std::array<int, 4>> CutPieces;
};

}

#endif
