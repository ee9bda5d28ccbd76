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
 * zeta is computed with the substitution x = -ln(1 - y (1 - e^-c)) / c, c = (tau0 + tau1) l / 2,
 * which takes out the exponential decay and leaves the bounded, smooth integrand
 * exp(b x (1 - x)), b = (tau1 - tau0) l / 2, for 8-point Gauss-Legendre quadrature (exact
 * when tau is constant: zeta = (1 - e^-c) / c).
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
  const double c = 0.5 * (a + d);
  const double b = 0.5 * (d - a);
  const double scale = c > 1e-9 ? -std::expm1(-c) : c; // 1 - e^-c
  if (std::abs(b) < 1e-9)
  {
    return c > 1e-9 ? scale / c : 1.0 - 0.5 * c; // constant extinction: (1 - e^-c) / c
  }
  // 8-point Gauss-Legendre on [0, 1]: the integrand is smooth and bounded by e^(|b|/4).
  static const double nodes[4] = { 0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
    0.9602898564975363 };
  static const double weights[4] = { 0.3626837833783620, 0.3137066458778873,
    0.2223810344533745, 0.1012285362903763 };
  double sum = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int sign = -1; sign <= 1; sign += 2)
    {
      const double y = 0.5 + 0.5 * sign * nodes[i];
      const double x = c > 1e-9 ? -std::log1p(-y * scale) / c : y;
      sum += 0.5 * weights[i] * std::exp(b * x * (1 - x));
    }
  }
  return (c > 1e-9 ? scale / c : 1.0 - 0.5 * c) * sum;
}

/**
 * The colour (I / alpha, per channel) and opacity of a segment of length l with front
 * colour c0 and extinction tau0, back colour c1 and extinction tau1 (per unit length).
 */
inline void SegmentColour(const double c0[3], double tau0, const double c1[3], double tau1,
  double l, double colour[3], double& alpha)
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
      colour[k] = w > 0 ? (w0 * c0[k] + w1 * c1[k]) / w : 0.5 * (c0[k] + c1[k]);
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
    colour[k] = w > 0 ? (w0 * c0[k] + w1 * c1[k]) / w : c0[k];
  }
}

}

#endif
