// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSUnstructuredGridVolumeRepresentation
 * @brief   ParaView's unstructured volume representation with the NNS mapper.
 *
 * The volume representation of ParaView's "NNS Volume" mode:
 * vtkUnstructuredGridVolumeRepresentation with vtkNNSProjectedTetrahedraMapper registered as the
 * first volume mapper (the default) and its sort, opacity and colour methods as properties.
 * GetVolumeMapperNames() lists it and the mappers this ParaView registers, so that the
 * server-manager XML names none of them.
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
#include "vtkNew.h"                  // For vtkNew
#include "vtkSmartPointer.h"         // For vtkSmartPointer
#include "vtkUnstructuredGridVolumeRepresentation.h"

class vtkAbstractVolumeMapper;
class vtkExtractBlockUsingDataAssembly;
class vtkStringArray;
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
   * mapper's opacity method and color method (vtkNNSProjectedTetrahedraMapper's constants
   * and defaults; ParaView sets them from the XML, default TEXTURE_OPACITY and
   * PRE_INTEGRATED_COLOR).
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
   * The sort's UseExteriorSpace (vtkNNSVisibilitySort; default on): the exact sort orders the
   * boundary cells through the convex leaves of the empty space instead of by pair tests in
   * every view.
   */
  void SetUseExteriorSpace(int use);
  int GetUseExteriorSpace();
  ///@}

  ///@{
  /**
   * The mapper's CurvedTolerance (vtkNNSProjectedTetrahedraMapper; default 0.005): quadratic,
   * Lagrange and Bézier cells are subdivided until their geometry and scalar are within it,
   * as fractions of the cell's size and of the scalar range.
   */
  void SetCurvedTolerance(double tolerance);
  double GetCurvedTolerance();
  ///@}

  ///@{
  /**
   * The volume mappers by name, vtkNNSProjectedTetrahedraMapper's first, then those ParaView
   * registers (AddVolumeMapper hides the superclass's to list them).  A null or empty name
   * selects vtkNNSProjectedTetrahedraMapper, the default.
   */
  void AddVolumeMapper(const char* name, vtkAbstractVolumeMapper* mapper);
  vtkStringArray* GetVolumeMapperNames();
  void SetActiveVolumeMapper(const char* name) override;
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

  vtkNew<vtkNNSProjectedTetrahedraMapper> NNSMapper;
  vtkNew<vtkNNSVisibilitySort> NNSSort;
  vtkNew<vtkExtractBlockUsingDataAssembly> BlockExtractor;
  vtkNew<vtkStringArray> VolumeMapperNames;

private:
  vtkNNSUnstructuredGridVolumeRepresentation(
    const vtkNNSUnstructuredGridVolumeRepresentation&) = delete;
  void operator=(const vtkNNSUnstructuredGridVolumeRepresentation&) = delete;
};

#endif
