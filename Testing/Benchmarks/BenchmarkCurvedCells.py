"""Frame times of "NNS Volume" and ParaView's "Volume" on curved cells under pvbatch, and
the cost of CurvedTolerance, as tables.

  sh Module/with-xvfb.sh pvbatch --force-offscreen-rendering \\
    Testing/Benchmarks/BenchmarkCurvedCells.py \\
    --plugin build/lib/paraview-5.11/plugins/NNSVolume/NNSVolume.so [--frames K] [--size 300]

Three grids of vtkCellTypeSource's cells, 8 x 8 x 8 blocks bent into a quarter annulus with a
smooth point scalar (quadratic tetrahedra, 6,144; quadratic hexahedra, 512; Lagrange
hexahedra of order 3, 512), written to a .vtu file and read by ParaView's XML reader, shown
with ParaView's default colour map and opacity.  For each, the first frame (for "NNS Volume":
the subdivision of the curved cells, the sort's preparation and the drawing; for "Volume": its
split into tetrahedra and the drawing) and the median of K frames after it, the camera
orbiting 7 degrees a frame, the two representations taking turns.  Then, for "NNS Volume",
the linear pieces and the first frame at each CurvedTolerance.
"""
import argparse
import math
import os
import statistics
import sys
import tempfile
import time

import numpy as np
from paraview.simple import (
    CreateView, Delete, GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin, Render,
    Show, XMLUnstructuredGridReader)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import (
    VTK_LAGRANGE_HEXAHEDRON, VTK_QUADRATIC_HEXAHEDRON, VTK_QUADRATIC_TETRA)
from vtkmodules.vtkFiltersSources import vtkCellTypeSource
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

GRIDS = (("quadratic tetrahedra", VTK_QUADRATIC_TETRA, 2),
         ("quadratic hexahedra", VTK_QUADRATIC_HEXAHEDRON, 2),
         ("Lagrange hexahedra, order 3", VTK_LAGRANGE_HEXAHEDRON, 3))
TOLERANCES = (0.1, 0.03, 0.01, 0.005)


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0].replace("\n", " "))
    parser.add_argument("--plugin", required=True, metavar="PATH",
                        help="the NNS Volume plugin (NNSVolume.so)")
    parser.add_argument("--frames", type=int, default=5, metavar="K",
                        help="frames timed after the first (default %(default)s)")
    parser.add_argument("--size", type=int, default=300, metavar="N",
                        help="the views' width and height (default %(default)s)")
    parser.add_argument("--blocks", type=int, default=8, metavar="B",
                        help="blocks along each axis (default %(default)s)")
    return parser.parse_args(argv)


def write_grid(cell_type, order, blocks, folder):
    """A bent grid of blocks^3 blocks of cell_type, as a .vtu file; its path and cells."""
    source = vtkCellTypeSource()
    source.SetCellType(cell_type)
    source.SetCellOrder(order)
    source.SetBlocksDimensions(blocks, blocks, blocks)
    source.Update()
    grid = source.GetOutput()
    uvw = vtk_to_numpy(grid.GetPoints().GetData()).astype(float) / blocks
    u, v, w = uvw[:, 0], uvw[:, 1], uvw[:, 2]
    bent = np.stack([(1 + u) * np.cos(v * math.pi / 2), (1 + u) * np.sin(v * math.pi / 2),
                     w * (1 + 0.2 * u)], axis=1)
    grid.GetPoints().SetData(numpy_to_vtk(bent, deep=True))
    field = numpy_to_vtk(0.5 + 0.5 * np.sin(2 * u + 1.5 * v) * np.cos(1.5 * w), deep=True)
    field.SetName("field")
    grid.GetPointData().SetScalars(field)
    path = os.path.join(folder, "curved-%d.vtu" % cell_type)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.Write()
    return path, grid.GetNumberOfCells()


def make_view(source, representation, size, tolerance=None):
    """A view showing source; the seconds of its first Render."""
    view = CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    display = Show(source, view)
    display.ColorArrayName = ["POINTS", "field"]
    display.LookupTable = GetColorTransferFunction("field")
    display.ScalarOpacityFunction = GetOpacityTransferFunction("field")
    display.SetRepresentationType(representation)
    if tolerance is not None:
        display.CurvedTolerance = tolerance
    view.ResetCamera()
    view.GetActiveCamera().Elevation(30.0)
    start = time.perf_counter()
    Render(view)
    return view, display, time.perf_counter() - start


def frames(views, count):
    times = {key: [] for key in views}
    for _ in range(count):
        for key, view in views.items():
            view.GetActiveCamera().Azimuth(7.0)
            start = time.perf_counter()
            Render(view)
            times[key].append(time.perf_counter() - start)
    return {key: statistics.median(values) for key, values in times.items()}


def sorted_cells(display):
    for line in str(display.GetClientSideObject().GetActiveRepresentation()).splitlines():
        key, _, value = line.strip().partition(": ")
        if key == "NumberOfSortedCells":
            return int(value)
    return -1


def main(argv):
    args = parse_args(argv)
    LoadPlugin(args.plugin, remote=False, ns=globals())
    folder = tempfile.mkdtemp()
    print(f"{args.size} x {args.size}, {args.blocks}^3 blocks bent, ParaView's default transfer "
          f"functions; later frames: median of {args.frames}, seconds (wall clock)\n")
    print("| cells | Volume, first s | NNS Volume, first s | Volume, later s "
          "| NNS Volume, later s | ratio later |")
    print("|---|---:|---:|---:|---:|---:|")
    sweep = []
    for name, cell_type, order in GRIDS:
        path, cells = write_grid(cell_type, order, args.blocks, folder)
        reader = XMLUnstructuredGridReader(FileName=[path])
        reader.UpdatePipeline()
        GetColorTransferFunction("field").RescaleTransferFunction(0.0, 1.0)
        GetOpacityTransferFunction("field").RescaleTransferFunction(0.0, 1.0)
        stock, _, stock_first = make_view(reader, "Volume", args.size)
        nns, _, nns_first = make_view(reader, "NNS Volume", args.size)
        later = frames({"Volume": stock, "NNS Volume": nns}, args.frames)
        print(f"| {name} ({cells}) | {stock_first:.2f} | {nns_first:.2f} | {later['Volume']:.3f} "
              f"| {later['NNS Volume']:.3f} | {later['NNS Volume'] / later['Volume']:.2f} |",
              flush=True)
        for tolerance in TOLERANCES:
            view, display, first = make_view(reader, "NNS Volume", args.size, tolerance)
            later = frames({"NNS Volume": view}, max(1, args.frames // 2))["NNS Volume"]
            sweep.append(f"| {name} | {tolerance:g} | {sorted_cells(display)} | {first:.2f} "
                         f"| {later:.3f} |")
            Delete(display)
        Delete(reader)
    print("\n| cells | CurvedTolerance | linear pieces | first frame s | later frames s |")
    print("|---|---:|---:|---:|---:|")
    print("\n".join(sweep), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
