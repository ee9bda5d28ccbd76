// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSRayIntegral.h
 * @brief  The emission-absorption integral of one ray segment (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering": colour C and extinction tau vary
 * linearly along the segment A0A1 of length l where a viewing ray crosses a tetrahedron
 * (front values C0, tau0; back values C1, tau1).  With T(s) = exp(-int_0^s tau) the
 * transparency from the front, the segment's opacity is alpha = 1 - T(l) and its emitted
 * intensity I = int_0^l C(s) tau(s) T(s) ds.  Since tau T = -dT/ds, integrating by parts
 *
 *   I = C0 - C1 T(l) + (C1 - C0) zeta,   zeta = (1/l) int_0^l T(s) ds,
 *
 * the exact colour of Williams and Max (1992), which the paper gives the thick vertex in
 * place of the average (C0 + C1)/2.  Blended as C_new = alpha C + (1 - alpha) C_old, the
 * segment's colour is C = I / alpha.
 *
 * zeta is integrated piecewise: the segment is cut where the optical depth from the front
 * reaches 2, 4, ... (the depth is a monotone quadratic, inverted in closed form), and each
 * piece takes 4-point Gauss-Legendre; constant extinction has the closed form
 * zeta = (1 - e^-c) / c, c = tau l.
 */

#ifndef vtkNNSRayIntegral_h
#define vtkNNSRayIntegral_h

#include <algorithm>
#include <cmath>

namespace nnsvolume
{

/// zeta = (1/l) int_0^l exp(-(tau0 s + (tau1 - tau0) s^2 / (2 l))) ds, from the optical
/// depths a = tau0 l and d = tau1 l at the front and the back.
inline double AverageTransparency(double a, double d)
{
  a = std::max(a, 0.0);
  d = std::max(d, 0.0);
  // phi(x) = a x + b x^2 is the optical depth from the front, x in [0, 1]; it rises
  // monotonically from 0 to c.
  const double b = 0.5 * (d - a);
  const double c = 0.5 * (a + d);
  if (std::abs(b) <= 1e-9 * (1 + c))
  {
    return c > 1e-9 ? -std::expm1(-c) / c : 1.0 - 0.5 * c; // constant extinction
  }
  // Pieces over which phi grows by at most 2, so exp(-phi) is smooth on each; 4-point
  // Gauss-Legendre on each piece; beyond an optical depth of 40 nothing is left.
  static const double nodes[2] = { 0.3399810435848563, 0.8611363115940526 };
  static const double weights[2] = { 0.6521451548625461, 0.3478548451374538 };
  auto inverse = [a, b](double p)
  {
    // x with phi(x) = p, in the form without cancellation.
    return 2 * p / (a + std::sqrt(std::max(0.0, a * a + 4 * b * p)));
  };
  const double end = std::min(c, 40.0);
  const int pieces = std::max(1, static_cast<int>(std::ceil(end / 2)));
  double sum = 0;
  double x0 = 0;
  for (int k = 1; k <= pieces; ++k)
  {
    const double x1 = k == pieces && end == c ? 1.0 : inverse(end * k / pieces);
    const double half = 0.5 * (x1 - x0), middle = 0.5 * (x1 + x0);
    for (int i = 0; i < 2; ++i)
    {
      for (int sign = -1; sign <= 1; sign += 2)
      {
        const double x = middle + sign * half * nodes[i];
        sum += half * weights[i] * std::exp(-(a * x + b * x * x));
      }
    }
    x0 = x1;
  }
  return sum;
}

/**
 * The colour (I / alpha, per channel) and opacity of a segment of length l with front
 * colour c0 and extinction tau0, back colour c1 and extinction tau1 (per unit length).
 */
inline void SegmentColor(const double c0[3], double tau0, const double c1[3], double tau1, double l,
  double color[3], double& alpha)
{
  const double a = std::max(tau0, 0.0) * l, d = std::max(tau1, 0.0) * l;
  const double depth = 0.5 * (a + d);
  alpha = -std::expm1(-depth);
  if (depth < 1e-6)
  {
    // Optically thin: I ~ l int (C tau), alpha ~ l (tau0 + tau1) / 2; the colour is the
    // extinction-weighted mean of the linear colour.
    const double w0 = 2 * a + d, w1 = a + 2 * d, w = w0 + w1;
    for (int k = 0; k < 3; ++k)
    {
      color[k] = w > 0 ? (w0 * c0[k] + w1 * c1[k]) / w : 0.5 * (c0[k] + c1[k]);
    }
    return;
  }
  const double zeta = AverageTransparency(a, d);
  const double back = std::exp(-depth); // T(l)
  // I = C0 (1 - zeta) + C1 (zeta - T(l)); both weights are >= 0 and sum to alpha.
  const double w0 = std::max(0.0, 1 - zeta), w1 = std::max(0.0, zeta - back);
  const double w = w0 + w1;
  for (int k = 0; k < 3; ++k)
  {
    color[k] = w > 0 ? (w0 * c0[k] + w1 * c1[k]) / w : c0[k];
  }
}

}

#endif
