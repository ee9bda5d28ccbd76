// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSOpacityTable.h"

#include "vtkType.h"

#include <cmath>

namespace nnsvolume
{

//------------------------------------------------------------------------------
bool OpacityTable::Update(int size, double range, double tauScale, double lengthScale, int size2)
{
  if (this->Size == size && this->Range == range && this->TauScale == tauScale &&
    this->LengthScale == lengthScale)
  {
    return false;
  }
  this->Table1D.resize(size);
  for (int i = 0; i < size; ++i)
  {
    const double t = static_cast<double>(i) / (size - 1);
    this->Table1D[i] = t >= 1 ? 1.0f : static_cast<float>(-std::expm1(-range * t / (1 - t)));
  }
  this->Table2D.resize(static_cast<size_t>(size2) * size2);
  for (int j = 0; j < size2; ++j)
  {
    const double tl = static_cast<double>(j) / (size2 - 1);
    for (int i = 0; i < size2; ++i)
    {
      const double tt = static_cast<double>(i) / (size2 - 1);
      const double tau = tt >= 1 ? VTK_DOUBLE_MAX : tauScale * tt / (1 - tt);
      const double l = tl >= 1 ? VTK_DOUBLE_MAX : lengthScale * tl / (1 - tl);
      const double u = (tt <= 0 || tl <= 0) ? 0.0 : tau * l;
      this->Table2D[static_cast<size_t>(j) * size2 + i] =
        std::isfinite(u) ? static_cast<float>(-std::expm1(-u)) : 1.0f;
    }
  }
  this->Size = size;
  this->Size2 = size2;
  this->Range = range;
  this->TauScale = tauScale;
  this->LengthScale = lengthScale;
  return true;
}

}
