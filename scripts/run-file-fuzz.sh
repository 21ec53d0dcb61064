#!/bin/sh
# run-file-fuzz.sh [SECONDS] [BUILD_DIR]
#
# Builds the libFuzzer target of ebremesh's file reading (Testing/Fuzz/FuzzFiles.cxx: the first byte
# of an input picks the format, .vtp .vtk .ply .stl .obj, the rest is the file, read by the tool's
# own readSurface() and, where small, remeshed by the filter) in a VTK-mode tree built with clang
# (-DEBR_BUILD_FILE_FUZZER=ON; the target and the tool's reading under -fsanitize=fuzzer,address,
# undefined, VTK's readers as Debian built them), and fuzzes it for SECONDS (default 180) from the
# seed files (Testing/Fuzz/files) and the reproducers of fixed crashes (Testing/Fuzz/file-regressions).
# New inputs go to BUILD_DIR/corpus (default BUILD_DIR: ./build-file-fuzz); a crash or timeout
# leaves its input in BUILD_DIR/artifacts/ and fails the script (leaks are not looked for: see below). Reproduce one with
# BUILD_DIR/bin/ebr_fuzz_files FILE (EBR_FUZZ_VERBOSE=1 shows the tool's messages).
# Environment: EBREMESH_READ_IN_PROCESS=1 runs VTK's readers in the fuzzed process (their crashes
# become findings: what the checks still miss; by default they run in a child process and a crash
# there is a refusal, as for users); JOBS (default 2) for the build; FUZZ_ARGS extra libFuzzer arguments; FUZZ_RUNS a
# number of executions to stop after, from an emptied BUILD_DIR/corpus-runs and the seed files in a
# fixed order: with a fixed seed (-seed=N in FUZZ_ARGS) that run is reproducible (.ci/run does this).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-180}
build=${2:-"$here/build-file-fuzz"}

sh "$here/scripts/setup.sh" --tools --packages-only
mkdir -p "$build"
cmake -S "$here" -B "$build" -G Ninja -DEBR_BUILD_FILE_FUZZER=ON -DEBR_WRAP_PYTHON=OFF \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "${JOBS:-2}" --target ebr_fuzz_files

corpus="$build/corpus"
runs=""
if [ -n "${FUZZ_RUNS:-}" ]; then
  corpus="$build/corpus-runs"
  rm -rf "$corpus"
fi
mkdir -p "$corpus" "$build/artifacts"
rm -f "$build"/artifacts/crash-* "$build"/artifacts/leak-* "$build"/artifacts/timeout-* \
  "$build"/artifacts/oom-* "$build"/artifacts/slow-unit-*
set -- "$corpus" "$here/Testing/Fuzz/files" "$here/Testing/Fuzz/file-regressions"
if [ -n "${FUZZ_RUNS:-}" ]; then
  find "$here/Testing/Fuzz/files" "$here/Testing/Fuzz/file-regressions" -type f ! -name '.*' | LC_ALL=C sort \
    | paste -sd, - > "$build/seed-inputs.txt"
  runs="-runs=$FUZZ_RUNS -reload=0 -seed_inputs=@$build/seed-inputs.txt"
  set -- "$corpus"
  echo "run-file-fuzz: fuzzing for $FUZZ_RUNS executions (at most $seconds s)"
else
  echo "run-file-fuzz: fuzzing for $seconds s"
fi
status=0
# (leaks are VTK's to keep: its readers' static tables, and what its XML reader loses on some broken
# .vtp files, which the check at exit reported after 840k in-process executions; -detect_leaks=0
# for each input and detect_leaks=0 at exit. The project's own leaks are the sanitizer suite's.)
# shellcheck disable=SC2086
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" "$build/bin/ebr_fuzz_files" -max_total_time="$seconds" -timeout=120 -rss_limit_mb=4096 -max_len=8192 \
  -detect_leaks=0 -print_final_stats=1 -artifact_prefix="$build/artifacts/" $runs ${FUZZ_ARGS:-} "$@" \
  > "$build/fuzz.log" 2>&1 || status=$?
grep -E "^#[0-9]+ +(INITED|DONE)|^stat::|ERROR|FAILED|SUMMARY|Test unit written" "$build/fuzz.log" || true
if [ "$status" -ne 0 ]; then
  tail -n 60 "$build/fuzz.log"
  echo "run-file-fuzz: FAILED (libFuzzer exit code $status); inputs in $build/artifacts/:" >&2
  ls -l "$build/artifacts/" >&2
  exit 1
fi
echo "run-file-fuzz: no crash in $(grep -E '^stat::number_of_executed_units' "$build/fuzz.log" | awk '{print $2}') executions (corpus: $(find "$corpus" -type f | wc -l) inputs in $corpus)"
