// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSProjectedTetrahedraMapper
 * @brief   Projected-tetrahedra volume mapper ordered by the exact NNS visibility sort.
 *
 * vtkNNSProjectedTetrahedraMapper renders the tetrahedra of a vtkUnstructuredGrid by the
 * Projected Tetrahedra algorithm of Shirley and Tuckman, as extended by Stein, Becker & Max
 * (1994), section "Volume Rendering".  Its cells are composited in the order of a
 * vtkNNSVisibilitySort (section "The Sorting Algorithm"), which needs no cell adjacency and
 * so orders grids with cavities and sliding interfaces as well as convex ones; any other
 * vtkVisibilitySort can be set with SetVisibilitySort().
 *
 * This first version composites each tetrahedron with the projection, classification and
 * compositing of vtkOpenGLProjectedTetrahedraMapper.  The paper's texture-lookup opacity
 * and Williams-Max thick-vertex colour, and cells other than tetrahedra, are added by
 * overriding ProjectTetrahedra().
 *
 * @sa vtkNNSVisibilitySort vtkOpenGLProjectedTetrahedraMapper
 */

#ifndef vtkNNSProjectedTetrahedraMapper_h
#define vtkNNSProjectedTetrahedraMapper_h

#include "NNSVolumeRenderingModule.h" // For export macro
#include "vtkOpenGLProjectedTetrahedraMapper.h"

class NNSVOLUMERENDERING_EXPORT vtkNNSProjectedTetrahedraMapper
  : public vtkOpenGLProjectedTetrahedraMapper
{
public:
  static vtkNNSProjectedTetrahedraMapper* New();
  vtkTypeMacro(vtkNNSProjectedTetrahedraMapper, vtkOpenGLProjectedTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  /**
   * The visibility sort defaults to a vtkNNSVisibilitySort.
   */
  vtkNNSProjectedTetrahedraMapper();
  ~vtkNNSProjectedTetrahedraMapper() override;

private:
  vtkNNSProjectedTetrahedraMapper(const vtkNNSProjectedTetrahedraMapper&) = delete;
  void operator=(const vtkNNSProjectedTetrahedraMapper&) = delete;
};

#endif
