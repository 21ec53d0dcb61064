#!/bin/sh
# run-fuzz.sh [SECONDS] [BUILD_DIR]
#
# Builds the libFuzzer target of the VTK-free core (Testing/Fuzz, -DEBR_BUILD_FUZZER=ON, clang with
# -fsanitize=fuzzer,address,undefined; no VTK) and fuzzes it for SECONDS (default 180), starting from
# the seed corpus (Testing/Fuzz/corpus) and the reproducers of fixed crashes (Testing/Fuzz/regressions).
# New inputs go to BUILD_DIR/corpus (default BUILD_DIR: ./build-fuzz), so the repository stays as it
# is; a crash, leak or timeout leaves its input in BUILD_DIR/artifacts/ and fails the script.
# Reproduce one with: BUILD_DIR/bin/ebr_fuzz_remesh FILE (EBR_FUZZ_VERBOSE=1 prints the case).
# Environment: JOBS (default 2) for the build; FUZZ_ARGS extra libFuzzer arguments.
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

mkdir -p "$build/corpus" "$build/artifacts"
rm -f "$build"/artifacts/crash-* "$build"/artifacts/leak-* "$build"/artifacts/timeout-* \
  "$build"/artifacts/oom-* "$build"/artifacts/slow-unit-*
echo "run-fuzz: fuzzing for $seconds s"
status=0
# -timeout=600: a hang detector, not a speed limit. Some tiny inputs legitimately take half a minute
# in a Release build and several under the sanitizers (docs/FUZZING.md, "Slow inputs"); they are
# written as slow-unit-* (more than 10 s) and listed below, but do not fail the run.
# shellcheck disable=SC2086
"$build/bin/ebr_fuzz_remesh" -max_total_time="$seconds" -timeout=600 -report_slow_units=10 \
  -rss_limit_mb=4096 -max_len=400 -print_final_stats=1 -artifact_prefix="$build/artifacts/" ${FUZZ_ARGS:-} \
  "$build/corpus" "$here/Testing/Fuzz/corpus" "$here/Testing/Fuzz/regressions" \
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
echo "run-fuzz: no crash in $seconds s (corpus: $(find "$build/corpus" -type f | wc -l) inputs in $build/corpus)"
