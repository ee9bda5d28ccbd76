// SPDX-License-Identifier: BSD-3-Clause
// The geometry of projected tetrahedra (Rendering/vtkNNSTetrahedronProjection.h), without a
// window: Shirley and Tuckman's class 1 and class 2, faces and edges seen edge-on, the cut at
// the near plane, and the thick vertex's values.  Rendering's vtkNNSTetrahedronProjection.cxx
// is compiled into this program (it is not exported).
#include "vtkNNSCellChecks.h" // For Orientation
#include "vtkNNSTetrahedronProjection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using nnsvolume::ProjectedCorner;

namespace
{
// A corner seen in parallel projection: clip (x, y, z, 1), eye (x, y, z).
ProjectedCorner At(double x, double y, double z, double tau = 1.0)
{
  ProjectedCorner c{};
  c.Eye[0] = c.Clip[0] = x;
  c.Eye[1] = c.Clip[1] = y;
  c.Eye[2] = c.Clip[2] = z;
  c.Clip[3] = 1;
  c.Color[0] = c.Color[1] = c.Color[2] = 0.5;
  c.Tau = tau;
  return c;
}

double Volume(const ProjectedCorner& a, const ProjectedCorner& b, const ProjectedCorner& c,
  const ProjectedCorner& d)
{
  return std::abs(nnsvolume::Orientation(a.Eye, b.Eye, c.Eye, d.Eye)) / 6.0;
}

double Distance(const ProjectedCorner& a, const ProjectedCorner& b)
{
  return std::sqrt((a.Eye[0] - b.Eye[0]) * (a.Eye[0] - b.Eye[0]) +
    (a.Eye[1] - b.Eye[1]) * (a.Eye[1] - b.Eye[1]) + (a.Eye[2] - b.Eye[2]) * (a.Eye[2] - b.Eye[2]));
}

// The part in front of the near plane (clip z + w >= 0, here z >= -1): its volume from the
// pieces, which must all lie in front.
double ClippedVolume(const std::vector<ProjectedCorner>& tet, int& inside, size_t& pieces)
{
  const ProjectedCorner* c[4] = { &tet[0], &tet[1], &tet[2], &tet[3] };
  std::vector<ProjectedCorner> cut;
  std::vector<std::array<int, 4>> parts;
  inside = nnsvolume::ClipToNearPlane(c, true, cut, parts);
  pieces = parts.size();
  double volume = 0;
  for (const auto& p : parts)
  {
    for (int k : p)
    {
      EXPECT_GE(cut[k].Clip[2] + cut[k].Clip[3], -1e-12);
    }
    volume += Volume(cut[p[0]], cut[p[1]], cut[p[2]], cut[p[3]]);
  }
  return volume;
}
}

TEST(TetrahedronProjection, ClassOneVertexInsideTheOthersTriangle)
{
  // The apex (0.25, 0.25) in front of the base triangle: thick vertex at the apex, A1 on the
  // base straight behind it, thickness 1.
  const ProjectedCorner p[4] = { At(0, 0, -5), At(1, 0, -5), At(0, 1, -5), At(0.25, 0.25, -4) };
  const ProjectedCorner* c[4] = { &p[0], &p[1], &p[2], &p[3] };
  const auto projection = nnsvolume::ProjectTetrahedron(c);
  EXPECT_EQ(projection.Class, 1);
  EXPECT_EQ(projection.ThinCount, 3);
  EXPECT_NEAR(projection.Front.Eye[2], -4, 1e-12);
  EXPECT_NEAR(projection.Back.Eye[2], -5, 1e-12);
  EXPECT_NEAR(projection.Back.Eye[0], 0.25, 1e-12);
  EXPECT_NEAR(projection.Back.Eye[1], 0.25, 1e-12);
}

TEST(TetrahedronProjection, ClassTwoOppositeEdgesCross)
{
  // Edge (0,0)-(1,1) at z = -4 over edge (1,0)-(0,1) at z = -5: they cross at (0.5, 0.5).
  const ProjectedCorner p[4] = { At(0, 0, -4), At(1, 1, -4), At(1, 0, -5), At(0, 1, -5) };
  const ProjectedCorner* c[4] = { &p[0], &p[1], &p[2], &p[3] };
  const auto projection = nnsvolume::ProjectTetrahedron(c);
  EXPECT_EQ(projection.Class, 2);
  EXPECT_EQ(projection.ThinCount, 4);
  for (const ProjectedCorner* point : { &projection.Front, &projection.Back })
  {
    EXPECT_NEAR(point->Eye[0], 0.5, 1e-12);
    EXPECT_NEAR(point->Eye[1], 0.5, 1e-12);
  }
  EXPECT_NEAR(projection.Front.Eye[2], -4, 1e-12);
  EXPECT_NEAR(projection.Back.Eye[2], -5, 1e-12);
}

TEST(TetrahedronProjection, FaceSeenEdgeOnIsNotDropped)
{
  // The apex projects onto the base triangle's edge y = 0 (the faces through that edge are
  // seen edge-on): still drawn, with the thickness 1 of the ray through the apex.
  const ProjectedCorner p[4] = { At(0, 0, -5), At(1, 0, -5), At(0, 1, -5), At(0.5, 0, -4) };
  const ProjectedCorner* c[4] = { &p[0], &p[1], &p[2], &p[3] };
  const auto projection = nnsvolume::ProjectTetrahedron(c);
  EXPECT_NE(projection.Class, 0);
  EXPECT_NEAR(Distance(projection.Front, projection.Back), 1.0, 1e-9);
  // Off the edge by round-off only, on either side: the same.
  for (double offset : { 1e-12, -1e-12 })
  {
    ProjectedCorner q[4] = { p[0], p[1], p[2], At(0.5, offset, -4) };
    const ProjectedCorner* d[4] = { &q[0], &q[1], &q[2], &q[3] };
    const auto nudged = nnsvolume::ProjectTetrahedron(d);
    EXPECT_NE(nudged.Class, 0) << "offset " << offset;
    EXPECT_NEAR(Distance(nudged.Front, nudged.Back), 1.0, 1e-6) << "offset " << offset;
  }
}

TEST(TetrahedronProjection, VertexOnAVertexAndWholeTetrahedronEdgeOn)
{
  // The apex straight in front of a base vertex: drawn (class 1 on the clamped weights).
  const ProjectedCorner p[4] = { At(0, 0, -5), At(1, 0, -5), At(0, 1, -5), At(0, 0, -4) };
  const ProjectedCorner* c[4] = { &p[0], &p[1], &p[2], &p[3] };
  const auto projection = nnsvolume::ProjectTetrahedron(c);
  EXPECT_NE(projection.Class, 0);
  EXPECT_NEAR(Distance(projection.Front, projection.Back), 1.0, 1e-9);
  // All four corners on one line on screen: no area, nothing to draw.
  const ProjectedCorner q[4] = { At(0, 0, -5), At(1, 1, -5), At(2, 2, -4), At(3, 3, -6) };
  const ProjectedCorner* d[4] = { &q[0], &q[1], &q[2], &q[3] };
  EXPECT_EQ(nnsvolume::ProjectTetrahedron(d).Class, 0);
}

TEST(TetrahedronProjection, PerspectiveCorrectBackPoint)
{
  // The base's corners at different w: A1 is found in space, not on screen.  The base
  // triangle at eye z = -2, -4, -4 with clip (x, y, ., w = -z) and the apex in front at the
  // point whose projection is the base's centroid on screen.
  auto perspective = [](double x, double y, double z)
  {
    ProjectedCorner c = At(x, y, z);
    c.Clip[0] = x;
    c.Clip[1] = y;
    c.Clip[2] = z;
    c.Clip[3] = -z;
    return c;
  };
  const ProjectedCorner p[4] = { perspective(0, 0, -2), perspective(4, 0, -4),
    perspective(0, 4, -4), perspective(0.1, 0.1, -1) };
  const ProjectedCorner* c[4] = { &p[0], &p[1], &p[2], &p[3] };
  const auto projection = nnsvolume::ProjectTetrahedron(c);
  ASSERT_EQ(projection.Class, 1);
  // A1 lies on the base plane and on the ray from the eye through the apex.
  const ProjectedCorner& a1 = projection.Back;
  EXPECT_NEAR(nnsvolume::Orientation(p[0].Eye, p[1].Eye, p[2].Eye, a1.Eye), 0.0, 1e-9);
  EXPECT_NEAR(a1.Eye[0] / a1.Eye[2], p[3].Eye[0] / p[3].Eye[2], 1e-9);
  EXPECT_NEAR(a1.Eye[1] / a1.Eye[2], p[3].Eye[1] / p[3].Eye[2], 1e-9);
}

TEST(TetrahedronProjection, NearPlaneClipping)
{
  const double whole = 2.0 / 6.0; // the unit corner tetrahedron stretched to depth 2
  int inside = 0;
  size_t pieces = 0;
  // All in front, all behind.
  std::vector<ProjectedCorner> front = { At(0, 0, 0), At(1, 0, 0), At(0, 1, 0), At(0, 0, -0.5) };
  EXPECT_EQ(ClippedVolume(front, inside, pieces), 0.0);
  EXPECT_EQ(inside, 4);
  std::vector<ProjectedCorner> behind = { At(0, 0, -2), At(1, 0, -2), At(0, 1, -2), At(0, 0, -3) };
  ClippedVolume(behind, inside, pieces);
  EXPECT_EQ(inside, 0);
  EXPECT_EQ(pieces, 0u);
  // One corner in front (z = 0, the others at z = -2, the plane at z = -1): a tetrahedron
  // of half the size, 1/8 of the volume.
  std::vector<ProjectedCorner> one = { At(0, 0, 0), At(1, 0, -2), At(0, 1, -2), At(0, 0, -2) };
  const double oneVolume = Volume(one[0], one[1], one[2], one[3]);
  EXPECT_NEAR(ClippedVolume(one, inside, pieces), oneVolume / 8, 1e-12);
  EXPECT_EQ(inside, 1);
  EXPECT_EQ(pieces, 1u);
  // Three in front: all but 1/8.
  std::vector<ProjectedCorner> three = { At(0, 0, 0), At(1, 0, 0), At(0, 1, 0), At(0, 0, -2) };
  EXPECT_NEAR(ClippedVolume(three, inside, pieces), whole * 7 / 8, 1e-12);
  EXPECT_EQ(inside, 3);
  EXPECT_EQ(pieces, 3u);
  // Two in front, two behind, the plane half way: by symmetry of the sections, half.
  std::vector<ProjectedCorner> two = { At(0, 0, 0), At(1, 0, 0), At(0, 0, -2), At(0, 1, -2) };
  const double twoVolume = Volume(two[0], two[1], two[2], two[3]);
  EXPECT_NEAR(ClippedVolume(two, inside, pieces), twoVolume / 2, 1e-12);
  EXPECT_EQ(inside, 2);
  EXPECT_EQ(pieces, 3u);
}

TEST(TetrahedronProjection, ThickVertexValues)
{
  nnsvolume::TetrahedronProjection projection;
  projection.Class = 1;
  projection.Front = At(0, 0, -4, 0.5);
  projection.Back = At(0, 0, -6, 1.5);
  projection.Front.Color[0] = 1;
  projection.Back.Color[0] = 0;
  double rgb[3] = { -1, -1, -1 }, opacity[2];
  nnsvolume::ThickVertexValues(projection, nnsvolume::ThickColor::Average, true, rgb, opacity);
  EXPECT_NEAR(rgb[0], 0.5, 1e-12);
  EXPECT_NEAR(opacity[0], 1 - std::exp(-1.0 * 2.0), 1e-12); // mean tau 1, length 2
  nnsvolume::ThickVertexValues(projection, nnsvolume::ThickColor::WilliamsMax, false, rgb, opacity);
  // The front colour weighs more than the back one: the back is seen through the front.
  EXPECT_GT(rgb[0], 0.5);
  EXPECT_LT(rgb[0], 1.0);
  EXPECT_NEAR(rgb[1], 0.5, 1e-9);
  EXPECT_NEAR(opacity[0], 1.0, 1e-12);
  EXPECT_NEAR(opacity[1], 2.0, 1e-12);
}
