// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSReferenceImage.h
 * @brief An exact CPU rendering of a tetrahedral grid, against which image tests measure a
 * projected-tetrahedra mapper.
 *
 * The optical model is the one that VTK's projected-tetrahedra mappers approximate, and that
 * the paper's "Volume Rendering" section computes with texture tables: at each point the colour C
 * is the colour transfer function at the point's scalar and the extinction tau is the scalar
 * opacity there divided by the ScalarOpacityUnitDistance (per world unit).  Inside a
 * tetrahedron C and tau are the barycentric interpolation of those vertex values (the
 * transfer functions are not applied along the ray).  Light is emitted with source C tau and
 * absorbed with tau.  Nothing here comes from NNSVolume; it uses VTK only.
 *
 * A ray segment of length l entering with (C0, tau0) and leaving with (C1, tau1), both linear
 * in the distance s from the entry, has the transmittance T(s) = exp(-(tau0 s + (tau1 - tau0)
 * s^2 / (2 l))) and therefore the opacity alpha = 1 - T(l) = 1 - exp(-(tau0 + tau1) l / 2).
 * Since tau T = -dT/ds, integrating by parts gives its emitted intensity
 *
 *   I = int_0^l C tau T ds = C0 - C1 T(l) + (C1 - C0) zeta = C0 (1 - zeta) + C1 (zeta - T(l))
 *
 * with zeta = (1/l) int_0^l T ds, the result of Williams and Max that the paper uses for the
 * colour of the thick vertex.  IntegrateSegment returns the two weights 1 - zeta and
 * zeta - T(l) as integrals of non-negative integrands written with expm1, so neither weight is
 * a difference of nearly equal numbers however thin the segment (that is the small-tau-l series,
 * to all orders), and integrates them by Gauss-Legendre quadrature over pieces of equal optical
 * depth, so that they stay exact however thick it is.
 *
 * Each ray is the one OpenGL rasterises through a pixel centre, cut to the near and far
 * clipping planes.  It is clipped against the four face planes of each tetrahedron.  A face's
 * plane is computed from its three points in increasing id order, so two tetrahedra that share
 * a face share the plane bit for bit, and their intervals along any ray meet exactly (no gaps,
 * no overlaps).  A ray that lies exactly in a face plane is given to one side by a symbolic
 * perturbation of the ray (Edelsbrunner and Muecke's simulation of simplicity), the same for
 * every face, so a ray along a shared face or edge is still counted once.  Segments are
 * composited back to front over the background, C = I + (1 - alpha) C_behind, which handles rays
 * that leave and re-enter a non-convex grid.
 *
 * With `alongRays` the transfer functions are applied to the scalar along each ray instead
 * (the picture a user means when the functions are not linear over a cell's scalars): the
 * scalar is interpolated to the segment's entry and exit, the segment is cut into sub-steps of
 * at most 1/2048 of the scalar range and of optical depth 0.02, and each sub-step gets the
 * mean colour and extinction of its ends, read from a table of 2^16 + 1 samples of VTK's own
 * evaluation of the functions (GetTable) over the data's scalar range.  Nothing of the
 * mapper's control-point walk is used; on linear functions it agrees with the exact model.
 */
#ifndef NNSReferenceImage_h
#define NNSReferenceImage_h

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace nnsreference
{
/**
 * A rendered image in linear [0, 1] colour.  RGB holds 3 * Width * Height values, pixel (i, j)
 * at 3 * (i + Width * j), row 0 at the bottom as in VTK's images.  Coverage holds, per pixel,
 * 1 - the total transmittance of the volume (0 off the volume's footprint).
 */
struct ReferenceImage
{
  int Width = 0;
  int Height = 0;
  std::vector<double> RGB;
  std::vector<double> Coverage;
};

/**
 * What a ray segment through one tetrahedron contributes: its intensity is
 * I = Front * C0 + Back * C1 for the colours C0 at its entry and C1 at its exit, its opacity is
 * Opacity = 1 - exp(-OpticalDepth).  Front + Back equals Opacity up to the quadrature error.
 */
struct SegmentWeights
{
  double Front = 0.0;        // 1 - zeta
  double Back = 0.0;         // zeta - T(l)
  double OpticalDepth = 0.0; // (tau0 + tau1) l / 2
  double Opacity = 0.0;      // 1 - T(l)
};

namespace detail
{
// Gauss-Legendre, 8 points, moved to [0, 1].  Nodes (1 + x_k) / 2 and weights w_k / 2 for the
// roots x_k of the Legendre polynomial P_8 on [-1, 1].
constexpr int QuadraturePoints = 8;
constexpr double QuadratureNodes[QuadraturePoints] = { 0.01985507175123188415821957,
  0.10166676129318663020422303, 0.23723379504183550709113047, 0.40828267875217509753026193,
  0.59171732124782490246973807, 0.76276620495816449290886953, 0.89833323870681336979577697,
  0.98014492824876811584178043 };
constexpr double QuadratureWeights[QuadraturePoints] = { 0.05061426814518812957626567,
  0.11119051722668723527217800, 0.15685332293894364366898110, 0.18134189168918099148257522,
  0.18134189168918099148257522, 0.15685332293894364366898110, 0.11119051722668723527217800,
  0.05061426814518812957626567 };

// The optical depth that one quadrature piece spans.  On a piece the integrands are e^-f times
// smooth factors with f quadratic in the parameter and varying by at most this much, which the
// 8-point rule integrates to about 1e-15 relative.
constexpr double DepthPerPiece = 2.0;

// Past this optical depth the transmittance (e^-60, about 1e-26) no longer changes either
// weight in double precision, so the rest of the segment is taken as opaque.
constexpr double DepthCutoff = 60.0;

/**
 * The parameter u in [0, 1] at which f(u) = a u + b u^2 reaches depth F, for f increasing on
 * [0, 1] (a >= 0, a + 2 b >= 0) and 0 <= F <= f(1).  The root is written without cancellation.
 */
inline double DepthToParameter(double a, double b, double depth)
{
  const double discriminant = std::max(0.0, a * a + 4.0 * b * depth);
  const double denominator = a + std::sqrt(discriminant);
  return denominator > 0.0 ? std::min(1.0, 2.0 * depth / denominator) : 1.0;
}
}

/**
 * The exact weights of a ray segment of length `length` along which the extinction goes
 * linearly from tau0 to tau1 (negative values count as 0).  Both weights are integrals over the
 * segment's parameter u in [0, 1] of non-negative integrands, with f(u) = a u + b u^2 the
 * optical depth from the entry (a = tau0 l, b = (tau1 - tau0) l / 2):
 *
 *   Front = 1 - zeta     = int_0^1 (1 - e^-f(u)) du          = int -expm1(-f)
 *   Back  = zeta - T(l)  = int_0^1 (e^-f(u) - e^-f(1)) du = int e^-f (-expm1(-(f(1) - f)))
 *
 * with f(1) - f(u) = (1 - u) (a + b (1 + u)).  Relative accuracy is 1e-12 or better from
 * tau l = 1e-8 to beyond 1e4, with tau0 and tau1 as different as one likes.
 */
inline SegmentWeights IntegrateSegment(double tau0, double tau1, double length)
{
  SegmentWeights weights;
  tau0 = std::max(0.0, tau0);
  tau1 = std::max(0.0, tau1);
  length = std::max(0.0, length);
  const double a = tau0 * length;
  const double b = 0.5 * (tau1 - tau0) * length;
  const double depth = 0.5 * (tau0 + tau1) * length;
  weights.OpticalDepth = depth;
  weights.Opacity = -std::expm1(-depth);
  if (!(depth > 0.0) || !std::isfinite(depth))
  {
    if (std::isinf(depth))
    {
      // Opaque at once: all of the entry colour.
      weights.Front = 1.0;
      weights.Opacity = 1.0;
    }
    return weights;
  }
  const double reach = std::min(depth, detail::DepthCutoff);
  const int pieces = std::max(1, static_cast<int>(std::ceil(reach / detail::DepthPerPiece)));
  double front = 0.0;
  double back = 0.0;
  double u0 = 0.0;
  for (int piece = 1; piece <= pieces; ++piece)
  {
    const double u1 = (piece == pieces && reach == depth)
      ? 1.0
      : std::max(u0, detail::DepthToParameter(a, b, reach * piece / pieces));
    const double h = u1 - u0;
    double pieceFront = 0.0;
    double pieceBack = 0.0;
    for (int q = 0; q < detail::QuadraturePoints; ++q)
    {
      const double u = u0 + h * detail::QuadratureNodes[q];
      const double f = u * (a + b * u);
      const double rest = (1.0 - u) * (a + b * (1.0 + u));
      pieceFront += detail::QuadratureWeights[q] * -std::expm1(-f);
      pieceBack += detail::QuadratureWeights[q] * std::exp(-f) * -std::expm1(-rest);
    }
    front += h * pieceFront;
    back += h * pieceBack;
    u0 = u1;
  }
  if (reach < depth)
  {
    // Beyond the cutoff 1 - e^-f is 1 and e^-f - e^-f(1) is 0 to double precision.
    front += 1.0 - u0;
  }
  weights.Front = front;
  weights.Back = back;
  return weights;
}

namespace detail
{
/**
 * A tetrahedron prepared for clipping rays.  Face f is the one opposite vertex f; its plane is
 * Normal[f] . (x - X[Anchor[f]]) = 0, with Normal[f] the cross product of its edges taken from
 * its points in increasing id order, so both tetrahedra that share it compute the same plane.
 * Height[f] is the plane's value at vertex f (its sign says which side is inside); the
 * barycentric coordinate of vertex f is the plane's value divided by Height[f].
 */
struct Tetrahedron
{
  vtkIdType Ids[4];
  vtkIdType Anchor[4];
  double Normal[4][3];
  double Height[4];
  int Box[4]; // the rays it may meet: i0, i1, j0, j1, inclusive
};

struct Segment
{
  int Pixel;    // in the tile
  double Entry; // ray parameter, for the depth order
  double OpticalDepth;
  double Opacity;
  double Intensity[3];
};

// A ray from the near plane (t = 0) to the far plane (t = 1), in world coordinates.
struct Ray
{
  double Origin[3];
  double Direction[3];
  double Length;
};

constexpr int TileSize = 16;

/**
 * The sign that simulation of simplicity gives a plane value that is exactly 0 for the whole
 * ray: the ray is moved by (e, e^2, e^3), e -> 0, the same for every plane.
 */
inline int PerturbedSign(const double normal[3])
{
  for (int c = 0; c < 3; ++c)
  {
    if (normal[c] != 0.0)
    {
      return normal[c] > 0.0 ? 1 : -1;
    }
  }
  return 0;
}

/**
 * Clips `ray` to `tet`; on a hit of positive length writes the parameters of entry and exit and
 * the barycentric coordinates there, and returns true.
 */
inline bool ClipRay(const Tetrahedron& tet, const double* points, const Ray& ray, double& entry,
  double& exit, double entryWeights[4], double exitWeights[4])
{
  double value[4], slope[4];
  entry = 0.0;
  exit = 1.0;
  for (int f = 0; f < 4; ++f)
  {
    const double* anchor = points + 3 * tet.Anchor[f];
    const double* n = tet.Normal[f];
    const double d[3] = { ray.Origin[0] - anchor[0], ray.Origin[1] - anchor[1],
      ray.Origin[2] - anchor[2] };
    value[f] = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    slope[f] = n[0] * ray.Direction[0] + n[1] * ray.Direction[1] + n[2] * ray.Direction[2];
    // Inside is where (value + slope t) has the sign of Height.  The crossing -value / slope is
    // the same number for both tetrahedra on the face (negation is exact).
    const bool positive = tet.Height[f] > 0.0;
    const double sv = positive ? value[f] : -value[f];
    const double ss = positive ? slope[f] : -slope[f];
    if (ss > 0.0)
    {
      entry = std::max(entry, -sv / ss);
    }
    else if (ss < 0.0)
    {
      exit = std::min(exit, -sv / ss);
    }
    else if (sv < 0.0 || (sv == 0.0 && PerturbedSign(n) * (positive ? 1 : -1) <= 0))
    {
      return false;
    }
    if (!(entry < exit))
    {
      return false;
    }
  }
  double entrySum = 0.0, exitSum = 0.0;
  for (int f = 0; f < 4; ++f)
  {
    entryWeights[f] = std::max(0.0, (value[f] + slope[f] * entry) / tet.Height[f]);
    exitWeights[f] = std::max(0.0, (value[f] + slope[f] * exit) / tet.Height[f]);
    entrySum += entryWeights[f];
    exitSum += exitWeights[f];
  }
  for (int f = 0; f < 4; ++f)
  {
    entryWeights[f] = entrySum > 0.0 ? entryWeights[f] / entrySum : 0.25;
    exitWeights[f] = exitSum > 0.0 ? exitWeights[f] / exitSum : 0.25;
  }
  return true;
}

/**
 * The rays of tiles [begin, end) of TileSize x TileSize rays, for vtkSMPTools::For: each ray's
 * segments through the tetrahedra binned to its tile, sorted by depth and composited back to
 * front over the background.  Tiles write disjoint parts of RGB and OpticalDepth.
 */
struct TileRenderer
{
  const std::vector<Tetrahedron>* Tets = nullptr;
  const std::vector<std::vector<int>>* Bins = nullptr;
  const double* Points = nullptr;
  const double* Colors = nullptr;
  const double* Taus = nullptr;
  // alongRays: point scalars, and the functions sampled over [Low, High].
  const double* Scalars = nullptr;
  const std::vector<double>* TableRGB = nullptr;
  const std::vector<double>* TableTau = nullptr;
  double Low = 0.0;
  double High = 1.0;
  double TauMax = 0.0;
  vtkMatrix4x4* NDCToWorld = nullptr;
  const double* Background = nullptr;
  int RaysX = 0;
  int RaysY = 0;
  int TilesX = 0;
  std::vector<double> RGB;          // 3 per ray
  std::vector<double> OpticalDepth; // total, per ray

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Ray rays[TileSize * TileSize];
    std::vector<Segment> segments;
    std::vector<Segment> sorted;
    std::vector<int> start(TileSize * TileSize + 1);
    std::vector<int> next(TileSize * TileSize);
    for (vtkIdType tile = begin; tile < end; ++tile)
    {
      const int x0 = static_cast<int>(tile % this->TilesX) * TileSize;
      const int y0 = static_cast<int>(tile / this->TilesX) * TileSize;
      const int x1 = std::min(x0 + TileSize, this->RaysX) - 1;
      const int y1 = std::min(y0 + TileSize, this->RaysY) - 1;
      for (int j = y0; j <= y1; ++j)
      {
        for (int i = x0; i <= x1; ++i)
        {
          this->MakeRay(i, j, rays[(j - y0) * TileSize + (i - x0)]);
        }
      }
      segments.clear();
      for (int t : (*this->Bins)[tile])
      {
        const Tetrahedron& tet = (*this->Tets)[t];
        for (int j = std::max(y0, tet.Box[2]); j <= std::min(y1, tet.Box[3]); ++j)
        {
          for (int i = std::max(x0, tet.Box[0]); i <= std::min(x1, tet.Box[1]); ++i)
          {
            const int local = (j - y0) * TileSize + (i - x0);
            Segment segment;
            if (this->Intersect(tet, rays[local], segment))
            {
              segment.Pixel = local;
              segments.push_back(segment);
            }
          }
        }
      }
      // Counting sort by ray, then by depth along each ray.
      std::fill(start.begin(), start.end(), 0);
      for (const Segment& s : segments)
      {
        ++start[s.Pixel + 1];
      }
      std::partial_sum(start.begin(), start.end(), start.begin());
      std::copy(start.begin(), start.end() - 1, next.begin());
      sorted.resize(segments.size());
      for (const Segment& s : segments)
      {
        sorted[next[s.Pixel]++] = s;
      }
      for (int j = y0; j <= y1; ++j)
      {
        for (int i = x0; i <= x1; ++i)
        {
          const int local = (j - y0) * TileSize + (i - x0);
          this->Composite(sorted.data() + start[local], sorted.data() + start[local + 1],
            static_cast<std::size_t>(j) * this->RaysX + i);
        }
      }
    }
  }

  // Ray (i, j) samples NDC ((i + 0.5) / RaysX * 2 - 1, (j + 0.5) / RaysY * 2 - 1).
  void MakeRay(int i, int j, Ray& ray) const
  {
    const double x = (i + 0.5) / this->RaysX * 2.0 - 1.0;
    const double y = (j + 0.5) / this->RaysY * 2.0 - 1.0;
    const double nearNDC[4] = { x, y, -1.0, 1.0 };
    const double farNDC[4] = { x, y, 1.0, 1.0 };
    double nearWorld[4], farWorld[4];
    this->NDCToWorld->MultiplyPoint(nearNDC, nearWorld);
    this->NDCToWorld->MultiplyPoint(farNDC, farWorld);
    for (int c = 0; c < 3; ++c)
    {
      ray.Origin[c] = nearWorld[c] / nearWorld[3];
      ray.Direction[c] = farWorld[c] / farWorld[3] - ray.Origin[c];
    }
    ray.Length = vtkMath::Norm(ray.Direction);
  }

  // The segment of `ray` in `tet`, with its intensity and opacity.
  bool Intersect(const Tetrahedron& tet, const Ray& ray, Segment& segment) const
  {
    double entry, exit, atEntry[4], atExit[4];
    if (!ClipRay(tet, this->Points, ray, entry, exit, atEntry, atExit))
    {
      return false;
    }
    if (this->Scalars)
    {
      this->IntegrateAlongRay(tet, atEntry, atExit, (exit - entry) * ray.Length, segment);
      segment.Entry = entry;
      return true;
    }
    double c0[3] = { 0.0, 0.0, 0.0 }, c1[3] = { 0.0, 0.0, 0.0 };
    double tau0 = 0.0, tau1 = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      const vtkIdType id = tet.Ids[k];
      tau0 += atEntry[k] * this->Taus[id];
      tau1 += atExit[k] * this->Taus[id];
      for (int c = 0; c < 3; ++c)
      {
        c0[c] += atEntry[k] * this->Colors[3 * id + c];
        c1[c] += atExit[k] * this->Colors[3 * id + c];
      }
    }
    const SegmentWeights w = IntegrateSegment(tau0, tau1, (exit - entry) * ray.Length);
    segment.Entry = entry;
    segment.OpticalDepth = w.OpticalDepth;
    segment.Opacity = w.Opacity;
    for (int c = 0; c < 3; ++c)
    {
      segment.Intensity[c] = w.Front * c0[c] + w.Back * c1[c];
    }
    return true;
  }

  // Colour and extinction at scalar s, interpolated in the sampled table.
  void Sample(double s, double rgb[3], double& tau) const
  {
    const int last = static_cast<int>(this->TableTau->size()) - 1;
    const double x =
      this->High > this->Low ? (s - this->Low) / (this->High - this->Low) * last : 0.0;
    const double clamped = std::min(static_cast<double>(last), std::max(0.0, x));
    const int k = std::min(last - 1, static_cast<int>(clamped));
    const double t = clamped - k;
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = (1 - t) * (*this->TableRGB)[3 * k + c] + t * (*this->TableRGB)[3 * (k + 1) + c];
    }
    tau = (1 - t) * (*this->TableTau)[k] + t * (*this->TableTau)[k + 1];
  }

  // The segment with the transfer functions applied along it, by fine sub-steps composited
  // front to back.
  void IntegrateAlongRay(const Tetrahedron& tet, const double atEntry[4], const double atExit[4],
    double length, Segment& segment) const
  {
    double s0 = 0.0, s1 = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      s0 += atEntry[k] * this->Scalars[tet.Ids[k]];
      s1 += atExit[k] * this->Scalars[tet.Ids[k]];
    }
    const double tauMax = this->TauMax;
    const double range = this->High > this->Low ? this->High - this->Low : 1.0;
    const double steps = std::max(std::abs(s1 - s0) / range * 2048.0, tauMax * length / 0.02);
    const int n = static_cast<int>(std::min(65536.0, std::max(1.0, std::ceil(steps))));
    const double h = length / n;
    double rgb[3] = { 0.0, 0.0, 0.0 };
    double transmittance = 1.0, depth = 0.0;
    double c0[3], tau0;
    this->Sample(s0, c0, tau0);
    for (int i = 1; i <= n; ++i)
    {
      double c1[3], tau1;
      this->Sample(s0 + (s1 - s0) * i / n, c1, tau1);
      const double d = 0.5 * (tau0 + tau1) * h;
      const double alpha = -std::expm1(-d);
      for (int c = 0; c < 3; ++c)
      {
        rgb[c] += transmittance * alpha * 0.5 * (c0[c] + c1[c]);
        c0[c] = c1[c];
      }
      transmittance *= 1.0 - alpha;
      depth += d;
      tau0 = tau1;
    }
    segment.OpticalDepth = depth;
    segment.Opacity = -std::expm1(-depth);
    std::copy(rgb, rgb + 3, segment.Intensity);
  }

  // C = I + (1 - alpha) C_behind from the rearmost segment forward, over the background.
  void Composite(Segment* first, Segment* last, std::size_t ray)
  {
    std::sort(first, last, [](const Segment& l, const Segment& r) { return l.Entry < r.Entry; });
    double rgb[3] = { this->Background[0], this->Background[1], this->Background[2] };
    double depth = 0.0;
    for (Segment* s = last; s != first;)
    {
      --s;
      const double transmittance = 1.0 - s->Opacity;
      for (int c = 0; c < 3; ++c)
      {
        rgb[c] = s->Intensity[c] + transmittance * rgb[c];
      }
      depth += s->OpticalDepth;
    }
    std::copy(rgb, rgb + 3, this->RGB.begin() + 3 * ray);
    this->OpticalDepth[ray] = depth;
  }
};
}

/**
 * Renders the VTK_TETRA cells of `tetrahedra` (other cells are ignored) as `camera` would show
 * them in a `width` x `height` viewport, over `background`.  `scalarArrayName` names the point
 * array (its component 0) that the transfer functions map; nullptr takes the active point
 * scalars.  `unitDistance` is the volume property's ScalarOpacityUnitDistance.  `model` is the
 * volume's model-to-world matrix (nullptr: identity).  Each pixel averages samplesPerAxis^2
 * rays on a regular grid inside it (1: the pixel centre, as OpenGL samples it).
 *
 * The rays are those that OpenGL rasterises: for the composite projection (camera) matrix P at
 * aspect width / height times `model`, the ray of NDC (x, y) runs from P^-1 (x, y, -1) to
 * P^-1 (x, y, 1), between the near and far clipping planes, for parallel and perspective
 * projections alike.  Returns an image of the background where the array is missing.
 * `alongRays`: apply the transfer functions along the rays (see the file comment) rather than
 * at the vertices.
 */
inline ReferenceImage Render(vtkUnstructuredGrid* tetrahedra, const char* scalarArrayName,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, double unitDistance,
  vtkCamera* camera, vtkMatrix4x4* model, int width, int height, const double background[3],
  int samplesPerAxis = 1, bool alongRays = false)
{
  ReferenceImage image;
  image.Width = std::max(0, width);
  image.Height = std::max(0, height);
  const std::size_t pixels = static_cast<std::size_t>(image.Width) * image.Height;
  image.RGB.resize(3 * pixels);
  image.Coverage.assign(pixels, 0.0);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      image.RGB[3 * p + c] = background[c];
    }
  }
  if (!tetrahedra || !color || !opacity || !camera || pixels == 0 || !tetrahedra->GetPoints() ||
    !(unitDistance > 0.0))
  {
    return image;
  }
  vtkDataArray* scalars = scalarArrayName ? tetrahedra->GetPointData()->GetArray(scalarArrayName)
                                          : tetrahedra->GetPointData()->GetScalars();
  if (!scalars)
  {
    return image;
  }
  const int samples = std::max(1, samplesPerAxis);
  const int raysX = image.Width * samples;
  const int raysY = image.Height * samples;

  // Per point: world position, colour and extinction.
  const vtkIdType numberOfPoints = tetrahedra->GetNumberOfPoints();
  std::vector<double> world(3 * numberOfPoints);
  std::vector<double> colors(3 * numberOfPoints);
  std::vector<double> taus(numberOfPoints);
  std::vector<double> pointScalars(numberOfPoints);
  for (vtkIdType id = 0; id < numberOfPoints; ++id)
  {
    double p[4] = { 0.0, 0.0, 0.0, 1.0 };
    tetrahedra->GetPoints()->GetPoint(id, p);
    if (model)
    {
      double q[4];
      model->MultiplyPoint(p, q);
      for (int c = 0; c < 3; ++c)
      {
        p[c] = q[c] / q[3];
      }
    }
    std::copy(p, p + 3, world.begin() + 3 * id);
    const double s = scalars->GetComponent(id, 0);
    pointScalars[id] = s;
    color->GetColor(s, colors.data() + 3 * id);
    taus[id] = std::max(0.0, opacity->GetValue(s)) / unitDistance;
  }

  // World to NDC, and back.
  vtkNew<vtkMatrix4x4> worldToNDC;
  worldToNDC->DeepCopy(camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(image.Width) / image.Height, -1.0, 1.0));
  vtkNew<vtkMatrix4x4> ndcToWorld;
  vtkMatrix4x4::Invert(worldToNDC, ndcToWorld);

  // The tetrahedra, and the rays each may meet.
  std::vector<detail::Tetrahedron> tets;
  tets.reserve(tetrahedra->GetNumberOfCells());
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (vtkIdType cell = 0; cell < tetrahedra->GetNumberOfCells(); ++cell)
    {
      if (tetrahedra->GetCellType(cell) != VTK_TETRA)
      {
        continue;
      }
      tetrahedra->GetCellPoints(cell, npts, pts);
      detail::Tetrahedron tet;
      std::copy(pts, pts + 4, tet.Ids);
      bool degenerate = false;
      for (int f = 0; f < 4 && !degenerate; ++f)
      {
        vtkIdType face[3];
        for (int k = 0, m = 0; k < 4; ++k)
        {
          if (k != f)
          {
            face[m++] = tet.Ids[k];
          }
        }
        std::sort(face, face + 3);
        const double* p0 = world.data() + 3 * face[0];
        const double* p1 = world.data() + 3 * face[1];
        const double* p2 = world.data() + 3 * face[2];
        const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
        const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
        vtkMath::Cross(e1, e2, tet.Normal[f]);
        tet.Anchor[f] = face[0];
        const double* opposite = world.data() + 3 * tet.Ids[f];
        const double d[3] = { opposite[0] - p0[0], opposite[1] - p0[1], opposite[2] - p0[2] };
        tet.Height[f] = vtkMath::Dot(tet.Normal[f], d);
        // A flat tetrahedron has no volume to integrate.
        degenerate = !(std::abs(tet.Height[f]) > 0.0) || !std::isfinite(tet.Height[f]);
      }
      if (degenerate)
      {
        continue;
      }
      // Its projection, where every vertex is in front of the eye; otherwise every ray.
      double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
      double hi[2] = { -lo[0], -lo[1] };
      bool bounded = true;
      for (int k = 0; k < 4 && bounded; ++k)
      {
        const double* x = world.data() + 3 * tet.Ids[k];
        const double in[4] = { x[0], x[1], x[2], 1.0 };
        double clip[4];
        worldToNDC->MultiplyPoint(in, clip);
        bounded = clip[3] > 0.0;
        for (int c = 0; c < 2 && bounded; ++c)
        {
          lo[c] = std::min(lo[c], clip[c] / clip[3]);
          hi[c] = std::max(hi[c], clip[c] / clip[3]);
        }
      }
      const int rays[2] = { raysX, raysY };
      for (int c = 0; c < 2; ++c)
      {
        // Ray k samples NDC (k + 0.5) / n * 2 - 1; one ray of margin against rounding.
        double first = bounded ? std::ceil((lo[c] + 1.0) * 0.5 * rays[c] - 0.5) - 1.0 : 0.0;
        double last = bounded ? std::floor((hi[c] + 1.0) * 0.5 * rays[c] - 0.5) + 1.0 : rays[c];
        first = std::min(std::max(first, 0.0), static_cast<double>(rays[c]));
        last = std::min(std::max(last, -1.0), rays[c] - 1.0);
        tet.Box[2 * c] = static_cast<int>(first);
        tet.Box[2 * c + 1] = static_cast<int>(last);
      }
      if (tet.Box[0] <= tet.Box[1] && tet.Box[2] <= tet.Box[3])
      {
        tets.push_back(tet);
      }
    }
  }

  // Tetrahedra by tile of rays.
  const int tilesX = (raysX + detail::TileSize - 1) / detail::TileSize;
  const int tilesY = (raysY + detail::TileSize - 1) / detail::TileSize;
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(tilesX) * tilesY);
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    const int* box = tets[t].Box;
    for (int ty = box[2] / detail::TileSize; ty <= box[3] / detail::TileSize; ++ty)
    {
      for (int tx = box[0] / detail::TileSize; tx <= box[1] / detail::TileSize; ++tx)
      {
        bins[static_cast<std::size_t>(ty) * tilesX + tx].push_back(static_cast<int>(t));
      }
    }
  }

  // Every ray, composited per tile.
  detail::TileRenderer tiles;
  tiles.Tets = &tets;
  tiles.Bins = &bins;
  tiles.Points = world.data();
  tiles.Colors = colors.data();
  tiles.Taus = taus.data();
  std::vector<double> tableRGB, tableTau;
  if (alongRays && numberOfPoints > 0)
  {
    constexpr int tableSize = 65537;
    tiles.Low = *std::min_element(pointScalars.begin(), pointScalars.end());
    tiles.High = *std::max_element(pointScalars.begin(), pointScalars.end());
    tableRGB.resize(3 * tableSize);
    tableTau.resize(tableSize);
    color->GetTable(tiles.Low, tiles.High, tableSize, tableRGB.data());
    opacity->GetTable(tiles.Low, tiles.High, tableSize, tableTau.data());
    for (double& tau : tableTau)
    {
      tau = std::max(0.0, tau) / unitDistance;
      tiles.TauMax = std::max(tiles.TauMax, tau);
    }
    tiles.Scalars = pointScalars.data();
    tiles.TableRGB = &tableRGB;
    tiles.TableTau = &tableTau;
  }
  tiles.NDCToWorld = ndcToWorld;
  tiles.Background = background;
  tiles.RaysX = raysX;
  tiles.RaysY = raysY;
  tiles.TilesX = tilesX;
  tiles.RGB.resize(3 * static_cast<std::size_t>(raysX) * raysY);
  tiles.OpticalDepth.assign(static_cast<std::size_t>(raysX) * raysY, 0.0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(bins.size()), tiles);
  const std::vector<double>& rayRGB = tiles.RGB;
  const std::vector<double>& rayDepth = tiles.OpticalDepth;

  // Average the rays of each pixel.
  const double share = 1.0 / (static_cast<double>(samples) * samples);
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      double rgb[3] = { 0.0, 0.0, 0.0 };
      double coverage = 0.0;
      for (int sj = 0; sj < samples; ++sj)
      {
        for (int si = 0; si < samples; ++si)
        {
          const std::size_t r =
            static_cast<std::size_t>(j * samples + sj) * raysX + (i * samples + si);
          for (int c = 0; c < 3; ++c)
          {
            rgb[c] += rayRGB[3 * r + c];
          }
          coverage += -std::expm1(-rayDepth[r]);
        }
      }
      const std::size_t p = static_cast<std::size_t>(j) * image.Width + i;
      for (int c = 0; c < 3; ++c)
      {
        image.RGB[3 * p + c] = rgb[c] * share;
      }
      image.Coverage[p] = coverage * share;
    }
  }
  return image;
}

/**
 * Render with the colour, scalar opacity and unit distance of `property`'s component 0.
 */
inline ReferenceImage Render(vtkUnstructuredGrid* tetrahedra, const char* scalarArrayName,
  vtkVolumeProperty* property, vtkCamera* camera, vtkMatrix4x4* model, int width, int height,
  const double background[3], int samplesPerAxis = 1, bool alongRays = false)
{
  return Render(tetrahedra, scalarArrayName, property->GetRGBTransferFunction(0),
    property->GetScalarOpacity(0), property->GetScalarOpacityUnitDistance(0), camera, model, width,
    height, background, samplesPerAxis, alongRays);
}

/**
 * The root-mean-square difference, in 8-bit units over R, G and B, between `rendered` (unsigned
 * char RGB or RGBA, row 0 at the bottom, as vtkWindowToImageFilter gives it) and `reference`
 * (taken as 255 times its clamped [0, 1] values, unrounded), over the pixels where the
 * reference's Coverage exceeds `coverageThreshold`.  A renderer exact but for rounding to 8
 * bits scores about 0.29.  Returns infinity when the sizes or formats differ and NaN when no
 * pixel is covered, so that a test comparing the result with a tolerance fails.
 */
inline double RMSError(
  vtkImageData* rendered, const ReferenceImage& reference, double coverageThreshold = 0.01)
{
  if (!rendered)
  {
    return std::numeric_limits<double>::infinity();
  }
  int dims[3];
  rendered->GetDimensions(dims);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(rendered->GetPointData()->GetScalars());
  if (dims[0] != reference.Width || dims[1] != reference.Height || dims[2] != 1 || !pixels ||
    pixels->GetNumberOfComponents() < 3 ||
    pixels->GetNumberOfTuples() != static_cast<vtkIdType>(reference.Coverage.size()))
  {
    return std::numeric_limits<double>::infinity();
  }
  const int components = pixels->GetNumberOfComponents();
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < reference.Coverage.size(); ++p)
  {
    if (!(reference.Coverage[p] > coverageThreshold))
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double expected = 255.0 * std::min(1.0, std::max(0.0, reference.RGB[3 * p + c]));
      const double got = pixels->GetValue(static_cast<vtkIdType>(p) * components + c);
      sum += (got - expected) * (got - expected);
    }
    ++count;
  }
  return count ? std::sqrt(sum / (3.0 * static_cast<double>(count)))
               : std::numeric_limits<double>::quiet_NaN();
}

/**
 * The reference as an unsigned char RGB image (rounded, clamped), for writing PNGs.
 */
inline vtkSmartPointer<vtkImageData> ToImage(const ReferenceImage& reference)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(reference.Width, reference.Height, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(reference.Width) * reference.Height);
  for (std::size_t v = 0; v < reference.RGB.size(); ++v)
  {
    const double x = std::min(1.0, std::max(0.0, reference.RGB[v]));
    rgb->SetValue(
      static_cast<vtkIdType>(v), static_cast<unsigned char>(std::floor(255.0 * x + 0.5)));
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}
}

#endif
