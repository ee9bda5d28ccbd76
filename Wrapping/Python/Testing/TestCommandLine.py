"""The ``nnsvolume`` command line and the Python helpers, run as a user would."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import nnsvolume

DATA = os.path.join(os.environ.get("NNSVOLUME_SOURCE_DIR", "."), "Testing", "Data", "gmsh")


def run(*args, env=None):
    """Run `python3 -m nnsvolume ARGS`; return (exit code, stdout, stderr)."""
    # Run from a neutral folder: the build tree has a partial nnsvolume/ beside the tests.
    process = subprocess.run([sys.executable, "-m", "nnsvolume", *args], capture_output=True,
                             text=True, env=env or os.environ.copy(), timeout=300,
                             cwd=tempfile.gettempdir())
    return process.returncode, process.stdout, process.stderr


# VTK 9.4 and later choose the window system when the program runs and need no X display.
HEADLESS_VTK = (vtk.vtkVersion.GetVTKMajorVersion(), vtk.vtkVersion.GetVTKMinorVersion()) >= (9, 4)


def read_png(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).reshape(height, width, -1)


class CommandLine(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="nnsvolume-cli-")
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(DATA, "part-tetra.vtu"))
        reader.Update()
        cls.grid = reader.GetOutput()
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetFileName(cls.path("part.vtk"))
        writer.SetInputData(cls.grid)
        writer.Write()
        blocks = vtk.vtkMultiBlockDataSet()
        blocks.SetNumberOfBlocks(1)
        blocks.SetBlock(0, cls.grid)
        writer = vtk.vtkXMLMultiBlockDataWriter()
        writer.SetFileName(cls.path("part.vtm"))
        writer.SetInputData(blocks)
        writer.Write()
        writer = vtk.vtkXMLPUnstructuredGridWriter()
        writer.SetFileName(cls.path("part.pvtu"))
        writer.SetInputData(cls.grid)
        writer.SetNumberOfPieces(2)
        writer.Write()
        # VTK's Exodus writer asks the global controller for its rank (and crashes without
        # one, outside pvpython): give it a single-process one.
        from vtkmodules.vtkParallelCore import vtkDummyController, vtkMultiProcessController
        # A VTK built without IOExodus (Module/build-vtk.sh) has no Exodus writer.
        cls.exodus = hasattr(vtk, "vtkExodusIIWriter")
        if cls.exodus:
            controller = vtkDummyController()
            vtkMultiProcessController.SetGlobalController(controller)
            writer = vtk.vtkExodusIIWriter()
            writer.SetFileName(cls.path("part.exo"))
            writer.SetInputData(cls.grid)
            writer.WriteAllTimeStepsOn()  # off, it writes no nodal variables
            writer.Write()
            vtkMultiProcessController.SetGlobalController(None)
        with open(cls.path("noise.vtu"), "wb") as handle:
            handle.write(bytes(range(256)) * 10)
        with open(os.path.join(DATA, "part-tetra.vtu"), "rb") as handle:
            data = handle.read()
        with open(cls.path("truncated.vtu"), "wb") as handle:
            handle.write(data[: len(data) // 2])
        # A polyhedron whose face count runs far past its faces array: VTK's XML reader
        # walks it without bounds and crashes (read in a child first: cli._read_in_child).
        with open(cls.path("face-overrun.vtu"), "w") as handle:
            handle.write(
                '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" '
                'byte_order="LittleEndian" header_type="UInt64">\n<UnstructuredGrid>\n'
                '<Piece NumberOfPoints="4" NumberOfCells="1">\n<Points><DataArray '
                'type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1'
                '</DataArray></Points>\n<Cells>\n'
                '<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3</DataArray>\n'
                '<DataArray type="Int64" Name="offsets" format="ascii">4</DataArray>\n'
                '<DataArray type="UInt8" Name="types" format="ascii">42</DataArray>\n'
                '<DataArray type="Int64" Name="faces" format="ascii">100000000 3 0 1 2 3 0 1 3 '
                '3 0 2 3 3 1 2 3</DataArray>\n'
                '<DataArray type="Int64" Name="faceoffsets" format="ascii">17</DataArray>\n'
                '</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n')

    @classmethod
    def path(cls, name):
        return os.path.join(cls.folder, name)

    def render(self, *args):
        output = self.path("out.png")
        code, out, err = run("render", *args, "-o", output, "--size", "160", "120", "-q")
        return code, out, err, output

    def assertPicture(self, output, width=160, height=120):
        pixels = read_png(output)
        self.assertEqual(pixels.shape[:2], (height, width))
        background = np.array([0.08, 0.08, 0.12]) * 255
        covered = (np.abs(pixels[:, :, :3] - background).max(axis=2) > 8).mean()
        self.assertGreater(covered, 0.05)

    def test_demo_without_input(self):
        code, out, err, output = self.render()
        self.assertEqual(code, 0, err)
        self.assertEqual(out.strip(), os.path.abspath(output))
        self.assertPicture(output)

    def test_formats(self):
        for name in ("part.vtk", "part.vtm", "part.pvtu"):
            code, _out, err, output = self.render(self.path(name))
            self.assertEqual(code, 0, f"{name}: {err}")
            self.assertPicture(output)
        for name in ("part-tetra.vtu", "part-mixed.vtu"):
            code, _out, err, output = self.render(os.path.join(DATA, name))
            self.assertEqual(code, 0, f"{name}: {err}")
            self.assertPicture(output)

    def test_exodus(self):
        """The gmsh part written as Exodus II renders as the .vtu does (same cells, same
        nodal variable)."""
        if not self.exodus:
            self.skipTest("this VTK has no Exodus II module")
        code, _out, err, output = self.render(os.path.join(DATA, "part-tetra.vtu"))
        self.assertEqual(code, 0, err)
        vtu = read_png(output).astype(int)
        code, _out, err, output = self.render(self.path("part.exo"), "--array", "Distance")
        self.assertEqual(code, 0, f"part.exo: {err}")
        self.assertPicture(output)
        exodus = read_png(output).astype(int)
        differing = (np.abs(exodus - vtu).max(axis=2) > 12).mean()
        self.assertLess(differing, 0.01)

    def test_errors_are_one_line(self):
        cases = {
            self.path("missing.vtu"): "no such file",
            self.folder: "is a folder",
            self.path("noise.vtu"): "not a valid",
            self.path("truncated.vtu"): "be read",  # "could not be read", "no cells could be read"
            self.path("face-overrun.vtu"): "VTK's reader crashed on it",
        }
        for name, message in cases.items():
            code, _out, err, _output = self.render(name)
            self.assertNotEqual(code, 0, name)
            self.assertIn(message, err)
            self.assertNotIn("Traceback", err)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
        code, _out, err, _output = self.render(os.path.join(DATA, "part-tetra.vtu"), "--array", "Nope")
        self.assertNotEqual(code, 0)
        self.assertIn("no array named 'Nope'", err)
        env = os.environ.copy()
        env.pop("DISPLAY", None)
        code, _out, err = run("render", "-o", self.path("x.png"), env=env)
        if HEADLESS_VTK:
            self.assertEqual(code, 0, err)  # VTK 9.4+: EGL or OSMesa without X
        else:
            self.assertNotEqual(code, 0)
            self.assertIn("xvfb-run", err)

    def test_two_dimensional_cells(self):
        triangles = vtk.vtkUnstructuredGrid()
        triangles.SetPoints(self.grid.GetPoints())
        triangles.GetPointData().ShallowCopy(self.grid.GetPointData())
        for i in range(50):
            triangles.InsertNextCell(vtk.VTK_TRIANGLE, 3, [i, i + 1, i + 2])
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetFileName(self.path("triangles.vtu"))
        writer.SetInputData(triangles)
        writer.Write()
        code, _out, err, _output = self.render(self.path("triangles.vtu"))
        self.assertNotEqual(code, 0)
        self.assertIn("no 3-D cells", err)
        mixed = vtk.vtkUnstructuredGrid()
        mixed.DeepCopy(self.grid)
        for i in range(20):
            mixed.InsertNextCell(vtk.VTK_TRIANGLE, 3, [i, i + 1, i + 2])
        writer.SetFileName(self.path("mixed2d.vtu"))
        writer.SetInputData(mixed)
        writer.Write()
        output = self.path("mixed2d.png")
        code, _out, err = run("render", self.path("mixed2d.vtu"), "-o", output, "--size", "160", "120")
        self.assertEqual(code, 0, err)
        self.assertIn("Skipped 20 of", err)
        self.assertIn("20 not linear 3-D cells", err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertPicture(output)

    def write(self, grid, name):
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetFileName(self.path(name))
        writer.SetInputData(grid)
        writer.Write()
        return self.path(name)

    def test_grids_that_cannot_be_drawn(self):
        points_only = vtk.vtkUnstructuredGrid()
        points_only.SetPoints(self.grid.GetPoints())
        no_arrays = vtk.vtkUnstructuredGrid()
        no_arrays.DeepCopy(self.grid)
        no_arrays.GetPointData().Initialize()
        no_arrays.GetCellData().Initialize()
        # Only bad 3-D cells: NaN coordinates, a repeated point.
        all_bad = vtk.vtkUnstructuredGrid()
        all_bad.DeepCopy(self.grid)
        nan = all_bad.GetPoints().InsertNextPoint(float("nan"), 0, 0)
        for i in range(all_bad.GetPointData().GetNumberOfArrays()):
            array = all_bad.GetPointData().GetArray(i)
            array.InsertNextTuple([0.0] * array.GetNumberOfComponents())
        cells = vtk.vtkCellArray()
        cells.InsertNextCell(4, [0, 1, 2, nan])
        cells.InsertNextCell(4, [0, 1, 1, 2])
        all_bad.SetCells(vtk.VTK_TETRA, cells)
        all_bad.GetCellData().Initialize()
        cases = {
            self.write(vtk.vtkUnstructuredGrid(), "empty.vtu"): "an empty grid",
            self.write(points_only, "points.vtu"): "points but no cells",
            self.write(no_arrays, "noarrays.vtu"): "no point or cell arrays",
            self.write(all_bad, "allbad.vtu"): "no 3-D cells to render: all its 2 cells are left out",
        }
        for name, message in cases.items():
            code, _out, err = run("render", name, "-o", self.path("x.png"), "--size", "64", "64")
            self.assertNotEqual(code, 0, name)
            self.assertIn(message, err)
            self.assertNotIn("Traceback", err)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("1 with NaN or infinite coordinates, 1 of zero volume", err)

    def test_bad_cells_and_values_among_good_ones(self):
        """A warning line names what was left out; the picture is that of the rest."""
        clean = self.write(self.grid, "clean.vtu")
        bad = vtk.vtkUnstructuredGrid()
        bad.DeepCopy(self.grid)
        points = bad.GetPoints()
        extra = [points.InsertNextPoint(float("nan"), 0, 0),
                 points.InsertNextPoint(0, float("inf"), 0),
                 points.InsertNextPoint(0, 0, 1e200)]
        data = bad.GetPointData()
        for i in range(data.GetNumberOfArrays()):
            for _ in extra:  # values within the range, so that the colour map stays the same
                data.GetArray(i).InsertNextTuple(data.GetArray(i).GetTuple(0))
        for point in extra:
            bad.InsertNextCell(vtk.VTK_TETRA, 4, [0, 1, 2, point])
        bad.InsertNextCell(vtk.VTK_TETRA, 4, [0, 0, 1, 2])
        bad.InsertNextCell(vtk.VTK_TETRA, 4, [0, 1, 2, 10 ** 9])
        bad.InsertNextCell(vtk.VTK_TRIANGLE, 3, [0, 1, 2])
        for i in range(bad.GetCellData().GetNumberOfArrays()):
            array = bad.GetCellData().GetArray(i)
            for _ in range(6):
                array.InsertNextTuple(array.GetTuple(0))
        bad_name = self.write(bad, "bad.vtu")
        size = ["--size", "160", "120"]
        code, _out, err = run("render", clean, "-o", self.path("clean.png"), *size)
        self.assertEqual(code, 0, err)
        self.assertEqual(err.strip(), "")
        code, _out, err = run("render", bad_name, "-o", self.path("bad.png"), *size)
        self.assertEqual(code, 0, err)
        lines = err.strip().splitlines()
        self.assertEqual(len(lines), 1, err)
        for reason in ("Skipped 6 of", "1 not linear 3-D cells", "1 with point ids out of range",
                       "2 with NaN or infinite coordinates", "1 with coordinates beyond 1e100",
                       "1 of zero volume"):
            self.assertIn(reason, lines[0])
        self.assertTrue(np.array_equal(read_png(self.path("clean.png")),
                                       read_png(self.path("bad.png"))))
        # NaN and infinite scalars: drawn transparent there, with a warning.
        values = vtk.vtkUnstructuredGrid()
        values.DeepCopy(self.grid)
        scalars = values.GetPointData().GetScalars() or values.GetPointData().GetArray(0)
        for i in range(0, values.GetNumberOfPoints(), 7):
            scalars.SetComponent(i, 0, float("nan") if i % 2 else float("inf"))
        code, _out, err = run("render", self.write(values, "nan.vtu"), "-o", self.path("nan.png"),
                              *size)
        self.assertEqual(code, 0, err)
        self.assertIn("have NaN or infinite scalars: drawn transparent there", err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertPicture(self.path("nan.png"))

    def test_camera_file_and_stats(self):
        camera = self.path("camera.json")
        code, out, err, first = self.render("--azimuth", "70", "--parallel", "--save-camera", camera, "--stats")
        self.assertEqual(code, 0, err)
        self.assertIn("cycles broken", out)
        with open(camera) as handle:
            self.assertTrue(json.load(handle)["parallel"])
        one = read_png(first).copy()
        code, _out, err, second = self.render("--camera", camera)
        self.assertEqual(code, 0, err)
        self.assertTrue(np.array_equal(one, read_png(second)))

    def test_compare(self):
        output = self.path("compare.png")
        code, out, err = run("render", "--compare", "--size", "120", "100", "--unit-distance", "0.05",
                             "-o", output, "-q")
        self.assertEqual(code, 0, err)
        panels = read_png(output)
        self.assertEqual(panels.shape[:2], (100, 600))  # five panels
        top_down = panels[::-1]  # read_png's rows run bottom to top, as VTK's
        for k in range(5):  # a label, white text, in each panel's top left corner
            corner = top_down[:24, 120 * k:120 * k + 60, :3].astype(int)
            self.assertGreater((corner.min(axis=2) > 200).sum(), 10, f"panel {k}")
        error_map = top_down[30:, 480:, :3].astype(int)
        self.assertTrue(np.all(error_map[:, :, 0] == error_map[:, :, 1]))
        self.assertLess(error_map.mean(), 40)
        errors = [float(line.split("RMS")[1].split("/")[0]) for line in out.splitlines() if "RMS" in line]
        self.assertEqual(len(errors), 2)
        # Against the true transfer functions: nnsvolume (pre-integrated, the default) closer
        # than VTK's stock mapper.
        true = [float(line.split(", ")[-1].split("/")[0]) for line in out.splitlines() if "RMS" in line]
        self.assertLess(true[1], true[0])

    def test_compare_with_cell_scalars(self):
        # Cell scalars: the vertex model is the true picture, so both references are one (the
        # two RMS figures of each line agree), and -q keeps the mapper's fallback warning off
        # stderr in the comparison's second render too.
        wavelet = vtk.vtkRTAnalyticSource()
        wavelet.SetWholeExtent(-3, 3, -3, 3, -3, 3)
        to_cells = vtk.vtkPointDataToCellData()
        to_cells.SetInputConnection(wavelet.GetOutputPort())
        to_cells.PassPointDataOff()
        tetrahedra = vtk.vtkDataSetTriangleFilter()
        tetrahedra.SetInputConnection(to_cells.GetOutputPort())
        tetrahedra.Update()
        output = self.path("compare-cells.png")
        code, out, err = run("render", self.write(tetrahedra.GetOutput(), "cells.vtu"), "--compare",
                             "--size", "80", "80", "-o", output, "-q")
        self.assertEqual(code, 0, err)
        self.assertEqual(err.strip(), "")
        self.assertEqual(read_png(output).shape[:2], (80, 400))
        lines = [line for line in out.splitlines() if "RMS" in line]
        self.assertEqual(len(lines), 2)
        for line in lines:
            vertex, true = (part.split("RMS")[-1].split("/")[0] for part in line.split(", "))
            self.assertEqual(float(vertex), float(true), line)

    # ------------------------------------------------------------------ what a new user tried
    def assertOneLineError(self, code, err, message, label=""):
        self.assertNotEqual(code, 0, f"{label}: {err}")
        self.assertIn(message, err, label)
        self.assertNotIn("Traceback", err, label)
        self.assertEqual(len(err.strip().splitlines()), 1, f"{label}: {err}")

    def test_nonsense_values_are_one_line_errors(self):
        camera = self.path("degenerate-camera.json")
        with open(camera, "w") as handle:
            json.dump({"position": [1, 2, 3], "focal_point": [1, 2, 3], "view_up": [0, 0, 1]},
                      handle)
        cases = [
            (["--azimuth", "nan"], "--azimuth: NaN or infinite"),
            (["--elevation", "inf"], "--elevation: NaN or infinite"),
            (["--range", "nan", "1"], "--range: NaN or infinite"),
            (["--range", "5", "1"], "MIN must be less than MAX"),
            (["--opacity", "2", "-1"], "--opacity: values must be between 0 and 1"),
            (["--background", "2", "2", "2"], "--background: values must be between 0 and 1"),
            (["--camera", camera], "position equals its focal point"),
        ]
        for arguments, message in cases:
            output = self.path("nonsense.png")
            if os.path.exists(output):
                os.remove(output)
            code, _out, err = run("render", *arguments, "-o", output, "--size", "64", "64")
            self.assertOneLineError(code, err, message, " ".join(arguments))
            self.assertFalse(os.path.exists(output), " ".join(arguments))

    def test_picture_format_follows_the_extension(self):
        magic = {"x.png": b"\x89PNG", "x.jpg": b"\xff\xd8\xff", "x.jpeg": b"\xff\xd8\xff",
                 "x.tif": (b"II*\x00", b"MM\x00*"), "x.TIFF": (b"II*\x00", b"MM\x00*")}
        for name, start in magic.items():
            code, _out, err = run("render", "-o", self.path(name), "--size", "64", "48", "-q")
            self.assertEqual(code, 0, f"{name}: {err}")
            with open(self.path(name), "rb") as handle:
                self.assertTrue(handle.read(4).startswith(start), name)
        for name in ("x.bmp", "x.txt", "noextension"):
            code, _out, err = run("render", "-o", self.path(name), "--size", "64", "48")
            self.assertOneLineError(code, err, "unknown picture format", name)
            self.assertFalse(os.path.exists(self.path(name)), name)

    def test_unwritable_outputs_give_only_the_one_line(self):
        os.makedirs(self.path("adir.png"), exist_ok=True)
        os.makedirs(self.path("adir"), exist_ok=True)
        cases = {self.path("adir.png"): "is a folder",
                 self.path("adir"): "is a folder",
                 "/proc/x.png": "cannot be written",
                 self.path("nofolder/x.png"): "does not exist"}
        for output, message in cases.items():
            code, _out, err = run("render", "-o", output, "--size", "64", "48")
            self.assertOneLineError(code, err, message, output)
            self.assertNotIn("disk space", err)

    def test_size_beyond_the_limits_is_refused_at_once(self):
        import time
        for size in (("16384", "16384"), ("5000", "4000"), ("1", "70000")):
            start = time.monotonic()
            code, _out, err = run("render", "-o", self.path("huge.png"), "--size", *size)
            self.assertOneLineError(code, err, "--size", " ".join(size))
            self.assertLess(time.monotonic() - start, 20)
        code, _out, err = run("render", "--compare", "-o", self.path("huge.png"),
                              "--size", "2100", "2100")
        self.assertOneLineError(code, err, "in the five panels")

    def test_render_without_a_display_raises(self):
        if HEADLESS_VTK:
            self.skipTest("VTK 9.4 and later render without X (EGL, OSMesa)")
        script = ("import nnsvolume\n"
                  "try:\n"
                  "    nnsvolume.render(nnsvolume.demo_grid(), size=(32, 32))\n"
                  "except RuntimeError as error:\n"
                  "    print('RuntimeError:', error)\n")
        for display in (None, ":987"):
            env = os.environ.copy()
            env.pop("DISPLAY", None)
            if display:
                env["DISPLAY"] = display
            process = subprocess.run([sys.executable, "-c", script], capture_output=True,
                                     text=True, env=env, timeout=120, cwd=tempfile.gettempdir())
            self.assertEqual(process.returncode, 0, f"{display}: {process.stderr}")
            self.assertIn("RuntimeError: ", process.stdout, display)
            self.assertIn("xvfb-run", process.stdout, display)
            code, _out, err = run("render", "-o", self.path("x.png"), env=env)
            self.assertOneLineError(code, err, "xvfb-run", display)

    def test_curved_cells_are_subdivided(self):
        quadratic = vtk.vtkUnstructuredGrid()
        points = vtk.vtkPoints()
        corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
        edges = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]
        for p in corners:
            points.InsertNextPoint(p)
        for a, b in edges:
            points.InsertNextPoint([(corners[a][k] + corners[b][k]) / 2 for k in range(3)])
        quadratic.SetPoints(points)
        quadratic.InsertNextCell(vtk.VTK_QUADRATIC_TETRA, 10, list(range(10)))
        values = vtk.vtkDoubleArray()
        values.SetName("v")
        for i in range(10):
            values.InsertNextValue(i)
        quadratic.GetPointData().SetScalars(values)
        # A curved tetrahedron (its mid-edge nodes pulled out): drawn, subdivided.
        for i, (a, b) in enumerate(edges):
            mid = [(corners[a][k] + corners[b][k]) / 2 for k in range(3)]
            points.SetPoint(4 + i, [m + 0.1 * (m - 0.25) for m in mid])
        output = self.path("quadratic.png")
        code, out, err = run("render", self.write(quadratic, "quadratic.vtu"), "-o", output,
                             "--size", "64", "64", "--stats", "--curved-tolerance", "0.001")
        self.assertEqual(code, 0, err)
        self.assertEqual(err.strip(), "")
        self.assertPicture(output, 64, 64)
        pieces = int(re.search(r"curved cells: (\d+) linear pieces", out).group(1))
        self.assertGreater(pieces, 8)
        code, out, err = run("render", self.path("quadratic.vtu"), "-o", output,
                             "--size", "64", "64", "--stats", "--curved-tolerance", "1")
        self.assertEqual(code, 0, err)
        self.assertIn("curved cells: 1 linear pieces", out)
        # Its edge 0-1's middle node pulled through the opposite face: the map folds.
        folded = vtk.vtkUnstructuredGrid()
        folded.DeepCopy(quadratic)
        folded.GetPoints().SetPoint(4, 0.5, 1.2, 1.2)
        code, out, err = run("render", self.write(folded, "folded.vtu"), "-o", output,
                             "--size", "64", "64")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("1 of 1 curved cells fold", err)
        self.assertPicture(output, 64, 64)
        # A Lagrange hexahedron of 9 points (no order has 9): one warning, the rest drawn.
        quadratic.InsertNextCell(vtk.VTK_LAGRANGE_HEXAHEDRON, 9, list(range(9)))
        code, out, err = run("render", self.write(quadratic, "bad-lagrange.vtu"), "-o", output,
                             "--size", "64", "64")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("Left out 1 of 2 curved cells: 1 with no HigherOrderDegrees", err)
        self.assertPicture(output, 64, 64)

    def test_image_data_and_structured_grids(self):
        wavelet = vtk.vtkRTAnalyticSource()
        wavelet.SetWholeExtent(-6, 6, -6, 6, -6, 6)
        wavelet.Update()
        image = wavelet.GetOutput()
        structured = vtk.vtkImageDataToPointSet()
        structured.SetInputData(image)
        structured.Update()
        files = []
        for writer, data, name in ((vtk.vtkXMLImageDataWriter(), image, "wavelet.vti"),
                                   (vtk.vtkXMLStructuredGridWriter(), structured.GetOutput(),
                                    "wavelet.vts")):
            writer.SetFileName(self.path(name))
            writer.SetInputData(data)
            writer.Write()
            files.append(self.path(name))
        pictures = []
        for name in files:
            code, _out, err, output = self.render(name)
            self.assertEqual(code, 0, f"{name}: {err}")
            self.assertPicture(output)
            pictures.append(read_png(output).astype(int))
        # The same voxels as hexahedra: the same picture.
        self.assertLess((np.abs(pictures[0] - pictures[1]).max(axis=2) > 12).mean(), 0.01)

    def test_help_and_version(self):
        code, out, err = run("render", "--help")
        self.assertEqual(code, 0, err)
        self.assertNotIn("``", out)
        options = [line.split()[0] for line in out.splitlines()
                   if line.startswith("  -") and line.split()[0] != "-h,"]
        self.assertGreaterEqual(len(options), 20)
        # Every option has a description: argparse puts it on the line or the next one.
        lines = out.splitlines()
        for index, line in enumerate(lines):
            if line.startswith("  -"):
                words = line.split()
                described = len(line) > 24 and line[24:].strip() and len(words) > 1
                following = index + 1 < len(lines) and lines[index + 1].startswith(" " * 24)
                self.assertTrue(described or following, line)
        flat = " ".join(out.split())
        for default in ("(default: 600 600)", "(default: 30.0)", "(default: exact)",
                        "(default: blackbody)", "(default: 0.08 0.08 0.12)"):
            self.assertIn(default, flat)
        code, out, err = run("--version")
        self.assertEqual(code, 0, err)
        self.assertEqual(out.strip(), f"nnsvolume {nnsvolume.__version__}")
        code, out, _err = run("--help")
        self.assertNotIn("``", out)

    def test_stats_name_the_papers_tests_and_time_the_first_render(self):
        code, out, err, _output = self.render("--stats")
        self.assertEqual(code, 0, err)
        for name in ("test 1, x extents overlap", "test 2, y extents overlap",
                     "test 3, P behind a back-facing face plane of Q",
                     "test 4, Q in front of a front-facing face plane of P",
                     "test 5, projected edges intersect",
                     "beyond the paper: the pair's plane kept, separating or of least overlap"):
            self.assertIn(name, out)
        self.assertNotIn("test 6", out)
        self.assertNotIn("test 7", out)
        preparation = float(out.split("preparation ")[1].split(" s")[0])
        self.assertGreater(preparation, 0.0)
        # The exact sort's profile: its phases, timed, and what it built.
        phases = out.split("fine sort phases: ")[1].splitlines()[0]
        self.assertIn("pair-tests", phases)
        self.assertIn("components", phases)
        self.assertIn("exterior leaves", out.split("fine sort built: ")[1].splitlines()[0])
        # The default colour method's tables, timed.
        built = float(out.split("pre-integration tables: built in ")[1].split(" s")[0])
        self.assertGreater(built, 0.0)

    def test_no_exterior_space_reaches_the_sort(self):
        code, out, err, _output = self.render("--no-exterior-space", "--stats")
        self.assertEqual(code, 0, err)
        built = out.split("fine sort built: ")[1].splitlines()[0]
        self.assertNotIn("exterior leaves", built)
        self.assertIn("boundary face pairs", built)

    def test_method_options_reach_the_mapper_and_the_sort(self):
        """Each --sort, --opacity-method and --color-method value sets the constant it names
        (the --stats lines print the constants' names); --perspective is gone (the default)."""
        cases = [("--sort", "exact", "EXACT"), ("--sort", "nns-list", "NNS_LIST"),
                 ("--sort", "rough", "ROUGH"),
                 ("--opacity-method", "linear", "LINEAR_OPACITY"),
                 ("--opacity-method", "texture", "TEXTURE_OPACITY"),
                 ("--opacity-method", "exact", "EXACT_OPACITY"),
                 ("--color-method", "average", "AVERAGE_COLOR"),
                 ("--color-method", "williams-max", "WILLIAMS_MAX_COLOR"),
                 ("--color-method", "per-fragment", "PER_FRAGMENT_COLOR"),
                 ("--color-method", "pre-integrated", "PRE_INTEGRATED_COLOR")]
        for option, value, constant in cases:
            code, out, err, _output = self.render(option, value, "--stats")
            self.assertEqual(code, 0, f"{option} {value}: {err}")
            named = out.split("sort: ")[1].split(",")[0] if option == "--sort" else \
                out.split("methods ")[1].split()
            self.assertIn(constant, named, f"{option} {value}")
        code, _out, err, _output = self.render("--perspective")
        self.assertEqual(code, 2, err)
        self.assertIn("unrecognized arguments: --perspective", err)

    def test_compare_warns_before_a_long_reference(self):
        from nnsvolume.cli import reference_warning
        self.assertIsNone(reference_warning(700, (300, 300)))
        text = reference_warning(40000, (600, 600))
        self.assertIn("40,000 tetrahedra", text)
        self.assertIn("about 1 min", text)
        self.assertIn("about 7 min", reference_warning(1000000, (300, 300)))

    def test_import_without_vtk_says_what_to_use(self):
        package = os.path.dirname(os.path.dirname(os.path.abspath(nnsvolume.__file__)))
        env = os.environ.copy()
        env["PYTHONPATH"] = package
        # -S: no site-packages, so no VTK -- as with a python3 that has none.
        process = subprocess.run([sys.executable, "-S", "-c", "import nnsvolume"],
                                 capture_output=True, text=True, env=env, timeout=60,
                                 cwd=tempfile.gettempdir())
        self.assertNotEqual(process.returncode, 0)
        last = process.stderr.strip().splitlines()[-1]
        self.assertTrue(last.startswith("ImportError: nnsvolume needs VTK"), process.stderr)
        self.assertIn("/usr/bin/python3", last)

    def test_readme_python_example(self):
        """The README's example, run as it stands, prints an error of about 0.3."""
        readme = os.path.join(os.environ.get("NNSVOLUME_SOURCE_DIR", "."), "README.md")
        with open(readme, encoding="utf-8") as handle:
            text = handle.read()
        section = text.split("## Using it from Python", 1)[1]
        example = section.split("```python", 1)[1].split("```", 1)[0]
        self.assertIn("print(", example)
        process = subprocess.run([sys.executable, "-c", example], capture_output=True, text=True,
                                 timeout=300, cwd=tempfile.gettempdir())
        self.assertEqual(process.returncode, 0, process.stderr)
        error = float(process.stdout.split("error =")[1].split()[0])
        self.assertGreater(error, 0.05)
        self.assertLess(error, 1.0)


def wavelet_scene():
    """A tetrahedralised 6^3 wavelet and a perspective camera looking at it from -y."""
    wavelet = vtk.vtkRTAnalyticSource()
    wavelet.SetWholeExtent(0, 5, 0, 5, 0, 5)
    wavelet.SetCenter(2.5, 2.5, 2.5)
    tetrahedra = vtk.vtkDataSetTriangleFilter()
    tetrahedra.SetInputConnection(wavelet.GetOutputPort())
    tetrahedra.Update()
    camera = vtk.vtkCamera()
    camera.SetFocalPoint(2.5, 2.5, 2.5)
    camera.SetPosition(2.5, -16, 7)
    camera.SetViewUp(0, 0, 1)
    camera.SetClippingRange(4, 40)
    return tetrahedra.GetOutput(), camera


class Helpers(unittest.TestCase):
    def test_reference_matches_per_fragment_rendering(self):
        grid, camera = wavelet_scene()
        volume = nnsvolume.scene.make_volume(grid, unit_distance=1.0)
        reference, coverage = nnsvolume.reference_image(grid, volume.GetProperty(), camera,
                                                        size=(120, 120), with_coverage=True)
        self.assertGreater((coverage > 0.01).mean(), 0.1)
        import nnsvolume.scene as scene
        original = scene.make_volume

        def per_fragment(*args, **kwargs):
            made = original(*args, **kwargs)
            made.GetMapper().SetColorMethodToPerFragment()
            return made
        scene.make_volume = per_fragment
        try:
            pixels = nnsvolume.render(grid, size=(120, 120), camera=camera, background=(0, 0, 0),
                                      unit_distance=1.0)
        finally:
            scene.make_volume = original
        self.assertLess(nnsvolume.rms_error(pixels, reference, coverage), 1.5)
        self.assertGreater(nnsvolume.rms_error(np.zeros_like(pixels), reference, coverage), 20)

    def test_vertex_values_match_vtks_evaluation(self):
        """The reference's transfer-function values at the vertices (one evaluation per
        distinct value) are what VTK's GetColor and GetValue give, value by value (NaN
        included)."""
        from nnsvolume.scene import _vertex_values
        grid, _camera = wavelet_scene()
        prop = nnsvolume.scene.make_volume(grid, unit_distance=0.7).GetProperty()
        values = vtk_to_numpy(grid.GetPointData().GetScalars()).astype(float)
        values = np.r_[values, float("nan")]
        colours, tau = _vertex_values(prop, values)
        colour_tf, opacity_tf = prop.GetRGBTransferFunction(), prop.GetScalarOpacity()
        expected = np.array([colour_tf.GetColor(v) for v in values])
        expected_tau = np.array([max(opacity_tf.GetValue(v), 0.0) for v in values]) / 0.7
        self.assertLess(np.abs(colours - expected).max(), 1e-6)
        self.assertLess(np.abs(tau - expected_tau).max(), 1e-6)

    def test_gmsh_cells_by_type(self):
        """_read_meshio turns meshio's cell blocks into VTK cells of the wrapped cell types,
        leaving out the blocks of other types (a stand-in meshio module: no .msh reader is
        installed here)."""
        import types
        from nnsvolume.cli import _read_meshio

        class Block:
            def __init__(self, kind, data):
                self.type, self.data = kind, np.array(data)

        mesh = types.SimpleNamespace(
            points=np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, 1, 0]],
                            float),
            cells=[Block("tetra", [[0, 1, 2, 3], [1, 2, 3, 4]]), Block("triangle", [[0, 1, 2]]),
                   Block("pyramid", [[0, 1, 5, 2, 3]])],
            point_data={"v": np.arange(6.0)})
        fake = types.ModuleType("meshio")
        fake.read = lambda _path: mesh
        saved = sys.modules.get("meshio")
        sys.modules["meshio"] = fake
        try:
            grid = _read_meshio("fake.msh")
        finally:
            if saved is None:
                del sys.modules["meshio"]
            else:
                sys.modules["meshio"] = saved
        self.assertEqual([grid.GetCellType(i) for i in range(grid.GetNumberOfCells())],
                         [vtk.VTK_TETRA, vtk.VTK_TETRA, vtk.VTK_PYRAMID])
        ids = [[grid.GetCell(i).GetPointId(k) for k in range(grid.GetCell(i).GetNumberOfPoints())]
               for i in range(grid.GetNumberOfCells())]
        self.assertEqual(ids, [[0, 1, 2, 3], [1, 2, 3, 4], [0, 1, 5, 2, 3]])
        self.assertEqual(grid.GetNumberOfPoints(), 6)
        self.assertEqual(vtk_to_numpy(grid.GetPointData().GetArray("v")).tolist(),
                         list(range(6)))

    def test_true_transfer_function_reference(self):
        """reference_image(along_rays=True): the exact model where the functions are linear,
        and with a narrow opacity peak the picture PRE_INTEGRATED_COLOR draws."""
        grid, camera = wavelet_scene()
        volume = nnsvolume.scene.make_volume(grid, unit_distance=1.0)
        prop = volume.GetProperty()
        low, high = grid.GetPointData().GetScalars().GetRange()
        linear = vtk.vtkColorTransferFunction()  # the default colour map bends: a linear one
        linear.AddRGBPoint(low, 0.1, 0.2, 0.8)
        linear.AddRGBPoint(high, 0.9, 0.6, 0.1)
        prop.SetColor(linear)
        exact = nnsvolume.reference_image(grid, prop, camera, size=(100, 100))
        along = nnsvolume.reference_image(grid, prop, camera, size=(100, 100), along_rays=True)
        self.assertLessEqual(np.abs(exact.astype(int) - along.astype(int)).max(), 1)
        peak = vtk.vtkPiecewiseFunction()
        for t, value in ((0.5, 0.0), (0.55, 1.0), (0.6, 0.0)):
            peak.AddPoint(low + t * (high - low), value)
        prop.SetScalarOpacity(peak)
        true, coverage = nnsvolume.reference_image(grid, prop, camera, size=(100, 100),
                                                   with_coverage=True, along_rays=True)
        vertex = nnsvolume.reference_image(grid, prop, camera, size=(100, 100))
        self.assertGreater(nnsvolume.rms_error(vertex, true, coverage), 5)
        renderer = vtk.vtkRenderer()
        renderer.AddVolume(volume)
        renderer.SetActiveCamera(camera)
        window = nnsvolume.scene.make_window(renderer, (100, 100))
        volume.GetMapper().SetColorMethodToPreIntegrated()
        window.Render()
        pixels = nnsvolume.scene.grab_window(window)
        self.assertLess(nnsvolume.rms_error(pixels, true, coverage), 1.5)


if __name__ == "__main__":
    unittest.main()
