#!/bin/sh
# Remake the meshes of Testing/Data/openfoam from OpenFOAM 1912's snappyHexMesh tutorials
# (Debian packages openfoam and openfoam-examples).  Developer tool: the build never runs it.
# Usage: sh Testing/Data/openfoam/make_mesh.sh [OUTDIR] [TUTORIAL]
# TUTORIAL is flange (the default: flange-whole.vtu, flange-decomposed.vtu and flange-case/),
# opposite_walls or iglooWithFridges (NAME-whole.vtu and NAME-decomposed.vtu).
# With FLANGE_BLOCKS="NX NY NZ" the flange's background mesh has that many blocks instead of
# the tutorial's 20 16 12: "33 26 20" gives flange-xl, the larger mesh of the sort benchmark
# (docs/benchmarks.md).
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${1:-$HERE}
TUTORIAL=${2:-flange}
mkdir -p "$OUT"
EXAMPLES=/usr/share/doc/openfoam-examples/examples
case "$TUTORIAL" in
  flange | opposite_walls) SOURCE=$EXAMPLES/mesh/snappyHexMesh/$TUTORIAL ;;
  iglooWithFridges) SOURCE=$EXAMPLES/heatTransfer/buoyantBoussinesqSimpleFoam/iglooWithFridges ;;
  *) echo "make_mesh.sh: unknown tutorial $TUTORIAL" >&2; exit 2 ;;
esac
if ! command -v snappyHexMesh >/dev/null || [ ! -d "$SOURCE" ]; then
  apt-get install -y --no-install-recommends openfoam openfoam-examples
fi
# Debian's OpenFOAM finds its etc/controlDict through WM_PROJECT_DIR.
export WM_PROJECT_DIR=/usr/share/openfoam
CASE=$(mktemp -d)/$TUTORIAL
trap 'rm -rf "$(dirname "$CASE")"' EXIT
cp -rL "$SOURCE" "$CASE"
chmod -R u+w "$CASE"
# The mesh only: the initial fields are not read (vtkOpenFOAMReader cannot read some).
rm -rf "$CASE/0"
gunzip "$CASE/system/snappyHexMeshDict.gz"
if [ "$TUTORIAL" = flange ]; then
  if [ -n "${FLANGE_BLOCKS:-}" ]; then
    sed -i "s/(20 16 12)/($FLANGE_BLOCKS)/" "$CASE/system/blockMeshDict"
  fi
  cp "$EXAMPLES/resources/geometry/flange.stl.gz" "$CASE/constant/triSurface/"
  # The tutorial's Allrun, as shipped (serial: the mesh does not depend on the machine).
  STEPS="blockMesh && surfaceFeatureExtract && snappyHexMesh -overwrite"
else
  # The Allrun's meshing steps; -overwrite puts the final mesh in constant/polyMesh.
  STEPS="blockMesh && snappyHexMesh -overwrite"
fi
(cd "$CASE" && eval "$STEPS" > log.mesh 2>&1) || { tail -20 "$CASE/log.mesh"; exit 1; }
touch "$CASE/case.foam"
/usr/bin/python3 "$HERE/write_vtu.py" "$CASE/case.foam" "$OUT" "$TUTORIAL"
if [ "$TUTORIAL" = flange ]; then
  # The mesh as an OpenFOAM case too, for ParaView's own OpenFOAM reader (the plugin test):
  # the polyMesh files, gzipped (the reader reads them so), and an empty case.foam.
  mkdir -p "$OUT/flange-case/constant/polyMesh"
  for f in points faces owner neighbour boundary; do
    gzip -9 -n -c "$CASE/constant/polyMesh/$f" > "$OUT/flange-case/constant/polyMesh/$f.gz"
  done
  : > "$OUT/flange-case/case.foam"
fi
