"""Helpers that build a volume-rendering scene around vtkNNSProjectedTetrahedraMapper."""

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)

from .NNSVolumeRendering import vtkNNSProjectedTetrahedraMapper
from .NNSVolumeSorting import vtkNNSPistonSource, vtkNNSVisibilitySort


def demo_grid(resolution=4, piston_position=0.5):
    """Return the built-in dataset: the paper's Figure 3 piston inside a cylinder.

    A ``vtkUnstructuredGrid`` of hexahedra (cylinder wall, piston, cylinder head) with a
    sliding interface and a cavity; point scalars ``Temperature``, cell data ``Part``.
    """
    source = vtkNNSPistonSource()
    source.SetResolution(resolution)
    source.SetPistonPosition(piston_position)
    source.Update()
    return source.GetOutput()


def visibility_order(grid, camera, front_to_back=False):
    """Return the ids of the grid's 3-D cells in visibility order for ``camera``.

    Back to front by default (the compositing order of a volume renderer).  Returns a
    numpy array of cell ids; cells that are not 3-D are not in it.
    """
    sort = vtkNNSVisibilitySort()
    sort.SetInput(grid)
    sort.SetCamera(camera)
    if front_to_back:
        sort.SetDirectionToFrontToBack()
    sort.InitTraversal()
    ids = vtkIdTypeArray()
    sort.GetSortedCellIds(ids)
    return vtk_to_numpy(ids).copy() if ids.GetNumberOfTuples() else np.zeros(0, np.int64)


def default_transfer_functions(scalar_range, opacity=(0.08, 0.6)):
    """A black-body colour map and a linear opacity ramp over ``scalar_range``."""
    low, high = scalar_range
    span = (high - low) or 1.0
    colour = vtkColorTransferFunction()
    for t, rgb in ((0.0, (0.15, 0.35, 0.85)), (0.35, (0.55, 0.15, 0.55)),
                   (0.65, (0.95, 0.35, 0.05)), (0.85, (1.0, 0.8, 0.1)), (1.0, (1.0, 1.0, 0.85))):
        colour.AddRGBPoint(low + t * span, *rgb)
    ramp = vtkPiecewiseFunction()
    ramp.AddPoint(low, opacity[0])
    ramp.AddPoint(high, opacity[1])
    return colour, ramp


def make_volume(grid, array=None, unit_distance=0.3, scalar_range=None):
    """A ``vtkVolume`` of ``grid`` mapped by vtkNNSProjectedTetrahedraMapper.

    Every convex linear cell type is rendered directly (tetrahedra, pyramids, wedges,
    hexahedra, voxels, prisms, convex polyhedra).  ``array`` names the point array to colour
    by (default: the active point scalars).
    """
    mapper = vtkNNSProjectedTetrahedraMapper()
    mapper.SetInputData(grid)
    if array:
        data = grid.GetPointData().GetArray(array)
        if data is None:
            raise KeyError(f"no point array named {array!r}")
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectScalarArray(array)
    else:
        data = grid.GetPointData().GetScalars()
        if data is None:
            raise KeyError("the grid has no active point scalars; name an array")
    colour, ramp = default_transfer_functions(scalar_range or data.GetRange())
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(ramp)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.SetInterpolationTypeToLinear()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    return volume


def render(grid, size=(400, 400), array=None, azimuth=30.0, elevation=25.0, zoom=1.0,
           background=(0.08, 0.08, 0.12), unit_distance=0.3, camera=None, offscreen=True):
    """Volume-render ``grid`` and return the picture as a ``(height, width, 3)`` uint8 array.

    The camera looks at the grid along -y with +z up, turned by ``azimuth`` and
    ``elevation`` degrees and magnified by ``zoom``, unless a ``vtkCamera`` is given.
    Needs an X display (under ``xvfb-run`` when headless) on VTK builds without OSMesa/EGL.
    """
    renderer = vtkRenderer()
    renderer.SetBackground(*background)
    renderer.AddVolume(make_volume(grid, array=array, unit_distance=unit_distance))
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1 if offscreen else 0)
    window.SetSize(int(size[0]), int(size[1]))
    window.AddRenderer(renderer)
    if camera is not None:
        renderer.SetActiveCamera(camera)
    else:
        active = renderer.GetActiveCamera()
        active.SetFocalPoint(0, 0, 0)
        active.SetPosition(0, -1, 0)
        active.SetViewUp(0, 0, 1)
        renderer.ResetCamera()
        active.Azimuth(azimuth)
        active.Elevation(elevation)
        active.OrthogonalizeViewUp()
        active.Zoom(zoom)
        renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)
    # VTK's rows run bottom to top.
    result = np.ascontiguousarray(pixels[::-1, :, :3])
    window.Finalize()
    return result
