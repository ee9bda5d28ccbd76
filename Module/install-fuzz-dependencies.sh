#!/bin/sh
# Install, with apt-get, what `make test-fuzz` needs beyond install-dependencies.sh: Debian
# 12's Clang 14 and its compiler-rt runtimes.  libFuzzer (libclang_rt.fuzzer*.a), the Clang
# ASan/UBSan runtimes and <fuzzer/FuzzedDataProvider.h> are in libclang-rt-14-dev, which
# clang-14 only recommends, so it is named here.
set -eu

packages="clang-14 libclang-rt-14-dev"

missing=""
for package in $packages; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing="$missing $package"
done

if [ -z "$missing" ]; then
  exit 0
fi

echo "make test-fuzz needs these Debian packages:$missing"
if [ "$(id -u)" -ne 0 ]; then
  echo "Run as root, or install them first: sudo apt-get install$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update
# shellcheck disable=SC2086
apt-get install -y --no-install-recommends $missing
