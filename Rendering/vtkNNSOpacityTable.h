// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSOpacityTable.h
 * @brief  The contents of TEXTURE_OPACITY's lookup tables of 1 - exp(-tau l), with no OpenGL
 * in it (private).
 *
 * Stein, Becker & Max (1994), section "Volume Rendering": the opacity 1 - exp(-tau l) of a
 * tetrahedron's thick vertex is not interpolated linearly across the fan (that gives the Mach
 * bands of the paper's Figure 2) but looked up per fragment in a texture.  Two tables:
 *
 * - the 1-D table of 1 - exp(-u), u = tau l interpolated from 0 at the thin vertices, where
 *   the extinction tau is constant over the tetrahedron;
 * - the 2-D table of 1 - exp(-tau l), indexed by the interpolated tau and l, where it varies.
 *
 * Both cover every optical depth: 1-D entry i holds u = R t / (1 - t), t = i / (n - 1) and R
 * the range; 2-D entry (i, j) holds tau = T ti / (1 - ti) and l = L tj / (1 - tj), T the
 * largest extinction and L the longest edge, so no value is ever clamped below its opacity.
 * The last entry along an axis (t = 1) is infinite depth, opacity 1.
 *
 * vtkNNSProjectedTetrahedraMapper uploads the tables as textures (vtkTextureObject).  Not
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
   * Compute the tables for these scales: `size` entries in the 1-D table at range `range`,
   * `size2` x `size2` in the 2-D one at extinction `tauScale` and length `lengthScale`.
   * Returns false, doing nothing, when size, range and scales are those of the last Update
   * (size2 follows from size in the mapper).
   */
  bool Update(int size, double range, double tauScale, double lengthScale, int size2);

  /// Forget the scales, so that the next Update computes the tables again.
  void Invalidate() { this->Size = 0; }

  /// Entries of the 1-D table (0 before the first Update), and along each axis of the 2-D one.
  int GetSize() const { return this->Size; }
  int GetSize2() const { return this->Size2; }

  /// 1 - exp(-u) at entry i, u = R t / (1 - t).
  const std::vector<float>& GetTable1D() const { return this->Table1D; }
  /// 1 - exp(-tau l), row j (the length) after row j - 1, entry i along the row (tau).
  const std::vector<float>& GetTable2D() const { return this->Table2D; }

private:
  int Size = 0, Size2 = 0;
  double Range = 0, TauScale = 0, LengthScale = 0;
  std::vector<float> Table1D, Table2D;
};

}

#endif
