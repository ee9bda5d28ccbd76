"""Frame times of "NNS Volume" and ParaView's "Volume" (projected tetrahedra) under pvbatch,
for the transfer functions a ParaView user meets first, as a table.

  sh Module/with-xvfb.sh pvbatch --force-offscreen-rendering \\
    Testing/Benchmarks/BenchmarkTransferFunctions.py \\
    --plugin build/lib/paraview-5.11/plugins/NNSVolume/NNSVolume.so \\
    [--mesh wavelet.vtu] [--foam case.foam] [--frames K] [--size 400]

Each mesh is shown in three render views of the same size, two with "NNS Volume" and one
with "Volume", coloured by its first point scalar (a --foam case: by the distance from its centre)
with ParaView's default colour map and opacity.  Three transfer functions: ParaView's
defaults ("Cool to Warm", a diverging colour space, the linear opacity ramp); the same with the
colour space set to RGB; and a 40-point opacity function (20 bands) with the default colours.
For each, "NNS Volume" with its default colour method, "NNS Volume" with Williams-Max and
"Volume" take turns frame by frame, the camera orbiting 7 degrees a frame, so that all three
see the same machine load.  A frame's time is the wall-clock seconds of its Render, and the
figure is the median of K frames after one warm-up frame each.
"""
import argparse
import statistics
import sys
import time

from paraview import servermanager
from paraview.simple import (
    Calculator, CreateView, GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin,
    OpenFOAMReader, Render, Show, XMLUnstructuredGridReader)

COLOR_METHODS = {"default": None, "Williams-Max": "Williams-Max"}


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0].replace("\n", " "))
    parser.add_argument("--plugin", required=True, metavar="PATH",
                        help="the NNS Volume plugin (NNSVolume.so)")
    parser.add_argument("--mesh", action="append", default=[], metavar="VTU",
                        help="an unstructured grid with a point scalar (repeatable)")
    parser.add_argument("--foam", action="append", default=[], metavar="CASE",
                        help="an OpenFOAM case.foam, read by ParaView's OpenFOAM reader with "
                             "Decompose polyhedra off: whole cells (repeatable)")
    parser.add_argument("--frames", type=int, default=5, metavar="K",
                        help="frames timed per mapper and row (default %(default)s)")
    parser.add_argument("--size", type=int, default=400, metavar="N",
                        help="the views' width and height (default %(default)s)")
    return parser.parse_args(argv)


def band_points(low, high, bands=20):
    """A 40-point opacity function across [low, high]: 20 bands, each rising from 0 to 0.8
    over its first half and falling back over its second."""
    points = []
    for b in range(bands):
        for k, opacity in ((0.0, 0.0), (0.5, 0.8)):
            points += [low + (high - low) * (b + k) / bands, opacity, 0.5, 0.0]
    return points


def source_of(path, kind):
    """The pipeline for one mesh and the name of the scalar to colour by."""
    if kind == "foam":
        reader = OpenFOAMReader(FileName=path)
        reader.MeshRegions = ["internalMesh"]
        reader.Decomposepolyhedra = 0  # the whole cells
        data = servermanager.Fetch(reader).GetBlock(0)
        b = data.GetBounds()
        centre = "(iHat*%r + jHat*%r + kHat*%r)" % tuple(
            (b[2 * i] + b[2 * i + 1]) / 2 for i in range(3))
        return Calculator(Input=reader, ResultArrayName="Distance",
                          Function="mag(coords - %s)" % centre), "Distance", data.GetNumberOfCells()
    reader = XMLUnstructuredGridReader(FileName=[path])
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    name = reader.PointData.keys()[0]
    return reader, name, info.GetNumberOfCells()


def make_view(source, name, representation, size, color_method=None):
    view = CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    display = Show(source, view)
    display.ColorArrayName = ["POINTS", name]
    display.LookupTable = GetColorTransferFunction(name)
    display.ScalarOpacityFunction = GetOpacityTransferFunction(name)
    display.SetRepresentationType(representation)
    if color_method:
        display.ColorMethod = color_method
    view.ResetCamera()
    Render(view)
    return view


def set_row(name, row, data_range):
    lut = GetColorTransferFunction(name)
    pwf = GetOpacityTransferFunction(name)
    lut.ApplyPreset("Cool to Warm", True)
    lut.ColorSpace = "RGB" if row == "colour space RGB" else "Diverging"
    lut.RescaleTransferFunction(*data_range)
    pwf.Points = [data_range[0], 0.0, 0.5, 0.0, data_range[1], 1.0, 0.5, 0.0]
    if row == "40-point opacity":
        pwf.Points = band_points(*data_range)


def time_row(views, frames):
    times = {key: [] for key in views}
    for frame in range(frames + 1):
        for key, view in views.items():
            view.GetActiveCamera().Azimuth(7.0)
            start = time.perf_counter()
            Render(view)
            elapsed = time.perf_counter() - start
            if frame > 0:
                times[key].append(elapsed)
    return {key: statistics.median(values) for key, values in times.items()}


def bench_mesh(path, kind, args):
    source, name, cells = source_of(path, kind)
    source.UpdatePipeline()
    data_range = source.PointData[name].GetRange()
    views = {"NNS Volume": make_view(source, name, "NNS Volume", args.size),
             "NNS Volume, Williams-Max": make_view(source, name, "NNS Volume", args.size,
                                                   "Williams-Max"),
             "Volume": make_view(source, name, "Volume", args.size)}
    rows = []
    for row in ("ParaView's defaults", "colour space RGB", "40-point opacity"):
        set_row(name, row, data_range)
        t = time_row(views, args.frames)
        stock = t["Volume"]
        rows.append(f"| {row} | {stock:.3f} | {t['NNS Volume']:.3f} | "
                    f"{t['NNS Volume'] / stock:.2f} | {t['NNS Volume, Williams-Max']:.3f} | "
                    f"{t['NNS Volume, Williams-Max'] / stock:.2f} |")
    return cells, rows


def main(argv):
    args = parse_args(argv)
    LoadPlugin(args.plugin, remote=False, ns=globals())
    meshes = [(m, "vtu") for m in args.mesh] + [(f, "foam") for f in args.foam]
    print(f"{args.size} x {args.size}, median of {args.frames} frames after a warm-up, "
          "seconds per frame (wall clock)\n")
    for path, kind in meshes:
        cells, rows = bench_mesh(path, kind, args)
        print(f"{path} ({cells} cells{', whole, OpenFOAM reader' if kind == 'foam' else ''}):\n")
        print("| transfer function | Volume s | NNS Volume (default) s | ratio "
              "| NNS Volume, Williams-Max s | ratio |")
        print("|---|---:|---:|---:|---:|---:|")
        print("\n".join(rows) + "\n", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
