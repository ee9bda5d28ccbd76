// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSUnstructuredGridVolumeRepresentation
 * @brief   ParaView's unstructured volume representation with the NNS mapper.
 *
 * The volume representation of ParaView's "NNS Volume" mode: vtkUnstructuredGridVolumeRepresentation
 * with vtkNNSProjectedTetrahedraMapper registered as the volume mapper "NNS Projected Tetra"
 * (the default) and its sort, opacity and colour methods as properties.
 *
 * @sa vtkNNSProjectedTetrahedraMapper vtkNNSVisibilitySort
 */

#ifndef vtkNNSUnstructuredGridVolumeRepresentation_h
#define vtkNNSUnstructuredGridVolumeRepresentation_h

#include "NNSVolumeParaViewModule.h" // For export macro
#include "vtkUnstructuredGridVolumeRepresentation.h"

class vtkNNSProjectedTetrahedraMapper;
class vtkNNSVisibilitySort;

class NNSVOLUMEPARAVIEW_EXPORT vtkNNSUnstructuredGridVolumeRepresentation
  : public vtkUnstructuredGridVolumeRepresentation
{
public:
  static vtkNNSUnstructuredGridVolumeRepresentation* New();
  vtkTypeMacro(vtkNNSUnstructuredGridVolumeRepresentation, vtkUnstructuredGridVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The sort's method (vtkNNSVisibilitySort::EXACT, NNS_LIST, ROUGH; default EXACT), the
   * mapper's opacity method (default texture) and colour method (default Williams-Max).
   */
  void SetSortMethod(int method);
  int GetSortMethod();
  void SetOpacityMethod(int method);
  int GetOpacityMethod();
  void SetColorMethod(int method);
  int GetColorMethod();
  ///@}

protected:
  vtkNNSUnstructuredGridVolumeRepresentation();
  ~vtkNNSUnstructuredGridVolumeRepresentation() override;

  vtkNNSProjectedTetrahedraMapper* NNSMapper;
  vtkNNSVisibilitySort* NNSSort;

private:
  vtkNNSUnstructuredGridVolumeRepresentation(
    const vtkNNSUnstructuredGridVolumeRepresentation&) = delete;
  void operator=(const vtkNNSUnstructuredGridVolumeRepresentation&) = delete;
};

#endif
