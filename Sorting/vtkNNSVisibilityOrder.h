// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSVisibilityOrder
 * @brief   Adds each cell's place in the exact back-to-front order as cell data.
 *
 * vtkNNSVisibilityOrder runs vtkNNSVisibilitySort (Stein, Becker & Max 1994, "The Sorting
 * Algorithm") on its input for a camera and passes the input through with two cell
 * arrays, so that the order can be coloured by, inspected and compared:
 *
 * - "VisibilityRank" (vtkIdType): the cell's position in the back-to-front order, 0 for
 *   the cell drawn first; -1 for cells the sort skips (not linear 3-D cells, bad ids);
 * - "VisibilityCycle" (unsigned char): 1 for the cells that took part in a cycle the sort
 *   had to break (no order is right for them), else 0.
 *
 * The camera is required; the order follows its projection (parallel or perspective).
 *
 * @sa vtkNNSVisibilitySort
 */

#ifndef vtkNNSVisibilityOrder_h
#define vtkNNSVisibilityOrder_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkCamera;
class vtkNNSVisibilitySort;

class NNSVOLUMESORTING_EXPORT vtkNNSVisibilityOrder : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkNNSVisibilityOrder* New();
  vtkTypeMacro(vtkNNSVisibilityOrder, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The camera to order the cells for.  No default: the filter reports an error without one.
   */
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * The sort's method: vtkNNSVisibilitySort::EXACT (default), NNS_LIST or ROUGH.
   */
  vtkSetClampMacro(Method, int, 0, 2);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * The sort's least face tolerance, as a fraction of a cell's diameter.  Default 1e-6.
   */
  vtkSetClampMacro(ToleranceFloor, double, 0.0, 1.0);
  vtkGetMacro(ToleranceFloor, double);
  ///@}

  /**
   * The output depends on the camera too.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkNNSVisibilityOrder();
  ~vtkNNSVisibilityOrder() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ForwardWarning(vtkObject* caller, unsigned long event, void* message);

  vtkCamera* Camera = nullptr;
  int Method = 0;
  double ToleranceFloor = 1e-6;

private:
  vtkNNSVisibilityOrder(const vtkNNSVisibilityOrder&) = delete;
  void operator=(const vtkNNSVisibilityOrder&) = delete;
};

#endif
