// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSPreIntegrationTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nnsvolume
{
namespace
{
// The function's own node at x, if it has one there: the first of several at one scalar, or
// the last with `above`; -1 if none.  xs: its nodes' scalars, ascending.
int NodeAt(const std::vector<double>& xs, double x, bool above)
{
  const auto range = std::equal_range(xs.begin(), xs.end(), x);
  if (range.first == range.second)
  {
    return -1;
  }
  return static_cast<int>((above ? range.second - 1 : range.first) - xs.begin());
}

// A function's values just below and just above x: its own nodes at x where it has them
// (the first and the last of two at one scalar), else its value there.
void ColorAt(vtkColorTransferFunction* color, const std::vector<double>& colorX, double x,
  bool above, double rgb[3])
{
  const int found = NodeAt(colorX, x, above);
  if (found < 0)
  {
    color->GetColor(x, rgb);
    return;
  }
  double node[6];
  color->GetNodeValue(found, node);
  std::copy(node + 1, node + 4, rgb);
}

double OpacityAt(
  vtkPiecewiseFunction* opacity, const std::vector<double>& opacityX, double x, bool above)
{
  const int found = NodeAt(opacityX, x, above);
  if (found < 0)
  {
    return opacity->GetValue(x);
  }
  double node[4];
  opacity->GetNodeValue(found, node);
  return node[1];
}

// Equally spaced scalars in each interval of the sorted xs, as many as maximumNodes allow
// (at most 32 to an interval).
void SampleIntervals(std::vector<double>& xs, int maximumNodes)
{
  const int parts =
    static_cast<int>(std::max<size_t>(1, std::min<size_t>(32, maximumNodes / (2 * xs.size()))));
  std::vector<double> sampled;
  for (size_t i = 0; i + 1 < xs.size(); ++i)
  {
    for (int p = 0; p < parts; ++p)
    {
      sampled.push_back(xs[i] + (xs[i + 1] - xs[i]) * p / parts);
    }
  }
  sampled.push_back(xs.back());
  xs.swap(sampled);
}

// The scalars of the functions' control points (colorX, opacityX); true when both are
// piecewise linear in RGB between them.
bool ControlPoints(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity,
  std::vector<double>& colorX, std::vector<double>& opacityX)
{
  bool linear = color->GetColorSpace() == VTK_CTF_RGB && color->GetScale() == VTK_CTF_LINEAR;
  for (int i = 0; i < color->GetSize(); ++i)
  {
    double node[6];
    color->GetNodeValue(i, node);
    colorX.push_back(node[0]);
    linear = linear && node[4] == 0.5 && node[5] == 0.0;
  }
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    opacityX.push_back(node[0]);
    linear = linear && node[2] == 0.5 && node[3] == 0.0;
  }
  return linear;
}

// The property's colour function of component 0: a grey function as an RGB one.
vtkSmartPointer<vtkColorTransferFunction> ColorFunction(vtkVolumeProperty* property)
{
  vtkSmartPointer<vtkColorTransferFunction> color = property->GetRGBTransferFunction(0);
  if (property->GetColorChannels(0) != 1)
  {
    return color;
  }
  vtkPiecewiseFunction* grey = property->GetGrayTransferFunction(0);
  color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AllowDuplicateScalarsOn();
  color->SetClamping(grey->GetClamping());
  for (int i = 0; i < grey->GetSize(); ++i)
  {
    double node[4];
    grey->GetNodeValue(i, node);
    color->AddRGBPoint(node[0], node[1], node[1], node[1], node[2], node[3]);
  }
  return color;
}
}

//------------------------------------------------------------------------------
std::vector<double> PreIntegrationTable::Merge(vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, double unitDistance, const double dataRange[2], bool* truncated)
{
  std::vector<double> colorX, opacityX;
  const bool linear = ControlPoints(color, opacity, colorX, opacityX);
  std::vector<double> xs = colorX;
  xs.insert(xs.end(), opacityX.begin(), opacityX.end());
  for (int k = 0; k < 2; ++k)
  {
    if (std::isfinite(dataRange[k]))
    {
      xs.push_back(dataRange[k]);
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  if (!linear && xs.size() > 1)
  {
    // Not linear between the points: sample each interval.
    SampleIntervals(xs, MaximumNodes);
  }
  std::vector<double> nodes;
  for (double x : xs)
  {
    if (nodes.size() / 5 + 2 > static_cast<size_t>(MaximumNodes))
    {
      if (truncated)
      {
        *truncated = true;
      }
      break;
    }
    double below[5] = { x, 0, 0, 0, 0 }, above[5] = { x, 0, 0, 0, 0 };
    ColorAt(color, colorX, x, false, below + 1);
    ColorAt(color, colorX, x, true, above + 1);
    below[4] = std::max(0.0, OpacityAt(opacity, opacityX, x, false)) / unitDistance;
    above[4] = std::max(0.0, OpacityAt(opacity, opacityX, x, true)) / unitDistance;
    nodes.insert(nodes.end(), below, below + 5);
    if (!std::equal(below, below + 5, above))
    {
      nodes.insert(nodes.end(), above, above + 5);
    }
  }
  return nodes;
}

//------------------------------------------------------------------------------
bool PreIntegrationTable::Build(
  vtkDataArray* scalars, vtkVolumeProperty* property, double unitDistance)
{
  const vtkIdType n = scalars->GetNumberOfTuples();
  double range[2] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double value = scalars->GetComponent(i, 0);
    if (std::isfinite(value))
    {
      range[0] = std::min(range[0], value);
      range[1] = std::max(range[1], value);
    }
  }
  this->Truncated = false;
  std::vector<double> nodes = Merge(
    ColorFunction(property), property->GetScalarOpacity(0), unitDistance, range, &this->Truncated);
  const bool changed = nodes != this->Nodes;
  this->Nodes.swap(nodes);
  const size_t count = this->Nodes.size() / 5;
  this->Offset = count > 0 ? this->Nodes[0] : 0.0;
  const double width = count > 0 ? this->Nodes[5 * (count - 1)] - this->Offset : 0.0;
  this->Scale = width > 0 && std::isfinite(width) ? width : 1.0;
  this->Scalars.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double value = scalars->GetComponent(i, 0);
    this->Scalars[i] = std::isfinite(value) ? (value - this->Offset) / this->Scale
                                            : std::numeric_limits<double>::quiet_NaN();
  }
  this->NodeScalars.resize(count);
  for (size_t k = 0; k < count; ++k)
  {
    this->NodeScalars[k] = (this->Nodes[5 * k] - this->Offset) / this->Scale;
  }
  return changed;
}

}
