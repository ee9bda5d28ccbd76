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
 * The order is for the camera set with SetCamera(); without one, for a camera built from the
 * Camera* properties below (so that ParaView and scripts can set it as plain values): by
 * default looking down -z at the centre of the input from three times its radius.
 *
 * @sa vtkNNSVisibilitySort
 */

#ifndef vtkNNSVisibilityOrder_h
#define vtkNNSVisibilityOrder_h

#include "NNSVolumeSortingModule.h" // For export macro
#include "vtkNNSVisibilitySort.h"   // For vtkNew member
#include "vtkNew.h"                 // For vtkNew member
#include "vtkUnstructuredGridAlgorithm.h"

class vtkCamera;

class NNSVOLUMESORTING_EXPORT vtkNNSVisibilityOrder : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkNNSVisibilityOrder* New();
  vtkTypeMacro(vtkNNSVisibilityOrder, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The camera to order the cells for.  Default none: the Camera* properties are used.
   */
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * The camera used when none is set: position, focal point, view up, view angle (degrees)
   * and projection.  When the position equals the focal point (the default, both at the
   * origin) the camera looks down -z at the centre of the input from three radii away.
   * Defaults: (0, 0, 0), (0, 0, 0), (0, 1, 0), 30, perspective.
   */
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetClampMacro(CameraViewAngle, double, 1e-3, 179.0);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, bool);
  vtkGetMacro(CameraParallelProjection, bool);
  vtkBooleanMacro(CameraParallelProjection, bool);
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

  /**
   * The sort the filter runs, kept between runs: what it prepared for an input (the cells'
   * faces and planes) serves every later camera until the input changes.  Its statistics
   * (cycles, timings) describe the last run.
   */
  vtkNNSVisibilitySort* GetSort() { return this->Sort; }

protected:
  vtkNNSVisibilityOrder();
  ~vtkNNSVisibilityOrder() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ForwardWarning(vtkObject* caller, unsigned long event, void* message);

  vtkCamera* Camera = nullptr;
  double CameraPosition[3] = { 0, 0, 0 };
  double CameraFocalPoint[3] = { 0, 0, 0 };
  double CameraViewUp[3] = { 0, 1, 0 };
  double CameraViewAngle = 30;
  bool CameraParallelProjection = false;
  int Method = 0;
  double ToleranceFloor = 1e-6;
  vtkNew<vtkNNSVisibilitySort> Sort;

private:
  vtkNNSVisibilityOrder(const vtkNNSVisibilityOrder&) = delete;
  void operator=(const vtkNNSVisibilityOrder&) = delete;
};

#endif
