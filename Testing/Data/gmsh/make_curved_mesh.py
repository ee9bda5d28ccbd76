#!/usr/bin/env python3
"""Regenerate part-quadratic.vtu: gmsh's boolean.geo meshed with second-order tetrahedra.

A developer tool, as make_meshes.py (README.md says how to run it: gmsh from PyPI in a venv
made by /usr/bin/python3 with --system-site-packages, for ParaView's VTK).  The CAD part of
part-tetra.vtu (a box intersected with a sphere, three cylinders removed), meshed coarsely
at order 2 so that the tetrahedra's mid-edge nodes lie on the sphere and the cylinders:
VTK_QUADRATIC_TETRA cells with curved faces, as a finite-element code writes them.  gmsh's
mid-edge nodes are matched to VTK's edges by position (the node nearest each edge's middle),
and each cell is turned right side out by its corners.  Point scalar "Distance", the distance
from the origin, active.
"""

import argparse
import os
import sys

import gmsh
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_QUADRATIC_TETRA, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

HERE = os.path.dirname(os.path.abspath(__file__))
# VTK_QUADRATIC_TETRA's edges, in the order of its nodes 4 to 9.
VTK_EDGES = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]


def examples_folder():
    for candidate in (os.path.join(sys.prefix, "share", "doc", "gmsh", "examples"),):
        if os.path.isfile(os.path.join(candidate, "boolean", "boolean.geo")):
            return candidate
    raise SystemExit("gmsh's examples not found under %s" % sys.prefix)


def quadratic_tetrahedra(size):
    """gmsh's order-2 mesh of boolean.geo: node coordinates and 10-node tetrahedra."""
    gmsh.initialize(["gmsh", "-nopopup"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.option.setNumber("Mesh.RandomSeed", 1)
        gmsh.open(os.path.join(examples_folder(), "boolean", "boolean.geo"))
        gmsh.option.setNumber("Mesh.MeshSizeMin", size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.model.mesh.generate(3)
        gmsh.model.mesh.setOrder(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        types, _, nodes = gmsh.model.mesh.getElements(3)
        tets = [np.asarray(n).reshape(-1, 10) for t, n in zip(types, nodes) if t == 11]
    finally:
        gmsh.finalize()
    xyz = np.asarray(coords).reshape(-1, 3)
    index = {int(t): i for i, t in enumerate(tags)}
    return xyz, np.vectorize(index.get)(np.concatenate(tets))


def vtk_order(cell, xyz):
    """A gmsh 10-node tetrahedron in VTK's node order, right side out."""
    corners = list(cell[:4])
    a, b, c, d = (xyz[i] for i in corners)
    if np.dot(np.cross(b - a, c - a), d - a) < 0:
        corners[1], corners[2] = corners[2], corners[1]
    middles = list(cell[4:])
    ordered = list(corners)
    for p, q in VTK_EDGES:
        centre = 0.5 * (xyz[corners[p]] + xyz[corners[q]])
        ordered.append(min(middles, key=lambda m: np.linalg.norm(xyz[m] - centre)))
    return ordered


def write(xyz, cells, path):
    used = np.unique(np.asarray(cells))
    renumber = {int(old): new for new, old in enumerate(used)}
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz[used].copy(), deep=True))
    grid.SetPoints(points)
    for cell in cells:
        grid.InsertNextCell(VTK_QUADRATIC_TETRA, 10, [renumber[int(i)] for i in cell])
    distance = numpy_to_vtk(np.linalg.norm(xyz[used], axis=1), deep=True)
    distance.SetName("Distance")
    grid.GetPointData().SetScalars(distance)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    writer.EncodeAppendedDataOff()
    writer.Write()
    print("%s: %d points, %d quadratic tetrahedra" % (os.path.basename(path), len(used),
                                                      len(cells)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=float, default=0.3, help="mesh size (default 0.3)")
    parser.add_argument("--output", default=os.path.join(HERE, "part-quadratic.vtu"))
    args = parser.parse_args()
    xyz, tets = quadratic_tetrahedra(args.size)
    write(xyz, [vtk_order(cell, xyz) for cell in tets], args.output)


if __name__ == "__main__":
    main()
