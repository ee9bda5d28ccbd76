"""The nnsvolume command line:  nnsvolume render [INPUT] -o OUT.png [options]

Volume-renders an unstructured grid, image data or a structured grid (or, without INPUT,
the built-in piston dataset) with vtkNNSProjectedTetrahedraMapper and the exact visibility
sort of Stein, Becker & Max (1994), headless.
"""

import argparse
import contextlib
import json
import math
import os
import sys

from .NNSVolumeRendering import vtkNNSProjectedTetrahedraMapper
from .NNSVolumeSorting import vtkNNSVisibilitySort
from .scene import COLORMAPS, default_transfer_functions, make_window, place_camera
from .scene import cell_types as scene_cell_types

INPUT_FORMATS = ".vtu .pvtu .vti .pvti .vts .pvts .vtr .pvtr .vtm .vtk .e .exo .ex2 .msh"
IMAGE_WRITERS = {".png": "vtkPNGWriter", ".jpg": "vtkJPEGWriter", ".jpeg": "vtkJPEGWriter",
                 ".tif": "vtkTIFFWriter", ".tiff": "vtkTIFFWriter"}
# The largest picture: llvmpipe and most drivers allocate several full-size buffers (the
# mapper's float framebuffer alone is 16 bytes per pixel), and 16384 x 16384 ran out of
# memory after minutes; beyond this the command refuses at once.  Each side is also held
# to the GL limits of the display (GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS).
MAX_PIXELS = 4096 * 4096
# The option values and the wrapped classes' constants they stand for.
SORTS = {"exact": vtkNNSVisibilitySort.EXACT, "nns-list": vtkNNSVisibilitySort.NNS_LIST,
         "rough": vtkNNSVisibilitySort.ROUGH}
OPACITY_METHODS = {"linear": vtkNNSProjectedTetrahedraMapper.LINEAR_OPACITY,
                   "texture": vtkNNSProjectedTetrahedraMapper.TEXTURE_OPACITY,
                   "exact": vtkNNSProjectedTetrahedraMapper.EXACT_OPACITY}
COLOR_METHODS = {"average": vtkNNSProjectedTetrahedraMapper.AVERAGE_COLOR,
                 "williams-max": vtkNNSProjectedTetrahedraMapper.WILLIAMS_MAX_COLOR,
                 "per-fragment": vtkNNSProjectedTetrahedraMapper.PER_FRAGMENT_COLOR,
                 "pre-integrated": vtkNNSProjectedTetrahedraMapper.PRE_INTEGRATED_COLOR}

class UserError(Exception):
    """An error the user can act on: reported in one line, no traceback."""


@contextlib.contextmanager
def _vtk_output_silenced():
    """VTK's warnings and log lines off while the block runs (put back after it)."""
    from vtkmodules.vtkCommonCore import vtkLogger, vtkObject

    display = vtkObject.GetGlobalWarningDisplay()
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkObject.GlobalWarningDisplayOff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        yield
    finally:
        vtkObject.SetGlobalWarningDisplay(display)
        vtkLogger.SetStderrVerbosity(verbosity)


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
    from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                               vtkCellArray, vtkUnstructuredGrid)

    try:
        mesh = meshio.read(path)
    except Exception as error:  # meshio raises many kinds
        raise UserError(f"{path}: not a readable mesh ({error})") from None
    types = {"tetra": VTK_TETRA, "hexahedron": VTK_HEXAHEDRON, "wedge": VTK_WEDGE,
             "pyramid": VTK_PYRAMID}
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(mesh.points[:, :3], dtype=float), deep=True))
    grid.SetPoints(points)
    blocks = [(types[block.type], np.asarray(block.data, dtype=np.int64))
              for block in mesh.cells if block.type in types and len(block.data)]
    cell_types = np.concatenate([np.full(len(data), kind, np.uint8) for kind, data in blocks]) \
        if blocks else np.zeros(0, np.uint8)
    connectivity = np.concatenate([data.ravel() for _, data in blocks]) \
        if blocks else np.zeros(0, np.int64)
    sizes = np.concatenate([np.full(len(data), data.shape[1]) for _, data in blocks]) \
        if blocks else np.zeros(0, np.int64)
    offsets = np.r_[0, np.cumsum(sizes)].astype(np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(connectivity, deep=True))
    grid.SetCells(numpy_to_vtk(cell_types, deep=True), cells)
    for name, values in mesh.point_data.items():
        array = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=True)
        array.SetName(name)
        grid.GetPointData().AddArray(array)
    return grid


def _may_have_polyhedra(path, extension):
    """Whether the XML file may hold polyhedra (a "faceoffsets" array).  A .pvtu or .vtm
    names other files, which may: both count as may."""
    if extension != ".vtu":
        return True
    import mmap
    with open(path, "rb") as handle:
        if os.path.getsize(path) == 0:
            return False
        with mmap.mmap(handle.fileno(), 0, access=mmap.ACCESS_READ) as data:
            return data.find(b"faceoffsets") >= 0


def _read_in_child(reader, path):
    """Read the file once in a child process first.  VTK's XML reader (9.1 to 9.7) walks a
    polyhedron's face stream without bounds checks
    (vtkXMLUnstructuredDataReader::ReadFaceArray): a corrupt "faces" array crashes it.  A
    crash in the child is reported as a one-line error; the parent then reads the file
    knowing it is safe.  Only files that may hold polyhedra pay for the second read."""
    sys.stdout.flush()
    sys.stderr.flush()
    child = os.fork()
    if child == 0:
        code = 1
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, 1)
            os.dup2(devnull, 2)
            reader.Update()
            code = 0
        finally:
            os._exit(code)
    _pid, status = os.waitpid(child, 0)
    if os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0:
        return
    # Killed by a signal; or, under a sanitizer (which handles the signal), exited non-zero.
    import signal
    how = (signal.Signals(os.WTERMSIG(status)).name if os.WIFSIGNALED(status)
           else f"exit status {os.WEXITSTATUS(status)}")
    raise UserError(f"{path}: could not be read: VTK's reader crashed on it ({how}; a "
                    "corrupt polyhedron face array?)")


def read_grid(path):
    """Read an unstructured grid from any format VTK reads (merged when in pieces)."""
    from vtkmodules.vtkIOLegacy import vtkDataSetReader
    from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLMultiBlockDataReader,
                                     vtkXMLPImageDataReader, vtkXMLPRectilinearGridReader,
                                     vtkXMLPStructuredGridReader, vtkXMLPUnstructuredGridReader,
                                     vtkXMLRectilinearGridReader, vtkXMLStructuredGridReader,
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
        try:
            from vtkmodules.vtkIOExodus import vtkExodusIIReader
        except ImportError:
            raise UserError(f"{path}: this VTK has no Exodus II reader (it was built without "
                            "the IOExodus module)") from None
        reader = vtkExodusIIReader()
        if not reader.CanReadFile(path):
            raise UserError(f"{path}: not an Exodus II file")
        reader.SetFileName(path)
        reader.UpdateInformation()
        reader.SetAllArrayStatus(vtkExodusIIReader.ELEM_BLOCK, 1)
        reader.SetAllArrayStatus(vtkExodusIIReader.NODAL, 1)
        reader.SetAllArrayStatus(vtkExodusIIReader.ELEM_BLOCK_ELEM_CONN, 1)
    else:
        # Image data, rectilinear and structured grids become unstructured grids of voxels
        # and hexahedra (_merge).
        readers = {".vtu": vtkXMLUnstructuredGridReader, ".pvtu": vtkXMLPUnstructuredGridReader,
                   ".vti": vtkXMLImageDataReader, ".pvti": vtkXMLPImageDataReader,
                   ".vts": vtkXMLStructuredGridReader, ".pvts": vtkXMLPStructuredGridReader,
                   ".vtr": vtkXMLRectilinearGridReader, ".pvtr": vtkXMLPRectilinearGridReader,
                   ".vtm": vtkXMLMultiBlockDataReader, ".vtk": vtkDataSetReader}
        if extension not in readers:
            raise UserError(f"{path}: unsupported format {extension!r} ({INPUT_FORMATS})")
        reader = readers[extension]()
        if extension != ".vtk" and not reader.CanReadFile(path):
            raise UserError(f"{path}: not a valid {extension} file")
    reader.SetFileName(path)
    if extension in (".vtu", ".pvtu", ".vtm") and _may_have_polyhedra(path, extension):
        _read_in_child(reader, path)
    from vtkmodules.vtkCommonCore import vtkCommand
    failed = []
    observer = reader.AddObserver(vtkCommand.ErrorEvent, lambda *_: failed.append(True))
    # The readers' parsers report their own errors over several lines; one line here says it.
    try:
        with _vtk_output_silenced():
            reader.Update()
    finally:
        reader.RemoveObserver(observer)
    if reader.GetErrorCode() if hasattr(reader, "GetErrorCode") else False:
        failed.append(True)
    output = reader.GetOutputDataObject(0)
    if failed or output is None:
        raise UserError(f"{path}: could not be read (corrupt or truncated?)")
    grid = _merge(output)
    if grid.GetNumberOfCells() == 0 and extension not in (".vtk", ".msh") and \
            not extension.startswith(".e"):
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
    """(linear 3-D cells, non-linear 3-D cells) of the grid, counted by cell type."""
    import numpy as np
    from vtkmodules.vtkCommonDataModel import vtkCellTypes, vtkGenericCell

    if grid.GetNumberOfCells() == 0:
        return 0, 0
    cell_types = scene_cell_types(grid)
    kinds, counts = np.unique(cell_types, return_counts=True)
    linear = nonlinear = 0
    cell = vtkGenericCell()
    for kind, count in zip(kinds.tolist(), counts.tolist()):
        cell.SetCellType(kind)
        if cell.GetCellDimension() == 3:
            if vtkCellTypes.IsLinear(kind):
                linear += count
            else:
                nonlinear += count
    return linear, nonlinear


def _build_property(args, grid, kind, name, mapper):
    from vtkmodules.vtkRenderingCore import vtkVolumeProperty

    data = (grid.GetPointData() if kind == "point" else grid.GetCellData()).GetArray(name)
    # The finite range: NaN and infinite values are drawn transparent by the mapper.
    scalar_range = args.range if args.range else \
        data.GetFiniteRange(-1 if data.GetNumberOfComponents() > 1 else 0)
    colour, ramp = default_transfer_functions(scalar_range, args.opacity, args.colormap)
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
        problem = _camera_problem(camera)
        if problem:
            raise UserError(f"{args.camera}: {problem}")
        renderer.ResetCameraClippingRange()
        return camera
    return place_camera(renderer, args.azimuth, args.elevation, args.zoom, args.parallel)


def _camera_problem(camera):
    """What makes a camera unusable (None if nothing): VTK would give a blank picture."""
    position, focal, up = camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp()
    numbers = (*position, *focal, *up, camera.GetViewAngle(), camera.GetParallelScale())
    if not all(math.isfinite(x) for x in numbers):
        return "the camera has NaN or infinite values"
    direction = [f - p for p, f in zip(position, focal)]
    length = math.sqrt(sum(d * d for d in direction))
    if length == 0:
        return "the camera's position equals its focal point (no view direction)"
    up_length = math.sqrt(sum(u * u for u in up))
    cross = (direction[1] * up[2] - direction[2] * up[1],
             direction[2] * up[0] - direction[0] * up[2],
             direction[0] * up[1] - direction[1] * up[0])
    if up_length == 0 or math.sqrt(sum(c * c for c in cross)) <= 1e-12 * length * up_length:
        return "the camera's view up is zero or along its view direction"
    if camera.GetParallelProjection():
        if not camera.GetParallelScale() > 0:
            return "the camera's parallel scale is not positive"
    elif not 0 < camera.GetViewAngle() < 180:
        return "the camera's view angle is not between 0 and 180 degrees"
    return None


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
        self.show(caller.GetProgress())

    def show(self, fraction):
        if not self.enabled:
            return
        percent = int(100 * fraction)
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


def _render_with(mapper, grid, prop, args, kind, name, progress=None, after_render=None):
    """Render ``grid`` with ``mapper`` off screen as the options say; return the picture and
    the camera."""
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume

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
    window = make_window(renderer, args.size)
    camera = _set_camera(renderer, args)
    if progress is not None:
        from vtkmodules.vtkCommonCore import vtkCommand
        mapper.AddObserver(vtkCommand.ProgressEvent, progress)
    window.Render()
    if after_render is not None:
        after_render()  # grabbing the picture renders again, with the sort's work cached
    pixels = grab_window(window)
    return pixels, camera


def _check_output(path):
    """Refuse at once an output the render could not be written to (before minutes of work)."""
    if os.path.isdir(path):
        raise UserError(f"{path}: is a folder; name the picture file to write")
    extension = os.path.splitext(path)[1].lower()
    if extension not in IMAGE_WRITERS:
        raise UserError(f"{path}: unknown picture format {extension or '(no extension)'!r}: "
                        "name a .png, .jpg/.jpeg or .tif/.tiff file")
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise UserError(f"{path}: the folder {directory} does not exist")
    # Open it for writing now (without truncating a file that exists), so that a folder the
    # OS will not write into is named here, with the OS's reason.
    existed = os.path.exists(path)
    try:
        with open(path, "ab"):
            pass
    except OSError as error:
        raise UserError(f"{path}: cannot be written ({error.strerror})") from None
    if not existed:
        os.remove(path)


def _write_image(pixels, path):
    """Write the picture in the format its extension names, VTK's own output silenced (its
    writers' messages say "Ran out of disk space" for any failed write)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    import vtkmodules.vtkIOImage as io_image

    _check_output(path)
    height, width, components = pixels.shape
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    data = numpy_to_vtk(pixels[::-1].reshape(-1, components), deep=True)
    image.GetPointData().SetScalars(data)
    writer = getattr(io_image, IMAGE_WRITERS[os.path.splitext(path)[1].lower()])()
    writer.SetFileName(path)
    writer.SetInputData(image)
    with _vtk_output_silenced():
        writer.Write()
    if writer.GetErrorCode():
        raise UserError(f"{path}: could not write the picture")


def _check_arguments(args):
    """One-line errors for values that would give a blank or meaningless picture."""
    for option, values in (("--azimuth", [args.azimuth]), ("--elevation", [args.elevation]),
                           ("--range", args.range or []), ("--opacity", args.opacity),
                           ("--background", args.background)):
        if not all(math.isfinite(v) for v in values):
            raise UserError(f"{option}: NaN or infinite values are not allowed")
    if args.range and not args.range[0] < args.range[1]:
        raise UserError(f"--range {args.range[0]:g} {args.range[1]:g}: MIN must be less than MAX")
    for option, values in (("--opacity", args.opacity), ("--background", args.background)):
        if not all(0 <= v <= 1 for v in values):
            raise UserError(f"{option}: values must be between 0 and 1 "
                            f"(got {' '.join(f'{v:g}' for v in values)})")
    width, height = args.size
    panels = 5 if args.compare else 1
    if width < 1 or height < 1:
        raise UserError(f"--size {width} {height}: both must be at least 1")
    if width * panels * height > MAX_PIXELS:
        raise UserError(f"--size {width} {height}: {width * panels * height:,} pixels "
                        f"{'in the five panels ' if panels > 1 else ''}is more than this "
                        f"command draws ({MAX_PIXELS:,}, 4096 x 4096)")
    _check_output(args.output)


def _check_size(args):
    """Refuse a size beyond the display's GL limits (asked of a one-pixel window)."""
    import ctypes
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(1, 1)
    window.Render()
    window.MakeCurrent()
    renderbuffer, viewport = 0, (0, 0)
    try:
        gl = ctypes.CDLL("libGL.so.1")
        value = (ctypes.c_int * 2)()
        gl.glGetIntegerv(0x84E8, value)  # GL_MAX_RENDERBUFFER_SIZE
        renderbuffer = value[0]
        gl.glGetIntegerv(0x0D3A, value)  # GL_MAX_VIEWPORT_DIMS
        viewport = (value[0], value[1])
    except (OSError, AttributeError):
        pass
    if renderbuffer <= 0 or min(viewport) <= 0:
        # No GLX context to ask through libGL (VTK 9.4+ on EGL or OSMesa): VTK's own query
        # of the largest texture, which bounds the mapper's framebuffer as well.
        from vtkmodules.vtkRenderingOpenGL2 import vtkTextureObject
        texture = vtkTextureObject.GetMaximumTextureSize(window)
        renderbuffer, viewport = texture, (texture, texture)
    window.Finalize()
    limit = [min(renderbuffer, viewport[0]), min(renderbuffer, viewport[1])]
    if limit[0] > 0 and limit[1] > 0 and (args.size[0] > limit[0] or args.size[1] > limit[1]):
        raise UserError(f"--size {args.size[0]} {args.size[1]}: this display's OpenGL draws at "
                        f"most {limit[0]} x {limit[1]} pixels")


def _statistics(grid, sort, mapper):
    """The sort's and the mapper's statistics, as lines."""
    # The counters of vtkNNSVisibilitySort: 1 to 5 are the paper's fine-tuning tests
    # (section "The Sorting Algorithm"), 6 to 8 this project's settling of what they leave.
    tests = ("test 1, x extents overlap", "test 2, y extents overlap",
             "test 3, P behind a back-facing face plane of Q",
             "test 4, Q in front of a front-facing face plane of P",
             "test 5, projected edges intersect",
             "beyond the paper: ray through the overlap",
             "beyond the paper: exact silhouette comparison",
             "beyond the paper: the pair's plane kept, separating or of least overlap")
    lines = [f"cells: {grid.GetNumberOfCells()} ({sort.GetNumberOfSortedCells()} sorted, "
             f"{sort.GetNumberOfSkippedCells()} skipped)",
             f"sort: {sort.GetMethodAsString()}, cycles broken {sort.GetNumberOfCyclesBroken()}, "
             f"face relations {sort.GetNumberOfFaceRelations()}, "
             f"candidate pairs {sort.GetNumberOfCandidatePairs()}, moves {sort.GetNumberOfMoves()}"]
    for number, label in enumerate(tests, 1):
        lines.append(f"  {label}: {sort.GetNumberOfPairsTested(number)} pairs tested, "
                     f"{sort.GetNumberOfPairsDecided(number)} decided")
    lines.append(f"times: preparation {sort.GetPreparationTime():.4f} s, transform "
                 f"{sort.GetTransformTime():.4f} s, rough sort {sort.GetRoughSortTime():.4f} s, "
                 f"fine sort {sort.GetFineSortTime():.4f} s (first render)")
    if sort.GetNumberOfPhases():
        lines.append("  fine sort phases: " + ", ".join(
            f"{sort.GetPhaseName(p)} {sort.GetPhaseTime(p):.4f} s"
            for p in range(sort.GetNumberOfPhases())))
        lines.append("  fine sort built: " + ", ".join(
            f"{sort.GetCounterName(c)} {sort.GetCounterValue(c)}"
            for c in range(sort.GetNumberOfCounters())))
    lines.append(f"tetrahedra drawn: {mapper.GetNumberOfRenderedTetrahedra()} "
                 f"({mapper.GetNumberOfClippedTetrahedra()} clipped by the near plane), "
                 f"methods {mapper.GetOpacityMethodAsString()} + {mapper.GetColorMethodAsString()}")
    if mapper.GetColorMethod() == mapper.PRE_INTEGRATED_COLOR:
        lines.append(f"pre-integration tables: built in {mapper.GetLastPreIntegrationTime():.4f} s")
    if mapper.GetNumberOfCurvedPieces():
        lines.append(f"curved cells: {mapper.GetNumberOfCurvedPieces()} linear pieces, made in "
                     f"{mapper.GetLastSubdivisionTime():.4f} s (tolerance "
                     f"{mapper.GetCurvedTolerance():g})")
    return lines


def _render(args):
    from vtkmodules.vtkCommonCore import vtkCommand

    from .scene import demo_grid, require_display

    _check_arguments(args)
    try:
        require_display()
    except RuntimeError as error:
        raise UserError(str(error)) from None
    _check_size(args)
    grid = read_grid(args.input) if args.input else demo_grid()
    solid, curved = _count_3d(grid)
    if solid + curved == 0:
        raise UserError(f"{args.input or 'the grid'}: no 3-D cells to volume-render")
    kind, name = _choose_array(grid, args.array)
    mapper = vtkNNSProjectedTetrahedraMapper()
    # The sort first: the mapper's first look at the grid (GetBounds, in _build_property)
    # has the sort check the cells, and warn.
    sort = vtkNNSVisibilitySort()
    sort.SetMethod(SORTS[args.sort])
    sort.SetUseExteriorSpace(not args.no_exterior_space)
    mapper.SetVisibilitySort(sort)
    # The sort's and the mapper's warnings (cells left out, NaN scalars, far non-planar
    # faces) and errors, each printed once as one line.
    warnings, errors = _Messages(), _Messages()
    for source in (sort, mapper):
        source.AddObserver(vtkCommand.WarningEvent, warnings)
        source.AddObserver(vtkCommand.ErrorEvent, errors)
    prop = _build_property(args, grid, kind, name, mapper)
    mapper.SetOpacityMethod(OPACITY_METHODS[args.opacity_method])
    mapper.SetCurvedTolerance(args.curved_tolerance)
    mapper.SetColorMethod(COLOR_METHODS[args.color_method])
    progress = _Progress("rendering", not args.quiet)
    statistics = []
    pixels, camera = _render_with(
        mapper, grid, prop, args, kind, name, progress,
        after_render=lambda: statistics.extend(_statistics(grid, sort, mapper)))
    if errors.texts:
        raise UserError(f"{args.input or 'the grid'}: {errors.texts[0]}")
    if not args.quiet:
        for text in warnings.texts:
            print(f"nnsvolume: warning: {text}", file=sys.stderr)

    if args.save_camera:
        _save_camera(camera, args.save_camera)
    if args.stats:
        print("\n".join(statistics))

    if args.compare:
        pixels = _compare(args, grid, prop, kind, name, camera, mapper)
    _write_image(pixels, args.output)
    print(os.path.abspath(args.output))
    return 0


# The exact reference's cost, measured: 40,000 tetrahedra at 600 x 600 took 69 s (and 2.8 GB).
REFERENCE_SECONDS_PER_TETRAHEDRON_PIXEL = 69.0 / (40000 * 600 * 600)


def reference_warning(tetrahedra, size, references=1):
    """What to say before exact references that take more than 20 s (None otherwise)."""
    seconds = REFERENCE_SECONDS_PER_TETRAHEDRON_PIXEL * tetrahedra * size[0] * size[1] * references
    if seconds <= 20:
        return None
    what = "the exact reference" if references == 1 else f"the {references} exact references"
    return (f"{what} of {tetrahedra:,} tetrahedra at {size[0]} x {size[1]} will "
            f"take about {max(1, round(seconds / 60))} min and gigabytes of memory "
            "(a smaller --size is faster)")


def _label(panel, text):
    """The panel with text written in its top left corner (VTK's FreeType text renderer)."""
    import numpy as np
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (registers the text renderer)
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkRenderingCore import vtkTextProperty, vtkTextRenderer

    style = vtkTextProperty()
    style.SetFontSize(12)
    style.SetColor(1, 1, 1)
    style.SetBackgroundColor(0, 0, 0)
    style.SetBackgroundOpacity(0.6)
    image = vtkImageData()
    if not vtkTextRenderer.GetInstance().RenderString(style, text, image, [0, 0], 96):
        return panel
    width, height, _ = image.GetDimensions()
    rgba = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, 4)[::-1]
    h, w = min(height, panel.shape[0]), min(width, panel.shape[1])
    alpha = rgba[:h, :w, 3:4] / 255.0
    labelled = panel.copy()
    labelled[:h, :w] = np.rint(alpha * rgba[:h, :w, :3] + (1 - alpha) * panel[:h, :w])
    return labelled


def _compare(args, grid, prop, kind, name, camera, mapper):
    """Five panels -- VTK's stock mapper, this project, the exact CPU reference of the vertex
    model (transfer functions applied at the vertices), the true picture (transfer functions
    applied along the rays) and this project's error against the true picture (amplified 8
    times) -- all of the same tetrahedra (VTK's tetrahedralisation of the grid), so that they
    show one volume; each renderer's RMS error against both references is printed."""
    import numpy as np
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLProjectedTetrahedraMapper

    from .scene import reference_image, rms_error

    tetrahedralise = vtkDataSetTriangleFilter()
    tetrahedralise.SetInputData(grid)
    tetrahedralise.TetrahedraOnlyOn()
    tetrahedralise.Update()
    tets = tetrahedralise.GetOutput()
    # Cell scalars are constant in each cell: the vertex model is then the true picture, and
    # one reference serves as both.
    cell_scalars = kind == "cell"
    warning = reference_warning(tets.GetNumberOfCells(), args.size,
                                references=1 if cell_scalars else 2)
    if warning and not args.quiet:
        print(f"nnsvolume: warning: {warning}", file=sys.stderr)
    stock, _camera = _render_with(vtkOpenGLProjectedTetrahedraMapper(), tets, prop, args, kind,
                                  name)
    ours_mapper = vtkNNSProjectedTetrahedraMapper()
    ours_mapper.SetOpacityMethod(mapper.GetOpacityMethod())
    ours_mapper.SetColorMethod(mapper.GetColorMethod())
    ours_mapper.SetVisibilitySort(mapper.GetVisibilitySort())
    # Its warnings are the main render's, already reported once (or silenced by -q): kept off
    # the terminal instead of printed again as VTK's raw log lines.
    ours_mapper.AddObserver(vtkCommand.WarningEvent, lambda *_: None)
    ours, _camera = _render_with(ours_mapper, tets, prop, args, kind, name)

    def reference(label, along_rays):
        bar = _Progress(label, not args.quiet)
        return reference_image(tets, prop, camera, size=tuple(args.size),
                               background=args.background, array=name,
                               cell_data=cell_scalars, with_coverage=True,
                               along_rays=along_rays, progress=bar.show)

    vertex, coverage = reference("exact reference", False)
    true, true_coverage = ((vertex, coverage) if cell_scalars
                           else reference("true transfer functions", True))
    methods = f"{mapper.GetOpacityMethodAsString()} + {mapper.GetColorMethodAsString()}"
    for label, panel in (("VTK stock (vtkOpenGLProjectedTetrahedraMapper)", stock),
                         (f"nnsvolume ({methods})", ours)):
        print(f"{label}: RMS {rms_error(panel, vertex, coverage):.2f} / 255 against the exact "
              f"reference, {rms_error(panel, true, true_coverage):.2f} / 255 against the true "
              "transfer functions")
    difference = np.abs(ours.astype(int) - true.astype(int)).max(axis=2)
    error_map = np.repeat(np.clip(difference * 8, 0, 255).astype(np.uint8)[:, :, None], 3, axis=2)
    panels = [_label(stock, "VTK stock"), _label(ours, "nnsvolume"),
              _label(vertex, "exact reference (vertex model)"),
              _label(true, "true transfer functions"), _label(error_map, "nnsvolume error x8")]
    return np.ascontiguousarray(np.concatenate(panels, axis=1))


def _positive(value):
    number = float(value)
    if not number > 0:
        raise argparse.ArgumentTypeError(f"{value} is not positive")
    return number


class _HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Each option's default after its description, where it has one worth showing."""

    def _get_help_string(self, action):
        if action.default in (None, False) or "default" in (action.help or ""):
            return action.help
        if isinstance(action.default, (tuple, list)):  # as it is typed: 600 600
            return f"{action.help} (default: {' '.join(str(v) for v in action.default)})"
        return super()._get_help_string(action)


def _parser():
    from . import __version__

    parser = argparse.ArgumentParser(prog="nnsvolume", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"nnsvolume {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    render = commands.add_parser(
        "render", help="volume-render a grid (default: the built-in piston) to a picture",
        description="Volume-render a grid (default: the built-in piston) to a picture.",
        formatter_class=_HelpFormatter)
    render.add_argument("input", nargs="?", default=None,
                        help=f"the mesh file ({INPUT_FORMATS}); none: the built-in piston")
    render.add_argument("-o", "--output", default="nnsvolume.png",
                        help="the picture to write: .png, .jpg/.jpeg or .tif/.tiff")
    render.add_argument("--array", help="point or cell array to colour by "
                        "(default: the active scalars, else the first array)")
    render.add_argument("--colormap", choices=sorted(COLORMAPS), default="blackbody",
                        help="colour map over the scalar range")
    render.add_argument("--range", nargs=2, type=float, metavar=("MIN", "MAX"),
                        help="scalar range of the colour map and opacity ramp, MIN < MAX "
                        "(default: the data's finite range)")
    render.add_argument("--opacity", nargs=2, type=float, default=(0.08, 0.6),
                        metavar=("LOW", "HIGH"),
                        help="scalar opacity (0 to 1) at the two ends of the range")
    render.add_argument("--unit-distance", type=_positive, metavar="D",
                        help="ScalarOpacityUnitDistance: the length over which the opacity "
                        "applies (default: a tenth of the grid's diagonal)")
    render.add_argument("--azimuth", type=float, default=30.0,
                        help="degrees the camera turns about the view up from -y")
    render.add_argument("--elevation", type=float, default=25.0,
                        help="degrees the camera rises after the azimuth")
    render.add_argument("--zoom", type=_positive, default=1.0, help="camera magnification")
    render.add_argument("--parallel", action="store_true",
                        help="parallel projection (default: perspective)")
    render.add_argument("--camera", metavar="FILE",
                        help="read the camera from FILE (JSON written by --save-camera); "
                        "overrides --azimuth, --elevation, --zoom and the projection")
    render.add_argument("--save-camera", metavar="FILE",
                        help="write the camera used to FILE (JSON)")
    render.add_argument("--size", nargs=2, type=int, default=(600, 600), metavar=("W", "H"),
                        help="picture size in pixels (at most 4096 x 4096 pixels in all, and "
                        "the display's OpenGL limits)")
    render.add_argument("--background", nargs=3, type=float, default=(0.08, 0.08, 0.12),
                        metavar=("R", "G", "B"), help="background colour, each 0 to 1")
    render.add_argument("--sort", choices=sorted(SORTS), default="exact",
                        help="visibility sort: exact, the paper's list algorithm, or the "
                        "rough sort alone")
    render.add_argument("--no-exterior-space", action="store_true",
                        help="exact sort: compare the cells on the mesh's outside, cavities and "
                        "sliding interfaces by the paper's tests in every view instead of "
                        "ordering them through the empty space's convex pieces")
    render.add_argument("--opacity-method", choices=sorted(OPACITY_METHODS), default="texture",
                        help="per-tetrahedron opacity: Shirley-Tuckman linear, the paper's "
                        "texture lookup, or exact")
    # Pre-integrated by default: exact for any piecewise-linear transfer function, where the
    # vertex methods are visibly off (docs/correctness.md, docs/benchmarks.md).
    render.add_argument("--color-method", choices=sorted(COLOR_METHODS), default="pre-integrated",
                        help="colour along each ray: average, Williams-Max thick vertex, the "
                        "exact integral per fragment of the vertex colours, or the transfer "
                        "functions pre-integrated along the ray (exact for the true picture)")
    render.add_argument("--curved-tolerance", type=_positive, default=0.005, metavar="T",
                        help="quadratic, Lagrange and Bezier cells: subdivide each until its "
                        "geometry and scalar are within T of the cell's size and of the scalar "
                        "range (default 0.005; 1e-4 to 1)")
    render.add_argument("--stats", action="store_true",
                        help="print the sort's statistics (pairs per test of the paper, cycles, "
                        "times of the first render) and the tetrahedra drawn")
    render.add_argument("--compare", action="store_true",
                        help="five labelled panels: VTK's stock mapper, nnsvolume, the exact CPU "
                        "reference of the vertex model, the true transfer functions and "
                        "nnsvolume's error map; prints each one's RMS errors")
    render.add_argument("-q", "--quiet", action="store_true", help="no warnings or progress bar")
    return parser


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        return _render(args)
    except UserError as error:
        print(f"nnsvolume: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
