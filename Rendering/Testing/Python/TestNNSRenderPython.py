"""Render the built-in dataset from Python, read the picture back, compare to a baseline.

Usage: TestNNSRenderPython.py BASELINE.png   (NNSVOLUME_WRITE_BASELINE=1 writes it instead)
"""
import os
import sys
import unittest

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import nnsvolume

BASELINE = sys.argv.pop(1) if len(sys.argv) > 1 else None
SIZE = (300, 300)


def to_image(pixels):
    height, width, components = pixels.shape
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(pixels[::-1].reshape(-1, components), deep=True))
    return image


class RenderFromPython(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.pixels = nnsvolume.render(nnsvolume.demo_grid(), size=SIZE)

    def test_picture_shape_and_content(self):
        self.assertEqual(self.pixels.shape, (SIZE[1], SIZE[0], 3))
        self.assertEqual(self.pixels.dtype, np.uint8)
        # The background is near black; the volume covers a good part of the picture, not all.
        background = np.array([0.08, 0.08, 0.12]) * 255
        covered = (np.abs(self.pixels - background).max(axis=2) > 8).mean()
        self.assertGreater(covered, 0.15)
        self.assertLess(covered, 0.9)
        # It is coloured: the hot chamber is orange, far from grey.
        spread = self.pixels.max(axis=2).astype(int) - self.pixels.min(axis=2)
        self.assertGreater(spread.max(), 100)

    def test_matches_baseline(self):
        self.assertIsNotNone(BASELINE, "no baseline given")
        if os.environ.get("NNSVOLUME_WRITE_BASELINE"):
            writer = vtk.vtkPNGWriter()
            writer.SetFileName(BASELINE)
            writer.SetInputData(to_image(self.pixels))
            writer.Write()
        reader = vtk.vtkPNGReader()
        reader.SetFileName(BASELINE)
        reader.Update()
        height, width, _ = self.pixels.shape
        baseline = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
        baseline = baseline.reshape(height, width, -1)[::-1, :, :3].astype(int)
        # llvmpipe renders deterministically: at most 0.2% of the pixels may be off by more
        # than 12 in a channel (VTK's own image difference forgives far more).
        differing = (np.abs(self.pixels.astype(int) - baseline).max(axis=2) > 12).mean()
        self.assertLessEqual(differing, 0.002)

if __name__ == "__main__":
    unittest.main()
