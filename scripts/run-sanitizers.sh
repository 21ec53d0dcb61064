#!/bin/sh
# run-sanitizers.sh [BUILD_DIR]
#
# Builds the VTK-mode tree with -DEBR_SANITIZE=ON (g++ with -fsanitize=address,undefined
# -fno-sanitize-recover=undefined: AddressSanitizer with LeakSanitizer, and UBSan, both stopping at
# the first report) in BUILD_DIR (default ./build-asan), then runs the whole VTK-mode ctest suite in
# it: core, filter, CLI, fuzz-corpus replay, Python and packaging tests. What is instrumented: every
# file of this project (library, Python module, ebremesh, tests). VTK and Python are not.
# Not run here:
#  - the soak test (label "soak"): it measures the heap with mallinfo2, which does not see
#    AddressSanitizer's allocator; LeakSanitizer checks the same code paths for leaks here;
#  - the ParaView-mode tests (scripts/test-paraview.sh): pvpython, pvbatch and the Qt GUI would need
#    the runtime preloaded into ParaView's own processes, whose leaks and MPI/Qt start-up are not ours;
#    the plugin compiles the same module sources that run instrumented here.
# Python tests load the instrumented module into /usr/bin/python3 with the ASan runtime preloaded and
# LeakSanitizer off in that process only (Testing/Python/CMakeLists.txt says why).
# Exit code: non-zero if the build or any test fails; a sanitizer report fails its test.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build-asan"}

"$here/scripts/setup.sh" "$build" -DEBR_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo

# Runtime options, for every instrumented process the tests start:
#  detect_leaks=1             LeakSanitizer on (the default on x86_64 Linux, said explicitly);
#  halt_on_error=1            (ASan and UBSan) the first report ends the process with an error;
#  detect_stack_use_after_return=1, check_initialization_order=1, strict_init_order=1: checks that
#                             are off by default;
#  print_stacktrace=1         UBSan reports with a stack;
#  suppressions               scripts/sanitizers/lsan.supp, each entry explained there.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/scripts/sanitizers/lsan.supp:print_suppressions=1"
cd "$build"
# -j 1 as in run-tests.sh. Tests run up to some twenty times slower instrumented: the tree scales the
# TIMEOUT of every test by ten (Testing/CMakeLists.txt), and --timeout covers tests without one.
ctest --output-on-failure --no-tests=error -LE soak -j 1 --timeout 3000
