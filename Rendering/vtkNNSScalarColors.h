// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSScalarColors.h
 * @brief  The scalars mapped to colours and extinctions per point or cell, in floating point,
 * with no OpenGL in it (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering": each vertex of a tetrahedron has a
 * colour C and an extinction coefficient tau, linear across the tetrahedron.  Here, as in
 * VTK's projected tetrahedra, C comes from the colour transfer function (or directly from
 * dependent components) and tau = scalar opacity / ScalarOpacityUnitDistance per world unit;
 * both are kept in floating point, not bytes.  A NaN or infinite scalar has no colour or
 * opacity: it is drawn transparent (black, no extinction) rather than with whatever the
 * transfer functions make of it.  Not part of the public API.
 */

#ifndef vtkNNSScalarColors_h
#define vtkNNSScalarColors_h

#include "vtkFloatArray.h" // For vtkFloatArray
#include "vtkNew.h"        // For vtkNew
#include "vtkSmartPointer.h"
#include "vtkTimeStamp.h" // For vtkTimeStamp
#include "vtkType.h"

#include <vector>

class vtkAbstractVolumeMapper;
class vtkDataArray;
class vtkDataSet;
class vtkVolumeProperty;

namespace nnsvolume
{

class ScalarColors
{
public:
  /**
   * The vector's magnitude (`magnitude`) or its component `component` (clamped to the
   * components there are), as an array of one component.
   */
  static vtkSmartPointer<vtkDataArray> SingleComponent(
    vtkDataArray* scalars, bool magnitude, int component);

  /**
   * The scalars `mapper` renders from `input` by its scalar mode and array (cellFlag: 1 for
   * cell scalars), or null.  No scalars are reported (an error on `mapper`) once until the
   * mapper (`mapperTime`, its own modification time), the input or the property changes,
   * not every frame.
   */
  vtkDataArray* Find(vtkAbstractVolumeMapper* mapper, vtkMTimeType mapperTime, vtkDataSet* input,
    vtkVolumeProperty* property, int& cellFlag);

  /**
   * Colours (RGBA, A the scalar opacity) and extinctions of the tuples of `mapped` through
   * the property's transfer functions; `scalars`, the array `mapped` was made from, tells
   * which tuples are not finite and whether four dependent unsigned char components are
   * colours in 0..255.  `unitDistance`: ScalarOpacityUnitDistance.  Returns how many tuples
   * have NaN or infinite scalars (drawn transparent).
   */
  vtkIdType Map(
    vtkDataArray* scalars, vtkDataArray* mapped, vtkVolumeProperty* property, double unitDistance);

  vtkIdType GetNumberOfColors() const { return this->Colors->GetNumberOfTuples(); }
  /// RGBA per point or cell, 4 floats each.
  const float* GetColors() const { return this->Colors->GetPointer(0); }
  /// Extinction per world unit, per point or cell.
  const std::vector<double>& GetTau() const { return this->Tau; }

private:
  vtkIdType ClearNonFinite(vtkDataArray* scalars);
  void Extinctions(bool bytes, double unitDistance);

  vtkNew<vtkFloatArray> Colors;
  std::vector<double> Tau;
  vtkTimeStamp NoScalarsReported;
};

}

#endif
