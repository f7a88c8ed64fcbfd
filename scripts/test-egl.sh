#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The EGL lane: DetailMapping built against the EGL VTK that scripts/build-egl-vtk.sh makes,
# and its C++ tests and C++ examples run with no X server at all (DISPLAY unset). It proves
# the window system first (the render window must be a vtkEGLRenderWindow; the OpenGL vendor,
# version and renderer strings are printed), and writes the technique gallery, rendered
# through EGL by the TechniqueGallery example, to $build/technique-gallery-egl.png. Python
# wrapping is off: that VTK has none. Extra arguments go to ctest.
# Another headless VTK instead (the user's own EGL or OSMesa build): set
# DETAILMAPPING_EGL_VTK_DIR to its lib/cmake/vtk-9.x folder, and DETAILMAPPING_RENDER_WINDOW
# to the class it must render through (vtkOSOpenGLRenderWindow for OSMesa).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
prefix="${DETAILMAPPING_EGL_PREFIX:-$HOME/.cache/detailmapping/egl}"
build="${DETAILMAPPING_EGL_BUILD_DIR:-$root/build-egl}"
vtk_dir="${DETAILMAPPING_EGL_VTK_DIR:-$prefix/vtk/lib/cmake/vtk-9.1}"
window="${DETAILMAPPING_RENDER_WINDOW:-vtkEGLRenderWindow}"

"$root/scripts/setup.sh"
[ -n "${DETAILMAPPING_EGL_VTK_DIR:-}" ] || "$root/scripts/build-egl-vtk.sh"
args=(-S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDETAILMAPPING_WRAP_PYTHON=OFF
  "-DVTK_DIR=$vtk_dir" "-DDETAILMAPPING_EXPECTED_RENDER_WINDOW=$window")
command -v ccache >/dev/null 2>&1 &&
  args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake "${args[@]}" >/dev/null
cmake --build "$build"
"$root/scripts/build-examples.sh" "$build"

export LD_LIBRARY_PATH="$prefix/vtk/lib:$prefix/glew/lib:$prefix/glew/lib64${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
unset DISPLAY
echo "EGL lane: the window system"
"$build/bin/DetailMappingCxxTests" TestRenderWindowSystem -WINDOW "$window"
status=0
ctest --test-dir "$build" --output-on-failure -j2 "$@" || status=1
ctest --test-dir "$build/examples" --output-on-failure -j2 "$@" || status=1
gallery="$build/technique-gallery-egl.png"
"$build/examples/TechniqueGallery" "$root/Testing/Data" --output "$gallery" || status=1
echo "EGL lane: the technique gallery, rendered through EGL: $gallery"
exit "$status"
