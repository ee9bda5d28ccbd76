#!/bin/sh
# Unpack Debian 12's plain VTK 9.1 (libvtk9.1, libvtk9-dev, python3-vtk9, vtk9, libvtk9.1-qt)
# into a private prefix, for the plain-VTK configuration of `make test`.  These packages
# cannot be installed beside python3-paraview (they conflict), so they are fetched with
# `apt-get download` and unpacked with `dpkg -x`, never installed.
#
#   sh Module/setup-vtk91.sh PREFIX
set -eu
prefix=$1
[ -f "$prefix/.unpacked" ] && exit 0
mkdir -p "$prefix/debs"
cd "$prefix/debs"
packages="libvtk9.1 libvtk9-dev python3-vtk9 vtk9 libvtk9.1-qt"
# apt-get download needs the package lists; refresh them once if it fails.
# shellcheck disable=SC2086
if ! apt-get download $packages >/dev/null 2>&1; then
  apt-get update >/dev/null
  # shellcheck disable=SC2086
  apt-get download $packages
fi
for deb in ./*.deb; do
  dpkg -x "$deb" "$prefix"
done
touch "$prefix/.unpacked"
echo "VTK 9.1 unpacked into $prefix"
