// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSPistonSource
 * @brief   The paper's Figure 3 mesh: a piston inside a cylinder, meshed with hexahedra.
 *
 * Stein, Becker & Max (1994), section "The Sorting Algorithm", motivate a sort that needs
 * no cell adjacency with "a mesh of a piston in a cylinder" (their Figure 3): cells that
 * meet on only part of their faces (a sliding interface) and a mesh that is not convex.
 * This source makes such a mesh, the project's built-in dataset:
 *
 * - the cylinder wall, an annulus of inner radius 1 and outer radius 1.4, height 3;
 * - the piston, a disk of radius 1 and height 0.8 inside it, whose side faces lie on the
 *   wall's inner faces but are layered differently along the axis (the sliding interface);
 * - the cylinder head, a disk of radius 1.4 and height 0.4 on top of the wall, whose
 *   layering does not match the wall's top faces either.
 *
 * The empty combustion chamber between the piston crown and the head is a cavity.  The
 * disks are O-grids (a square core and rings of quadrilaterals on radial rays), so every
 * cell is a convex hexahedron with planar faces.
 *
 * Point data "Temperature" (kelvin, hottest in the chamber, slightly asymmetric so that
 * views differ) is the active scalar; cell data "Part" is 0 for the wall, 1 for the
 * piston, 2 for the head.
 */

#ifndef vtkNNSPistonSource_h
#define vtkNNSPistonSource_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class NNSVOLUMESORTING_EXPORT vtkNNSPistonSource : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkNNSPistonSource* New();
  vtkTypeMacro(vtkNNSPistonSource, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of cells along a quarter of the circumference; the rest of the mesh is refined
   * in proportion.  Default 4 (1136 hexahedra).
   */
  vtkSetClampMacro(Resolution, int, 1, 64);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Where the piston is along its stroke: 0 at the bottom of the cylinder, 1 at the top
   * (leaving a chamber of 0.2 under the head).  Default 0.5.
   */
  vtkSetClampMacro(PistonPosition, double, 0.0, 1.0);
  vtkGetMacro(PistonPosition, double);
  ///@}

protected:
  vtkNNSPistonSource();
  ~vtkNNSPistonSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution = 4;
  double PistonPosition = 0.5;

private:
  vtkNNSPistonSource(const vtkNNSPistonSource&) = delete;
  void operator=(const vtkNNSPistonSource&) = delete;
};

#endif
