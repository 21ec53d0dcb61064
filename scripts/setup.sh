#!/bin/sh
# setup.sh [--tools] [--packages-only] [BUILD_DIR [CMAKE_ARG...]]
#
# Installs what is missing (Debian 12, as root), then configures and builds the VTK-mode tree
# (library, Python package, ebremesh, tests). BUILD_DIR defaults to ./build; CMAKE_ARGs are appended
# to the configure line (so -DCMAKE_BUILD_TYPE=... given there wins over the default Release).
#   --tools          also install the tool packages of the sanitizer and fuzzer steps (clang and its
#                    compiler runtimes: libFuzzer, ASan, UBSan); see scripts/run-sanitizers.sh and
#                    scripts/run-fuzz.sh.
#   --packages-only  install the packages and stop (no configure, no build).
# The Debian packages are listed here and only here.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)

PACKAGES="cmake ninja-build g++ libeigen3-dev paraview paraview-dev python3-paraview \
libopenmpi-dev libdouble-conversion-dev xvfb python3-matplotlib"
# Only the fuzzer step needs these: clang (14, /usr/bin/clang++) and libclang-rt-14-dev, clang's
# runtimes (libclang_rt.fuzzer, .asan, .ubsan_standalone); clang only recommends the latter, and
# recommendations are not installed. The sanitizer build uses g++, whose ASan and UBSan runtimes
# (libasan8, libubsan1) come with g++ itself.
TOOLS_PACKAGES="clang libclang-rt-14-dev"

want="$PACKAGES"
packages_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --tools) want="$want $TOOLS_PACKAGES"; shift ;;
    --packages-only) packages_only=1; shift ;;
    *) break ;;
  esac
done
build=${1:-"$here/build"}
[ $# -gt 0 ] && shift

missing=""
for p in $want; do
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
[ "$packages_only" -eq 1 ] && exit 0

mkdir -p "$build"
log="$build/configure.log"
cmake -S "$here" -B "$build" -G Ninja \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release "$@" > "$log" 2>&1 \
  || { cat "$log"; exit 1; }
cmake --build "$build" -j "${JOBS:-2}"
