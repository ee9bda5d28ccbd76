// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSOpacityTable.h"

#include <cmath>

namespace nnsvolume
{

//------------------------------------------------------------------------------
bool OpacityTable::Update(int size, double range)
{
  if (this->Size == size && this->Range == range)
  {
    return false;
  }
  this->Table.resize(size);
  for (int i = 0; i < size; ++i)
  {
    const double t = static_cast<double>(i) / (size - 1);
    this->Table[i] = t >= 1 ? 1.0f : static_cast<float>(-std::expm1(-range * t / (1 - t)));
  }
  this->Size = size;
  this->Range = range;
  return true;
}

}
