#!/bin/sh
# test-paraview.sh [BUILD_DIR] [-- extra ctest args]
#
# Configures (ParaView mode, -DBUILD_PARAVIEW_PLUGIN=ON), builds with one job and runs the ParaView-mode
# tests (ctest -R ebr.paraview) of the ErrorBoundedRemesh plugin. BUILD_DIR defaults to build-pv in the
# repository root. Needs: paraview paraview-dev python3-paraview libeigen3-dev ninja-build xvfb, and
# for find_package(ParaView) on Debian 12 also libopenmpi-dev libdouble-conversion-dev.
# Environment: JOBS (default 1) for the build; CTEST_ARGS extra ctest arguments.
# Exit code: that of the failing step (configure, build or ctest).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build-pv"}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
jobs=${JOBS:-1}

cmake -S "$here" -B "$build" -G Ninja -DBUILD_PARAVIEW_PLUGIN=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"
cd "$build"
# shellcheck disable=SC2086
ctest -R '^ebr\.paraview\.' --output-on-failure --no-tests=error ${CTEST_ARGS:-} "$@"
