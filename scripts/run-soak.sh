#!/bin/sh
# run-soak.sh [BUILD_DIR] [ITERATIONS]
#
# The soak test (not part of the default run): builds the VTK-mode tree in BUILD_DIR (default ./build)
# and runs the tests labelled "soak": Testing/Soak/TestSoak remeshes Testing/Data/sphere_uv.vtp
# ITERATIONS times (default 60; two filter runs each: a kept filter re-executed and a new one) in one
# process and fails if the heap in use or the resident set grows after a warm-up of 10 iterations
# (limits: 16 KiB of heap, 2 MiB of RSS), or grows in most iterations. The numbers are printed.
# The filters run on one thread (TestSoak.cxx says why).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
if [ $# -ge 2 ]; then
  "$here/scripts/setup.sh" "$build" "-DEBR_SOAK_ITERATIONS=$2"
else
  "$here/scripts/setup.sh" "$build"
fi
cd "$build"
ctest -L soak -V --no-tests=error
