#!/bin/sh
# run-fuzz.sh [SECONDS] [BUILD_DIR]
#
# Builds the libFuzzer target of the VTK-free core (Testing/Fuzz, -DEBR_BUILD_FUZZER=ON, clang with
# -fsanitize=fuzzer,address,undefined; no VTK) and fuzzes it for SECONDS (default 180), starting from
# the seed corpus (Testing/Fuzz/corpus) and the reproducers of fixed crashes (Testing/Fuzz/regressions).
# New inputs go to BUILD_DIR/corpus (default BUILD_DIR: ./build-fuzz), so the repository stays as it
# is; a crash, leak or timeout leaves its input in BUILD_DIR/artifacts/ and fails the script.
# Reproduce one with: BUILD_DIR/bin/ebr_fuzz_remesh FILE (EBR_FUZZ_VERBOSE=1 prints the case).
# Environment: JOBS (default 2) for the build; FUZZ_ARGS extra libFuzzer arguments; FUZZ_RUNS a
# number of executions to stop after (SECONDS is then only a cap), starting from an emptied
# BUILD_DIR/corpus-runs instead of BUILD_DIR/corpus. With a fixed seed (-seed=N in FUZZ_ARGS) that
# run is reproducible: libFuzzer's choices depend on the seed and on what each execution covers,
# not on the clock, so a failure that CI's run finds, the same command finds on any machine with the
# same clang (.ci/run does this).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-180}
build=${2:-"$here/build-fuzz"}

sh "$here/scripts/setup.sh" --tools --packages-only
mkdir -p "$build"
cmake -S "$here" -B "$build" -G Ninja -DEBR_BUILD_FUZZER=ON -DBUILD_TESTING=OFF \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "${JOBS:-2}"

corpus="$build/corpus"
if [ -n "${FUZZ_RUNS:-}" ]; then
  corpus="$build/corpus-runs"
  rm -rf "$corpus"
fi
mkdir -p "$corpus" "$build/artifacts"
rm -f "$build"/artifacts/crash-* "$build"/artifacts/leak-* "$build"/artifacts/timeout-* \
  "$build"/artifacts/oom-* "$build"/artifacts/slow-unit-*
# The reproducible run: the seed inputs in a fixed order (as -seed_inputs, sorted by name: libFuzzer
# sorts its initial corpus by size only, so the order of a directory listing, which differs between
# file systems, would decide among inputs of equal size), no corpus reloading, an empty corpus.
runs=""
set -- "$corpus" "$here/Testing/Fuzz/corpus" "$here/Testing/Fuzz/regressions"
if [ -n "${FUZZ_RUNS:-}" ]; then
  find "$here/Testing/Fuzz/corpus" "$here/Testing/Fuzz/regressions" -type f | LC_ALL=C sort | paste -sd, - \
    > "$build/seed-inputs.txt"
  runs="-runs=$FUZZ_RUNS -reload=0 -seed_inputs=@$build/seed-inputs.txt"
  set -- "$corpus"
  echo "run-fuzz: fuzzing for $FUZZ_RUNS executions (at most $seconds s)"
else
  echo "run-fuzz: fuzzing for $seconds s"
fi
status=0
# -timeout=600: a hang detector, not a speed limit. Some tiny inputs legitimately take half a minute
# in a Release build and several under the sanitizers (docs/FUZZING.md, "Slow inputs"); they are
# written as slow-unit-* (more than 10 s) and listed below, but do not fail the run.
# shellcheck disable=SC2086
"$build/bin/ebr_fuzz_remesh" -max_total_time="$seconds" -timeout=600 -report_slow_units=10 \
  -rss_limit_mb=4096 -max_len=400 -print_final_stats=1 -artifact_prefix="$build/artifacts/" $runs ${FUZZ_ARGS:-} \
  "$@" \
  > "$build/fuzz.log" 2>&1 || status=$?
grep -E "^#[0-9]+ +(INITED|DONE)|^stat::|ERROR|FAILED|SUMMARY|Test unit written" "$build/fuzz.log" || true
if [ "$status" -ne 0 ]; then
  tail -n 60 "$build/fuzz.log"
  echo "run-fuzz: FAILED (libFuzzer exit code $status); inputs in $build/artifacts/:" >&2
  ls -l "$build/artifacts/" >&2
  exit 1
fi
for f in "$build"/artifacts/slow-unit-*; do
  [ -e "$f" ] && echo "run-fuzz: slow input (not a failure): $f"
done
echo "run-fuzz: no crash in $(grep -E '^stat::number_of_executed_units' "$build/fuzz.log" | awk '{print $2}') executions (corpus: $(find "$corpus" -type f | wc -l) inputs in $corpus)"
