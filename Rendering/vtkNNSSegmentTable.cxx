// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSSegmentTable.h"

#include "vtkNNSPreIntegrationTable.h"
#include "vtkNNSRayIntegral.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace nnsvolume
{
namespace
{
constexpr int Stride = 5; // doubles per node: scalar, R, G, B, extinction

// The values (R, G, B, extinction) at u of the piece running from node n to node n + 1; the
// end nodes' values beyond the table.
void PieceValue(const std::vector<double>& nodes, long n, double u, double value[4])
{
  const long count = static_cast<long>(nodes.size() / Stride);
  if (n < 0 || n + 1 >= count)
  {
    const double* node = nodes.data() + Stride * (n < 0 ? 0 : count - 1);
    std::copy(node + 1, node + 5, value);
    return;
  }
  const double* a = nodes.data() + Stride * n;
  const double* b = a + Stride;
  const double t = b[0] > a[0] ? std::min(1.0, std::max(0.0, (u - a[0]) / (b[0] - a[0]))) : 0.0;
  for (int c = 0; c < 4; ++c)
  {
    value[c] = a[1 + c] + (b[1 + c] - a[1 + c]) * t;
  }
}

// The piece whose open interval holds u: the last node at or below u (-1 below the first).
long PieceAt(const std::vector<double>& scalars, double u)
{
  return static_cast<long>(std::upper_bound(scalars.begin(), scalars.end(), u) - scalars.begin()) -
    1;
}

std::vector<double> ScalarsOf(const std::vector<double>& nodes)
{
  std::vector<double> scalars(nodes.size() / Stride);
  for (size_t k = 0; k < scalars.size(); ++k)
  {
    scalars[k] = nodes[Stride * k];
  }
  return scalars;
}
}

//------------------------------------------------------------------------------
void SegmentTable::Integrate(
  const std::vector<double>& nodes, double sFront, double sBack, double kappa, double rgba[4])
{
  IntegrateOver(nodes, ScalarsOf(nodes), sFront, sBack, kappa, rgba);
}

//------------------------------------------------------------------------------
void SegmentTable::IntegrateOver(const std::vector<double>& nodes,
  const std::vector<double>& scalars, double sFront, double sBack, double kappa, double rgba[4])
{
  std::fill(rgba, rgba + 4, 0.0);
  if (nodes.size() < Stride || !(sFront != sBack))
  {
    return;
  }
  const double low = std::min(sFront, sBack), high = std::max(sFront, sBack);
  // The cuts: the segment's ends and every node strictly between them, ascending.
  std::vector<double> cuts = { low };
  const auto first = std::upper_bound(scalars.begin(), scalars.end(), low);
  const auto last = std::lower_bound(scalars.begin(), scalars.end(), high);
  for (auto it = first; it < last; ++it)
  {
    if (*it > cuts.back())
    {
      cuts.push_back(*it);
    }
  }
  cuts.push_back(high);
  const bool up = sBack > sFront;
  double transmittance = 1;
  const size_t pieces = cuts.size() - 1;
  for (size_t p = 0; p < pieces; ++p)
  {
    const size_t q = up ? p : pieces - 1 - p;
    const double u0 = cuts[q], u1 = cuts[q + 1];
    const long n = PieceAt(scalars, 0.5 * (u0 + u1));
    double v0[4], v1[4];
    PieceValue(nodes, n, up ? u0 : u1, v0);
    PieceValue(nodes, n, up ? u1 : u0, v1);
    double color[3], alpha;
    SegmentColor(v0, v0[3], v1, v1[3], kappa * (u1 - u0), color, alpha);
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] += transmittance * alpha * color[c];
    }
    transmittance *= 1 - alpha;
  }
  rgba[3] = 1 - transmittance;
}

//------------------------------------------------------------------------------
double SegmentTable::OpticalDepth(const std::vector<double>& nodes, double s)
{
  const size_t count = nodes.size() / Stride;
  if (count == 0)
  {
    return 0;
  }
  double depth = 0;
  for (size_t n = 0; n + 1 < count; ++n)
  {
    const double* a = nodes.data() + Stride * n;
    const double* b = a + Stride;
    if (s <= a[0])
    {
      break;
    }
    if (b[0] <= a[0])
    {
      continue; // a jump
    }
    const double end = std::min(s, b[0]);
    double at[4];
    PieceValue(nodes, static_cast<long>(n), end, at);
    depth += 0.5 * (std::max(a[4], 0.0) + std::max(at[3], 0.0)) * (end - a[0]);
  }
  return depth;
}

//------------------------------------------------------------------------------
bool SegmentTable::Update(const PreIntegrationTable& table, double lengthScale)
{
  const std::vector<double>& source = table.GetNodes();
  const std::vector<double>& scalars = table.GetNodeScalars();
  std::vector<double> nodes(source.size());
  for (size_t k = 0; k < scalars.size(); ++k)
  {
    nodes[Stride * k] = scalars[k];
    std::copy_n(source.data() + Stride * k + 1, 3, nodes.data() + Stride * k + 1);
    nodes[Stride * k + 4] = std::min(source[Stride * k + 4] * lengthScale, 1e30);
  }
  if (nodes == this->Source && lengthScale == this->SourceLengthScale && !this->Colors.empty())
  {
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  this->Build(nodes);
  this->Source.swap(nodes);
  this->SourceLengthScale = lengthScale;
  this->BuildTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

//------------------------------------------------------------------------------
// The colour table, layer by layer of kappa: each cell's integral up and down, then each
// row composited from its front scalar outwards.
void SegmentTable::Build(const std::vector<double>& nodes)
{
  constexpr int n = ScalarSamples;
  const double total = OpticalDepth(nodes, 1.0);
  this->BuildDepths(nodes, total);
  this->Colors.assign(static_cast<size_t>(4) * ColorWidth * ColorHeight, 0.0f);
  if (!(total > 0) || !std::isfinite(total))
  {
    this->LogKappaMin = 0;
    this->LogKappaMax = 1;
    return;
  }
  this->LogKappaMin = std::log(1e-4 / total);
  this->LogKappaMax = std::log(20.0 * (n - 1) / total);
  const std::vector<double> scalars = ScalarsOf(nodes);
  vtkSMPTools::For(0, KappaSamples,
    [&](int begin, int end)
    {
      std::vector<double> up(4 * (n - 1)), down(4 * (n - 1));
      for (int layer = begin; layer < end; ++layer)
      {
        const double kappa = std::exp(
          this->LogKappaMin + (this->LogKappaMax - this->LogKappaMin) * layer / (KappaSamples - 1));
        for (int i = 0; i + 1 < n; ++i)
        {
          const double s0 = static_cast<double>(i) / (n - 1), s1 = (i + 1.0) / (n - 1);
          IntegrateOver(nodes, scalars, s0, s1, kappa, up.data() + 4 * i);
          IntegrateOver(nodes, scalars, s1, s0, kappa, down.data() + 4 * i);
        }
        auto entryAt = [this, layer](int front, int back)
        { return this->Colors.data() + EntryIndex(front, back, layer); };
        for (int front = 0; front < n; ++front)
        {
          // Back scalar j: the cells between front and j, front to back.
          for (int direction = -1; direction <= 1; direction += 2)
          {
            double rgb[3] = { 0, 0, 0 }, transmittance = 1;
            for (int j = front + direction; j >= 0 && j < n; j += direction)
            {
              const double* cell = direction > 0 ? up.data() + 4 * (j - 1) : down.data() + 4 * j;
              for (int c = 0; c < 3; ++c)
              {
                rgb[c] += transmittance * cell[c];
              }
              transmittance *= 1 - cell[3];
              float* entry = entryAt(front, j);
              std::copy(rgb, rgb + 3, entry);
              entry[3] = static_cast<float>(1 - transmittance);
            }
          }
          // sb = sf: the colour at sf, weighted as the neighbouring entries are.
          const float* next = entryAt(front, std::min(front + 1, n - 1));
          const float* previous = entryAt(front, std::max(front - 1, 0));
          const double weight = 0.5 * (next[3] + previous[3]);
          double value[4];
          const double s = static_cast<double>(front) / (n - 1);
          PieceValue(nodes, PieceAt(scalars, s), s, value);
          float* entry = entryAt(front, front);
          for (int c = 0; c < 3; ++c)
          {
            entry[c] = static_cast<float>(value[c] * weight);
          }
          entry[3] = static_cast<float>(weight);
        }
      }
    });
}

//------------------------------------------------------------------------------
// T at DepthSamples scalars, exactly (trapezoids of the linear extinction between nodes),
// split for the shader into a high and a low float.
void SegmentTable::BuildDepths(const std::vector<double>& nodes, double total)
{
  constexpr int m = DepthSamples;
  std::vector<double> depth(m);
  const std::vector<double> scalars = ScalarsOf(nodes);
  // T at every node, then at each entry from the node below it.
  std::vector<double> atNode(scalars.size(), 0.0);
  for (size_t k = 1; k < scalars.size(); ++k)
  {
    atNode[k] = atNode[k - 1] +
      0.5 * (std::max(nodes[Stride * (k - 1) + 4], 0.0) + std::max(nodes[Stride * k + 4], 0.0)) *
        (scalars[k] - scalars[k - 1]);
  }
  for (int i = 0; i < m; ++i)
  {
    const double s = static_cast<double>(i) / (m - 1);
    const long k = PieceAt(scalars, s);
    if (k < 0)
    {
      depth[i] = 0;
      continue;
    }
    double value[4];
    PieceValue(nodes, k, s, value);
    depth[i] = atNode[k] +
      0.5 * (std::max(nodes[Stride * k + 4], 0.0) + std::max(value[3], 0.0)) * (s - scalars[k]);
  }
  depth[m - 1] = std::isfinite(total) ? total : depth[m - 1];
  this->Depths.assign(static_cast<size_t>(4) * m, 0.0f);
  for (int i = 0; i < m; ++i)
  {
    const float high = static_cast<float>(depth[i]);
    this->Depths[4 * i] = high;
    this->Depths[4 * i + 1] = static_cast<float>(depth[i] - high);
    this->Depths[4 * i + 2] = i + 1 < m ? static_cast<float>(depth[i + 1] - depth[i]) : 0.0f;
  }
}

}
