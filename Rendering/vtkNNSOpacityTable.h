// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSOpacityTable.h
 * @brief  The contents of TEXTURE_OPACITY's lookup table of 1 - exp(-u), with no OpenGL in
 * it (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering": the opacity 1 - exp(-tau l) of a
 * tetrahedron's thick vertex is not interpolated linearly across the fan (that gives the Mach
 * bands of the paper's Figure 2) but looked up per fragment in a texture.  The paper indexes
 * a 2-D table by the interpolated tau and l, for hardware that could not multiply per
 * fragment; the fragment shader forms u = tau l from the same interpolated values and looks
 * 1 - exp(-u) up in this 1-D table: the same function, from a table of a few thousand
 * entries instead of a million.
 *
 * The table covers every optical depth: entry i holds u = R t / (1 - t), t = i / (n - 1) and R
 * the range, so no depth is ever clamped below its opacity.  The last entry (t = 1) is
 * infinite depth, opacity 1.
 *
 * vtkNNSProjectedTetrahedraMapper uploads the table as a texture (vtkTextureObject).  Not
 * part of the public API.
 */

#ifndef vtkNNSOpacityTable_h
#define vtkNNSOpacityTable_h

#include <vector>

namespace nnsvolume
{

class OpacityTable
{
public:
  /**
   * Compute the table: `size` entries at range `range`.  Returns false, doing nothing, when
   * size and range are those of the last Update.
   */
  bool Update(int size, double range);

  /// Forget the size and range, so that the next Update computes the table again.
  void Invalidate() { this->Size = 0; }

  /// Entries of the table (0 before the first Update).
  int GetSize() const { return this->Size; }

  /// 1 - exp(-u) at entry i, u = R t / (1 - t).
  const std::vector<float>& GetTable() const { return this->Table; }

private:
  int Size = 0;
  double Range = 0;
  std::vector<float> Table;
};

}

#endif
