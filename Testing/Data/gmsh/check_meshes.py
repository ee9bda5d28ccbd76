#!/usr/bin/env python3
"""Read the gmsh-made .vtu files back with VTK and check them.

Usage: python3 check_meshes.py [file.vtu ...]   (default: the two files beside this script)

Needs only VTK 9.x (Debian's ParaView 5.11 VTK 9.2 will do; numpy is not needed).
For each file it prints the cell count per VTK type and fails (exit status 1)
unless the file reads, holds only linear 3-D cells, has an active point scalar
"Distance" without NaNs, and every cell is convex and right side out in
VTK 9.2's node ordering:

  * signed volume from VTK 9.2's face lists (divergence theorem) > 0, and every
    other vertex behind every face plane (convexity, relative tolerance 1e-9);
  * vtkCellSizeFilter volume > 0;
  * vtkCellValidator sets no flag other than "Nonconvex".  VTK 9.2 and 9.3 flag
    some exactly planar-faced hexahedra and wedges as nonconvex (its 3-D
    convexity test ignores the tolerance and goes through
    vtkPolyhedron::IsConvex); VTK 9.5 flags none of them.  The convexity
    test above is the one that counts.

vtkMeshQuality's Volume is printed, but for wedges only one common sign is
required: VTK 9.2's verdict wedge is the mirror image of vtkWedge, so right-side
out wedges get a negative verdict volume there.

VTK 9.7 changed vtkWedge to gmsh's node ordering, the mirror image of VTK 9.2's
(9.6.2 still has 9.2's).  Run with such a VTK, the checks that use VTK's own wedge
(vtkCellSizeFilter, vtkCellValidator) see the wedges of these files inside out;
the script says so and does not count that as a failure.
"""

import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                           vtkWedge)
try:                                    # VTK >= 9.6
    from vtkmodules.vtkCommonDataModel import vtkCellTypeUtilities as vtkCellTypes
except ImportError:
    from vtkmodules.vtkCommonDataModel import vtkCellTypes
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkFiltersGeneral import vtkCellValidator
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter, vtkMeshQuality

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = [os.path.join(HERE, f) for f in ("part-tetra.vtu", "part-mixed.vtu")]
NAMES = {VTK_TETRA: "VTK_TETRA", VTK_HEXAHEDRON: "VTK_HEXAHEDRON", VTK_WEDGE: "VTK_WEDGE",
         VTK_PYRAMID: "VTK_PYRAMID"}

# Outward faces in VTK 9.2's node ordering (same tables as make_meshes.py).
VTK92_FACES = {
    VTK_TETRA: [[0, 1, 3], [1, 2, 3], [2, 0, 3], [0, 2, 1]],
    VTK_HEXAHEDRON: [[0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2], [0, 3, 2, 1],
                     [4, 5, 6, 7]],
    VTK_WEDGE: [[0, 1, 2], [3, 5, 4], [0, 3, 4, 1], [1, 4, 5, 2], [2, 5, 3, 0]],
    VTK_PYRAMID: [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
}
VALIDITY = {1: "WrongNumberOfPoints", 2: "IntersectingEdges", 4: "IntersectingFaces",
            8: "NoncontiguousEdges", 16: "Nonconvex", 32: "FacesAreOrientedIncorrectly"}


def this_vtk_has_vtk92_wedge():
    w = vtkWedge()
    for i in range(6):
        w.GetPointIds().SetId(i, i)
    faces = []
    for f in range(w.GetNumberOfFaces()):
        face = w.GetFace(f)
        faces.append([face.GetPointId(k) for k in range(face.GetNumberOfPoints())])
    return faces == VTK92_FACES[VTK_WEDGE]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cell_geometry(p, faces):
    """Signed volume and worst convexity violation (relative) of one cell."""
    n = len(p)
    c = tuple(sum(q[k] for q in p) / n for k in range(3))
    q = [sub(x, c) for x in p]
    size = max(max(x[k] for x in p) - min(x[k] for x in p) for k in range(3))
    vol, worst = 0.0, -math.inf
    for face in faces:
        f = [q[i] for i in face]
        if len(f) == 3:
            tris = [(f[0], f[1], f[2])]
        else:
            m = tuple(sum(x[k] for x in f) / len(f) for k in range(3))
            tris = [(f[i], f[(i + 1) % len(f)], m) for i in range(len(f))]
        for a, b, d in tris:
            vol += dot(a, cross(b, d)) / 6.0
        # Newell normal of the face; all other vertices must lie behind it.
        nrm = [0.0, 0.0, 0.0]
        for i in range(len(f)):
            cr = cross(f[i], f[(i + 1) % len(f)])
            nrm = [nrm[k] + cr[k] for k in range(3)]
        ln = math.sqrt(dot(nrm, nrm))
        if ln == 0:
            return vol, math.inf
        nrm = [x / ln for x in nrm]
        m = tuple(sum(x[k] for x in f) / len(f) for k in range(3))
        for i in range(n):
            if i not in face:
                worst = max(worst, dot(sub(q[i], m), nrm) / size)
    return vol, worst


def run_validator(g):
    """vtkCellValidator states; its report of bad cells on stdout is discarded."""
    cv = vtkCellValidator()
    cv.SetInputData(g)
    sys.stdout.flush()
    saved = os.dup(1)
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        cv.Update()
    finally:
        os.dup2(saved, 1)
        os.close(null)
        os.close(saved)
    a = cv.GetOutput().GetCellData().GetArray("ValidityState")
    return [int(a.GetTuple1(i)) for i in range(g.GetNumberOfCells())]


def check(path, vtk92_wedge):
    ok = True

    def fail(msg):
        nonlocal ok
        print("  FAIL: " + msg)
        ok = False

    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    nc, npts = g.GetNumberOfCells(), g.GetNumberOfPoints()
    print("%s: %d points, %d cells, %d bytes"
          % (os.path.basename(path), npts, nc, os.path.getsize(path)))
    if r.GetErrorCode() or nc == 0:
        fail("did not read")
        return False

    types = [g.GetCellType(i) for i in range(nc)]
    counts = {}
    for t in types:
        counts[t] = counts.get(t, 0) + 1
    for t in sorted(counts):
        print("  %-16s %6d" % (vtkCellTypes.GetClassNameFromTypeId(t), counts[t]))
        if t not in NAMES:
            fail("cell type %d is not a linear 3-D cell" % t)
    if not ok:
        return False
    has_wedges = VTK_WEDGE in counts

    s = g.GetPointData().GetScalars()
    if s is None or s.GetName() != "Distance" or s.GetNumberOfTuples() != npts:
        fail("active point scalars are not 'Distance'")
    else:
        lo, hi = s.GetRange()
        print("  active point scalars 'Distance': range [%.4g, %.4g]" % (lo, hi))
        if any(math.isnan(s.GetTuple1(i)) for i in range(npts)):
            fail("NaN in Distance")

    # Own signed volume and convexity, from VTK 9.2's face lists.
    pts = g.GetPoints()
    smin, worst, neg, nonconvex = math.inf, -math.inf, 0, 0
    for i in range(nc):
        ids = g.GetCell(i).GetPointIds()
        p = [pts.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
        v, w = cell_geometry(p, VTK92_FACES[types[i]])
        smin, worst = min(smin, v), max(worst, w)
        neg += v <= 0
        nonconvex += w > 1e-9
    print("  signed volume (VTK 9.2 faces): min %.4g, non-positive %d" % (smin, neg))
    print("  convexity: worst vertex in front of a face %.2g (relative), nonconvex %d"
          % (worst, nonconvex))
    if neg:
        fail("inside-out or flat cells")
    if nonconvex:
        fail("nonconvex cells")

    # VTK's own filters.
    orientation_applies = vtk92_wedge or not has_wedges
    cs = vtkCellSizeFilter()
    cs.SetInputData(g)
    cs.ComputeVertexCountOff()
    cs.ComputeLengthOff()
    cs.ComputeAreaOff()
    cs.ComputeSumOn()
    cs.Update()
    va = cs.GetOutput().GetCellData().GetArray("Volume")
    vmin, vmax = va.GetRange()
    total = cs.GetOutput().GetFieldData().GetArray("Volume").GetTuple1(0)
    print("  vtkCellSizeFilter volume: min %.4g max %.4g total %.6g" % (vmin, vmax, total))
    if not vmin > 0:
        if orientation_applies:
            fail("non-positive vtkCellSizeFilter volume")
        else:
            print("  (negative wedge volumes expected: this VTK uses the newer wedge ordering)")

    mq = vtkMeshQuality()
    mq.SetInputData(g)
    mq.SetTetQualityMeasureToVolume()
    mq.SetHexQualityMeasureToVolume()
    mq.SetWedgeQualityMeasureToVolume()
    mq.SetPyramidQualityMeasureToVolume()
    mq.Update()
    q = mq.GetOutput().GetCellData().GetArray("Quality")
    per = {}
    for i in range(nc):
        per.setdefault(types[i], []).append(q.GetTuple1(i))
    ranges = []
    for t in sorted(per):
        lo, hi = min(per[t]), max(per[t])
        ranges.append("%s [%.3g, %.3g]" % (NAMES[t][4:].lower(), lo, hi))
        if t == VTK_WEDGE:
            if not (lo > 0 or hi < 0):
                fail("vtkMeshQuality wedge volumes zero or of both signs")
        elif not lo > 0:
            fail("vtkMeshQuality volume <= 0 for %s" % NAMES[t])
    print("  vtkMeshQuality volume: " + ", ".join(ranges))
    if VTK_WEDGE in per and max(per[VTK_WEDGE]) < 0:
        print("  (all wedge volumes negative: verdict's wedge is the mirror of VTK 9.2's)")

    states = run_validator(g)
    flags = {}
    for t, st in zip(types, states):
        for bit, name in VALIDITY.items():
            if st & bit:
                key = "%s %s" % (NAMES[t][4:].lower(), name)
                flags[key] = flags.get(key, 0) + 1
    print("  vtkCellValidator: %s" % (", ".join("%s %d" % kv for kv in sorted(flags.items()))
                                      or "all cells valid"))
    for key in flags:
        if key.endswith("Nonconvex"):
            if nonconvex == 0:
                print("  (%s ignored: the convexity test above passed; see the docstring)" % key)
                continue
            fail("vtkCellValidator: " + key)
            continue
        if key.startswith("wedge FacesAreOrientedIncorrectly") and not orientation_applies:
            print("  (wedges inside out for this VTK's newer wedge ordering: expected)")
            continue
        fail("vtkCellValidator: " + key)

    print("  " + ("OK" if ok else "FAILED"))
    return ok


def main(paths=None):
    paths = paths or DEFAULT
    vtk92_wedge = this_vtk_has_vtk92_wedge()
    print("VTK %s (vtkWedge node ordering: %s)"
          % (vtkVersion.GetVTKVersion(), "as in VTK 9.2" if vtk92_wedge
             else "NEWER, mirror image of VTK 9.2's"))
    results = [check(p, vtk92_wedge) for p in paths]
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
