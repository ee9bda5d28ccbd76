"""The scene of the parallel and client-server tests, and of the parallel benchmark.

Usage:
  [mpiexec -n N] pvbatch --force-offscreen-rendering NNSParallelScene.py NNSVolume.so OUT.png
  pvpython --force-offscreen-rendering NNSParallelScene.py NNSVolume.so OUT.png --connect PORT
  ... NNSParallelScene.py NNSVolume.so OUT.png --frames K   (prints the mean frame time)

A wavelet thresholded to a band of its values: a thick shell around the wavelet's maximum
with a cavity inside and a bumpy outside, tetrahedralised.  Under pvbatch with N ranks the
wavelet is split among the ranks, so that no rank's piece is convex; ParaView
redistributes the pieces for ordered compositing, and each rank sorts and renders its own
with "NNS Volume".  With --connect the script is a pvpython client of a pvserver on
localhost: the plugin is loaded on both sides and the server renders (remote rendering
forced).  The picture is written by SaveScreenshot.
"""
import argparse
import time

from paraview import servermanager
from paraview.simple import (
    ColorBy, Connect, GetActiveViewOrCreate, GetColorTransferFunction,
    GetOpacityTransferFunction, GetSettingsProxy, LoadPlugin, Render, SaveScreenshot, Show,
    Tetrahedralize, Threshold, Wavelet)

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("output")
parser.add_argument("--connect", type=int, metavar="PORT")
parser.add_argument("--frames", type=int, default=0)
parser.add_argument("--extent", type=int, default=12)
parser.add_argument("--representation", default="NNS Volume",
                    help='"NNS Volume", or "Volume" (ParaView\'s own, projected tetrahedra)')
args = parser.parse_args()

if args.connect:
    Connect("localhost", args.connect)
    LoadPlugin(args.plugin, remote=True, ns=globals())
    # The server renders (not the client, which small data would otherwise be sent to).
    GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0
LoadPlugin(args.plugin, remote=False, ns=globals())

e = args.extent
wavelet = Wavelet(WholeExtent=[-e, e, -e, e, -e, e])
shell = Threshold(Input=wavelet, Scalars=["POINTS", "RTData"])
shell.LowerThreshold = 150.0
shell.UpperThreshold = 235.0
tets = Tetrahedralize(Input=shell)

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0, 0, 0]
display = Show(tets, view)
ColorBy(display, ("POINTS", "RTData"))
display.SetRepresentationType(args.representation)
if args.representation == "NNS Volume":
    display.SortMethod = "Exact"
else:
    display.SelectMapper = "Projected tetra"
lut = GetColorTransferFunction("RTData")
lut.RescaleTransferFunction(150.0, 235.0)
pwf = GetOpacityTransferFunction("RTData")
pwf.Points = [150.0, 0.05, 0.5, 0.0, 235.0, 0.5, 0.5, 0.0]
display.ScalarOpacityUnitDistance = e / 4.0
Render(view)  # the first render resets the camera: place it afterwards
view.CameraPosition = [2.6 * e, 1.7 * e, 3.3 * e]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[300, 300])

if args.frames:
    # Each frame from a new camera position, so that every one sorts again.
    start = time.perf_counter()
    for k in range(args.frames):
        view.CameraPosition = [2.6 * e, 1.7 * e + 0.05 * e * (k + 1), 3.3 * e]
        Render(view)
    seconds = (time.perf_counter() - start) / args.frames
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    cells = servermanager.Fetch(tets).GetNumberOfCells() if ranks == 1 else None
    print(f"frame {seconds:.4f} s" + (f", {cells} cells" if cells else ""))
