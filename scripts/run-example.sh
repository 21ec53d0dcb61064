#!/bin/sh
# run-example.sh: set up and build, then remesh the shipped example mesh and print the summary.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
mkdir -p "$here/build/example"
"$here/build/bin/ebremesh" "$here/Testing/Data/spot.ply" "$here/build/example/spot_remeshed.vtp" \
  --min-angle 30 --max-error 0.2 --stats "$here/build/example/spot_remeshed.json"
echo "output: $here/build/example/spot_remeshed.vtp (summary in spot_remeshed.json)"
