#!/usr/bin/env bash
# Sets up what is missing, builds, installs into a fresh temporary prefix, builds Examples/
# against that install as a downstream project would, and runs every test (main build and
# examples) headless under Xvfb; then the EGL lane: the C++ tests again against an EGL build
# of VTK, with no X server (scripts/test-egl.sh; its VTK is built once, about 26 minutes,
# then cached). Extra arguments go to ctest (for example: -L unit).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"

"$root/scripts/setup.sh"
"$root/scripts/build.sh"

prefix="$(mktemp -d /tmp/detailmapping-install.XXXXXX)"
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
examples_args=(-S "$root/Examples" -B "$build/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release
  "-DDetailMapping_DIR=$prefix/lib/cmake/DetailMapping"
  "-DDETAILMAPPING_TESTING_DIR=$root/Testing")
[ -n "${VTK_DIR:-}" ] && examples_args+=("-DVTK_DIR=$VTK_DIR")
command -v ccache >/dev/null 2>&1 && examples_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
rm -f "$build/examples/CMakeCache.txt" # the install prefix is new every run
cmake "${examples_args[@]}" >/dev/null
cmake --build "$build/examples"

# Debian's VTK renders through GLX: give it a virtual X server with Mesa's llvmpipe.
xvfb-run -a -s "-screen 0 1280x1024x24" \
  bash -c 'ctest --test-dir "$1" --output-on-failure -j2 "${@:3}"; a=$?;
           ctest --test-dir "$2" --output-on-failure -j2 "${@:3}"; b=$?;
           exit $((a || b))' _ "$build" "$build/examples" "$@"

# The EGL lane.
"$root/scripts/test-egl.sh" "$@"
