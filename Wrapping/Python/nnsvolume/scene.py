"""Helpers that build a volume-rendering scene around vtkNNSProjectedTetrahedraMapper."""

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkPiecewiseFunction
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


# Colour maps: (t, r, g, b) nodes over the scalar range, t from 0 to 1.
COLORMAPS = {
    "blackbody": [(0.0, 0.15, 0.35, 0.85), (0.35, 0.55, 0.15, 0.55), (0.65, 0.95, 0.35, 0.05),
                  (0.85, 1.0, 0.8, 0.1), (1.0, 1.0, 1.0, 0.85)],
    "coolwarm": [(0.0, 0.23, 0.30, 0.75), (0.5, 0.87, 0.87, 0.87), (1.0, 0.71, 0.02, 0.15)],
    "viridis": [(0.0, 0.27, 0.00, 0.33), (0.25, 0.23, 0.32, 0.55), (0.5, 0.13, 0.57, 0.55),
                (0.75, 0.37, 0.79, 0.38), (1.0, 0.99, 0.91, 0.14)],
    "rainbow": [(0.0, 0.0, 0.0, 1.0), (0.25, 0.0, 1.0, 1.0), (0.5, 0.0, 1.0, 0.0),
                (0.75, 1.0, 1.0, 0.0), (1.0, 1.0, 0.0, 0.0)],
    "grey": [(0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0)],
}


def default_transfer_functions(scalar_range, opacity=(0.08, 0.6), colormap="blackbody"):
    """A colour map of :data:`COLORMAPS` (default black-body) and a linear opacity ramp from
    ``opacity[0]`` to ``opacity[1]`` over ``scalar_range``."""
    low, high = scalar_range
    span = (high - low) or 1.0
    colour = vtkColorTransferFunction()
    for t, r, g, b in COLORMAPS[colormap]:
        colour.AddRGBPoint(low + t * span, r, g, b)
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


def cell_types(grid):
    """The grid's cell types as a numpy array.  VTK 9.6 keeps them in any vtkDataArray
    (GetCellTypes(); GetCellTypesArray() gives None for some grids), VTK 9.1 to 9.5 in a
    vtkUnsignedCharArray (GetCellTypesArray())."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if grid.GetNumberOfCells() == 0:
        return np.zeros(0, np.uint8)
    array = grid.GetCellTypesArray()
    if array is None:
        array = grid.GetCellTypes()
    return vtk_to_numpy(array)


def require_display():
    """Raise RuntimeError unless an X display can be opened, where VTK needs one.

    VTK before 9.4 (Debian's, ParaView 5.11's) is built for one window system: its X render
    window aborts the whole interpreter ("bad X server connection") when it cannot open the
    display; this asks Xlib first.  VTK 9.4 and later choose the window system when the
    program runs -- X, else EGL, else OSMesa -- and need no display.
    """
    import ctypes
    import ctypes.util
    import os
    from vtkmodules.vtkCommonCore import vtkVersion

    if (vtkVersion.GetVTKMajorVersion(), vtkVersion.GetVTKMinorVersion()) >= (9, 4):
        return
    if _DISPLAY_PROBES:
        return
    name = os.environ.get("DISPLAY")
    if not name:
        raise RuntimeError("no X display (DISPLAY is not set): run under xvfb-run -a "
                           "(this VTK is built for X only, without OSMesa or EGL)")
    library = ctypes.util.find_library("X11")
    if library is None:
        return  # no Xlib to ask; VTK will
    xlib = ctypes.CDLL(library)
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = xlib.XOpenDisplay(name.encode())
    if not display:
        raise RuntimeError(f"cannot open the X display {name!r}: run under xvfb-run -a "
                           "(this VTK is built for X only, without OSMesa or EGL)")
    # Kept open: closing the server's last connection makes it reset, and VTK's window,
    # connecting right after, would be refused (and abort) while it does.
    _DISPLAY_PROBES.append(display)


_DISPLAY_PROBES = []


def place_camera(renderer, azimuth=30.0, elevation=25.0, zoom=1.0, parallel=False):
    """Point ``renderer``'s active camera at its props along -y with +z up, fit them in
    view, then turn it by ``azimuth`` and ``elevation`` degrees and magnify by ``zoom``;
    return the camera."""
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, -1, 0)
    camera.SetViewUp(0, 0, 1)
    camera.SetParallelProjection(bool(parallel))
    renderer.ResetCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(zoom)
    renderer.ResetCameraClippingRange()
    return camera


def make_window(renderer, size=(400, 400), offscreen=True):
    """A ``vtkRenderWindow`` of ``size`` pixels showing ``renderer``: off screen by default
    and without multisampling, so that the picture is what the mapper drew."""
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1 if offscreen else 0)
    window.SetMultiSamples(0)
    window.SetSize(int(size[0]), int(size[1]))
    window.AddRenderer(renderer)
    return window


def render(grid, size=(400, 400), array=None, azimuth=30.0, elevation=25.0, zoom=1.0,
           background=(0.08, 0.08, 0.12), unit_distance=0.3, camera=None, offscreen=True):
    """Volume-render ``grid`` and return the picture as a ``(height, width, 3)`` uint8 array.

    The camera looks at the grid along -y with +z up, turned by ``azimuth`` and
    ``elevation`` degrees and magnified by ``zoom``, unless a ``vtkCamera`` is given.
    Needs an X display (under xvfb-run when headless) on VTK builds without OSMesa/EGL:
    raises RuntimeError when none can be opened.
    """
    require_display()
    renderer = vtkRenderer()
    renderer.SetBackground(*background)
    renderer.AddVolume(make_volume(grid, array=array, unit_distance=unit_distance))
    window = make_window(renderer, size, offscreen)
    if camera is not None:
        renderer.SetActiveCamera(camera)
    else:
        place_camera(renderer, azimuth, elevation, zoom)
    window.Render()
    result = grab_window(window)
    window.Finalize()
    return result


def grab_window(window):
    """The picture of a rendered ``vtkRenderWindow`` as a ``(height, width, 3)`` uint8 array."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)
    # VTK's rows run bottom to top.
    return np.ascontiguousarray(pixels[::-1, :, :3])


# ----------------------------------------------------------------------------- reference
# Gauss-Legendre nodes and weights on [0, 1], 4 points.
_GL_NODES = np.array([0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                      0.9305681557970263])
_GL_WEIGHTS = np.array([0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                        0.1739274225687269])


def _average_transparency(a, d, pieces=16):
    """zeta = int_0^1 exp(-(a x + (d - a) x^2 / 2)) dx per element, composite Gauss-Legendre."""
    b = 0.5 * (d - a)
    edges = np.linspace(0.0, 1.0, pieces + 1)
    total = np.zeros_like(a)
    for k in range(pieces):
        x = edges[k] + (edges[k + 1] - edges[k]) * _GL_NODES[:, None]
        total += ((edges[k + 1] - edges[k]) * _GL_WEIGHTS[:, None] *
                  np.exp(-(a[None, :] * x + b[None, :] * x * x))).sum(axis=0)
    return total


def _transfer_tables(volume_property, low, high, size=65537):
    """The scalars, colours and extinctions (opacity / unit distance) of ``size`` samples of
    VTK's own evaluation of the volume property's functions over [low, high]."""
    colour_table = np.zeros(3 * size)
    opacity_table = np.zeros(size)
    volume_property.GetRGBTransferFunction().GetTable(low, high, size, colour_table)
    volume_property.GetScalarOpacity().GetTable(low, high, size, opacity_table)
    unit = volume_property.GetScalarOpacityUnitDistance() or 1.0
    return (np.linspace(low, high, size), colour_table.reshape(size, 3),
            np.maximum(opacity_table, 0.0) / unit)


def _vertex_values(volume_property, values):
    """The colour (n x 3) and extinction (n) of the transfer functions at each of ``values``:
    VTK's own evaluation, once per distinct value (exact: interpolating a table of samples
    would blur a step in a function for the vertices near it)."""
    distinct, inverse = np.unique(values, return_inverse=True)
    colour_tf = volume_property.GetRGBTransferFunction()
    opacity_tf = volume_property.GetScalarOpacity()
    unit = volume_property.GetScalarOpacityUnitDistance() or 1.0
    colours = np.array([colour_tf.GetColor(v) for v in distinct]).reshape(-1, 3)
    tau = np.array([max(opacity_tf.GetValue(v), 0.0) for v in distinct]) / unit
    return colours[inverse], tau[inverse]


def _along_rays(volume_property, values, s0, s1, span, chunk=200000):
    """Intensity and optical depth of ray segments with the transfer functions applied to the
    scalar along them (linear from s0 to s1 over length span): sub-steps of at most 1/1024 of
    the scalar range, each with the mean colour and extinction of its ends, from a table of
    2^16 + 1 samples of VTK's own evaluation of the functions, composited front to back."""
    low, high = float(np.min(values)), float(np.max(values))
    grid_x, colour_table, tau_table = _transfer_tables(volume_property, low, high)
    scale = (high - low) or 1.0
    steps = np.ceil(np.maximum(np.abs(s1 - s0) / scale * 1024,
                               tau_table.max() * span / 0.05)).astype(np.int64)
    steps = np.clip(steps, 1, 4096)
    intensity = np.zeros((len(s0), 3))
    depth = np.zeros(len(s0))
    for begin in range(0, len(s0), chunk):
        end = min(begin + chunk, len(s0))
        n = steps[begin:end]
        owner = np.repeat(np.arange(end - begin), n)
        first = np.r_[0, np.cumsum(n)[:-1]]
        index = np.arange(len(owner)) - first[owner]
        a = s0[begin:end][owner]
        b = s1[begin:end][owner]
        fraction0 = index / n[owner]
        fraction1 = (index + 1) / n[owner]
        sa, sb = a + (b - a) * fraction0, a + (b - a) * fraction1
        h = span[begin:end][owner] / n[owner]
        tau = 0.5 * (np.interp(sa, grid_x, tau_table) + np.interp(sb, grid_x, tau_table))
        rgb = 0.5 * np.stack([np.interp(sa, grid_x, colour_table[:, c]) +
                              np.interp(sb, grid_x, colour_table[:, c]) for c in range(3)], 1)
        d = tau * h
        cumulative = np.cumsum(d)
        before = cumulative - d - (cumulative[first] - d[first])[owner]
        contribution = (np.exp(-before) * -np.expm1(-d))[:, None] * rgb
        intensity[begin:end] = np.add.reduceat(contribution, first, axis=0)
        depth[begin:end] = np.add.reduceat(d, first)
    return intensity, depth


def reference_image(grid, volume_property, camera, size=(400, 400), background=(0, 0, 0),
                    array=None, cell_data=False, with_coverage=False, along_rays=False,
                    progress=None):
    """The exact picture of ``grid``'s tetrahedra, computed on the CPU with numpy.

    For each pixel-centre ray: the emission-absorption integral through every tetrahedron
    it crosses, with colour and extinction linear inside each (the vertex values of the
    transfer functions), composited in depth order over ``background`` -- the optical
    model of vtkNNSProjectedTetrahedraMapper and VTK's projected-tetrahedra mappers.  Only
    VTK_TETRA cells are used (tetrahedralise other cells first).  Returns a
    ``(height, width, 3)`` uint8 array (and the per-pixel coverage 1 - transmittance when
    ``with_coverage``).  Meant for comparisons: it is slow for large grids (40,000
    tetrahedra at 600 x 600 take about 70 s); ``progress``, a function, is called with the
    fraction of the tetrahedra done.

    ``along_rays``: the transfer functions applied to the scalar along each ray instead (the
    true picture when they are not linear over a cell's scalars; point scalars only).
    """
    width, height = int(size[0]), int(size[1])
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    types = cell_types(grid)
    cells = grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
    connectivity = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    keep = np.nonzero((types == VTK_TETRA) & (np.diff(offsets) == 4))[0]
    tets = np.stack([connectivity[offsets[keep] + k] for k in range(4)], axis=1)

    data = grid.GetCellData() if cell_data else grid.GetPointData()
    scalars = data.GetArray(array) if array else data.GetScalars()
    if scalars is None:
        raise KeyError(f"no {'cell' if cell_data else 'point'} array {array!r}")
    values = vtk_to_numpy(scalars).astype(float)
    values = values if values.ndim == 1 else values[:, 0]
    colours, tau = _vertex_values(volume_property, values)

    # Rays through pixel centres from the inverse of the composite projection.
    matrix = camera.GetCompositeProjectionTransformMatrix(width / height, -1, 1)
    m = np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])
    inverse = np.linalg.inv(m)
    xs = (np.arange(width) + 0.5) / width * 2 - 1
    ys = (np.arange(height) + 0.5) / height * 2 - 1
    gx, gy = np.meshgrid(xs, ys)
    def unproject(z):
        h = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, z), np.ones(gx.size)])
        w = inverse @ h
        return (w[:3] / w[3]).T
    near, far = unproject(-1.0), unproject(1.0)
    direction = far - near  # the ray from the near plane (t = 0) to the far plane (t = 1)
    length = np.linalg.norm(direction, axis=1)

    # Projected bounding boxes of the tetrahedra, in pixels.
    homogeneous = np.c_[points, np.ones(len(points))] @ m.T
    with np.errstate(divide="ignore", invalid="ignore"):
        ndc = homogeneous[:, :2] / homogeneous[:, 3:4]
    pixel_x = (ndc[:, 0] + 1) / 2 * width - 0.5
    pixel_y = (ndc[:, 1] + 1) / 2 * height - 0.5
    segments = []
    step = max(1, len(tets) // 100)
    for t_index, tet in enumerate(tets):
        if progress is not None and t_index % step == 0:
            progress(t_index / len(tets))
        if np.any(homogeneous[tet, 3] <= 0):
            x0, x1, y0, y1 = 0, width - 1, 0, height - 1  # crosses the eye plane
        else:
            x0 = max(int(np.floor(pixel_x[tet].min())), 0)
            x1 = min(int(np.ceil(pixel_x[tet].max())), width - 1)
            y0 = max(int(np.floor(pixel_y[tet].min())), 0)
            y1 = min(int(np.ceil(pixel_y[tet].max())), height - 1)
        if x0 > x1 or y0 > y1:
            continue
        px, py = np.meshgrid(np.arange(x0, x1 + 1), np.arange(y0, y1 + 1))
        pixel = (py * width + px).ravel()
        p = points[tet]
        origin, ray = near[pixel], direction[pixel]
        entry = np.zeros(len(pixel))
        leave = np.ones(len(pixel))
        centre = p.mean(axis=0)
        for face in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
            a, b, c = p[face[0]], p[face[1]], p[face[2]]
            normal = np.cross(b - a, c - a)
            if np.dot(normal, centre - a) > 0:
                normal = -normal
            distance = (origin - a) @ normal
            rate = ray @ normal
            with np.errstate(divide="ignore", invalid="ignore"):
                t = -distance / rate
            entering = rate < 0
            leaving = rate > 0
            entry = np.where(entering, np.maximum(entry, t), entry)
            leave = np.where(leaving, np.minimum(leave, t), leave)
            outside = (rate == 0) & (distance > 0)
            leave = np.where(outside, -1.0, leave)
        hit = leave > entry
        if not np.any(hit):
            continue
        pixel, entry, leave = pixel[hit], entry[hit], leave[hit]
        origin, ray = near[pixel], direction[pixel]
        # Barycentric coordinates of the entry and exit points.
        basis = np.linalg.inv(np.c_[p[1] - p[0], p[2] - p[0], p[3] - p[0]])
        def weights(t):
            local = (origin + t[:, None] * ray - p[0]) @ basis.T
            return np.c_[1 - local.sum(axis=1), local]
        cols = colours[keep[t_index]][None, :].repeat(4, 0) if cell_data else colours[tet]
        taus = np.full(4, tau[keep[t_index]]) if cell_data else tau[tet]
        w0, w1 = weights(entry), weights(leave)
        scalar = np.full(4, values[keep[t_index]]) if cell_data else values[tet]
        segments.append((pixel, entry, leave - entry, w0 @ cols, w0 @ taus, w1 @ cols, w1 @ taus,
                         w0 @ scalar, w1 @ scalar))

    if progress is not None:
        progress(1.0)
    image = np.tile(np.asarray(background, float), (width * height, 1))
    coverage = np.zeros(width * height)
    if segments:
        pixel = np.concatenate([s[0] for s in segments])
        entry = np.concatenate([s[1] for s in segments])
        span = np.concatenate([s[2] for s in segments]) * length[pixel]
        c0 = np.concatenate([s[3] for s in segments])
        t0 = np.concatenate([s[4] for s in segments])
        c1 = np.concatenate([s[5] for s in segments])
        t1 = np.concatenate([s[6] for s in segments])
        if along_rays and not cell_data:
            s0 = np.concatenate([s[7] for s in segments])
            s1 = np.concatenate([s[8] for s in segments])
            intensity, depth = _along_rays(volume_property, values, s0, s1, span)
        else:
            a, d = t0 * span, t1 * span
            depth = 0.5 * (a + d)
            zeta = _average_transparency(a, d)
            front_weight = np.maximum(0.0, 1.0 - zeta)
            back_weight = np.maximum(0.0, zeta - np.exp(-depth))
            intensity = front_weight[:, None] * c0 + back_weight[:, None] * c1
        # Front to back per pixel: transmittance in front of each segment.
        order = np.lexsort((entry, pixel))
        pixel, intensity, depth = pixel[order], intensity[order], depth[order]
        cumulative = np.cumsum(depth)
        first = np.r_[True, pixel[1:] != pixel[:-1]]
        start = np.maximum.accumulate(np.where(first, np.arange(len(pixel)), 0))
        before = cumulative - depth - (cumulative[start] - depth[start])
        transmittance = np.exp(-before)
        contribution = transmittance[:, None] * intensity
        summed = np.zeros((width * height, 3))
        np.add.at(summed, pixel, contribution)
        total = np.zeros(width * height)
        np.add.at(total, pixel, depth)
        coverage = -np.expm1(-total)
        image = summed + np.exp(-total)[:, None] * image
    pixels = np.clip(np.rint(image * 255), 0, 255).astype(np.uint8).reshape(height, width, 3)[::-1]
    pixels = np.ascontiguousarray(pixels)
    if with_coverage:
        return pixels, np.ascontiguousarray(coverage.reshape(height, width)[::-1])
    return pixels


def rms_error(pixels, reference, coverage=None, threshold=0.01):
    """RMS difference in 8-bit units between two pictures, over the pixels a volume covers
    (``coverage`` > ``threshold``, from ``reference_image(..., with_coverage=True)``)."""
    difference = pixels.astype(float) - reference.astype(float)
    mask = coverage > threshold if coverage is not None else np.ones(pixels.shape[:2], bool)
    if not mask.any():
        return float("nan")
    return float(np.sqrt(np.mean(difference[mask] ** 2)))
