#!/bin/sh
# run-tests.sh: set up and build both kinds of tree, then run the whole test suite with ctest:
# VTK mode (core, filter, CLI, Python, install, examples) in ./build and ParaView mode (plugin,
# pvpython, pvbatch, rendering, GUI playback) in ./build-pv. The soak test (label "soak",
# scripts/run-soak.sh) is left out: it runs for minutes and measures memory, not correctness.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
status=0
(cd "$here/build" && ctest --output-on-failure --no-tests=error -LE soak -j 1) || status=1
JOBS=${JOBS:-2} "$here/scripts/test-paraview.sh" "$here/build-pv" || status=1
if [ "$status" -ne 0 ]; then
  echo "run-tests: FAILED" >&2
fi
exit $status
