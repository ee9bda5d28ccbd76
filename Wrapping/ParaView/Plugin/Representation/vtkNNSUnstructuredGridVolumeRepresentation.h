// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSUnstructuredGridVolumeRepresentation
 * @brief   ParaView's unstructured volume representation with the NNS mapper.
 *
 * The volume representation of ParaView's "NNS Volume" mode: vtkUnstructuredGridVolumeRepresentation
 * with vtkNNSProjectedTetrahedraMapper registered as the volume mapper "NNS Projected Tetra"
 * (the default) and its sort, opacity and colour methods as properties.
 *
 * ParaView's representation splits every cell into tetrahedra before its mapper
 * (vtkVolumeRepresentationPreprocessor).  With the NNS mapper active this one gives the mapper
 * the dataset's own cells instead, as the paper means it: the sort orders the cells whole and
 * the mapper splits each one itself.  Composite input is merged from the selected blocks, as
 * ParaView's does, and ghost cells are removed.
 *
 * @sa vtkNNSProjectedTetrahedraMapper vtkNNSVisibilitySort
 */

#ifndef vtkNNSUnstructuredGridVolumeRepresentation_h
#define vtkNNSUnstructuredGridVolumeRepresentation_h

#include "NNSVolumeParaViewModule.h" // For export macro
#include "vtkNew.h"          // For vtkNew
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkUnstructuredGridVolumeRepresentation.h"

class vtkExtractBlockUsingDataAssembly;
class vtkUnstructuredGrid;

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

  ///@{
  /**
   * The blocks of composite input to draw, as in vtkUnstructuredGridVolumeRepresentation
   * (these hide its methods so that this class's own block extraction follows them too).
   */
  void SetActiveAssembly(const char* name);
  void AddBlockSelector(const char* selector);
  void RemoveAllBlockSelectors();
  ///@}

protected:
  vtkNNSUnstructuredGridVolumeRepresentation();
  ~vtkNNSUnstructuredGridVolumeRepresentation() override;

  /// With the NNS mapper active, the input's own cells become the piece to draw.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The input's cells as one vtkUnstructuredGrid (composite input merged), or nullptr.
  vtkSmartPointer<vtkUnstructuredGrid> WholeCells(vtkDataObject* input);

  vtkNNSProjectedTetrahedraMapper* NNSMapper;
  vtkNNSVisibilitySort* NNSSort;
  vtkNew<vtkExtractBlockUsingDataAssembly> BlockExtractor;

private:
  vtkNNSUnstructuredGridVolumeRepresentation(
    const vtkNNSUnstructuredGridVolumeRepresentation&) = delete;
  void operator=(const vtkNNSUnstructuredGridVolumeRepresentation&) = delete;
};

#endif
