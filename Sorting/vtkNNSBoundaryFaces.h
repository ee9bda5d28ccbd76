// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSBoundaryFaces.h
 * @brief  The mesh's boundary faces that the exterior space is built of, and their pieces
 *         as fragments for its tree (private).
 *
 * A boundary face here is a face of a boundary cell with planes that no other cell has, and
 * whose plane the cell trusts (ConvexCells::FacePlane::Delta >= 0).  The BSP tree of these
 * faces (vtkNNSBoundaryTree.h) cuts the empty space around the mesh into convex leaves, as
 * BSP-XMPVO does (Comba et al. 1999; see vtkNNSExteriorSpace.h).
 */

#ifndef vtkNNSBoundaryFaces_h
#define vtkNNSBoundaryFaces_h

#include "vtkNNSConvexCells.h"
#include "vtkNNSConvexPolygon.h"

#include <cstdint>
#include <vector>

namespace nnsvolume
{

class BoundaryFaces
{
public:
  /// A boundary face, or a piece of one, with its cell and outward plane.
  struct Fragment
  {
    ConvexPolygon Points;
    std::int32_t Cell;
    ConvexPolygon::Plane Plane;
  };

  /// The boundary faces of `cells`, whose planes must be computed (the object keeps a
  /// reference to `cells`).
  explicit BoundaryFaces(const ConvexCells& cells);

  /// Is face f of cell c a boundary face?  A polyhedron's faces from the eighth on share one
  /// boundary bit (ConvexCells::IsBoundaryFace): those another cell has too are not.
  bool IsBoundaryFace(vtkIdType c, int f) const;

  /// visit(c, f, plane) for each boundary face with a trusted plane, by cell and face.
  template <typename Visit>
  void ForEach(Visit&& visit) const
  {
    const ConvexCells& cells = this->Cells;
    const vtkIdType n = cells.GetNumberOfCells();
    for (vtkIdType c = 0; c < n; ++c)
    {
      if (!cells.IsBoundary(c) || !cells.HasPlanes(c))
      {
        continue;
      }
      const FacePlane* planes = cells.Planes(c);
      for (int f = 0; f < cells.NumberOfFaces(c); ++f)
      {
        if (this->IsBoundaryFace(c, f) && planes[f].Delta >= 0)
        {
          visit(c, f, planes[f]);
        }
      }
    }
  }

  /// The bounding box (xmin, xmax, ymin, ...) of the faces' points; empty (xmin > xmax)
  /// where there is no face.
  void ComputeBounds(const double* model, double bounds[6]) const;

  /// The faces as fragments: a flat one as it is (pressed onto its plane), a warped one as
  /// the fan of triangles from its smallest-id vertex, each on its own plane, so that the
  /// faces still close the mesh's boundary without cracks (a warped face pressed onto one
  /// plane would open them).  A face is flat where its points lie within 100 eps of its
  /// plane.  `smallest` becomes the least size of a fragment (the largest distance of its
  /// points from its first), infinity where there is none.
  std::vector<Fragment> MakeFragments(const double* model, double eps, double& smallest) const;

private:
  void AddFace(vtkIdType c, int f, const FacePlane& facePlane, const double* model, double eps,
    std::vector<Fragment>& fragments, double& smallest) const;

  const ConvexCells& Cells;
  // 256 * cell + face for each face from the eighth on that two cells share.
  std::vector<std::int64_t> SharedLate;
};

}

#endif
