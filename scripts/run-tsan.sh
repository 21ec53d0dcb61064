#!/bin/sh
# run-tsan.sh [BUILD_DIR]
#
# ThreadSanitizer on the VTK-free core, where the threads are (Options::threads: an operator's
# bounds run as tasks on helper threads). Compiles, with g++ -fsanitize=thread, the core's unit
# tests (TestCoreRemesh runs every case with the automatic thread count, 2 on a 2-core machine, and
# ThreadsDoNotChangeTheResult with 1, 2, 3) and the fuzz-corpus replay (whose cases take 1 or 2
# threads, and whose second runs take the other number), in BUILD_DIR (default ./build-tsan), then
# runs them. A data race or another TSan report fails the script (halt_on_error). No VTK: the
# filter's locator adapter is called under the core's mutex; TestCoreRemesh checks that with a
# query that fails on overlapping calls and answers trianglesNear() as the adapter does (the path
# where the core reads the candidates after releasing the lock).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build-tsan"}

sh "$here/scripts/setup.sh" --packages-only
mkdir -p "$build"
flags="-std=c++17 -O1 -g -ffp-contract=off -fsanitize=thread -I$here/Filters/Core -I/usr/include/eigen3 -pthread"
echo "run-tsan: compiling in $build"
# the core's sources once (every file of Filters/Core), two at a time, then the three programs
mkdir -p "$build/core"
# shellcheck disable=SC2086
ls "$here"/Filters/Core/*.cxx | xargs -P 2 -I{} sh -c 'g++ '"$flags"' -c "{}" -o "'"$build"'/core/$(basename "{}" .cxx).o"'
core=$(echo "$build"/core/*.o)
# shellcheck disable=SC2086
g++ $flags $core "$here/Testing/Cxx/TestCoreRemesh.cxx" -o "$build/TestCoreRemesh"
# shellcheck disable=SC2086
g++ $flags $core "$here/Testing/Cxx/TestCoreParts.cxx" -o "$build/TestCoreParts"
# shellcheck disable=SC2086
g++ $flags $core "$here/Testing/Fuzz/FuzzRemesh.cxx" "$here/Testing/Fuzz/ReplayMain.cxx" \
  -o "$build/ebr_fuzz_replay"

export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
"$build/TestCoreRemesh"
"$build/TestCoreParts"
"$build/ebr_fuzz_replay" "$here/Testing/Fuzz/corpus" "$here/Testing/Fuzz/regressions"
echo "run-tsan: no report"
