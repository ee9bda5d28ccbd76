"""The ``nnsvolume`` command line: ``python3 -m nnsvolume render [INPUT] -o OUT.png``."""

import argparse
import os
import sys


class UserError(Exception):
    """An error the user can act on: reported in one line, no traceback."""


def _read_grid(path):
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    if not os.path.exists(path):
        raise UserError(f"{path}: no such file")
    if os.path.isdir(path):
        raise UserError(f"{path}: is a folder, not a mesh file")
    extension = os.path.splitext(path)[1].lower()
    readers = {".vtu": vtkXMLUnstructuredGridReader, ".vtk": vtkUnstructuredGridReader}
    if extension not in readers:
        raise UserError(f"{path}: unsupported format {extension!r} (use .vtu or .vtk)")
    reader = readers[extension]()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if not isinstance(grid, vtkUnstructuredGrid) or grid.GetNumberOfCells() == 0:
        raise UserError(f"{path}: could not read an unstructured grid with cells from it")
    return grid


def _write_png(pixels, path):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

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
    from .scene import demo_grid, render

    grid = _read_grid(args.input) if args.input else demo_grid()
    if not os.environ.get("DISPLAY"):
        raise UserError("no X display: run under `xvfb-run -a` (this VTK has no OSMesa or EGL)")
    try:
        pixels = render(grid, size=tuple(args.size), array=args.array)
    except KeyError as error:
        raise UserError(error.args[0]) from None
    _write_png(pixels, args.output)
    print(os.path.abspath(args.output))
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="nnsvolume", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    render = commands.add_parser("render", help="volume-render a grid (default: the built-in piston) to a PNG")
    render.add_argument("input", nargs="?", help="a .vtu or legacy .vtk unstructured grid")
    render.add_argument("-o", "--output", default="nnsvolume.png", help="the PNG to write")
    render.add_argument("--size", nargs=2, type=int, default=(600, 600), metavar=("W", "H"))
    render.add_argument("--array", help="the point array to colour by (default: active scalars)")
    args = parser.parse_args(argv)
    try:
        return _render(args)
    except UserError as error:
        print(f"nnsvolume: {error}", file=sys.stderr)
        return 1
