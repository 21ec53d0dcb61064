#!/bin/sh
# setup.sh [BUILD_DIR]: installs what is missing (Debian 12, as root), then configures and builds the
# VTK-mode tree (library, Python package, ebremesh, tests). BUILD_DIR defaults to ./build.
# The Debian packages are listed here and only here.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}

PACKAGES="cmake ninja-build g++ libeigen3-dev paraview paraview-dev python3-paraview \
libopenmpi-dev libdouble-conversion-dev xvfb python3-matplotlib"

missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing:$missing"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: run as root (or install these Debian packages yourself):$missing" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing > /dev/null
fi

mkdir -p "$build"
log="$build/configure.log"
cmake -S "$here" -B "$build" -G Ninja \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release > "$log" 2>&1 \
  || { cat "$log"; exit 1; }
cmake --build "$build" -j "${JOBS:-2}"
