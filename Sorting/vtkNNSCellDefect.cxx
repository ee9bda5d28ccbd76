// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNNSCellDefect.h"

namespace nnsvolume
{

//------------------------------------------------------------------------------
std::string DescribeDefects(const vtkIdType counts[static_cast<int>(CellDefect::Count)])
{
  static const char* const what[] = { "", "not linear 3-D cells", "with point ids out of range",
    "polyhedra with a bad face list",
    "polyhedra of more than 254 faces or with a face of more than 255 vertices",
    "with NaN or infinite coordinates", "with coordinates beyond 1e100 or a size below 1e-100",
    "of zero volume", "not convex (faces fold over)" };
  std::string text;
  for (int d = 1; d < static_cast<int>(CellDefect::Count); ++d)
  {
    if (counts[d])
    {
      text += (text.empty() ? "" : ", ") + std::to_string(counts[d]) + " " + what[d];
    }
  }
  return text;
}

}
