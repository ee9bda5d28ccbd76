// SPDX-License-Identifier: BSD-3-Clause
// The fans of projected tetrahedra (Rendering/vtkNNSFanBuilder.h), without a window: the
// vertices and triangles of class 1 and class 2, the cut at the near plane, the thick
// vertex's values and the per-fragment and pre-integrated layouts.
#include "vtkNNSFanBuilder.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace
{
// Four points seen in parallel projection (clip = (x, y, z, 1), eye = (x, y, z)) with their
// colours and extinctions: the arrays a FanBuilder reads.
struct Points
{
  std::vector<double> Eye, Clip, Tau, Scalars;
  std::vector<float> Colors;

  void Add(double x, double y, double z, double red, double tau, double scalar = 0)
  {
    this->Eye.insert(this->Eye.end(), { x, y, z });
    this->Clip.insert(this->Clip.end(), { x, y, z, 1 });
    this->Colors.insert(this->Colors.end(), { static_cast<float>(red), 0.0f, 0.0f, 0.0f });
    this->Tau.push_back(tau);
    this->Scalars.push_back(scalar);
  }
  nnsvolume::FanInputs Inputs() const
  {
    nnsvolume::FanInputs in;
    in.EyePoints = this->Eye.data();
    in.ClipPoints = this->Clip.data();
    in.Colors = this->Colors.data();
    in.Tau = this->Tau.data();
    in.Scalars = this->Scalars.data();
    return in;
  }
};

nnsvolume::FanSettings Paper(nnsvolume::ThickColor thick = nnsvolume::ThickColor::Average)
{
  nnsvolume::FanSettings settings;
  settings.Thick = thick;
  settings.Parallel = true;
  return settings;
}

const std::array<vtkIdType, 4> Tet = { 0, 1, 2, 3 };

// Vertex k's first floats (its position in normalised device coordinates).
const float* Vertex(const nnsvolume::FanBuilder& fans, vtkIdType k)
{
  return fans.GetVertices().data() + k * fans.GetSettings().Layout.Stride();
}
}

TEST(FanBuilder, ClassOneIsThreeTrianglesAroundTheThickVertex)
{
  // The apex (0.25, 0.25) in front of the base: the thick vertex there, A1 on the base, the
  // ray through it of length 1; red 1 at the apex, 0 on the base.
  Points p;
  p.Add(0, 0, -0.5, 0, 2);
  p.Add(1, 0, -0.5, 0, 2);
  p.Add(0, 1, -0.5, 0, 2);
  p.Add(0.25, 0.25, 0.5, 1, 2);
  nnsvolume::FanBuilder fans;
  fans.Begin(Paper(), p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  ASSERT_EQ(fans.GetNumberOfVertices(), 4);
  ASSERT_EQ(fans.GetIndices().size(), 9u);
  EXPECT_EQ(fans.GetNumberOfRendered(), 1);
  EXPECT_EQ(fans.GetNumberOfClipped(), 0);
  const float* thick = Vertex(fans, 0);
  EXPECT_FLOAT_EQ(thick[0], 0.25f);
  EXPECT_FLOAT_EQ(thick[1], 0.25f);
  EXPECT_FLOAT_EQ(thick[2], 0.5f);
  EXPECT_FLOAT_EQ(thick[3], 1.0f);
  EXPECT_FLOAT_EQ(thick[4], 0.5f); // AVERAGE_COLOR: (C0 + C1) / 2
  EXPECT_FLOAT_EQ(thick[7], 2.0f); // mean extinction
  EXPECT_FLOAT_EQ(thick[8], 1.0f); // length of A0A1
  for (vtkIdType k = 1; k < 4; ++k)
  {
    const float* thin = Vertex(fans, k);
    EXPECT_FLOAT_EQ(thin[2], -0.5f);
    EXPECT_FLOAT_EQ(thin[7], 2.0f); // its own extinction, no length
    EXPECT_FLOAT_EQ(thin[8], 0.0f);
  }
  // Every triangle is the thick vertex and two successive corners of the fan.
  const std::vector<unsigned int>& indices = fans.GetIndices();
  for (size_t t = 0; t < 3; ++t)
  {
    EXPECT_EQ(indices[3 * t], 0u);
    EXPECT_EQ(indices[3 * t + 2], 1 + (indices[3 * t + 1] - 1 + 1) % 3);
  }
  fans.Clear();
  EXPECT_TRUE(fans.GetVertices().empty());
  EXPECT_TRUE(fans.GetIndices().empty());
}

TEST(FanBuilder, ClassTwoIsFourTrianglesAndLinearOpacityTheOpacityItself)
{
  // Edge (0,0)-(1,1) at z = 0.5 over edge (1,0)-(0,1) at z = -0.5: crossing at (0.5, 0.5).
  Points p;
  p.Add(0, 0, 0.5, 1, 1);
  p.Add(1, 1, 0.5, 1, 1);
  p.Add(1, 0, -0.5, 1, 1);
  p.Add(0, 1, -0.5, 1, 1);
  nnsvolume::FanSettings settings = Paper();
  settings.LinearOpacity = true;
  nnsvolume::FanBuilder fans;
  fans.Begin(settings, p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  ASSERT_EQ(fans.GetNumberOfVertices(), 5);
  EXPECT_EQ(fans.GetIndices().size(), 12u);
  const float* thick = Vertex(fans, 0);
  EXPECT_FLOAT_EQ(thick[0], 0.5f);
  EXPECT_FLOAT_EQ(thick[1], 0.5f);
  EXPECT_NEAR(thick[7], 1.0 - std::exp(-1.0), 1e-6); // 1 - exp(-tau l), tau = l = 1
  for (vtkIdType k = 1; k < 5; ++k)
  {
    EXPECT_EQ(Vertex(fans, k)[7], 0.0f); // no opacity at the thin vertices
  }
}

TEST(FanBuilder, TetrahedronCrossingTheNearPlaneGivesTheCutFan)
{
  // The near plane is clip z = -w, here z = -1.  The apex (0.2, 0.2) at z = 0 in front of it,
  // the base at z = -2 behind: the part in front is the apex over the base's section at
  // z = -1, half way, the triangle (0.1, 0.1), (0.6, 0.1), (0.1, 0.6); its fan is class 1
  // around the apex, with the ray through it ending on the section: length 1.
  Points p;
  p.Add(0, 0, -2, 0, 1);
  p.Add(1, 0, -2, 0, 1);
  p.Add(0, 1, -2, 0, 1);
  p.Add(0.2, 0.2, 0, 1, 1);
  nnsvolume::FanBuilder fans;
  fans.Begin(Paper(), p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  EXPECT_EQ(fans.GetNumberOfClipped(), 1);
  EXPECT_EQ(fans.GetNumberOfRendered(), 1);
  ASSERT_EQ(fans.GetNumberOfVertices(), 4);
  ASSERT_EQ(fans.GetIndices().size(), 9u);
  const float* thick = Vertex(fans, 0);
  EXPECT_NEAR(thick[0], 0.2, 1e-6);
  EXPECT_NEAR(thick[1], 0.2, 1e-6);
  EXPECT_NEAR(thick[2], 0.0, 1e-6);
  EXPECT_NEAR(thick[4], 0.75, 1e-6); // the average of red 1 at the apex and 0.5 half way
  EXPECT_NEAR(thick[8], 1.0, 1e-6);
  std::set<std::array<float, 2>> cut;
  for (vtkIdType k = 1; k < 4; ++k)
  {
    const float* thin = Vertex(fans, k);
    EXPECT_NEAR(thin[2], -1.0, 1e-6) << "corner " << k << " on the near plane";
    EXPECT_NEAR(thin[4], 0.5, 1e-6) << "corner " << k << "'s colour, half way";
    cut.insert({ std::round(thin[0] * 1e5f) / 1e5f, std::round(thin[1] * 1e5f) / 1e5f });
  }
  const std::set<std::array<float, 2>> expected = { { 0.1f, 0.1f }, { 0.6f, 0.1f },
    { 0.1f, 0.6f } };
  EXPECT_EQ(cut, expected);
}

TEST(FanBuilder, ThreeCornersInFrontGiveThreePiecesAndNoneNothing)
{
  Points p;
  p.Add(0, 0, 0, 0, 1);
  p.Add(1, 0, 0, 0, 1);
  p.Add(0, 1, 0, 0, 1);
  p.Add(0.3, 0.3, -2, 1, 1);
  p.Add(0, 0, -2, 0, 1);
  p.Add(1, 0, -2, 0, 1);
  p.Add(0, 1, -3, 0, 1);
  nnsvolume::FanBuilder fans;
  fans.Begin(Paper(), p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  EXPECT_EQ(fans.GetNumberOfClipped(), 1);
  EXPECT_EQ(fans.GetNumberOfRendered(), 3); // the prism in front as three tetrahedra
  for (vtkIdType k = 0; k < fans.GetNumberOfVertices(); ++k)
  {
    EXPECT_GE(Vertex(fans, k)[2], -1.0f - 1e-6f) << "vertex " << k << " behind the near plane";
  }
  // Wholly behind the near plane: no fan, not counted as clipped.
  fans.Begin(Paper(), p.Inputs());
  fans.AppendTetrahedron(0, { 4, 5, 6, 3 });
  EXPECT_EQ(fans.GetNumberOfVertices(), 0);
  EXPECT_EQ(fans.GetNumberOfRendered(), 0);
  EXPECT_EQ(fans.GetNumberOfClipped(), 0);
}

TEST(FanBuilder, PerFragmentVerticesHoldFrontAndBackOverW)
{
  // Perspective: w = 2 at every corner; lengths in units of the longest edge, 4.
  Points p;
  p.Add(0, 0, -0.5, 0.5, 1);
  p.Add(1, 0, -0.5, 0.5, 1);
  p.Add(0, 1, -0.5, 0.5, 1);
  p.Add(0.25, 0.25, 0.5, 0.5, 1);
  for (size_t k = 3; k < p.Clip.size(); k += 4)
  {
    p.Clip[k] = 2;
  }
  nnsvolume::FanSettings settings = Paper(nnsvolume::ThickColor::None);
  settings.Layout.PerFragment = true;
  settings.Layout.LengthScale = 4;
  nnsvolume::FanBuilder fans;
  fans.Begin(settings, p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  ASSERT_EQ(fans.GetSettings().Layout.Stride(), 20);
  ASSERT_EQ(fans.GetNumberOfVertices(), 4);
  const float* thin = Vertex(fans, 1);
  EXPECT_FLOAT_EQ(thin[18], 2.0f);        // L / w
  EXPECT_FLOAT_EQ(thin[4], 0.5f * 2.0f);  // colour times L / w
  EXPECT_FLOAT_EQ(thin[7], 1 * 4 * 2.0f); // extinction times L, times L / w
  EXPECT_FLOAT_EQ(thin[14], -0.5f / 4 * 2.0f);
  const float* thick = Vertex(fans, 0);
  EXPECT_FLOAT_EQ(thick[0], 0.125f);            // x / w
  EXPECT_FLOAT_EQ(thick[14], 0.5f / 4 * 2.0f);  // front eye z
  EXPECT_FLOAT_EQ(thick[17], -0.5f / 4 * 2.0f); // back eye z
}

TEST(FanBuilder, PreIntegratedVerticesHoldTheFrontAndBackScalars)
{
  Points p;
  p.Add(0, 0, -0.5, 0, 1, 0.7);
  p.Add(1, 0, -0.5, 0, 1, 0.9);
  p.Add(0, 1, -0.5, 0, 1, 0.6);
  p.Add(0.25, 0.25, 0.5, 0, 1, 0.8);
  nnsvolume::FanSettings settings = Paper(nnsvolume::ThickColor::None);
  settings.Layout.PerFragment = settings.Layout.PreIntegrated = true;
  nnsvolume::FanBuilder fans;
  fans.Begin(settings, p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  ASSERT_EQ(fans.GetSettings().Layout.Stride(), 14);
  ASSERT_EQ(fans.GetNumberOfVertices(), 4);
  // The thick vertex: the apex's scalar in front, the opposite face's under it behind
  // (0.7 / 2 + 0.9 / 4 + 0.6 / 4); w = 1, so the scalars over w are the scalars.
  EXPECT_FLOAT_EQ(Vertex(fans, 0)[12], 0.8f);
  EXPECT_FLOAT_EQ(Vertex(fans, 0)[13], 0.725f);
  // The thin vertices: their own scalar at both ends.
  for (vtkIdType k = 1; k < 4; ++k)
  {
    EXPECT_EQ(Vertex(fans, k)[12], Vertex(fans, k)[13]);
  }
  EXPECT_FLOAT_EQ(Vertex(fans, 1)[12], 0.7f);
  // A scalar that is not finite: nothing to integrate through, no fan.
  p.Scalars[2] = std::numeric_limits<double>::quiet_NaN();
  fans.Begin(settings, p.Inputs());
  fans.AppendTetrahedron(0, Tet);
  EXPECT_EQ(fans.GetNumberOfVertices(), 0);
  EXPECT_EQ(fans.GetNumberOfRendered(), 0);
}

TEST(FanBuilder, CellColorsAndAttributesCoverTheStride)
{
  Points p;
  p.Add(0, 0, -0.5, 0, 1);
  p.Add(1, 0, -0.5, 0, 1);
  p.Add(0, 1, -0.5, 0, 1);
  p.Add(0.25, 0.25, 0.5, 0, 1);
  p.Colors[4 * 2] = 0.75f; // cell 2's colour (the colours are per cell here)
  nnsvolume::FanSettings settings = Paper();
  settings.CellColors = true;
  nnsvolume::FanBuilder fans;
  fans.Begin(settings, p.Inputs());
  fans.AppendTetrahedron(2, Tet);
  ASSERT_EQ(fans.GetNumberOfVertices(), 4);
  for (vtkIdType k = 0; k < 4; ++k)
  {
    EXPECT_FLOAT_EQ(Vertex(fans, k)[4], 0.75f);
  }
  for (int method = 0; method < 3; ++method)
  {
    nnsvolume::VertexLayout layout;
    layout.PerFragment = method > 0;
    layout.PreIntegrated = method > 1;
    int next = 0;
    for (const nnsvolume::VertexAttribute& a : nnsvolume::FanBuilder::Attributes(layout))
    {
      EXPECT_EQ(a.Offset, next) << a.Name;
      next += a.Components;
    }
    EXPECT_EQ(next, layout.Stride()) << "method " << method;
  }
}
