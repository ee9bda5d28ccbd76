#!/bin/sh
# Builds the VTK modules NNSVolume uses, with Python wrapping, from a VTK source folder into
# a prefix outside the repository, then builds NNSVolume against it and runs its tests
# (docs/vtk-versions.md).  This checks the code against a VTK newer than ParaView 5.11's;
# the project itself never builds VTK (make test uses ParaView's VTK 9.2 and Debian's 9.1).
#
#   sh Module/build-vtk.sh VTK_SOURCE PREFIX
#
# VTK_SOURCE: an unpacked VTK source tree (e.g. git archive of a release tag of
# https://gitlab.kitware.com/vtk/vtk); PREFIX: where VTK is installed.  VTK's build tree
# is PREFIX-build, NNSVolume's PREFIX-nnsvolume; the test log is PREFIX-nnsvolume/ctest.log.
# About 1.5 hours on 2 cores.  Environment: JOBS (default: all cores), NNSVOLUME_SOURCE
# (default: this checkout), SKIP_VTK=1 to reuse an installed PREFIX.
#
# Since VTK 9.4 the OpenGL window system is chosen when the program runs: X when there is a
# display, else EGL, else OSMesa (Mesa's libOSMesa, loaded by VTK at run time).  The tests
# are run twice: under Xvfb, and with no X server at all, on OSMesa
# (VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow).
set -eu

if [ $# -ne 2 ]; then
  echo "usage: sh Module/build-vtk.sh VTK_SOURCE PREFIX" >&2
  exit 2
fi
src=$(cd "$1" && pwd)
mkdir -p "$2"
prefix=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")/.." && pwd)
nns=${NNSVOLUME_SOURCE:-$here}
jobs=${JOBS:-$(nproc)}
case "$prefix/" in
  "$nns"/*) echo "build-vtk.sh: PREFIX must be outside the repository ($nns)" >&2; exit 2 ;;
esac

# What VTK's build needs besides NNSVolume's own dependencies; libosmesa6 for the run
# without X.
sh "$here/Module/install-dependencies.sh"
missing=""
for package in libosmesa6 libx11-dev libxcursor-dev python3-dev python3-numpy ninja-build; do
  dpkg -s "$package" >/dev/null 2>&1 || missing="$missing $package"
done
if [ -n "$missing" ]; then
  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing
fi

# The modules of NNSVolume's CMake (Module/NNSVolumeHelpers.cmake) and of its Python code,
# less IOExodus (it brings HDF5 and NetCDF: a third of the build): the command line then
# says that it cannot read Exodus files, and its Exodus test is skipped.
modules="CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  CommonTransforms FiltersCore FiltersGeneral FiltersSources IOImage IOLegacy
  IOParallelXML IOXML ImagingCore InteractionStyle ParallelCore RenderingCore
  RenderingFreeType RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 TestingCore
  TestingRendering"
enable=""
for module in $modules; do
  enable="$enable -DVTK_MODULE_ENABLE_VTK_$module=YES"
done
# Every other module only where one of those needs it.
for group in Imaging MPI Qt Rendering StandAlone Views Web; do
  enable="$enable -DVTK_GROUP_ENABLE_$group=DONT_WANT"
done

if [ "${SKIP_VTK:-0}" != 1 ]; then
  # shellcheck disable=SC2086
  cmake -S "$src" -B "$prefix-build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DBUILD_SHARED_LIBS=ON \
    -DVTK_BUILD_TESTING=OFF \
    -DVTK_BUILD_EXAMPLES=OFF \
    -DVTK_BUILD_DOCUMENTATION=OFF \
    -DVTK_WRAP_PYTHON=ON \
    -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DVTK_ENABLE_REMOTE_MODULES=OFF \
    -DVTK_SMP_IMPLEMENTATION_TYPE=STDThread \
    $enable
  cmake --build "$prefix-build" -j "$jobs"
  cmake --install "$prefix-build"
fi

vtk_dir=$(dirname "$(find "$prefix" -name vtk-config.cmake | head -n 1)")
python_dir=$(dirname "$(find "$prefix" -type d -name vtkmodules | head -n 1)")
lib_dir=$(dirname "$(find "$prefix" -name 'libvtkCommonCore-*.so' | head -n 1)")
echo "build-vtk.sh: VTK in $vtk_dir, Python modules in $python_dir"

cmake -S "$nns" -B "$prefix-nnsvolume" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DNNSVOLUME_BUILD_PARAVIEW_PLUGIN=OFF \
  -DVTK_DIR="$vtk_dir" \
  -DNNSVOLUME_TEST_PYTHONPATH="$python_dir" \
  -DNNSVOLUME_TEST_LIBRARY_PATH="$lib_dir"
LD_LIBRARY_PATH="$lib_dir" cmake --build "$prefix-nnsvolume" -j "$jobs"

cd "$prefix-nnsvolume"
status=0
echo "build-vtk.sh: the tests under Xvfb"
LD_LIBRARY_PATH="$lib_dir" sh "$here/Module/with-xvfb.sh" ctest -j "$jobs" --output-on-failure \
  > ctest.log 2>&1 || status=1
tail -n 5 ctest.log
echo "build-vtk.sh: the tests with no X server (OSMesa)"
env -u DISPLAY LD_LIBRARY_PATH="$lib_dir" VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow \
  ctest -j "$jobs" --output-on-failure > ctest-osmesa.log 2>&1 || status=1
tail -n 5 ctest-osmesa.log
exit $status
