"""The NNSVolume ParaView plugin in ParaView 5.11 (builtin session).

Usage: pvpython TestNNSVolumePlugin.py NNSVolume.so BASELINE.png FLANGE/case.foam
(NNSVOLUME_WRITE_BASELINE=1 writes the baseline instead)

1. The NNS Visibility Order filter on a tetrahedralised wavelet gives every cell a distinct
   rank, and across every shared face the cell behind the face (seen from the camera) has
   the lower rank: the exact back-to-front order of a convex mesh.
2. The "NNS Volume" representation renders with vtkNNSProjectedTetrahedraMapper, its
   properties reach the mapper and the sort, its mapper list is the NNS mapper (the
   default) then ParaView's own Volume list, each choice reaching the representation, the
   picture matches a baseline image, and
   it matches ParaView's own
   "Volume" representation with the stock projected-tetrahedra mapper to within the
   opacity/colour differences the paper describes (same coverage, small mean difference).
3. On a real snappyHexMesh mesh (Testing/Data/openfoam: hexahedra, wedges, polyhedra) read
   by ParaView's OpenFOAM reader, with "Decompose polyhedra" off and on, "NNS Volume" gives
   the mapper the dataset's own cells: the sort orders as many cells as the reader gives,
   less those it reports skipped (ParaView's own path would hand it their tetrahedra).
4. Quadratic tetrahedra, bent, read by ParaView's XML reader: "NNS Volume" subdivides them
   as its CurvedTolerance says and covers the footprint of ParaView's "Volume".
"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (
    Calculator, Delete, GetActiveViewOrCreate, OpenFOAMReader, GetColorTransferFunction, GetOpacityTransferFunction,
    LoadPlugin, Render, Show, Tetrahedralize, Wavelet)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import (
    VTK_HEXAHEDRON, VTK_POLYHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE, vtkImageData)
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

PLUGIN = sys.argv[1]
BASELINE = sys.argv[2] if len(sys.argv) > 2 else None
FOAM_CASE = sys.argv[3] if len(sys.argv) > 3 else None


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


LoadPlugin(PLUGIN, remote=False, ns=globals())
if "NNSVisibilityOrder" not in globals():
    fail("the plugin did not define NNSVisibilityOrder")

# ----------------------------------------------------------------------------- the filter
wavelet = Wavelet(WholeExtent=[-4, 4, -4, 4, -4, 4])
tets = Tetrahedralize(Input=wavelet)
eye = np.array([23.0, 17.0, 31.0])
order = NNSVisibilityOrder(Input=tets, CameraPosition=list(eye), CameraFocalPoint=[0, 0, 0],
                           CameraViewUp=[0, 1, 0])
grid = servermanager.Fetch(order)
n = grid.GetNumberOfCells()
ranks = vtk_to_numpy(grid.GetCellData().GetArray("VisibilityRank"))
if n == 0 or sorted(ranks.tolist()) != list(range(n)):
    fail("VisibilityRank is not a permutation of 0..%d" % (n - 1))

points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
faces = {}
for c in range(n):
    ids = [grid.GetCell(c).GetPointId(i) for i in range(4)]
    for skip in range(4):
        face = tuple(sorted(ids[:skip] + ids[skip + 1:]))
        faces.setdefault(face, []).append((c, ids[skip]))
checked = 0
for face, owners in faces.items():
    if len(owners) != 2:
        continue
    (a, apex_a), (b, _) = owners
    p0, p1, p2 = points[list(face)]
    normal = np.cross(p1 - p0, p2 - p0)
    # The eye and the cell on its side of the face: that cell is in front.
    eye_side = np.dot(normal, eye - p0)
    a_side = np.dot(normal, points[apex_a] - p0)
    front, back = (a, b) if eye_side * a_side > 0 else (b, a)
    if ranks[back] >= ranks[front]:
        fail("cell %d (behind a shared face) is drawn after cell %d" % (back, front))
    checked += 1
print("filter: %d cells, %d shared faces in order" % (n, checked))

# ----------------------------------------------------------------------------- rendering
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.Background = [0, 0, 0]
view.UseColorPaletteForBackground = 0
Render(view)  # simple.Render resets the camera on a view's first render: do that now
lut = GetColorTransferFunction("RTData")
lut.RescaleTransferFunction(37.0, 277.0)
pwf = GetOpacityTransferFunction("RTData")
pwf.RescaleTransferFunction(37.0, 277.0)
pwf.Points = [37.0, 0.0, 0.5, 0.0, 277.0, 0.6, 0.5, 0.0]


def grab(representation_type, setup=None):
    display = Show(tets, view)
    display.ColorArrayName = ["POINTS", "RTData"]
    display.LookupTable = lut
    display.ScalarOpacityFunction = pwf
    display.SetRepresentationType(representation_type)
    if setup:
        setup(display)
    view.CameraPosition = list(eye)
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 8
    return display, rendered_pixels()


def rendered_pixels():
    """The view rendered, read back from the back buffer as float RGB rows."""
    Render(view)
    grabber = vtkWindowToImageFilter()
    grabber.SetInput(view.GetRenderWindow())
    grabber.ReadFrontBufferOff()
    grabber.Update()
    out = grabber.GetOutput()
    width, height, _ = out.GetDimensions()
    pixels = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
    return pixels.astype(float)


defaults = []


def nns_setup(display):
    defaults.append(display.GetProperty("ColorMethod").GetData())
    display.SortMethod = "Exact"
    display.OpacityMethod = "Texture lookup"
    display.ColorMethod = "Williams-Max"


display, nns = grab("NNS Volume", nns_setup)
if defaults != ["Pre-integrated (exact transfer function)"]:
    fail("the NNS Volume representation's default colour method is %s" % defaults)
# The representation (and so the mapper) that drew it.
nns_vtk = display.GetClientSideObject().GetActiveRepresentation()
if nns_vtk.GetClassName() != "vtkNNSUnstructuredGridVolumeRepresentation":
    fail("the NNS Volume representation is a %s" % nns_vtk.GetClassName())


def printed():
    """The representation's state as its PrintSelf gives it (the plugin's classes are not
    Python-wrapped, so Python sees the base class)."""
    found = {}
    for line in str(nns_vtk).splitlines():
        key, _, value = line.strip().partition(": ")
        found.setdefault(key, value)
    return found


def methods():
    found = printed()
    return tuple(int(found.get(key, -1)) for key in ("SortMethod", "OpacityMethod", "ColorMethod"))


state = printed()
if state.get("ActiveVolumeMapper") != "vtkNNSProjectedTetrahedraMapper":
    fail("the NNS Volume representation drew with %s" % state.get("ActiveVolumeMapper"))
if int(state.get("NumberOfSortedCells", 0)) != n:
    fail("the NNS sort ordered %s cells, not %d" % (state.get("NumberOfSortedCells"), n))

# The mapper choice: the NNS mapper first and by default, then every mapper ParaView's own
# Volume representation offers (the plugin's XML names none of them), each reaching the
# representation.
names = state.get("VolumeMapperNames", "").split(", ")
available = list(display.GetProperty("NNSSelectMapper").Available)
if available != names or display.NNSSelectMapper != names[0]:
    fail("the mapper list %s (selected %s) is not the representation's %s"
         % (available, display.NNSSelectMapper, names))
stock_display = Show(tets, view)
stock_display.SetRepresentationType("Volume")
stock_names = list(stock_display.GetProperty("SelectMapper").Available)
Delete(stock_display)
if not stock_names or names[1:] != stock_names:
    fail("the NNS Volume mappers %s are not the NNS mapper and ParaView's %s"
         % (names, stock_names))
display.NNSSelectMapper = "Projected tetra"
if printed().get("ActiveVolumeMapper") == "vtkNNSProjectedTetrahedraMapper":
    fail("NNSSelectMapper = Projected tetra did not reach the representation")
display.NNSSelectMapper = names[0]
if printed().get("ActiveVolumeMapper") != "vtkNNSProjectedTetrahedraMapper":
    fail("NNSSelectMapper = %s did not select the NNS mapper again" % names[0])
print("mappers: %s" % ", ".join(names))

if methods() != (0, 1, 1):
    fail("properties did not reach the representation: %s" % str(methods()))
display.SortMethod = "Rough"
display.ColorMethod = "Per fragment (exact)"
if methods() != (2, 1, 2):
    fail("SortMethod = Rough, ColorMethod = Per fragment did not reach the mapper: %s"
         % str(methods()))
display.ColorMethod = "Pre-integrated (exact transfer function)"
if methods()[2] != 3:
    fail("ColorMethod = Pre-integrated did not reach the mapper: %s" % str(methods()))
if display.UseExteriorSpace != 1 or printed().get("UseExteriorSpace") != "1":
    fail("UseExteriorSpace is not on by default: %s" % printed().get("UseExteriorSpace"))
display.UseExteriorSpace = 0
if printed().get("UseExteriorSpace") != "0":
    fail("UseExteriorSpace = 0 did not reach the sort")
display.UseExteriorSpace = 1
display.SortMethod = "Exact"
display.ColorMethod = "Williams-Max"
Delete(display)

_, stock = grab("Volume", lambda d: setattr(d, "SelectMapper", "Projected tetra"))



def to_image(pixels):
    image = vtkImageData()
    image.SetDimensions(pixels.shape[1], pixels.shape[0], 1)
    image.GetPointData().SetScalars(
        numpy_to_vtk(pixels.reshape(-1, 3).astype(np.uint8), deep=True))
    return image


def write_png(pixels, path):
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(to_image(pixels))
    writer.Write()


out_dir = os.environ.get("NNSVOLUME_TEST_OUTPUT")
if out_dir:
    write_png(nns, os.path.join(out_dir, "TestNNSVolumePlugin.png"))
    write_png(stock, os.path.join(out_dir, "TestNNSVolumePlugin-stock.png"))
if BASELINE is None:
    fail("no baseline given")
if os.environ.get("NNSVOLUME_WRITE_BASELINE"):
    write_png(nns, BASELINE)
reader = vtkPNGReader()
reader.SetFileName(BASELINE)
reader.Update()
baseline = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
if baseline.size != nns.size // 3 * baseline.shape[-1]:
    fail("the baseline %s is not %dx%d" % (BASELINE, nns.shape[1], nns.shape[0]))
baseline = baseline.reshape(nns.shape[0], nns.shape[1], -1)[:, :, :3].astype(float)
# llvmpipe renders deterministically: at most 0.2% of the pixels may be off by more than 12.
differing = (np.abs(nns - baseline).max(axis=2) > 12).mean()
print("baseline: %.4f of the pixels differ" % differing)
if differing > 0.002:
    fail("the NNS Volume picture differs from the baseline in %.4f of the pixels" % differing)

lit_nns = nns.sum(axis=2) > 3
lit_stock = stock.sum(axis=2) > 3
coverage = lit_nns.mean()
if coverage < 0.05:
    fail("the NNS Volume picture is (nearly) empty: %.3f of the pixels lit" % coverage)
overlap = (lit_nns & lit_stock).sum() / max(1, (lit_nns | lit_stock).sum())
mean_diff = np.abs(nns - stock).mean() / 255.0
print("render: %.3f lit, footprint overlap with stock %.3f, mean |difference| %.4f"
      % (coverage, overlap, mean_diff))
if overlap < 0.9:
    fail("the NNS Volume footprint differs from the stock one (overlap %.3f)" % overlap)
if mean_diff > 0.15:
    fail("the NNS Volume picture differs too much from the stock one (%.4f)" % mean_diff)

# ----------------------------------------------------------------------------- a real mesh
if FOAM_CASE is None:
    fail("no OpenFOAM case given")
Delete(tets)
for decompose in (0, 1):
    reader = OpenFOAMReader(FileName=FOAM_CASE)
    reader.MeshRegions = ["internalMesh"]
    reader.Decomposepolyhedra = decompose
    mesh = servermanager.Fetch(reader).GetBlock(0)
    cells = mesh.GetNumberOfCells()
    types = set(np.unique(vtk_to_numpy(mesh.GetCellTypesArray())).tolist())
    wanted = {VTK_HEXAHEDRON, VTK_WEDGE, VTK_POLYHEDRON} if decompose == 0 else \
        {VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID}
    if types != wanted:
        fail("the OpenFOAM reader gave cell types %s, not %s" % (sorted(types), sorted(wanted)))
    b = mesh.GetBounds()
    centre = "(iHat*%r + jHat*%r + kHat*%r)" % tuple((b[2 * i] + b[2 * i + 1]) / 2 for i in range(3))
    distance = Calculator(Input=reader, ResultArrayName="Distance",
                          Function="mag(coords - %s)" % centre)
    display = Show(distance, view)
    display.ColorArrayName = ["POINTS", "Distance"]
    display.SetRepresentationType("NNS Volume")
    view.ResetCamera()
    Render(view)
    nns_vtk = display.GetClientSideObject().GetActiveRepresentation()
    state = printed()
    sorted_cells = int(state.get("NumberOfSortedCells", -1))
    skipped = int(state.get("NumberOfSkippedCells", -1))
    print("real mesh, Decompose polyhedra %d: %d cells, %d sorted, %d skipped"
          % (decompose, cells, sorted_cells, skipped))
    if state.get("ActiveVolumeMapper") != "vtkNNSProjectedTetrahedraMapper":
        fail("the real mesh was drawn with %s" % state.get("ActiveVolumeMapper"))
    if skipped < 0 or sorted_cells != cells - skipped:
        fail("the NNS sort ordered %d cells (%d skipped) of the reader's %d"
             % (sorted_cells, skipped, cells))
    Delete(display)
    Delete(distance)
    Delete(reader)

# ----------------------------------------------------------------------------- curved cells
# Quadratic tetrahedra bent into a quarter annulus, read by ParaView's XML reader, with
# ParaView's default transfer functions: "NNS Volume" subdivides them (more cells sorted than
# the file has, more still at a finer CurvedTolerance) and covers the footprint that "Volume"
# (the cells split through their nodes) covers.
import math
import tempfile
from paraview.simple import XMLUnstructuredGridReader
from vtkmodules.vtkCommonDataModel import VTK_QUADRATIC_TETRA
from vtkmodules.vtkFiltersSources import vtkCellTypeSource
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

source = vtkCellTypeSource()
source.SetCellType(VTK_QUADRATIC_TETRA)
source.SetBlocksDimensions(3, 3, 3)
source.Update()
curved_grid = source.GetOutput()
uvw = vtk_to_numpy(curved_grid.GetPoints().GetData()).astype(float) / 3.0
bent = np.stack([(1 + uvw[:, 0]) * np.cos(uvw[:, 1] * math.pi / 2),
                 (1 + uvw[:, 0]) * np.sin(uvw[:, 1] * math.pi / 2), uvw[:, 2]], axis=1)
curved_grid.GetPoints().SetData(numpy_to_vtk(bent, deep=True))
field = numpy_to_vtk(0.5 + 0.5 * np.sin(2 * uvw[:, 0] + 1.5 * uvw[:, 1]), deep=True)
field.SetName("field")
curved_grid.GetPointData().SetScalars(field)
curved_path = os.path.join(out_dir or tempfile.mkdtemp(), "TestNNSVolumePlugin-curved.vtu")
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(curved_path)
writer.SetInputData(curved_grid)
writer.Write()
curved = XMLUnstructuredGridReader(FileName=[curved_path])


def grab_curved(representation_type, setup=None):
    curved_display = Show(curved, view)
    curved_display.ColorArrayName = ["POINTS", "field"]
    curved_display.SetRepresentationType(representation_type)
    if setup:
        setup(curved_display)
    view.ResetCamera()
    return curved_display, rendered_pixels()


display, curved_nns = grab_curved("NNS Volume")
nns_vtk = display.GetClientSideObject().GetActiveRepresentation()
fine_cells = int(printed().get("NumberOfSortedCells", -1))
default_tolerance = display.CurvedTolerance
display.CurvedTolerance = 0.05
Render(view)
coarse_cells = int(printed().get("NumberOfSortedCells", -1))
tolerance = printed().get("CurvedTolerance")
Delete(display)
_, curved_stock = grab_curved("Volume", lambda d: setattr(d, "SelectMapper", "Projected tetra"))
lit_nns = curved_nns.sum(axis=2) > 3
lit_stock = curved_stock.sum(axis=2) > 3
overlap = (lit_nns & lit_stock).sum() / max(1, (lit_nns | lit_stock).sum())
print("curved: %d quadratic tetrahedra, %d and %d sorted (tolerance %s, %s), %.3f lit "
      "(Volume %.3f), overlap %.3f" % (curved_grid.GetNumberOfCells(), fine_cells, coarse_cells,
                                      default_tolerance, tolerance, lit_nns.mean(),
                                      lit_stock.mean(), overlap))
if not curved_grid.GetNumberOfCells() < coarse_cells < fine_cells or tolerance != "0.05":
    fail("the quadratic tetrahedra were not subdivided as CurvedTolerance says")
if lit_nns.mean() < 0.05 or overlap < 0.95:
    fail("NNS Volume does not cover the quadratic grid's footprint (overlap %.3f)" % overlap)
print("OK")
