"""The ``nnsvolume`` command line: ``python3 -m nnsvolume render [INPUT] -o OUT.png``.

Volume-renders an unstructured grid (or, without INPUT, the built-in piston dataset) with
vtkNNSProjectedTetrahedraMapper and the exact visibility sort, headless.
"""

import argparse
import json
import math
import os
import sys

COLORMAPS = {
    # name: list of (t, r, g, b) over the scalar range
    "blackbody": [(0.0, 0.15, 0.35, 0.85), (0.35, 0.55, 0.15, 0.55), (0.65, 0.95, 0.35, 0.05),
                  (0.85, 1.0, 0.8, 0.1), (1.0, 1.0, 1.0, 0.85)],
    "coolwarm": [(0.0, 0.23, 0.30, 0.75), (0.5, 0.87, 0.87, 0.87), (1.0, 0.71, 0.02, 0.15)],
    "viridis": [(0.0, 0.27, 0.00, 0.33), (0.25, 0.23, 0.32, 0.55), (0.5, 0.13, 0.57, 0.55),
                (0.75, 0.37, 0.79, 0.38), (1.0, 0.99, 0.91, 0.14)],
    "rainbow": [(0.0, 0.0, 0.0, 1.0), (0.25, 0.0, 1.0, 1.0), (0.5, 0.0, 1.0, 0.0),
                (0.75, 1.0, 1.0, 0.0), (1.0, 1.0, 0.0, 0.0)],
    "grey": [(0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0)],
}
SORTS = {"exact": "SetMethodToExact", "nns-list": "SetMethodToNNSList", "rough": "SetMethodToRough"}
OPACITY_METHODS = {"linear": 0, "texture": 1, "exact": 2}
COLOR_METHODS = {"average": 0, "williams-max": 1, "per-fragment": 2, "pre-integrated": 3}


class UserError(Exception):
    """An error the user can act on: reported in one line, no traceback."""


# ----------------------------------------------------------------------------- reading
def _merge(data):
    """One unstructured grid from a data set or a (nested) multiblock."""
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    from vtkmodules.vtkFiltersCore import vtkAppendFilter

    if isinstance(data, vtkUnstructuredGrid):
        return data
    append = vtkAppendFilter()
    append.MergePointsOn()
    if data.IsA("vtkCompositeDataSet"):
        iterator = data.NewIterator()
        iterator.InitTraversal()
        while not iterator.IsDoneWithTraversal():
            append.AddInputData(iterator.GetCurrentDataObject())
            iterator.GoToNextItem()
    else:
        append.AddInputData(data)
    if append.GetNumberOfInputConnections(0) == 0:
        return vtkUnstructuredGrid()
    append.Update()
    return append.GetOutput()


def _read_meshio(path):
    try:
        import meshio
    except ImportError:
        raise UserError(f"{path}: reading gmsh .msh files needs meshio "
                        "(pip install meshio, or apt-get install python3-meshio)") from None
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid

    try:
        mesh = meshio.read(path)
    except Exception as error:  # meshio raises many kinds
        raise UserError(f"{path}: not a readable mesh ({error})") from None
    types = {"tetra": 10, "hexahedron": 12, "wedge": 13, "pyramid": 14}
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(mesh.points[:, :3], dtype=float), deep=True))
    grid.SetPoints(points)
    cell_types, connectivity, offsets = [], [], [0]
    for block in mesh.cells:
        if block.type not in types:
            continue
        for cell in block.data:
            cell_types.append(types[block.type])
            connectivity.extend(cell.tolist())
            offsets.append(len(connectivity))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.array(offsets, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(np.array(connectivity, dtype=np.int64), deep=True))
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
    type_array = vtkUnsignedCharArray()
    for t in cell_types:
        type_array.InsertNextValue(t)
    grid.SetCells(type_array, cells)
    for name, values in mesh.point_data.items():
        array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=True)
        array.SetName(name)
        grid.GetPointData().AddArray(array)
    return grid


def read_grid(path):
    """Read an unstructured grid from any format VTK reads (merged when in pieces)."""
    from vtkmodules.vtkIOLegacy import vtkDataSetReader
    from vtkmodules.vtkIOXML import (vtkXMLMultiBlockDataReader, vtkXMLPUnstructuredGridReader,
                                     vtkXMLUnstructuredGridReader)

    if not os.path.exists(path):
        raise UserError(f"{path}: no such file")
    if os.path.isdir(path):
        raise UserError(f"{path}: is a folder, not a mesh file")
    if not os.access(path, os.R_OK):
        raise UserError(f"{path}: not readable (permission denied)")
    extension = os.path.splitext(path)[1].lower()
    if extension == ".msh":
        return _read_meshio(path)
    if extension in (".e", ".exo", ".ex2", ".exii", ".g"):
        from vtkmodules.vtkIOExodus import vtkExodusIIReader
        reader = vtkExodusIIReader()
        if not reader.CanReadFile(path):
            raise UserError(f"{path}: not an Exodus II file")
        reader.SetFileName(path)
        reader.UpdateInformation()
        reader.SetAllArrayStatus(vtkExodusIIReader.ELEM_BLOCK, 1)
        reader.SetAllArrayStatus(vtkExodusIIReader.NODAL, 1)
        reader.SetAllArrayStatus(vtkExodusIIReader.ELEM_BLOCK_ELEM_CONN, 1)
    else:
        readers = {".vtu": vtkXMLUnstructuredGridReader, ".pvtu": vtkXMLPUnstructuredGridReader,
                   ".vtm": vtkXMLMultiBlockDataReader, ".vtk": vtkDataSetReader}
        if extension not in readers:
            raise UserError(f"{path}: unsupported format {extension!r} "
                            "(.vtu .pvtu .vtm .vtk .e .exo .ex2 .msh)")
        reader = readers[extension]()
        if extension != ".vtk" and not reader.CanReadFile(path):
            raise UserError(f"{path}: not a valid {extension} file")
    reader.SetFileName(path)
    from vtkmodules.vtkCommonCore import vtkCommand, vtkObject
    failed = []
    observer = reader.AddObserver(vtkCommand.ErrorEvent, lambda *_: failed.append(True))
    # The readers' parsers report their own errors over several lines; one line here says it.
    from vtkmodules.vtkCommonCore import vtkLogger
    display = vtkObject.GetGlobalWarningDisplay()
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkObject.GlobalWarningDisplayOff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        reader.Update()
    finally:
        vtkObject.SetGlobalWarningDisplay(display)
        vtkLogger.SetStderrVerbosity(verbosity)
        reader.RemoveObserver(observer)
    if reader.GetErrorCode() if hasattr(reader, "GetErrorCode") else False:
        failed.append(True)
    output = reader.GetOutputDataObject(0)
    if failed or output is None:
        raise UserError(f"{path}: could not be read (corrupt or truncated?)")
    grid = _merge(output)
    if grid.GetNumberOfCells() == 0 and extension in (".vtu", ".pvtu", ".vtm"):
        # VTK's XML readers give an empty grid, without an error, for a file cut short.
        with open(path, "rb") as handle:
            handle.seek(max(0, os.path.getsize(path) - 256))
            if b"</VTKFile>" not in handle.read():
                raise UserError(f"{path}: truncated (no closing </VTKFile>): "
                                "no cells could be read from it")
    if grid.GetNumberOfCells() == 0:
        if grid.GetNumberOfPoints() > 0:
            raise UserError(f"{path}: {grid.GetNumberOfPoints()} points but no cells: "
                            "nothing to render")
        raise UserError(f"{path}: an empty grid (no points, no cells)")
    return grid


# ----------------------------------------------------------------------------- scene
def _choose_array(grid, name):
    """(association, name) of the array to colour by: the named one, or the active point
    scalars, else the first point array, else the first cell array."""
    point, cell = grid.GetPointData(), grid.GetCellData()
    if name:
        if point.GetArray(name) is not None:
            return "point", name
        if cell.GetArray(name) is not None:
            return "cell", name
        available = [point.GetArrayName(i) for i in range(point.GetNumberOfArrays())] + \
            [cell.GetArrayName(i) for i in range(cell.GetNumberOfArrays())]
        raise UserError(f"no array named {name!r} (available: {', '.join(available) or 'none'})")
    if point.GetScalars() is not None and point.GetScalars().GetName():
        return "point", point.GetScalars().GetName()
    for data, kind in ((point, "point"), (cell, "cell")):
        for i in range(data.GetNumberOfArrays()):
            if data.GetArray(i) is not None and data.GetArrayName(i):
                return kind, data.GetArrayName(i)
    raise UserError("the grid has no point or cell arrays to colour by")


def _count_3d(grid):
    linear3d = {10, 11, 12, 13, 14, 15, 16, 42}
    return sum(1 for i in range(grid.GetNumberOfCells()) if grid.GetCellType(i) in linear3d)


def _build_property(args, grid, kind, name, mapper):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

    data = (grid.GetPointData() if kind == "point" else grid.GetCellData()).GetArray(name)
    # The finite range: NaN and infinite values are drawn transparent by the mapper.
    low, high = args.range if args.range else \
        data.GetFiniteRange(-1 if data.GetNumberOfComponents() > 1 else 0)
    span = (high - low) or 1.0
    colour = vtkColorTransferFunction()
    for t, r, g, b in COLORMAPS[args.colormap]:
        colour.AddRGBPoint(low + t * span, r, g, b)
    ramp = vtkPiecewiseFunction()
    ramp.AddPoint(low, args.opacity[0])
    ramp.AddPoint(high, args.opacity[1])
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(ramp)
    if args.unit_distance:
        prop.SetScalarOpacityUnitDistance(args.unit_distance)
    else:
        # The size of what is drawn: the mapper's bounds leave out the cells it cannot draw
        # (a stray NaN or far-off point must not make the grid transparent).
        mapper.SetInputData(grid)
        b = mapper.GetBounds()
        diagonal = math.sqrt(sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3))) \
            if b[0] <= b[1] else 1.0
        prop.SetScalarOpacityUnitDistance(max(diagonal / 10.0, 1e-300))
    return prop


def _set_camera(renderer, args):
    camera = renderer.GetActiveCamera()
    if args.camera:
        try:
            with open(args.camera) as handle:
                saved = json.load(handle)
            camera.SetPosition(*saved["position"])
            camera.SetFocalPoint(*saved["focal_point"])
            camera.SetViewUp(*saved["view_up"])
            camera.SetViewAngle(saved.get("view_angle", 30.0))
            camera.SetParallelProjection(bool(saved.get("parallel", False)))
            camera.SetParallelScale(saved.get("parallel_scale", 1.0))
        except (OSError, ValueError, KeyError, TypeError) as error:
            raise UserError(f"{args.camera}: not a camera file written by --save-camera ({error})") from None
        renderer.ResetCameraClippingRange()
        return camera
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0, -1, 0)
    camera.SetViewUp(0, 0, 1)
    camera.SetParallelProjection(bool(args.parallel))
    renderer.ResetCamera()
    camera.Azimuth(args.azimuth)
    camera.Elevation(args.elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(args.zoom)
    renderer.ResetCameraClippingRange()
    return camera


def _save_camera(camera, path):
    saved = {"position": camera.GetPosition(), "focal_point": camera.GetFocalPoint(),
             "view_up": camera.GetViewUp(), "view_angle": camera.GetViewAngle(),
             "parallel": bool(camera.GetParallelProjection()),
             "parallel_scale": camera.GetParallelScale()}
    try:
        with open(path, "w") as handle:
            json.dump(saved, handle, indent=2)
    except OSError as error:
        raise UserError(f"{path}: could not write the camera ({error.strerror})") from None


class _Progress:
    """A progress bar on stderr for long sorts and renders; silent when not a terminal."""

    def __init__(self, label, enabled):
        self.label, self.enabled, self.shown = label, enabled and sys.stderr.isatty(), -1

    def __call__(self, caller, _event):
        if not self.enabled:
            return
        percent = int(100 * caller.GetProgress())
        if percent != self.shown:
            self.shown = percent
            bar = "#" * (percent // 4)
            sys.stderr.write(f"\r{self.label} [{bar:<25}] {percent:3d}%")
            if percent >= 100:
                sys.stderr.write("\n")
            sys.stderr.flush()


class _Messages:
    """An observer of VTK warnings or errors keeping each message's text once, without the
    "Warning: In file, line" header and the object's address."""

    def __init__(self):
        from vtkmodules.util.vtkConstants import VTK_STRING
        self.CallDataType = VTK_STRING  # VTK then passes the message text to __call__
        self.texts = []

    def __call__(self, _caller, _event, text=None):
        text = " ".join((text or "").split("): ", 1)[-1].split())
        if text and text not in self.texts:
            self.texts.append(text)


def _render_with(mapper, grid, prop, args, kind, name, progress=None):
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume

    from .scene import grab_window

    mapper.SetInputData(grid)
    if kind == "cell":
        mapper.SetScalarModeToUseCellFieldData()
    else:
        mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray(name)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.SetBackground(*args.background)
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*args.size)
    window.AddRenderer(renderer)
    camera = _set_camera(renderer, args)
    if progress is not None:
        from vtkmodules.vtkCommonCore import vtkCommand
        mapper.AddObserver(vtkCommand.ProgressEvent, progress)
    window.Render()
    pixels = grab_window(window)
    return pixels, camera, window


def _write_png(pixels, path):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise UserError(f"{path}: the folder {directory} does not exist")
    height, width, components = pixels.shape
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    data = numpy_to_vtk(pixels[::-1].reshape(-1, components), deep=True)
    image.GetPointData().SetScalars(data)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    if writer.GetErrorCode():
        raise UserError(f"{path}: could not write the image")


def _render(args):
    from vtkmodules.vtkCommonCore import vtkCommand

    from .NNSVolumeRendering import vtkNNSProjectedTetrahedraMapper
    from .NNSVolumeSorting import vtkNNSVisibilitySort
    from .scene import demo_grid

    if not os.environ.get("DISPLAY"):
        raise UserError("no X display: run under `xvfb-run -a` "
                        "(this VTK is built for X only, without OSMesa or EGL)")
    grid = read_grid(args.input) if args.input else demo_grid()
    solid = _count_3d(grid)
    if solid == 0:
        raise UserError(f"{args.input or 'the grid'}: no 3-D cells to volume-render")
    kind, name = _choose_array(grid, args.array)
    mapper = vtkNNSProjectedTetrahedraMapper()
    prop = _build_property(args, grid, kind, name, mapper)
    mapper.SetOpacityMethod(OPACITY_METHODS[args.opacity_method])
    mapper.SetColorMethod(COLOR_METHODS[args.color_method])
    sort = vtkNNSVisibilitySort()
    getattr(sort, SORTS[args.sort])()
    mapper.SetVisibilitySort(sort)
    # The sort's and the mapper's warnings (cells left out, NaN scalars, far non-planar
    # faces) and errors, each printed once as one line.
    warnings, errors = _Messages(), _Messages()
    for source in (sort, mapper):
        source.AddObserver(vtkCommand.WarningEvent, warnings)
        source.AddObserver(vtkCommand.ErrorEvent, errors)
    progress = _Progress("rendering", not args.quiet)
    pixels, camera, _window = _render_with(mapper, grid, prop, args, kind, name, progress)
    if errors.texts:
        raise UserError(f"{args.input or 'the grid'}: {errors.texts[0]}")
    if not args.quiet:
        for text in warnings.texts:
            print(f"nnsvolume: warning: {text}", file=sys.stderr)

    if args.save_camera:
        _save_camera(camera, args.save_camera)
    if args.stats:
        print(f"cells: {grid.GetNumberOfCells()} ({sort.GetNumberOfSortedCells()} sorted, "
              f"{sort.GetNumberOfSkippedCells()} skipped)")
        print(f"sort: {sort.GetMethodAsString()}, cycles broken {sort.GetNumberOfCyclesBroken()}, "
              f"face relations {sort.GetNumberOfFaceRelations()}, "
              f"candidate pairs {sort.GetNumberOfCandidatePairs()}, moves {sort.GetNumberOfMoves()}")
        for test in range(1, 8):
            print(f"  test {test}: {sort.GetNumberOfPairsTested(test)} pairs tested, "
                  f"{sort.GetNumberOfPairsDecided(test)} decided")
        print(f"times: preparation {sort.GetPreparationTime():.4f} s, transform "
              f"{sort.GetTransformTime():.4f} s, rough sort {sort.GetRoughSortTime():.4f} s, "
              f"fine sort {sort.GetFineSortTime():.4f} s")
        print(f"tetrahedra drawn: {mapper.GetNumberOfRenderedTetrahedra()} "
              f"({mapper.GetNumberOfClippedTetrahedra()} clipped by the near plane), "
              f"methods {mapper.GetOpacityMethodAsString()} + {mapper.GetColorMethodAsString()}")

    if args.compare:
        pixels = _compare(args, grid, prop, kind, name, camera, mapper)
    _write_png(pixels, args.output)
    print(os.path.abspath(args.output))
    return 0


def _compare(args, grid, prop, kind, name, camera, mapper):
    """Four panels -- VTK's stock mapper, this project, the exact CPU reference of the vertex
    model (transfer functions applied at the vertices), the true picture (transfer functions
    applied along the rays) -- all of the same tetrahedra (VTK's tetrahedralisation of the
    grid), so that they show one volume; each panel's RMS error against both references is
    printed."""
    import numpy as np
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLProjectedTetrahedraMapper

    from .NNSVolumeRendering import vtkNNSProjectedTetrahedraMapper
    from .scene import reference_image, rms_error

    tetrahedralise = vtkDataSetTriangleFilter()
    tetrahedralise.SetInputData(grid)
    tetrahedralise.TetrahedraOnlyOn()
    tetrahedralise.Update()
    tets = tetrahedralise.GetOutput()
    stock, _camera, _window = _render_with(vtkOpenGLProjectedTetrahedraMapper(), tets, prop,
                                           args, kind, name)
    ours_mapper = vtkNNSProjectedTetrahedraMapper()
    ours_mapper.SetOpacityMethod(mapper.GetOpacityMethod())
    ours_mapper.SetColorMethod(mapper.GetColorMethod())
    ours_mapper.SetVisibilitySort(mapper.GetVisibilitySort())
    ours, _camera, _window = _render_with(ours_mapper, tets, prop, args, kind, name)
    reference, coverage = reference_image(tets, prop, camera, size=tuple(args.size),
                                          background=args.background, array=name,
                                          cell_data=(kind == "cell"), with_coverage=True)
    # Cell scalars are constant in each cell: the vertex model is then the true picture.
    true, true_coverage = reference_image(tets, prop, camera, size=tuple(args.size),
                                          background=args.background, array=name,
                                          cell_data=(kind == "cell"), with_coverage=True,
                                          along_rays=True)
    for label, panel in (("VTK stock (vtkOpenGLProjectedTetrahedraMapper)", stock),
                         (f"nnsvolume ({mapper.GetOpacityMethodAsString()} + "
                          f"{mapper.GetColorMethodAsString()})", ours)):
        print(f"{label}: RMS {rms_error(panel, reference, coverage):.2f} / 255 against the exact "
              f"reference, {rms_error(panel, true, true_coverage):.2f} / 255 against the true "
              "transfer functions")
    return np.ascontiguousarray(np.concatenate([stock, ours, reference, true], axis=1))


def _positive(value):
    number = float(value)
    if not number > 0:
        raise argparse.ArgumentTypeError(f"{value} is not positive")
    return number


def main(argv=None):
    parser = argparse.ArgumentParser(prog="nnsvolume", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    render = commands.add_parser("render", help="volume-render a grid (default: the built-in piston) to a PNG")
    render.add_argument("input", nargs="?", help=".vtu .pvtu .vtm .vtk .e .exo .ex2 .msh")
    render.add_argument("-o", "--output", default="nnsvolume.png", help="the PNG to write")
    render.add_argument("--array", help="point or cell array to colour by (default: active scalars)")
    render.add_argument("--colormap", choices=sorted(COLORMAPS), default="blackbody")
    render.add_argument("--range", nargs=2, type=float, metavar=("MIN", "MAX"),
                        help="scalar range of the colour map and opacity ramp (default: the data's)")
    render.add_argument("--opacity", nargs=2, type=float, default=(0.08, 0.6), metavar=("LOW", "HIGH"),
                        help="scalar opacity at the two ends of the range")
    render.add_argument("--unit-distance", type=_positive,
                        help="ScalarOpacityUnitDistance (default: a tenth of the diagonal)")
    render.add_argument("--azimuth", type=float, default=30.0)
    render.add_argument("--elevation", type=float, default=25.0)
    render.add_argument("--zoom", type=_positive, default=1.0)
    projection = render.add_mutually_exclusive_group()
    projection.add_argument("--parallel", action="store_true", help="parallel projection")
    projection.add_argument("--perspective", action="store_true", help="perspective projection (default)")
    render.add_argument("--camera", help="a camera file written by --save-camera")
    render.add_argument("--save-camera", metavar="FILE", help="write the camera used to FILE (JSON)")
    render.add_argument("--size", nargs=2, type=int, default=(600, 600), metavar=("W", "H"))
    render.add_argument("--background", nargs=3, type=float, default=(0.08, 0.08, 0.12),
                        metavar=("R", "G", "B"))
    render.add_argument("--sort", choices=sorted(SORTS), default="exact")
    render.add_argument("--opacity-method", choices=sorted(OPACITY_METHODS), default="texture")
    # Pre-integrated by default: exact for any piecewise-linear transfer function (0.29/255
    # RMS against the true picture where the vertex methods are off by 2-38/255), at about
    # 1.5x the stock mapper's frame time (README: the error and speed tables).
    render.add_argument("--color-method", choices=sorted(COLOR_METHODS), default="pre-integrated")
    render.add_argument("--stats", action="store_true", help="print sort and render statistics")
    render.add_argument("--compare", action="store_true",
                        help="four panels: VTK's stock mapper, nnsvolume, the exact CPU reference "
                             "(transfer functions at the vertices), the true transfer functions")
    render.add_argument("-q", "--quiet", action="store_true", help="no warnings or progress bar")
    args = parser.parse_args(argv)
    if args.size[0] < 1 or args.size[1] < 1 or args.size[0] > 16384 or args.size[1] > 16384:
        parser.error("--size must be between 1 and 16384")
    try:
        return _render(args)
    except UserError as error:
        print(f"nnsvolume: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
