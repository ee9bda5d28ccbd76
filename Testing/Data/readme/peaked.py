"""The README's picture of a peaked opacity function: VTK's stock mapper, nnsvolume's default
colour (Williams-Max), PRE_INTEGRATED_COLOR and the true picture (the transfer functions applied
along the rays, nnsvolume.reference_image(along_rays=True)), side by side, with each panel's RMS
error against the last.

    PYTHONPATH=build/lib/python3.11/dist-packages xvfb-run -a /usr/bin/python3 \
        Testing/Data/readme/peaked.py Testing/Data/readme/peaked.png
"""
import sys

import numpy as np
import vtk

import nnsvolume
from nnsvolume.cli import _write_image
from nnsvolume.scene import grab_window, make_window

SIZE = 200
wavelet = vtk.vtkRTAnalyticSource()
wavelet.SetWholeExtent(-6, 6, -6, 6, -6, 6)
tetrahedra = vtk.vtkDataSetTriangleFilter()
tetrahedra.SetInputConnection(wavelet.GetOutputPort())
tetrahedra.Update()
grid = tetrahedra.GetOutput()
low, high = grid.GetPointData().GetScalars().GetRange()
colour = vtk.vtkColorTransferFunction()
colour.AddRGBPoint(low, 0.1, 0.2, 0.85)
colour.AddRGBPoint(0.5 * (low + high), 0.95, 0.95, 0.4)
colour.AddRGBPoint(high, 0.85, 0.1, 0.1)
opacity = vtk.vtkPiecewiseFunction()  # a tent 6 % of the range wide at 55 %, peak 1
for t, value in ((0.52, 0.0), (0.55, 1.0), (0.58, 0.0)):
    opacity.AddPoint(low + t * (high - low), value)
prop = vtk.vtkVolumeProperty()
prop.SetColor(colour)
prop.SetScalarOpacity(opacity)
prop.SetScalarOpacityUnitDistance(1.5)
camera = vtk.vtkCamera()
camera.SetFocalPoint(0, 0, 0)
camera.SetPosition(0, -40, 0)
camera.SetViewUp(0, 0, 1)
camera.Azimuth(30)
camera.Elevation(20)
camera.OrthogonalizeViewUp()
camera.SetClippingRange(20, 60)


def draw(mapper):
    mapper.SetInputData(grid)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetActiveCamera(camera)
    window = make_window(renderer, (SIZE, SIZE))
    window.Render()
    return grab_window(window)


panels = [("VTK stock", draw(vtk.vtkOpenGLProjectedTetrahedraMapper()))]
for label, method in (("nnsvolume default (Williams-Max)",
                       nnsvolume.vtkNNSProjectedTetrahedraMapper.WILLIAMS_MAX_COLOR),
                      ("pre-integrated", nnsvolume.vtkNNSProjectedTetrahedraMapper.PRE_INTEGRATED_COLOR)):
    mapper = nnsvolume.vtkNNSProjectedTetrahedraMapper()
    mapper.SetColorMethod(method)
    panels.append((label, draw(mapper)))
true, coverage = nnsvolume.reference_image(grid, prop, camera, size=(SIZE, SIZE),
                                           with_coverage=True, along_rays=True)
for label, pixels in panels:
    print(f"{label}: RMS {nnsvolume.rms_error(pixels, true, coverage):.2f} / 255")
_write_image(np.ascontiguousarray(np.concatenate([p for _, p in panels] + [true], axis=1)),
           sys.argv[1] if len(sys.argv) > 1 else "peaked.png")
