// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSPreIntegrationTable.h
 * @brief  PRE_INTEGRATED_COLOR's node table: the colour and the opacity transfer functions'
 * control points merged into one sorted table, with no OpenGL in it (private).
 *
 * Beyond Stein, Becker & Max (1994): the scalar, not the colour, is interpolated to where a
 * pixel's ray enters and leaves a tetrahedron, and the fragment shader integrates the
 * emission-absorption model of the paper's section "Volume Rendering" through the transfer
 * functions themselves.  For piecewise-linear functions that is exact when the ray's segment
 * is cut at every control point of either function: this table holds those points, sorted,
 * each with the colour and the extinction there (5 doubles per node: scalar, R, G, B,
 * extinction per world unit), two nodes at a scalar where a function jumps.  Functions that
 * are not piecewise linear in RGB (a midpoint or sharpness other than 0.5 and 0, a colour
 * space other than RGB, log scale) are sampled 32 times between their points.
 *
 * The scalars are kept in the table's units, (s - offset) / scale, so that the table spans
 * [0, 1]; the point scalars are given in the same units, which the shader reads in float.
 * The tables the shader looks segments up in are built from these nodes (SegmentTable).
 * Not part of the public API.
 */

#ifndef vtkNNSPreIntegrationTable_h
#define vtkNNSPreIntegrationTable_h

#include "vtkType.h"

#include <cstddef>
#include <vector>

class vtkColorTransferFunction;
class vtkDataArray;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace nnsvolume
{

class PreIntegrationTable
{
public:
  /// The most nodes a table holds (65,536, with the two of a jump counted apart).
  static constexpr int MaximumNodes = 65536;

  /**
   * Both functions' control points merged into one sorted table, 5 doubles per node (scalar,
   * R, G, B, extinction = max(0, opacity) / unitDistance), the finite ends of `dataRange`
   * added as points; where a function has two nodes at one scalar (a jump) or the functions'
   * values differ just below and above a scalar, the node below comes first.  Past
   * MaximumNodes the table ends (`truncated` set): the last node's values then hold above it.
   */
  static std::vector<double> Merge(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity,
    double unitDistance, const double dataRange[2], bool* truncated = nullptr);

  /**
   * The table of the property's first component's functions (a grey function as an RGB one)
   * over the range of the finite `scalars` (component 0), and those scalars in the table's
   * units (NaN where not finite).  Returns whether the node table differs from the last one.
   */
  bool Build(vtkDataArray* scalars, vtkVolumeProperty* property, double unitDistance);

  std::size_t GetNumberOfNodes() const { return this->Nodes.size() / 5; }
  /// Whether the last Build's functions had more than MaximumNodes nodes.
  bool IsTruncated() const { return this->Truncated; }
  /// 5 doubles per node: scalar, R, G, B, extinction per world unit.
  const std::vector<double>& GetNodes() const { return this->Nodes; }
  /// The nodes' scalars in the table's units, ascending.
  const std::vector<double>& GetNodeScalars() const { return this->NodeScalars; }
  /// The point scalars of the last Build in the table's units.
  const std::vector<double>& GetScalars() const { return this->Scalars; }
  /// The table's units: s is (s - offset) / scale in them.
  double GetOffset() const { return this->Offset; }
  double GetScale() const { return this->Scale; }

private:
  std::vector<double> Nodes;
  std::vector<double> NodeScalars;
  std::vector<double> Scalars;
  double Offset = 0, Scale = 1;
  bool Truncated = false;
};

}

#endif
