// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkNNSTetrahedronProjection.h
 * @brief The geometry of projected tetrahedra, with no OpenGL in it: Shirley and Tuckman's
 * classification of a projected tetrahedron and its thick vertex, the cut at the near plane,
 * and the values of the thick vertex (Stein, Becker and Max 1994, "Volume Rendering").
 *
 * Private to NNSVolume::Rendering (vtkNNSProjectedTetrahedraMapper draws what these give);
 * the unit tests compile vtkNNSTetrahedronProjection.cxx into their own program, so nothing
 * here is exported.
 */
#ifndef vtkNNSTetrahedronProjection_h
#define vtkNNSTetrahedronProjection_h

#include <array>
#include <vector>

namespace nnsvolume
{
/// A corner of a tetrahedron (or of a piece of one cut by the near plane).
struct ProjectedCorner
{
  double Eye[3];  ///< eye coordinates
  double Clip[4]; ///< clip coordinates
  double Color[3];
  double Tau;    ///< extinction per world unit
  double Scalar; ///< for PRE_INTEGRATED_COLOR: (s - offset) / scale of the node table
};

/// Every value of the corner linear from a (t = 0) to b (t = 1).
ProjectedCorner Lerp(const ProjectedCorner& a, const ProjectedCorner& b, double t);

/**
 * A projected tetrahedron as Shirley and Tuckman draw it: the thick vertex (where the ray
 * through the tetrahedron is longest) with its front and back points A0 and A1, and the
 * corners around it (three for class 1, four for class 2) that make a fan of triangles.
 */
struct TetrahedronProjection
{
  int Class = 0;           ///< 1 or 2; 0: no area on screen (seen edge-on)
  ProjectedCorner Front{}; ///< A0, the thick vertex's front point
  ProjectedCorner Back{};  ///< A1
  int Thin[4] = { 0, 0, 0, 0 };
  int ThinCount = 0; ///< 3 for class 1, 4 for class 2 (the fan's corners, in order)
};

/**
 * Class 1: one vertex projects inside the triangle of the others; it is the thick vertex, and
 * A1 lies on the opposite face.  Class 2: two opposite edges cross; the thick vertex is the
 * crossing.  A face seen edge-on puts a vertex on an edge of the others' triangle (or two
 * edges' crossing at a vertex), where round-off decides the tests' signs: each test is scored
 * by how far inside it is (barycentric coordinates, edge parameters), the best of class 1 is
 * taken when it is inside up to a relative tolerance, else the best of class 2, and the
 * parameters are clamped to the triangle or the edges.  Corners must be in front of the near
 * plane (clip w > 0).
 */
TetrahedronProjection ProjectTetrahedron(const ProjectedCorner* const corners[4]);

/**
 * The part of a tetrahedron in front of the near plane (clip z + w >= 0) as up to three
 * tetrahedra, back to front.  Returns how many of the four corners are in front: 4 (nothing
 * cut, `pieces` empty), 0 (nothing to draw) or 1 to 3 (the pieces, as corners into `cut`).
 * `parallel`: the camera's projection, for the order of the pieces.
 */
int ClipToNearPlane(const ProjectedCorner* const corners[4], bool parallel,
  std::vector<ProjectedCorner>& cut, std::vector<std::array<int, 4>>& pieces);

/// How the thick vertex's colour is made.
enum class ThickColor
{
  Average,     ///< the mean of A0's and A1's
  WilliamsMax, ///< the exact colour of the segment A0A1 (vtkNNSRayIntegral.h)
  None         ///< not made here (the per-fragment methods)
};

/**
 * The thick vertex's colour and opacity terms.  opacity: with `linearOpacity` the opacity
 * 1 - exp(-tau l) of the segment in [0]; else (mean tau, length l) for the shaders' table or
 * exponential.
 */
void ThickVertexValues(const TetrahedronProjection& projection, ThickColor color,
  bool linearOpacity, double rgb[3], double opacity[2]);
}

#endif
