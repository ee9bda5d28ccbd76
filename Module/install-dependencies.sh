#!/bin/sh
# Install, with apt-get, the Debian 12 packages NNSVolume builds and tests with, when any is
# missing.  Run by `make build` (and so by `make demo` and `make test`).
#   sh Module/install-dependencies.sh          # what make build needs
#   sh Module/install-dependencies.sh --fuzz   # what make test-fuzz needs beyond that
#
# ParaView 5.11 (paraview, paraview-dev, python3-paraview) carries the project's VTK 9.2.
# ParaView's CMake package looks for the -dev packages of the libraries its VTK was built
# with; the ones paraview-dev does not pull in itself are listed here too.  TBB is what
# Debian's plain VTK 9.1 (unpacked privately by setup-vtk91.sh) needs beyond those.
set -eu

if [ "${1:-}" = "--fuzz" ]; then
  # Debian 12's Clang 14 and its compiler-rt runtimes: libFuzzer (libclang_rt.fuzzer*.a),
  # Clang's ASan/UBSan runtimes and <fuzzer/FuzzedDataProvider.h> are in
  # libclang-rt-14-dev, which clang-14 only recommends, so it is named here.
  purpose="make test-fuzz"
  packages="clang-14 libclang-rt-14-dev"
else
purpose="NNSVolume"
packages="
  cmake ninja-build g++ make
  paraview paraview-dev python3-paraview python3-numpy
  libgtest-dev clang-format-14
  xvfb xauth libgl1-mesa-dri
  libopenmpi-dev libutfcpp-dev libglew-dev liblz4-dev libdouble-conversion-dev libtiff-dev
  libeigen3-dev libexpat1-dev libfreetype-dev libfontconfig-dev libjpeg-dev libpng-dev
  liblzma-dev zlib1g-dev libpython3-dev
  libopengl-dev libglx-dev libegl-dev libgles-dev libglu1-mesa-dev
  libx11-dev libxt-dev libxext-dev libxrender-dev
  libtbb12 libtbb-dev
"
fi

missing=""
for package in $packages; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing="$missing $package"
done

if [ -z "$missing" ]; then
  exit 0
fi

echo "$purpose needs these Debian packages:$missing"
if [ "$(id -u)" -ne 0 ]; then
  echo "Run as root, or install them first: sudo apt-get install$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update
# shellcheck disable=SC2086
apt-get install -y --no-install-recommends $missing
