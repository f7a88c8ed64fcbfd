#!/usr/bin/env bash
# The EGL lane: DetailMapping built against the EGL VTK that scripts/build-egl-vtk.sh makes,
# and its C++ tests run with no X server at all (DISPLAY unset). Python wrapping is off: that
# VTK has none. Extra arguments go to ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
prefix="${DETAILMAPPING_EGL_PREFIX:-$HOME/.cache/detailmapping/egl}"
build="${DETAILMAPPING_EGL_BUILD_DIR:-$root/build-egl}"

"$root/scripts/setup.sh"
"$root/scripts/build-egl-vtk.sh"
args=(-S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDETAILMAPPING_WRAP_PYTHON=OFF
  "-DVTK_DIR=$prefix/vtk/lib/cmake/vtk-9.1")
command -v ccache >/dev/null 2>&1 &&
  args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake "${args[@]}" >/dev/null
cmake --build "$build"
export LD_LIBRARY_PATH="$prefix/vtk/lib:$prefix/glew/lib:$prefix/glew/lib64${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
env -u DISPLAY ctest --test-dir "$build" --output-on-failure -j2 "$@"
