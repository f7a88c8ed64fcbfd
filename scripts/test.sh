#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Every test, on the lanes:
#  1. Debian's VTK 9.1 (X only): builds, installs into a fresh prefix, builds Examples/
#     against that install as a downstream project would (scripts/build-examples.sh), and
#     runs every test of the build and of the examples under one virtual X server
#     (scripts/with-xvfb.sh);
#  2. the sanitizer and fuzz lane (scripts/test-fuzz.sh): Core, Filters and IO built with
#     clang, ASan, UBSan (fatal) and LeakSanitizer; every test that needs no OpenGL, the
#     replay of the fuzz corpus, and each fuzz target for 60 s. --no-fuzz-lane skips it.
#  3. with --with-egl-lane: VTK 9.7 headless through EGL, with no X server at all
#     (scripts/test-egl.sh; its VTK is built once by scripts/build-vtk.sh, 40-50 minutes on
#     2 cores, then cached outside the clone). Not yet part of the default run: that VTK
#     has not yet been built to the end on this project's machines (see README).
#   scripts/test.sh [--no-setup] [--no-fuzz-lane] [--with-egl-lane] [ctest arguments...]
# First it installs what the machine lacks (scripts/setup.sh: apt-get and npm, as root or
# with sudo); --no-setup skips that on a machine that is already set up. Other arguments go
# to ctest (-L unit, say).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"

setup=1
fuzz=1
egl=0
while [ $# -gt 0 ]; do
  case "$1" in
    --no-setup) setup=0 ;;
    --no-fuzz-lane) fuzz=0 ;;
    --with-egl-lane) egl=1 ;;
    *) break ;;
  esac
  shift
done
[ "$setup" = 0 ] || "$root/scripts/setup.sh"

echo "Lane 1: Debian's VTK 9.1 under Xvfb"
"$root/scripts/build.sh"
examples_args=()
[ -n "${VTK_DIR:-}" ] && examples_args+=("-DVTK_DIR=$VTK_DIR")
"$root/scripts/build-examples.sh" "$build" "${examples_args[@]}"
status=0
"$root/scripts/with-xvfb.sh" bash -c \
  'ctest --test-dir "$1" --output-on-failure -j2 "${@:3}"; a=$?;
   ctest --test-dir "$2" --output-on-failure -j2 "${@:3}"; b=$?;
   exit $((a || b))' _ "$build" "$build/examples" "$@" || status=1

if [ "$fuzz" = 1 ]; then
  echo "Lane 2: ASan, UBSan and the fuzzers (clang, no Rendering)"
  "$root/scripts/test-fuzz.sh" "$@" || status=1
else
  echo "Lane 2 (sanitizers and fuzzers) not run: --no-fuzz-lane"
fi

if [ "$egl" = 1 ]; then
  echo "Lane 3: VTK 9.7 through EGL, no X server"
  "$root/scripts/test-egl.sh" --no-setup "$@" || status=1
else
  echo "Lane 3 (VTK 9.7 through EGL) not run: scripts/test.sh --with-egl-lane runs it"
fi
exit "$status"
