// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSScalarColors.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace nnsvolume
{

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> ScalarColors::SingleComponent(
  vtkDataArray* scalars, bool magnitude, int component)
{
  const int components = scalars->GetNumberOfComponents();
  const int which = std::max(0, std::min(component, components - 1));
  vtkNew<vtkDoubleArray> single;
  single->SetNumberOfTuples(scalars->GetNumberOfTuples());
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    double value = 0;
    if (magnitude)
    {
      for (int k = 0; k < components; ++k)
      {
        const double x = scalars->GetComponent(i, k);
        value += x * x;
      }
      value = std::sqrt(value);
    }
    else
    {
      value = scalars->GetComponent(i, which);
    }
    single->SetValue(i, value);
  }
  return single;
}

//------------------------------------------------------------------------------
vtkDataArray* ScalarColors::Find(vtkAbstractVolumeMapper* mapper, vtkMTimeType mapperTime,
  vtkDataSet* input, vtkVolumeProperty* property, int& cellFlag)
{
  const int scalarMode = mapper->GetScalarMode();
  const int accessMode = mapper->GetArrayAccessMode();
  const char* arrayName = mapper->GetArrayName();
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, scalarMode, accessMode, mapper->GetArrayId(), arrayName, cellFlag);
  if (scalars)
  {
    return scalars;
  }
  const bool report = this->NoScalarsReported < mapperTime ||
    this->NoScalarsReported < input->GetMTime() || this->NoScalarsReported < property->GetMTime();
  if (!report)
  {
    return nullptr;
  }
  this->NoScalarsReported.Modified();
  const bool byName = accessMode == VTK_GET_ARRAY_BY_NAME &&
    (scalarMode == VTK_SCALAR_MODE_USE_POINT_FIELD_DATA ||
      scalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
  if (byName)
  {
    const bool cells = scalarMode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA;
    vtkErrorWithObjectMacro(mapper, << "No " << (cells ? "cell" : "point") << " array named '"
                                    << (arrayName ? arrayName : "") << "' to render.");
  }
  else
  {
    vtkErrorWithObjectMacro(mapper, << "Can't use projected tetrahedra without scalars!");
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkIdType ScalarColors::Map(
  vtkDataArray* scalars, vtkDataArray* mapped, vtkVolumeProperty* property, double unitDistance)
{
  vtkProjectedTetrahedraMapper::MapScalarsToColors(this->Colors, property, mapped);
  // Four dependent unsigned char components are colours in 0..255.
  const bool bytes = !property->GetIndependentComponents() &&
    scalars->GetNumberOfComponents() == 4 && scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  const vtkIdType nonFinite = this->ClearNonFinite(scalars);
  this->Extinctions(bytes, unitDistance);
  return nonFinite;
}

//------------------------------------------------------------------------------
// The colours of tuples with a NaN or infinite scalar or colour made transparent black.
vtkIdType ScalarColors::ClearNonFinite(vtkDataArray* scalars)
{
  const vtkIdType count = this->Colors->GetNumberOfTuples();
  float* c = this->Colors->GetPointer(0);
  vtkIdType nonFinite = 0;
  const int components = scalars->GetNumberOfComponents();
  for (vtkIdType i = 0; i < count && i < scalars->GetNumberOfTuples(); ++i)
  {
    bool finite = true;
    for (int k = 0; k < components; ++k)
    {
      finite = finite && std::isfinite(scalars->GetComponent(i, k));
    }
    for (int k = 0; k < 4; ++k)
    {
      finite = finite && std::isfinite(c[4 * i + k]);
    }
    if (!finite)
    {
      c[4 * i] = c[4 * i + 1] = c[4 * i + 2] = c[4 * i + 3] = 0.0f;
      ++nonFinite;
    }
  }
  return nonFinite;
}

//------------------------------------------------------------------------------
// Byte colours scaled to 0..1, and the extinctions max(0, A) / unitDistance.
void ScalarColors::Extinctions(bool bytes, double unitDistance)
{
  const vtkIdType count = this->Colors->GetNumberOfTuples();
  float* c = this->Colors->GetPointer(0);
  this->Tau.resize(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (bytes)
    {
      for (int k = 0; k < 4; ++k)
      {
        c[4 * i + k] /= 255.0f;
      }
    }
    const double tau = std::max(0.0, static_cast<double>(c[4 * i + 3])) / unitDistance;
    this->Tau[i] = std::isfinite(tau) ? tau : 0.0;
  }
}

}
