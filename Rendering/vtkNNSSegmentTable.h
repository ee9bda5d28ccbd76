// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSSegmentTable.h
 * @brief  PRE_INTEGRATED_COLOR's pre-integration tables: the colour and opacity of every ray
 * segment through the transfer functions, looked up in constant time (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering", take colour and extinction linear
 * along a ray's segment through a tetrahedron; PRE_INTEGRATED_COLOR instead interpolates the
 * scalar, linear along the segment, and applies the transfer functions to it.  A segment is
 * then fixed by its front scalar sf, its back scalar sb and its length l, as in the
 * pre-integration of Röttger, Kraus & Ertl (2000) and Engel, Kraus & Ertl (2001).  This class
 * holds two tables, over the node table's scalar units [0, 1] (PreIntegrationTable):
 *
 * - **optical depth** (exact): with T(s) the integral of the extinction from 0 to s, a
 *   segment's optical depth is l (T(sb) - T(sf)) / (sb - sf).  DepthSamples entries of T,
 *   computed exactly for the piecewise-linear extinction; the shader interpolates them
 *   linearly, from four floats per entry (T split into a high and a low float, and the step to
 *   the next entry) so that the difference of two nearby values keeps its precision;
 * - **colour**: the emission of a segment depends on sf, sb and kappa = l / |sb - sf|, the
 *   ray's length per unit of scalar.  For a fixed kappa, the segment from s_i to s_k is the
 *   segments over the table's cells in between, composited front to back, so the table is
 *   built exactly at its grid points, row by row, from the integral over each cell (the
 *   incremental pre-integration of Lum, Wilson & Ma 2004, with kappa in place of the length).
 *   Each cell's integral is the exact Williams-Max integral (vtkNNSRayIntegral.h) over the
 *   pieces between the nodes inside it.  ScalarSamples^2 front and back scalars and
 *   KappaSamples values of kappa, spaced evenly in log kappa from kappaMin (where every
 *   segment is optically thin: depth at most 1e-4 across the whole range) to kappaMax (where
 *   the mean cell is 20 optical depths thick); outside, kappa is clamped, where the colour no
 *   longer changes.  Each entry holds the premultiplied colour and the opacity, so that the
 *   shader's trilinear interpolation weights colours by their opacity; the shader takes the
 *   colour from the ratio and the opacity from the optical depth table.
 *
 * The cost of a fragment is thus three texture reads whatever the transfer functions; the
 * tables are rebuilt only when the node table or the scale of lengths changes.
 */

#ifndef vtkNNSSegmentTable_h
#define vtkNNSSegmentTable_h

#include <cstddef>
#include <vector>

namespace nnsvolume
{

class PreIntegrationTable;

class SegmentTable
{
public:
  /// Front and back scalars of the colour table, each axis.
  static constexpr int ScalarSamples = 128;
  /// Values of kappa = l / |sb - sf| in the colour table.
  static constexpr int KappaSamples = 48;
  /// Entries of the optical depth table.
  static constexpr int DepthSamples = 4096;
  /// The colour table as a 2-D texture: the kappa layers as tiles of ScalarSamples^2 entries,
  /// TileColumns to a row (1,024 x 768 texels, within every OpenGL 3.2's texture size).
  static constexpr int TileColumns = 8;
  static constexpr int ColorWidth = TileColumns * ScalarSamples;
  static constexpr int ColorHeight = (KappaSamples + TileColumns - 1) / TileColumns * ScalarSamples;

  /// The first of the 4 floats of an entry of the colour table in GetColors().
  static size_t EntryIndex(int front, int back, int layer)
  {
    const size_t x = static_cast<size_t>(layer % TileColumns) * ScalarSamples + front;
    const size_t y = static_cast<size_t>(layer / TileColumns) * ScalarSamples + back;
    return 4 * (y * ColorWidth + x);
  }

  /**
   * The tables for `nodes` (its nodes and its scalar units) with lengths in units of
   * `lengthScale` (extinctions times it).  Built again only when either changed since the last
   * call; returns whether it was.
   */
  bool Update(const PreIntegrationTable& nodes, double lengthScale);

  /// The nodes of the last build: 5 doubles each, the scalar in table units, RGB and the
  /// extinction per unit of the length scale.
  const std::vector<double>& GetNodes() const { return this->Source; }

  /// ColorWidth x ColorHeight RGBA floats, the premultiplied colour and the opacity of each
  /// segment: in the tile of its kappa layer, x the front scalar and y the back one.
  const std::vector<float>& GetColors() const { return this->Colors; }
  /// 4 floats per entry of T at s = i / (DepthSamples - 1): high and low parts of T, the step
  /// to the next entry, 0.
  const std::vector<float>& GetDepths() const { return this->Depths; }
  double GetLogKappaMin() const { return this->LogKappaMin; }
  double GetLogKappaMax() const { return this->LogKappaMax; }
  /// Seconds the last build took.
  double GetBuildTime() const { return this->BuildTime; }

  /**
   * The reference the table is built to match: the premultiplied colour and opacity of the
   * segment from sFront to sBack (table units) at kappa, integrated piece by piece between the
   * nodes (5 doubles each: scalar in table units, RGB, extinction per length unit).
   */
  static void Integrate(
    const std::vector<double>& nodes, double sFront, double sBack, double kappa, double rgba[4]);

  /// The integral of the extinction from 0 to s over the same nodes.
  static double OpticalDepth(const std::vector<double>& nodes, double s);

private:
  static void IntegrateOver(const std::vector<double>& nodes, const std::vector<double>& scalars,
    double sFront, double sBack, double kappa, double rgba[4]);
  void Build(const std::vector<double>& nodes);
  void BuildDepths(const std::vector<double>& nodes, double total);

  std::vector<double> Source; // the nodes of the last build, as given to Build
  double SourceLengthScale = 0;
  std::vector<float> Colors;
  std::vector<float> Depths;
  double LogKappaMin = 0, LogKappaMax = 1;
  double BuildTime = 0;
};

}

#endif
