// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNNSProjectedTetrahedraMapper
 * @brief   Projected tetrahedra with texture-lookup opacity and Williams-Max colours.
 *
 * vtkNNSProjectedTetrahedraMapper volume-renders the convex cells of a vtkUnstructuredGrid
 * (tetrahedra, pyramids, wedges, hexahedra, voxels, prisms, convex polyhedra; no
 * tetrahedralising filter needed) by the Projected Tetrahedra algorithm of Shirley and
 * Tuckman as extended by Stein, Becker & Max (1994), section "Volume Rendering":
 *
 * - the cells are ordered whole by a visibility sort (vtkNNSVisibilitySort, exact, by
 *   default; section "The Sorting Algorithm"), then each is split into tetrahedra drawn
 *   back to front among themselves;
 * - each tetrahedron projects to one to four triangles around a "thick" vertex, the
 *   projection of the segment A0A1 where a viewing ray crosses it;
 * - opacity: TEXTURE_OPACITY (default) looks 1 - exp(-tau l) up in a texture, with the
 *   extinction tau and the length l interpolated across the fan (l from 0 at the thin
 *   vertices): the paper's 2-D table of (tau, l) as a 1-D table of u = tau l, the product
 *   formed per fragment; LINEAR_OPACITY interpolates the opacity itself (Shirley-Tuckman, with
 *   the Mach bands of the paper's Figure 2); EXACT_OPACITY evaluates the exponential per
 *   fragment;
 * - colour: WILLIAMS_MAX_COLOR (default) gives the thick vertex the exact colour of the ray
 *   segment A0A1 with colour and extinction linear along it (Williams and Max 1992) instead
 *   of AVERAGE_COLOR's (C0 + C1) / 2; PER_FRAGMENT_COLOR, beyond the paper, evaluates that
 *   integral (colour and opacity) in the fragment shader from the interpolated front and
 *   back values, so each pixel is the ray integral through the tetrahedron;
 *   PRE_INTEGRATED_COLOR, beyond that, interpolates the scalar (not the colour) to where
 *   the pixel's ray enters and leaves the tetrahedron and integrates the emission-absorption
 *   model through the transfer functions themselves.  Each segment is looked up in
 *   pre-integration tables (Röttger, Kraus & Ertl 2000; Engel, Kraus & Ertl 2001) indexed
 *   by its front and back scalars and its length per unit of scalar, built exactly at their
 *   grid points from both functions' control points (two at a jump), with the opacity exact
 *   from the integral of the extinction: a fragment costs the same whatever the functions,
 *   40 control points or 4,000.  Functions that are not piecewise linear in RGB (a midpoint
 *   or sharpness other than 0.5 and 0, a colour space other than RGB, log scale) are
 *   sampled 32 times between their points.  The tables are built again only when the
 *   functions change (GetLastPreIntegrationTime).  A tetrahedron with a NaN or infinite
 *   scalar at a vertex is left out by this method.
 *
 * The optical model is VTK's: per point (or cell) colour from the colour transfer function
 * and extinction tau = scalar opacity / ScalarOpacityUnitDistance per world unit, source
 * C tau, fragments blended back to front.  Colours and extinctions are kept in floating
 * point; values at the thick vertex and across triangles are perspective-correct; cells
 * crossing the near plane are clipped to it rather than dropped.  Scalar mode, array
 * selection, point and cell scalars, dependent components, the floating-point framebuffer,
 * the volume's model transform and opaque geometry in the scene (depth test) work as with
 * vtkOpenGLProjectedTetrahedraMapper.
 *
 * The opacity table covers every optical depth: its entry t holds the opacity at
 * u = R t / (1 - t), R = OpacityTableRange, so no value is ever clamped below its opacity.
 *
 * @sa vtkNNSVisibilitySort vtkOpenGLProjectedTetrahedraMapper
 */

#ifndef vtkNNSProjectedTetrahedraMapper_h
#define vtkNNSProjectedTetrahedraMapper_h

#include "NNSVolumeRenderingModule.h" // For export macro
#include "vtkOpenGLProjectedTetrahedraMapper.h"

#include <memory> // For std::unique_ptr

class NNSVOLUMERENDERING_EXPORT vtkNNSProjectedTetrahedraMapper
  : public vtkOpenGLProjectedTetrahedraMapper
{
public:
  static vtkNNSProjectedTetrahedraMapper* New();
  vtkTypeMacro(vtkNNSProjectedTetrahedraMapper, vtkOpenGLProjectedTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OpacityMethods
  {
    LINEAR_OPACITY = 0,
    TEXTURE_OPACITY = 1,
    EXACT_OPACITY = 2
  };
  enum ColorMethods
  {
    AVERAGE_COLOR = 0,
    WILLIAMS_MAX_COLOR = 1,
    PER_FRAGMENT_COLOR = 2,
    PRE_INTEGRATED_COLOR = 3
  };

  ///@{
  /**
   * How opacity is computed across each projected tetrahedron.  Default TEXTURE_OPACITY.
   * (PER_FRAGMENT_COLOR integrates opacity with the colour and ignores this.)
   */
  vtkSetClampMacro(OpacityMethod, int, LINEAR_OPACITY, EXACT_OPACITY);
  vtkGetMacro(OpacityMethod, int);
  void SetOpacityMethodToLinear() { this->SetOpacityMethod(LINEAR_OPACITY); }
  void SetOpacityMethodToTexture() { this->SetOpacityMethod(TEXTURE_OPACITY); }
  void SetOpacityMethodToExact() { this->SetOpacityMethod(EXACT_OPACITY); }
  const char* GetOpacityMethodAsString();
  ///@}

  ///@{
  /**
   * How colour is computed.  Default WILLIAMS_MAX_COLOR.  PRE_INTEGRATED_COLOR applies the
   * transfer functions along each ray rather than at the vertices (see the class comment);
   * with cell scalars or dependent components (colours given directly) there is nothing to
   * pre-integrate, and it draws as PER_FRAGMENT_COLOR, with one warning.
   */
  vtkSetClampMacro(ColorMethod, int, AVERAGE_COLOR, PRE_INTEGRATED_COLOR);
  vtkGetMacro(ColorMethod, int);
  void SetColorMethodToAverage() { this->SetColorMethod(AVERAGE_COLOR); }
  void SetColorMethodToWilliamsMax() { this->SetColorMethod(WILLIAMS_MAX_COLOR); }
  void SetColorMethodToPerFragment() { this->SetColorMethod(PER_FRAGMENT_COLOR); }
  void SetColorMethodToPreIntegrated() { this->SetColorMethod(PRE_INTEGRATED_COLOR); }
  const char* GetColorMethodAsString();
  ///@}

  enum VectorModes
  {
    FIRST_COMPONENT = -1,
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  ///@{
  /**
   * How scalars of several independent components are mapped: FIRST_COMPONENT (default, as
   * vtkOpenGLProjectedTetrahedraMapper does), MAGNITUDE (the vector's length) or COMPONENT
   * (component VectorComponent, default 0).  Dependent components (2 or 4, with
   * IndependentComponents off on the volume property) are not affected.
   */
  vtkSetClampMacro(VectorMode, int, FIRST_COMPONENT, COMPONENT);
  vtkGetMacro(VectorMode, int);
  void SetVectorModeToMagnitude() { this->SetVectorMode(MAGNITUDE); }
  void SetVectorModeToComponent() { this->SetVectorMode(COMPONENT); }
  vtkSetClampMacro(VectorComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(VectorComponent, int);
  ///@}

  ///@{
  /**
   * Entries of the opacity table.  It is sampled without filtering (fast on every OpenGL,
   * llvmpipe included): the opacity is off by at most half the step between two entries,
   * less than 2e-4 at the defaults.  Default 4096.
   */
  vtkSetClampMacro(OpacityTableSize, int, 16, 16384);
  vtkGetMacro(OpacityTableSize, int);
  ///@}

  ///@{
  /**
   * The optical depth u = tau l at the middle of the opacity table (entry t holds
   * u = R t / (1 - t)).  Near R the entries are closest in opacity: 1 spaces them most
   * evenly.  Default 1.
   */
  vtkSetClampMacro(OpacityTableRange, double, 1e-6, 1e6);
  vtkGetMacro(OpacityTableRange, double);
  ///@}

  ///@{
  /**
   * Curved cells (quadratic, Lagrange and Bézier tetrahedra, hexahedra, wedges, pyramids) are
   * subdivided into linear cells of their own family on a lattice of 1, 2, 3, 4, 6 or 8
   * divisions per edge: the finest that any of them needs for its isoparametric map to be
   * within CurvedTolerance times the cell's size (its nodes' bounding-box diagonal), and its
   * scalar within CurvedTolerance times the scalar's range, of the linear pieces, as
   * vtkTessellatorFilter bounds its chord and field errors.  All alike, so that neighbours meet
   * face to face.  The pieces are then sorted and drawn as linear cells are.  The subdivision
   * is made when the input, the tolerance or the scalar array changes, not every render.
   * Default 0.005.
   */
  vtkSetClampMacro(CurvedTolerance, double, 1e-4, 1.0);
  vtkGetMacro(CurvedTolerance, double);
  ///@}

  /**
   * The linear cells the last subdivision made of the input's curved cells (0 when it has
   * none), and the seconds it took.
   */
  vtkIdType GetNumberOfCurvedPieces() const;
  double GetLastSubdivisionTime() const;

  /**
   * Tetrahedra drawn in the last render, and how many of them the near plane clipped.
   */
  vtkIdType GetNumberOfRenderedTetrahedra() const;
  vtkIdType GetNumberOfClippedTetrahedra() const;

  /**
   * Seconds the last split of the input's cells into tetrahedra took (0 before the first).
   * The split is done when the input changes, not every render; each split is also logged
   * at vtkLogger's TRACE verbosity.
   */
  double GetLastSplitTime() const;

  /**
   * PRE_INTEGRATED_COLOR: seconds the last build of the pre-integration tables took (0
   * before the first).  They are built again only when a transfer function, the scalar range,
   * the unit distance or the grid's scale changes, not every render; each build is also
   * logged at vtkLogger's TRACE verbosity.
   */
  double GetLastPreIntegrationTime() const;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /**
   * The bounds of the cells this mapper draws: those the sort does not leave out (see
   * vtkNNSVisibilitySort), so that a stray NaN, infinite or far-off point of an unused or
   * skipped cell neither hides the volume (culling) nor spoils a camera reset.
   */
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;

protected:
  /**
   * The visibility sort defaults to a vtkNNSVisibilitySort.
   */
  vtkNNSProjectedTetrahedraMapper();
  ~vtkNNSProjectedTetrahedraMapper() override;

  /**
   * Sort the cells, split them into tetrahedra and draw those back to front.
   */
  void ProjectTetrahedra(
    vtkRenderer* renderer, vtkVolume* volume, vtkOpenGLRenderWindow* window) override;

  /**
   * Fire a progress event (every tenth of the cells), keeping the OpenGL state.
   */
  void ReportProgress(double value, vtkOpenGLRenderWindow* window);

  /**
   * Split the input's cells into tetrahedra when it changed since the last call.
   */
  void AnalyzeInput();

  int OpacityMethod = TEXTURE_OPACITY;
  int ColorMethod = WILLIAMS_MAX_COLOR;
  int OpacityTableSize = 4096;
  double OpacityTableRange = 1.0;
  int VectorMode = FIRST_COMPONENT;
  int VectorComponent = 0;
  double CurvedTolerance = 0.005;

private:
  vtkNNSProjectedTetrahedraMapper(const vtkNNSProjectedTetrahedraMapper&) = delete;
  void operator=(const vtkNNSProjectedTetrahedraMapper&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
