// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSTetrahedronProjection.h"

#include "vtkNNSCellChecks.h" // For Orientation
#include "vtkNNSRayIntegral.h"

#include "vtkMath.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace nnsvolume
{
namespace
{
constexpr double Inside = -1e-7; // relative: barycentric coordinates, edge parameters

// Class 1: the vertex that projects inside the triangle of the other three, best scored.
bool ClassOne(const ProjectedCorner* const c[4], const double x[4], const double y[4],
  TetrahedronProjection& result)
{
  double extent = 0;
  for (int i = 1; i < 4; ++i)
  {
    extent = std::max(extent, std::max(std::abs(x[i] - x[0]), std::abs(y[i] - y[0])));
  }
  // Areas and cross products below this are those of points that coincide on screen.
  const double degenerate = 1e-14 * extent * extent;
  int best = -1;
  double bestScore = -DBL_MAX, bestWeights[3] = { 0, 0, 0 };
  for (int i = 0; i < 4; ++i)
  {
    const int j = (i + 1) % 4, k = (i + 2) % 4, m = (i + 3) % 4;
    const double area = (x[k] - x[j]) * (y[m] - y[j]) - (x[m] - x[j]) * (y[k] - y[j]);
    if (!(std::abs(area) > degenerate))
    {
      continue;
    }
    const double bj = ((x[k] - x[i]) * (y[m] - y[i]) - (x[m] - x[i]) * (y[k] - y[i])) / area;
    const double bk = ((x[m] - x[i]) * (y[j] - y[i]) - (x[j] - x[i]) * (y[m] - y[i])) / area;
    const double bm = 1 - bj - bk;
    const double score = std::min(bj, std::min(bk, bm));
    if (score > bestScore)
    {
      best = i;
      bestScore = score;
      bestWeights[0] = bj;
      bestWeights[1] = bk;
      bestWeights[2] = bm;
    }
  }
  if (best < 0 || bestScore < Inside)
  {
    return false;
  }
  const int i = best, j = (i + 1) % 4, k = (i + 2) % 4, m = (i + 3) % 4;
  const double bj = std::max(0.0, bestWeights[0]), bk = std::max(0.0, bestWeights[1]),
               bm = std::max(0.0, bestWeights[2]);
  // Perspective-correct: screen weights over w are the weights in space.
  double lj = bj / c[j]->Clip[3], lk = bk / c[k]->Clip[3], lm = bm / c[m]->Clip[3];
  const double sum = lj + lk + lm;
  lj /= sum;
  lk /= sum;
  lm /= sum;
  ProjectedCorner face = Lerp(*c[j], *c[k], lj + lk > 0 ? lk / (lj + lk) : 0.0);
  face = Lerp(face, *c[m], lm);
  const bool vertexInFront = c[i]->Eye[2] >= face.Eye[2];
  result.Front = vertexInFront ? *c[i] : face;
  result.Back = vertexInFront ? face : *c[i];
  result.Thin[0] = j;
  result.Thin[1] = k;
  result.Thin[2] = m;
  result.ThinCount = 3;
  result.Class = 1;
  return true;
}

// Class 2: the pair of opposite edges that cross on screen, best scored.
bool ClassTwo(const ProjectedCorner* const c[4], const double x[4], const double y[4],
  TetrahedronProjection& result)
{
  static const int pairs[3][4] = { { 0, 1, 2, 3 }, { 0, 2, 1, 3 }, { 0, 3, 1, 2 } };
  int best = -1;
  double bestScore = -DBL_MAX, bestS = 0, bestT = 0;
  for (int p = 0; p < 3; ++p)
  {
    const int a = pairs[p][0], b = pairs[p][1], cc = pairs[p][2], d = pairs[p][3];
    const double rx = x[b] - x[a], ry = y[b] - y[a], sx = x[d] - x[cc], sy = y[d] - y[cc];
    const double denominator = rx * sy - ry * sx;
    // Parallel on screen (relative to the edges' lengths): they do not cross.
    if (!(std::abs(denominator) > 1e-14 * (rx * rx + ry * ry + sx * sx + sy * sy)))
    {
      continue;
    }
    const double qx = x[cc] - x[a], qy = y[cc] - y[a];
    const double s = (qx * sy - qy * sx) / denominator;
    const double t = (qx * ry - qy * rx) / denominator;
    const double score = std::min(std::min(s, 1 - s), std::min(t, 1 - t));
    if (score > bestScore)
    {
      best = p;
      bestScore = score;
      bestS = s;
      bestT = t;
    }
  }
  if (best < 0 || bestScore < Inside)
  {
    return false;
  }
  const int a = pairs[best][0], b = pairs[best][1], cc = pairs[best][2], d = pairs[best][3];
  const double s = std::min(1.0, std::max(0.0, bestS));
  const double t = std::min(1.0, std::max(0.0, bestT));
  // Screen parameters to parameters in space: s w_a / ((1 - s) w_b + s w_a).
  const double wa = c[a]->Clip[3], wb = c[b]->Clip[3], wc = c[cc]->Clip[3], wd = c[d]->Clip[3];
  const ProjectedCorner first = Lerp(*c[a], *c[b], s * wa / ((1 - s) * wb + s * wa));
  const ProjectedCorner second = Lerp(*c[cc], *c[d], t * wc / ((1 - t) * wd + t * wc));
  const bool firstInFront = first.Eye[2] >= second.Eye[2];
  result.Front = firstInFront ? first : second;
  result.Back = firstInFront ? second : first;
  result.Thin[0] = a;
  result.Thin[1] = cc;
  result.Thin[2] = b;
  result.Thin[3] = d;
  result.ThinCount = 4;
  result.Class = 2;
  return true;
}

// Is piece p behind piece q (across their shared face), seen from the eye?
bool Behind(const std::vector<ProjectedCorner>& corners, const std::array<int, 4>& p,
  const std::array<int, 4>& q, bool parallel)
{
  int shared[3], apex = -1, count = 0;
  for (int a : p)
  {
    if (std::find(q.begin(), q.end(), a) != q.end())
    {
      if (count < 3)
      {
        shared[count] = a;
      }
      ++count;
    }
    else
    {
      apex = a;
    }
  }
  if (count != 3 || apex < 0)
  {
    return false;
  }
  const double* a = corners[shared[0]].Eye;
  const double* b = corners[shared[1]].Eye;
  const double* d = corners[shared[2]].Eye;
  const double origin[3] = { 0, 0, 0 };
  const double towardsEye[3] = { a[0], a[1], a[2] + 1 };
  const double eyeSide = Orientation(a, b, d, parallel ? towardsEye : origin);
  const double pSide = Orientation(a, b, d, corners[apex].Eye);
  return (eyeSide > 0) != (pSide > 0);
}

// The pieces meet face to face; at most three: the first permutation that puts no piece after
// one it is behind.
void OrderPieces(const std::vector<ProjectedCorner>& corners,
  std::vector<std::array<int, 4>>& pieces, bool parallel)
{
  std::vector<int> order(pieces.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    order[i] = static_cast<int>(i);
  }
  do
  {
    bool consistent = true;
    for (size_t i = 0; consistent && i < order.size(); ++i)
    {
      for (size_t j = i + 1; consistent && j < order.size(); ++j)
      {
        consistent = !Behind(corners, pieces[order[j]], pieces[order[i]], parallel);
      }
    }
    if (consistent)
    {
      break;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  std::vector<std::array<int, 4>> ordered;
  for (int p : order)
  {
    ordered.push_back(pieces[p]);
  }
  pieces.swap(ordered);
}
}

//------------------------------------------------------------------------------
ProjectedCorner Lerp(const ProjectedCorner& a, const ProjectedCorner& b, double t)
{
  ProjectedCorner c;
  for (int k = 0; k < 3; ++k)
  {
    c.Eye[k] = a.Eye[k] + t * (b.Eye[k] - a.Eye[k]);
    c.Color[k] = a.Color[k] + t * (b.Color[k] - a.Color[k]);
  }
  for (int k = 0; k < 4; ++k)
  {
    c.Clip[k] = a.Clip[k] + t * (b.Clip[k] - a.Clip[k]);
  }
  c.Tau = a.Tau + t * (b.Tau - a.Tau);
  c.Scalar = a.Scalar + t * (b.Scalar - a.Scalar);
  return c;
}

//------------------------------------------------------------------------------
TetrahedronProjection ProjectTetrahedron(const ProjectedCorner* const corners[4])
{
  double x[4], y[4];
  for (int i = 0; i < 4; ++i)
  {
    x[i] = corners[i]->Clip[0] / corners[i]->Clip[3];
    y[i] = corners[i]->Clip[1] / corners[i]->Clip[3];
  }
  // Otherwise a tetrahedron with a face seen edge-on was dropped as if it had no area,
  // leaving dark wedges in axis-aligned views.
  TetrahedronProjection result;
  if (!ClassOne(corners, x, y, result))
  {
    ClassTwo(corners, x, y, result);
  }
  return result;
}

//------------------------------------------------------------------------------
int ClipToNearPlane(const ProjectedCorner* const c[4], bool parallel,
  std::vector<ProjectedCorner>& cut, std::vector<std::array<int, 4>>& pieces)
{
  cut.clear();
  pieces.clear();
  double h[4];
  int in[4], out[4], ni = 0, no = 0;
  for (int i = 0; i < 4; ++i)
  {
    h[i] = c[i]->Clip[2] + c[i]->Clip[3];
    (h[i] >= 0 ? in[ni++] : out[no++]) = i;
  }
  if (ni == 4 || ni == 0)
  {
    return ni;
  }
  auto at = [&](int a, int b) { return Lerp(*c[a], *c[b], h[a] / (h[a] - h[b])); };
  if (ni == 1)
  {
    cut = { *c[in[0]], at(in[0], out[0]), at(in[0], out[1]), at(in[0], out[2]) };
    pieces = { { 0, 1, 2, 3 } };
  }
  else if (ni == 3)
  {
    // A wedge: the three inside corners and the cuts towards the outside one.
    cut = { *c[in[0]], *c[in[1]], *c[in[2]], at(in[0], out[0]), at(in[1], out[0]),
      at(in[2], out[0]) };
    pieces = { { 0, 1, 2, 5 }, { 0, 1, 5, 4 }, { 0, 4, 5, 3 } };
  }
  else
  {
    // Two inside: a wedge with triangles (in0, cut00, cut01) and (in1, cut10, cut11).
    cut = { *c[in[0]], at(in[0], out[0]), at(in[0], out[1]), *c[in[1]], at(in[1], out[0]),
      at(in[1], out[1]) };
    pieces = { { 0, 1, 2, 5 }, { 0, 1, 5, 4 }, { 0, 4, 5, 3 } };
  }
  OrderPieces(cut, pieces, parallel);
  return ni;
}

//------------------------------------------------------------------------------
void ThickVertexValues(const TetrahedronProjection& projection, ThickColor color,
  bool linearOpacity, double rgb[3], double opacity[2])
{
  const ProjectedCorner& front = projection.Front;
  const ProjectedCorner& back = projection.Back;
  const double l = std::sqrt(vtkMath::Distance2BetweenPoints(front.Eye, back.Eye));
  const double meanTau = 0.5 * (front.Tau + back.Tau);
  if (color == ThickColor::Average)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] = 0.5 * (front.Color[k] + back.Color[k]);
    }
  }
  else if (color == ThickColor::WilliamsMax)
  {
    double alpha;
    SegmentColor(front.Color, front.Tau, back.Color, back.Tau, l, rgb, alpha);
  }
  opacity[0] = opacity[1] = 0;
  if (linearOpacity)
  {
    opacity[0] = -std::expm1(-meanTau * l);
  }
  else
  {
    opacity[0] = meanTau;
    opacity[1] = l;
  }
}
}
