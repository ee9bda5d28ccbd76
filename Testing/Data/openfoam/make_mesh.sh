#!/bin/sh
# Remake flange-whole.vtu, flange-decomposed.vtu and flange-case/ from OpenFOAM 1912's snappyHexMesh
# tutorial "flange" (Debian packages openfoam and openfoam-examples).  Developer tool: the
# build never runs it.  Usage: sh Testing/Data/openfoam/make_mesh.sh [OUTDIR]
# With FLANGE_BLOCKS="NX NY NZ" the background mesh has that many blocks instead of the
# tutorial's 20 16 12: "33 26 20" gives flange-xl, the larger mesh of the sort benchmark
# (docs/benchmarks.md).
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${1:-$HERE}
EXAMPLES=/usr/share/doc/openfoam-examples/examples
if ! command -v snappyHexMesh >/dev/null || [ ! -d "$EXAMPLES/mesh/snappyHexMesh/flange" ]; then
  apt-get install -y --no-install-recommends openfoam openfoam-examples
fi
# Debian's OpenFOAM finds its etc/controlDict through WM_PROJECT_DIR.
export WM_PROJECT_DIR=/usr/share/openfoam
CASE=$(mktemp -d)/flange
trap 'rm -rf "$(dirname "$CASE")"' EXIT
cp -r "$EXAMPLES/mesh/snappyHexMesh/flange" "$CASE"
chmod -R u+w "$CASE"
gunzip "$CASE/system/snappyHexMeshDict.gz"
if [ -n "${FLANGE_BLOCKS:-}" ]; then
  sed -i "s/(20 16 12)/($FLANGE_BLOCKS)/" "$CASE/system/blockMeshDict"
fi
cp "$EXAMPLES/resources/geometry/flange.stl.gz" "$CASE/constant/triSurface/"
# The tutorial's Allrun, as shipped (serial: the mesh does not depend on the machine).
(cd "$CASE" && blockMesh > log.blockMesh 2>&1 && surfaceFeatureExtract > log.sfe 2>&1 &&
  snappyHexMesh -overwrite > log.snappyHexMesh 2>&1) ||
  { tail -20 "$CASE"/log.*; exit 1; }
touch "$CASE/case.foam"
/usr/bin/python3 "$HERE/write_vtu.py" "$CASE/case.foam" "$OUT"
# The mesh as an OpenFOAM case too, for ParaView's own OpenFOAM reader (the plugin test):
# the polyMesh files, gzipped (the reader reads them so), and an empty case.foam.
mkdir -p "$OUT/flange-case/constant/polyMesh"
for f in points faces owner neighbour boundary; do
  gzip -9 -n -c "$CASE/constant/polyMesh/$f" > "$OUT/flange-case/constant/polyMesh/$f.gz"
done
: > "$OUT/flange-case/case.foam"
