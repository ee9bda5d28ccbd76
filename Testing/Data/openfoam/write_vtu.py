#!/usr/bin/env python3
"""Read an OpenFOAM case's internal mesh with VTK's vtkOpenFOAMReader and write it as .vtu.

Usage: write_vtu.py CASE.foam OUTDIR [NAME].  Writes OUTDIR/NAME-whole.vtu (polyhedra whole,
the reader's "Decompose polyhedra" off) and OUTDIR/NAME-decomposed.vtu (on, ParaView's default;
NAME is "flange" unless given),
each with one point scalar "Distance": the distance from the centre of the mesh's bounds, set
as the active scalars (the case has no solution field).  Prints the cells by VTK type.
"""
import collections
import os
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter


def internal_mesh(case, decompose):
    reader = vtkOpenFOAMReader()
    reader.SetFileName(case)
    reader.SetDecomposePolyhedra(decompose)
    reader.UpdateInformation()
    for i in range(reader.GetNumberOfPatchArrays()):
        name = reader.GetPatchArrayName(i)
        reader.SetPatchArrayStatus(name, 1 if name == "internalMesh" else 0)
    reader.Update()
    block = reader.GetOutput().GetBlock(0)
    grid = vtkUnstructuredGrid()
    grid.ShallowCopy(block)
    # Only the geometry and the one scalar: the reader's cellLevel/pointLevel are dropped.
    grid.GetPointData().Initialize()
    grid.GetCellData().Initialize()
    bounds = grid.GetBounds()
    centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    distance = vtkDoubleArray()
    distance.SetName("Distance")
    for i in range(grid.GetNumberOfPoints()):
        p = grid.GetPoint(i)
        distance.InsertNextValue(sum((p[k] - centre[k]) ** 2 for k in range(3)) ** 0.5)
    grid.GetPointData().SetScalars(distance)
    return grid


def main():
    case, out = sys.argv[1], sys.argv[2]
    stem = sys.argv[3] if len(sys.argv) > 3 else "flange"
    for decompose, form in ((0, "whole"), (1, "decomposed")):
        name = "%s-%s.vtu" % (stem, form)
        grid = internal_mesh(case, decompose)
        types = collections.Counter(grid.GetCellType(i) for i in range(grid.GetNumberOfCells()))
        print("%s: %d points, %d cells %s" % (name, grid.GetNumberOfPoints(),
                                             grid.GetNumberOfCells(), dict(sorted(types.items()))))
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetFileName(os.path.join(out, name))
        writer.SetInputData(grid)
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        writer.SetCompressorTypeToZLib()
        writer.SetHeaderTypeToUInt64()
        # (Write() can return 1 when the file could not be opened: the error code says.)
        if not writer.Write() or writer.GetErrorCode() != 0:
            sys.exit("could not write " + os.path.join(out, name))


if __name__ == "__main__":
    main()
