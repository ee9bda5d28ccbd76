// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSFacePlanes.h
 * @brief  The cells' outward face planes and their tolerances (private).
 *
 * The paper's third and fourth tests evaluate the outward plane of a face, stored "when
 * reading in the topological data-set" (Stein, Becker & Max 1994, "The Sorting Algorithm");
 * for faces that are not quite planar the plane is Newell's, through the face's centre of
 * gravity, with a tolerance delta per face, the largest deviation of a vertex from that
 * plane (section "Non-planar Faces").  ConvexCells::ComputePlanes (vtkNNSFacePlanes.cxx)
 * makes them for the cells that need them, and the planes of the shared faces in floats for
 * the sort's per-view pass; ConvexCells::SharedFaceNormal gives a shared face's plane from
 * the per-view points.
 */

#ifndef vtkNNSFacePlanes_h
#define vtkNNSFacePlanes_h

namespace nnsvolume
{

/// An outward face plane n.x + d = 0 (|n| = 1, model coordinates) and its tolerance.
struct FacePlane
{
  double N[3];
  double D;
  double Delta; // the paper's delta: largest vertex distance from the plane, plus the floor
};

}

#endif
