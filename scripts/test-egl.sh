#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The current-VTK lane: DetailMapping built against VTK 9.7 (scripts/build-vtk.sh builds it
# once into a cache outside the clone), installed, Examples/ built against the install, and
# every C++ and Python test and example run headless through EGL, with DISPLAY unset and no
# X server at all. It proves the window system first (TestRenderWindowSystem: the render
# window must be a vtkEGLRenderWindow; the OpenGL vendor, version and renderer strings are
# printed), and writes the technique gallery, rendered through EGL by the TechniqueGallery
# example, to $build/technique-gallery-egl.png.
#   scripts/test-egl.sh [--no-setup] [ctest arguments...]
# Another VTK instead (the user's own EGL or OSMesa build): set DETAILMAPPING_EGL_VTK_DIR to
# its lib/cmake/vtk-9.x folder, DETAILMAPPING_RENDER_WINDOW to the class it must render
# through (vtkOSOpenGLRenderWindow for OSMesa), and DETAILMAPPING_WRAP_PYTHON=OFF if it has
# no Python wrapping.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
vtk_prefix="${DETAILMAPPING_VTK_PREFIX:-$HOME/.cache/detailmapping/vtk-9.7}"
build="${DETAILMAPPING_EGL_BUILD_DIR:-$root/build-egl}"
vtk_dir="${DETAILMAPPING_EGL_VTK_DIR:-$vtk_prefix/lib/cmake/vtk-9.7}"
window="${DETAILMAPPING_RENDER_WINDOW:-vtkEGLRenderWindow}"
python="${DETAILMAPPING_WRAP_PYTHON:-ON}"

if [ "${1:-}" = "--no-setup" ]; then
  shift
else
  "$root/scripts/setup.sh"
fi
[ -n "${DETAILMAPPING_EGL_VTK_DIR:-}" ] || "$root/scripts/build-vtk.sh"
args=(-S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "-DVTK_DIR=$vtk_dir"
  "-DDETAILMAPPING_WRAP_PYTHON=$python" "-DDETAILMAPPING_EXPECTED_RENDER_WINDOW=$window")
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
args+=("${ccache_args[@]}")
cmake "${args[@]}" >/dev/null
cmake --build "$build"
"$root/scripts/build-examples.sh" "$build" "-DVTK_DIR=$vtk_dir"

vtk_lib="$(cd "$vtk_dir/../.." && pwd)"
export LD_LIBRARY_PATH="$vtk_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
unset DISPLAY
echo "EGL lane ($vtk_dir): the window system"
"$build/bin/DetailMappingCxxTests" TestRenderWindowSystem -WINDOW "$window"
status=0
ctest --test-dir "$build" --output-on-failure -j2 "$@" || status=1
ctest --test-dir "$build/examples" --output-on-failure -j2 "$@" || status=1
gallery="$build/technique-gallery-egl.png"
"$build/examples/TechniqueGallery" "$root/Testing/Data" --output "$gallery" || status=1
echo "EGL lane: the technique gallery, rendered through EGL: $gallery"
exit "$status"
