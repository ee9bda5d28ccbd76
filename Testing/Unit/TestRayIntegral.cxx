// SPDX-License-Identifier: BSD-3-Clause
// The Williams-Max segment integral (Rendering/vtkNNSRayIntegral.h) against brute-force
// quadrature of the emission-absorption integral, from optically thin to thick segments.
#include "vtkNNSRayIntegral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
// I / alpha and alpha by the midpoint rule on 200,000 steps.
void BruteForce(const double c0[3], double tau0, const double c1[3], double tau1, double l,
  double color[3], double& alpha)
{
  const int steps = 200000;
  double intensity[3] = { 0, 0, 0 }, depth = 0;
  const double ds = l / steps;
  for (int i = 0; i < steps; ++i)
  {
    const double s = (i + 0.5) / steps;
    const double tau = tau0 + (tau1 - tau0) * s;
    const double transparency = std::exp(-(depth + 0.5 * tau * ds));
    for (int k = 0; k < 3; ++k)
    {
      intensity[k] += (c0[k] + (c1[k] - c0[k]) * s) * tau * transparency * ds;
    }
    depth += tau * ds;
  }
  alpha = -std::expm1(-depth);
  for (int k = 0; k < 3; ++k)
  {
    color[k] = alpha > 0 ? intensity[k] / alpha : 0;
  }
}
}

TEST(RayIntegral, MatchesBruteForceQuadrature)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial)
  {
    const double c0[3] = { unit(random), unit(random), unit(random) };
    const double c1[3] = { unit(random), unit(random), unit(random) };
    // Optical depths from 1e-5 to 30, extinction ratios up to 1000.
    const double l = std::pow(10.0, -2 + 3 * unit(random));
    const double tau0 = std::pow(10.0, -3 + 4 * unit(random)) / l * 0.03;
    const double tau1 = tau0 * std::pow(10.0, -3 + 6 * unit(random));
    double expected[3], expectedAlpha, color[3], alpha;
    BruteForce(c0, tau0, c1, tau1, l, expected, expectedAlpha);
    nnsvolume::SegmentColor(c0, tau0, c1, tau1, l, color, alpha);
    EXPECT_NEAR(alpha, expectedAlpha, 1e-6 * (1 + expectedAlpha));
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(color[k], expected[k], 2e-4) << "tau0 " << tau0 << " tau1 " << tau1 << " l " << l;
    }
  }
}

// The paper's point: the front colour dominates a thick segment; a thin one averages by
// extinction; constant colour stays constant.
TEST(RayIntegral, Limits)
{
  const double front[3] = { 1, 0, 0 }, back[3] = { 0, 0, 1 };
  double color[3], alpha;
  nnsvolume::SegmentColor(front, 20, back, 20, 1, color, alpha);
  EXPECT_GT(color[0], 0.94);
  EXPECT_NEAR(alpha, 1, 1e-8);
  nnsvolume::SegmentColor(front, 1e-9, back, 1e-9, 1, color, alpha);
  EXPECT_NEAR(color[0], 0.5, 1e-6);
  EXPECT_NEAR(color[2], 0.5, 1e-6);
  nnsvolume::SegmentColor(front, 0, back, 0, 1, color, alpha);
  EXPECT_EQ(alpha, 0);
  const double grey[3] = { 0.3, 0.3, 0.3 };
  nnsvolume::SegmentColor(grey, 0.1, grey, 7, 2, color, alpha);
  EXPECT_NEAR(color[1], 0.3, 1e-12);
  // Seen from the other end the back colour dominates instead.
  nnsvolume::SegmentColor(back, 20, front, 20, 1, color, alpha);
  EXPECT_GT(color[2], 0.94);
}
