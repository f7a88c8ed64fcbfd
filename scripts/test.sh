#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Sets up what is missing, builds, installs into a fresh prefix and builds Examples/ against
# that install as a downstream project would (scripts/build-examples.sh), and runs every test
# (main build and examples) headless under Xvfb; then the EGL lane: the C++ tests and the C++
# examples again against an EGL build of VTK, with no X server (scripts/test-egl.sh; its VTK
# is built once, about 26 minutes, then cached). Extra arguments go to ctest (-L unit, say).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"

"$root/scripts/setup.sh"
"$root/scripts/build.sh"

examples_args=()
[ -n "${VTK_DIR:-}" ] && examples_args+=("-DVTK_DIR=$VTK_DIR")
"$root/scripts/build-examples.sh" "$build" "${examples_args[@]}"

# Debian's VTK renders through GLX: give it a virtual X server with Mesa's llvmpipe. A test
# that fails runs once more: once in about ten full runs here, a test's connection to Xvfb
# failed at start-up ("bad X server connection") and VTK aborted; a real failure fails twice.
xvfb-run -a -s "-screen 0 1280x1024x24" \
  bash -c 'ctest --test-dir "$1" --output-on-failure -j2 --repeat until-pass:2 "${@:3}"; a=$?;
           ctest --test-dir "$2" --output-on-failure -j2 --repeat until-pass:2 "${@:3}"; b=$?;
           exit $((a || b))' _ "$build" "$build/examples" "$@"

# The EGL lane.
"$root/scripts/test-egl.sh" "$@"
