"""vtkNNSVisibilitySort from Python, on a grid and a camera made with ``import vtk``."""
import unittest

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import nnsvolume


def hexahedron_column(z_ranges):
    """Unit hexahedra over x, y in [0, 1], one per (zmin, zmax)."""
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    for zmin, zmax in z_ranges:
        base = points.GetNumberOfPoints()
        for z in (zmin, zmax):
            for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
                points.InsertNextPoint(x, y, z)
        grid.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, list(range(base, base + 8)))
    grid.SetPoints(points)
    return grid


def camera_on_z(distance, parallel):
    camera = vtk.vtkCamera()
    camera.SetFocalPoint(0.5, 0.5, 0)
    camera.SetPosition(0.5, 0.5, distance)
    camera.SetViewUp(0, 1, 0)
    camera.SetParallelProjection(parallel)
    return camera


class VisibilitySortFromPython(unittest.TestCase):
    def test_helper_orders_back_to_front(self):
        grid = hexahedron_column([(-5, -4), (-12, -11), (-8, -7)])
        for parallel in (False, True):
            order = nnsvolume.visibility_order(grid, camera_on_z(10, parallel))
            self.assertEqual(order.tolist(), [1, 2, 0])
            order = nnsvolume.visibility_order(grid, camera_on_z(10, parallel), front_to_back=True)
            self.assertEqual(order.tolist(), [0, 2, 1])

    def test_wrapped_class_traversal(self):
        grid = hexahedron_column([(-float(i) - 1, -float(i)) for i in range(7)])
        sort = nnsvolume.vtkNNSVisibilitySort()
        self.assertIsInstance(sort, vtk.vtkVisibilitySort)
        sort.SetInput(grid)
        sort.SetCamera(camera_on_z(10, False))
        sort.SetMaxCellsReturned(3)
        sort.InitTraversal()
        batches = []
        ids = sort.GetNextCells()
        while ids is not None:
            batches.append([ids.GetValue(i) for i in range(ids.GetNumberOfTuples())])
            ids = sort.GetNextCells()
        self.assertEqual(batches, [[6, 5, 4], [3, 2, 1], [0]])

    def test_demo_grid_is_a_permutation(self):
        grid = nnsvolume.demo_grid()
        camera = vtk.vtkCamera()
        camera.SetPosition(4, -6, 5)
        camera.SetFocalPoint(0, 0, 1.7)
        order = nnsvolume.visibility_order(grid, camera)
        self.assertEqual(sorted(order.tolist()), list(range(grid.GetNumberOfCells())))
        self.assertTrue(np.issubdtype(order.dtype, np.integer))

    def test_methods_agree_on_a_column(self):
        grid = hexahedron_column([(-5, -4), (-12, -11), (-8, -7)])
        for method in ("Exact", "NNSList", "Rough"):
            sort = nnsvolume.vtkNNSVisibilitySort()
            getattr(sort, "SetMethodTo" + method)()
            sort.SetInput(grid)
            sort.SetCamera(camera_on_z(10, False))
            sort.InitTraversal()
            ids = vtk.vtkIdTypeArray()
            sort.GetSortedCellIds(ids)
            self.assertEqual([ids.GetValue(i) for i in range(3)], [1, 2, 0], method)
        self.assertEqual(nnsvolume.vtkNNSVisibilitySort.EXACT, 0)

    def test_visibility_order_filter_on_a_wavelet(self):
        wavelet = vtk.vtkRTAnalyticSource()
        wavelet.SetWholeExtent(-4, 4, -4, 4, -4, 4)
        tetrahedra = vtk.vtkDataSetTriangleFilter()
        tetrahedra.SetInputConnection(wavelet.GetOutputPort())
        camera = vtk.vtkCamera()
        camera.SetPosition(30, 20, 25)
        order = nnsvolume.vtkNNSVisibilityOrder()
        order.SetInputConnection(tetrahedra.GetOutputPort())
        order.SetCamera(camera)
        order.Update()
        output = order.GetOutput()
        ranks = vtk_to_numpy(output.GetCellData().GetArray("VisibilityRank"))
        cycles = vtk_to_numpy(output.GetCellData().GetArray("VisibilityCycle"))
        self.assertEqual(sorted(ranks.tolist()), list(range(output.GetNumberOfCells())))
        self.assertEqual(int(cycles.sum()), 0)
        # The first cell drawn is one of the farthest from the camera.
        first = int(np.argmin(ranks))
        centre = np.zeros(3)
        cell = output.GetCell(first)
        for i in range(cell.GetNumberOfPoints()):
            centre += np.array(output.GetPoint(cell.GetPointId(i))) / cell.GetNumberOfPoints()
        distance = np.linalg.norm(centre - np.array(camera.GetPosition()))
        self.assertGreater(distance, np.linalg.norm(np.array(camera.GetPosition())))


if __name__ == "__main__":
    unittest.main()
