#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Write the seed corpus of the sort's fuzz harness (Testing/Fuzz/FuzzSort.cxx).

    /usr/bin/python3 Testing/Fuzz/make_corpus.py [output folder, default: corpus/ beside it]

Each seed is in the harness's byte format (see the comment at the top of FuzzSort.cxx):
cell soups that reach every part of the sort (shared faces, cavities, cycles, every cell
type, polyhedra, cameras inside the grid and on face planes) and hostile ones, and small
.vtu files, wrapped and raw.  The fuzzer starts from these; regression seeds (inputs that
once found a bug) are written here too, so the folder can be made again from this script.
"""
import math
import os
import struct
import sys

# Indices into SoupTypes of FuzzSort.cxx.
TETRA, HEX, VOXEL, WEDGE, PYRAMID, PENTA, HEXA, POLYHEDRON = range(8)
VERTEX, POLY_VERTEX, LINE, POLY_LINE, TRIANGLE, STRIP, POLYGON, PIXEL, QUAD = range(11, 20)
QUADRATIC_TETRA, QUADRATIC_HEX, TRIQUADRATIC_HEX, LAGRANGE_TETRA, CONVEX_POINT_SET, EMPTY = range(20, 26)
VARIABLE = {POLY_VERTEX, POLY_LINE, STRIP, POLYGON, POLYHEDRON, LAGRANGE_TETRA, CONVEX_POINT_SET}

SPECIAL = {"nan": 224, "inf": 225, "-inf": 226, 1e30: 227, -1e30: 228, 1e-30: 229, -1e-30: 230,
           "denorm": 231, "max": 232, "-0": 233, 1e15: 234, -1e15: 235, 1e-15: 236,
           1.0 + 1e-15: 237, 1e300: 238, -1e300: 239}

# Where the camera is (bits 1-3 of the view flags).
OUTSIDE, AT_POINT, IN_CELL, ON_PLANE, EXPLICIT, ON_EDGE, ON_AXIS = 0, 2, 3, 4, 5, 6, 7
PARALLEL, FOCAL, UP, MODEL, FRONT_TO_BACK = 0x01, 0x10, 0x20, 0x40, 0x80


def coordinate(v):
    """The harness's coordinate encoding: lattice tags when exact, else a raw double."""
    if isinstance(v, str) or v in SPECIAL and not (float(v).is_integer() and -8 <= v <= 7):
        return bytes([SPECIAL[v]])
    if float(v).is_integer() and -8 <= v <= 7:
        return bytes([int(v) + 8])
    if (v * 8).is_integer() and -6 <= v <= 5.875:
        return bytes([int(v * 8) + 176])
    return bytes([240]) + struct.pack("<d", v)


def view(where=OUTSIDE, flags=0, select=(0, 1, 2, 128, 0), vector=(1, 2, 3), focal=None,
         up=None, model=None, batch=0, clipping=0):
    """The view block; focal, up and model (angle byte, axis, scale) set their flag bits."""
    flags |= where << 1
    flags |= FOCAL if focal else 0
    flags |= UP if up else 0
    flags |= MODEL if model else 0
    out = bytes([flags]) + bytes(select)
    out += b"".join(coordinate(v) for v in vector)
    if focal:
        out += b"".join(coordinate(v) for v in focal)
    if up:
        out += b"".join(coordinate(v) for v in up)
    if model:
        angle, axis, scale = model
        out += bytes([angle]) + b"".join(coordinate(v) for v in axis)
        out += b"".join(coordinate(v) for v in scale)
    return out + bytes([batch, clipping])


def point_id(i, points):
    """An id byte: in range as is; "out:k" for numberOfPoints + k; -1."""
    if i == -1:
        return bytes([240])
    if isinstance(i, str):
        return bytes([245 + int(i.split(":")[1])])
    assert 0 <= i < len(points) and i < 240
    return bytes([i])


def soup(points, cells, form=None, **kw):
    """Mode 0.  cells: (type, ids) or (type, ids, count) for a wrong point count, or
    (POLYHEDRON, ids, faces) with faces a template number 1-3 or a list of local-index
    lists.  form: (how, which), how the face arrays are spoilt afterwards (SpoilFaces)."""
    out = bytes([0]) + view(**kw) + bytes([len(points)])
    for p in points:
        out += b"".join(coordinate(v) for v in p)
    out += bytes([len(cells)])
    for cell in cells:
        kind, ids = cell[0], cell[1]
        if kind == POLYHEDRON:
            out += bytes([kind, len(ids)]) + b"".join(point_id(i, points) for i in ids)
            faces = cell[2]
            if isinstance(faces, int):
                out += bytes([faces])
            else:
                out += bytes([0, len(faces)])
                for face in faces:
                    out += bytes([len(face)] + list(face))
            continue
        if len(cell) == 3 or kind in VARIABLE:
            out += bytes([kind | (0x80 if kind not in VARIABLE else 0), len(ids)])
        else:
            out += bytes([kind])
        out += b"".join(point_id(i, points) for i in ids)
    if form:
        out += bytes(form)
    return out


def vtu(piece, raw=True, **kw):
    """Modes 1 (the Piece only: the harness wraps it) and 2 (a whole file)."""
    if raw:
        text = ('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" '
                'byte_order="LittleEndian" header_type="UInt64">\n<UnstructuredGrid>\n'
                + piece + '\n</UnstructuredGrid>\n</VTKFile>\n')
        return bytes([2]) + view(**kw) + text.encode()
    return bytes([1]) + view(**kw) + piece.encode()


def piece(points, connectivity, offsets, types, faces=None, faceoffsets=None):
    def array(kind, name, values, components=None):
        comps = ' NumberOfComponents="%d"' % components if components else ""
        name = ' Name="%s"' % name if name else ""
        return '<DataArray type="%s"%s%s format="ascii">%s</DataArray>\n' % (
            kind, name, comps, " ".join(str(v) for v in values))
    out = '<Piece NumberOfPoints="%d" NumberOfCells="%d">\n' % (len(points), len(types))
    out += "<Points>\n" + array("Float64", None, [c for p in points for c in p], 3) + "</Points>\n"
    out += "<Cells>\n" + array("Int64", "connectivity", connectivity)
    out += array("Int64", "offsets", offsets) + array("UInt8", "types", types)
    if faces is not None:
        out += array("Int64", "faces", faces) + array("Int64", "faceoffsets", faceoffsets)
    return out + "</Cells>\n</Piece>"


TET = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
CUBE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def lattice(nx, ny, nz, step=1):
    return [(i * step - 4, j * step - 4, k * step - 4)
            for k in range(nz) for j in range(ny) for i in range(nx)]


def hexes(nx, ny, nz):
    """Hexahedra of an nx x ny x nz block of lattice(nx + 1, ny + 1, nz + 1)."""
    idx = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    cells = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                cells.append((HEX, [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k),
                                    idx(i, j + 1, k), idx(i, j, k + 1), idx(i + 1, j, k + 1),
                                    idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]))
    return cells


def prism(n, z0=0.0, z1=1.0):
    ring = [(round(2 * math.cos(2 * math.pi * k / n), 6), round(2 * math.sin(2 * math.pi * k / n), 6))
            for k in range(n)]
    return [(x, y, z0) for x, y in ring] + [(x, y, z1) for x, y in ring]


def seeds():
    s = {}
    s["soup-tetra"] = soup(TET, [(TETRA, [0, 1, 2, 3])])
    s["soup-tetra-parallel"] = soup(TET, [(TETRA, [0, 1, 2, 3])], flags=PARALLEL, vector=(-1, 0.5, 2))
    # Two tetrahedra sharing face 0 1 2; the camera on that face's plane.
    two = TET + [(0, 0, -1)]
    s["soup-shared-face-on-plane"] = soup(
        two, [(TETRA, [0, 1, 2, 3]), (TETRA, [0, 2, 1, 4])], where=ON_PLANE,
        select=(0, 1, 2, 132, 132))
    # A row of every linear type.
    row = [(x + dx, y, z) for dx in (-6, -3, 0, 3) for (x, y, z) in CUBE]
    s["soup-every-type"] = soup(row, [
        (HEX, list(range(0, 8))), (VOXEL, [8, 9, 11, 10, 12, 13, 15, 14]),
        (WEDGE, [16, 17, 19, 20, 21, 23]), (PYRAMID, [24, 25, 26, 27, 30])], vector=(1, -1, 2))
    s["soup-prisms"] = soup(prism(5) + prism(6, 2.0, 3.0), [
        (PENTA, list(range(10))), (HEXA, list(range(10, 22)))], vector=(0.5, 1, 1))
    # Polyhedra: a cube, a tetrahedron and a wedge from the templates, and a cube spelled out.
    poly = CUBE + [(x + 2, y, z) for x, y, z in TET] + [(x - 2, y, z) for x, y, z in CUBE[:6]]
    s["soup-polyhedra"] = soup(poly, [
        (POLYHEDRON, list(range(8)), 2), (POLYHEDRON, [8, 9, 10, 11], 1),
        (POLYHEDRON, list(range(12, 18)), 3),
        (POLYHEDRON, list(range(8)), [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5],
                                      [2, 3, 7, 6], [3, 0, 4, 7]])], vector=(2, 1, 3))
    # The same with face arrays InsertNextCell() never makes: none at all, a polyhedron
    # without a stream, the array cut short, a location inside another cell's stream.
    for how, which, name in ((1, 0, "no-faces"), (2, 1, "no-stream"), (3, 20, "cut-short"),
                             (4, 2, "bad-location")):
        s["soup-polyhedra-" + name] = soup(poly, [
            (POLYHEDRON, list(range(8)), 2), (POLYHEDRON, [8, 9, 10, 11], 1),
            (POLYHEDRON, list(range(12, 18)), 3), (TETRA, [8, 9, 10, 11])], form=(how, which))
    # Polyhedra with bad face lists: open, too few faces, a face off the cell's points, and
    # a non-planar, non-convex one that is closed.
    bent = CUBE[:6] + [(1.5, 1.5, 1.5), (0, 1, 1)]
    s["soup-bad-polyhedra"] = soup(bent, [
        (POLYHEDRON, list(range(8)), [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4]]),
        (POLYHEDRON, [0, 1, 2, 3], [[0, 1, 2], [0, 2, 3]]),
        (POLYHEDRON, [0, 1, 2, 3], [[0, 1, 2], [0, 1, 3], [1, 2, 3], [0, 3, 2, 2]]),
        (POLYHEDRON, [0, 1, 2], 1),
        (POLYHEDRON, list(range(8)), 2)])
    # Hostile geometry: repeated ids, zero volume, an inverted cell, NaN, Inf, huge, tiny.
    hostile = TET + [(2, 2, 0), ("nan", 0, 0), ("inf", 1, 1), (1e30, -1e30, 0),
                     (1e-30, 1e-30, 1e-30), (0.5, 0.5, 0)]
    s["soup-hostile-geometry"] = soup(hostile, [
        (TETRA, [0, 0, 1, 2]), (TETRA, [0, 1, 2, 9]), (TETRA, [0, 2, 1, 3]),
        (TETRA, [4, 1, 2, 3]), (TETRA, [5, 1, 2, 3]), (TETRA, [6, 7, 8, 3]),
        (HEX, [0, 1, 2, 3, 0, 1, 2, 3]), (TETRA, [0, 1, 2, 3])])
    # Cells the sort must skip: low-dimensional and higher-order cells, wrong counts, ids
    # out of range.
    s["soup-skipped-cells"] = soup(CUBE, [
        (VERTEX, [0]), (POLY_VERTEX, [0, 1, 2]), (LINE, [0, 1]), (POLY_LINE, [0, 1, 2, 3]),
        (TRIANGLE, [0, 1, 2]), (STRIP, [0, 1, 2, 3]), (POLYGON, [0, 1, 2, 3]),
        (PIXEL, [0, 1, 3, 2]), (QUAD, [0, 1, 2, 3]), (QUADRATIC_TETRA, [0, 1, 2, 3, 4, 5, 6, 7, 0, 1]),
        (CONVEX_POINT_SET, list(range(8))), (EMPTY, []), (TETRA, [0, 1, 2], 3),
        (HEX, list(range(8)) + [0], 9), (TETRA, [0, 1, 2, "out:0"]), (TETRA, [0, 1, -1, 3]),
        (LAGRANGE_TETRA, [0, 1, 2, 3]), (TETRA, [0, 1, 3, 4])])
    # Intersecting cells, and three hexahedral sticks that overlap cyclically.
    s["soup-intersecting"] = soup(TET + [(0.25, 0.25, -0.5), (1, 1, 0.5), (-0.5, 0.5, 0.5), (0.5, -0.5, 0.5)],
                                  [(TETRA, [0, 1, 2, 3]), (TETRA, [4, 5, 6, 7])], vector=(0, 0, 1))

    def stick(x0, x1, y0, y1, z0, z1):
        return [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
                (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    sticks = (stick(-3, 3, -1, 0, 0, 1) + stick(2, 3, -3, 3, 1, 2) +
              stick(-3, 3, 2, 3, 0.5, 1.5) + stick(-3, -2, -3, 3, -1, 0.5))
    s["soup-cycle"] = soup(sticks, [(HEX, list(range(k, k + 8))) for k in (0, 8, 16, 24)],
                           vector=(0, 0, 1))
    s["soup-cycle-parallel"] = soup(sticks, [(HEX, list(range(k, k + 8))) for k in (0, 8, 16, 24)],
                                    flags=PARALLEL, vector=(0.125, 0.25, 1))
    # A block of hexahedra (shared faces), seen from inside a cell, from a grid point, from
    # an edge, along an axis, with a mirroring model transform, front to back in batches.
    block = lattice(4, 4, 3)
    cells = hexes(3, 3, 2)
    s["soup-block"] = soup(block, cells)
    s["soup-block-inside-cell"] = soup(block, cells, where=IN_CELL, select=(4, 0, 0, 128, 1))
    s["soup-block-at-point"] = soup(block, cells, where=AT_POINT, select=(21, 0, 0, 128, 2))
    s["soup-block-on-edge"] = soup(block, cells, where=ON_EDGE, select=(21, 22, 0, 128, 3),
                                   flags=PARALLEL)
    s["soup-block-on-axis"] = soup(block, cells, where=ON_AXIS, select=(2, 3, 0, 128, 4), flags=PARALLEL)
    s["soup-block-mirrored"] = soup(block, cells, model=(40, (1, 1, 0), (-1, 2, 0.5)),
                                    flags=FRONT_TO_BACK, batch=5, clipping=16)
    s["soup-block-singular-model"] = soup(block, cells, model=(0, (0, 0, 0), (1, 0, 1)))
    s["soup-degenerate-camera"] = soup(block, cells, where=EXPLICIT, vector=(0, 0, 0),
                                       focal=(0, 0, 0), up=(0, 0, 0))
    s["soup-nan-camera"] = soup(TET, [(TETRA, [0, 1, 2, 3])], where=EXPLICIT,
                                vector=("nan", 0, "inf"), up=(0, 0, 1))
    # 48 tetrahedra: five per cube of a 2 x 2 x 2 block, less two; NNS_LIST's largest input.
    tets = []
    for (_, ids) in hexes(2, 2, 2):
        a, b, c, d, e, f, g, h = ids
        tets += [[a, b, d, e], [b, c, d, g], [b, e, f, g], [d, e, g, h], [b, d, e, g]]
    tets = tets[:40] + [[0, 1, 3, 9]] * 8
    s["soup-48-tetrahedra"] = soup(lattice(3, 3, 3), [(TETRA, t) for t in tets], vector=(1, 3, 2))

    # .vtu: a tetrahedron (raw), a hexahedron (wrapped), a polyhedron cube, bad ids, mixed.
    s["vtu-tetra-raw"] = vtu(piece(TET, [0, 1, 2, 3], [4], [10]))
    s["vtu-hexahedron-wrapped"] = vtu(piece(CUBE, range(8), [8], [12]), raw=False)
    cube_faces = [6, 4, 0, 3, 2, 1, 4, 4, 5, 6, 7, 4, 0, 1, 5, 4, 4, 1, 2, 6, 5, 4, 2, 3, 7, 6,
                  4, 3, 0, 4, 7]
    s["vtu-polyhedron-raw"] = vtu(piece(CUBE + TET, list(range(8)) + [8, 9, 10, 11], [8, 12],
                                        [42, 10], cube_faces, [len(cube_faces), -1]))
    s["vtu-bad-ids-wrapped"] = vtu(piece(TET, [0, 1, 2, 7, 0, 1, -2, 3, 0, 1, 2, 3], [4, 8, 12],
                                         [10, 10, 10]), raw=False)
    s["vtu-mixed-raw"] = vtu(piece(CUBE, [0, 1, 2, 0, 1, 0, 1, 2, 3, 4, 5, 6, 7], [3, 5, 13],
                                   [5, 3, 12]), flags=PARALLEL)
    # Polyhedra larger than any fixed scratch array of 64 held: two prisms over a 72-gon
    # (144 points, caps of 72 vertices) stacked on a shared cap, and one over a 260-gon
    # (262 faces), which the sort refuses with its reason.
    s["vtu-large-polyhedra-raw"] = vtu(large_polyhedra(72, 2), vector=(1, 2, 1.5))
    s["vtu-polyhedron-too-large-raw"] = vtu(large_polyhedra(260, 1))
    # A face count that runs far past the faces array: VTK's reader walks it without bounds
    # and crashes (the harness reads such texts in a child first: ReaderSurvives).
    s["vtu-reader-face-count-overrun-raw"] = vtu(piece(
        TET, [0, 1, 2, 3], [4], [42], [100000000] + cube_faces[1:17], [17]))
    return s


def large_polyhedra(sides, height):
    """A piece of `height` prisms over a regular `sides`-gon, stacked sharing their caps."""
    rings = [[(round(2 * math.cos(2 * math.pi * k / sides), 6),
               round(2 * math.sin(2 * math.pi * k / sides), 6), level - 1.0)
              for k in range(sides)] for level in range(height + 1)]
    points = [p for ring in rings for p in ring]
    ring = lambda level: [level * sides + k for k in range(sides)]
    connectivity, offsets, faces, faceoffsets = [], [], [], []
    for level in range(height):
        bottom, top = ring(level), ring(level + 1)
        connectivity += bottom + top
        offsets.append(len(connectivity))
        stream = [sides + 2, sides] + bottom[::-1] + [sides] + top
        for k in range(sides):
            stream += [4, bottom[k], bottom[(k + 1) % sides], top[(k + 1) % sides], top[k]]
        faces += stream
        faceoffsets.append(len(faces))
    return piece(points, connectivity, offsets, [42] * height, faces, faceoffsets)


# Inputs the fuzzer found that once broke a check, as it wrote them (hex).
REGRESSIONS = {
    # A cell whose faces fold over and whose tetrahedra all have no volume counted as
    # sorted though none of it was returned.
    "regression-split-cell-no-volume": "00000001028000090a0b00000a0808080976746b54797065496e74363408080809080808090a0a08e00808e10909e3e408e5e5e5b4b408080000000102000001020900000201030004010203000501020300060708030100010203000102030000010203",
    # NNS_LIST tested 3 pairs of 2 cells in a cycle: more than the n(n-1) once stated.
    "regression-list-cycle-bound": "000f0203008004090a0b0000300404040504040604040704040405040505040605040705040406040506040606040706040407040507040607040707040404050531040506040507040504050505050506070606040706050706060706070706120100010504101115140101020605111216150102030706121317160104050908141519180105060a0915161a190106070b0a16171b1a0108090d0c18191d1c01090a0e0d191a1e1d010a0b0f0e1a1b1f1e0110111514202125240111121615212226250112131716222327260114151918242529280115161a1925262a290116171b1a26272b2a0118191d1c28292d2c01191a1e1d292a2e1b011f1a2d1e2a2b2f2e",
}


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
    os.makedirs(folder, exist_ok=True)
    all_seeds = seeds()
    all_seeds.update((name, bytes.fromhex(data)) for name, data in REGRESSIONS.items())
    for name, data in sorted(all_seeds.items()):
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)
    print("%d seeds in %s" % (len(all_seeds), folder))


if __name__ == "__main__":
    main()
