#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Every test, on the lanes:
#  1. Debian's VTK 9.1 (X only): builds, installs into a fresh prefix, builds Examples/
#     against that install as a downstream project would (scripts/build-examples.sh), and
#     runs every test of the build and of the examples under one virtual X server
#     (scripts/with-xvfb.sh);
#  2. VTK 9.7 headless through EGL, with no X server at all (scripts/test-egl.sh). Its VTK
#     is built once by scripts/build-vtk.sh and cached outside the clone; that build is
#     longer than CI allows on 2 cores, so lane 2 runs last and its VTK build stops after
#     what is left of DETAILMAPPING_TEST_MINUTES (default 75) since the start, at most
#     DETAILMAPPING_VTK_BUILD_MINUTES (default 40); the next run goes on where it stopped. Until it has finished, lane 2 is reported NOT RUN (loudly, and as a failure
#     with DETAILMAPPING_REQUIRE_EGL_LANE=1); --no-egl-lane skips it.
#  3. the sanitizer lane (scripts/test-fuzz.sh): Core, Filters and IO built with clang, ASan,
#     UBSan (fatal) and LeakSanitizer; every test that needs no OpenGL, the replay of the
#     committed fuzz corpus, and a bounded run of each fuzz target (a fixed seed and number
#     of executions, about a minute each, the same on every run: CI's result does not
#     depend on luck). --no-fuzz-lane skips it.
#  4. the ParaView lane (scripts/test-paraview.sh): the DetailMappingParaView plugin built
#     against Debian's ParaView 5.11 (VTK 9.2 inside), its proxies test and the pvpython
#     examples of Examples/ParaView as regression image tests. --no-paraview-lane skips it.
#  5. the sanitized rendering lane (scripts/test-sanitize.sh): the whole module set on
#     Debian's VTK 9.1 built with gcc's ASan and UBSan (fatal), LeakSanitizer on, and the
#     unit and image tests, those that render included. --no-sanitize-lane skips it.
#   scripts/test.sh [--no-setup] [--no-egl-lane] [--no-fuzz-lane] [--no-paraview-lane]
#                   [--no-sanitize-lane] [ctest arguments...]
# First it installs what the machine lacks (scripts/setup.sh: apt-get and npm, as root or
# with sudo); --no-setup skips that on a machine that is already set up. Other arguments go
# to ctest (-L unit, say).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"

setup=1
egl=1
fuzz=1
paraview=1
sanitize=1
while [ $# -gt 0 ]; do
  case "$1" in
    --no-setup) setup=0 ;;
    --no-egl-lane) egl=0 ;;
    --no-fuzz-lane) fuzz=0 ;;
    --no-paraview-lane) paraview=0 ;;
    --no-sanitize-lane) sanitize=0 ;;
    --with-egl-lane) egl=1 ;; # the default since lane 2 joined; kept for older commands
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
lane1_status="$status"

lane3="not run (--no-fuzz-lane)"
if [ "$fuzz" = 1 ]; then
  echo "Lane 3: ASan, UBSan and the fuzz corpus (clang, no Rendering)"
  lane3="passed"
  "$root/scripts/test-fuzz.sh" "$@" || {
    lane3="FAILED"
    status=1
  }
fi
lane4="not run (--no-paraview-lane)"
if [ "$paraview" = 1 ]; then
  echo "Lane 4: the ParaView 5.11 plugin and pvpython examples"
  lane4="passed"
  "$root/scripts/test-paraview.sh" --no-setup "$@" || {
    lane4="FAILED"
    status=1
  }
fi
lane5="not run (--no-sanitize-lane)"
if [ "$sanitize" = 1 ]; then
  echo "Lane 5: ASan and UBSan, unit and image tests (gcc, VTK 9.1, Xvfb)"
  lane5="passed"
  "$root/scripts/test-sanitize.sh" "$@" || {
    lane5="FAILED"
    status=1
  }
fi
lane2="not run (--no-egl-lane)"
if [ "$egl" = 1 ]; then
  echo "Lane 2: VTK 9.7 through EGL, no X server"
  egl_status=0
  # Its VTK build gets what is left of DETAILMAPPING_TEST_MINUTES (default 75) after the
  # other lanes, at most DETAILMAPPING_VTK_BUILD_MINUTES (default 40), at least 1 minute.
  left=$(((${DETAILMAPPING_TEST_MINUTES:-75} * 60 - SECONDS) / 60))
  minutes="${DETAILMAPPING_VTK_BUILD_MINUTES:-40}"
  [ "$minutes" = 0 ] || [ "$left" -ge "$minutes" ] || minutes=$((left > 1 ? left : 1))
  DETAILMAPPING_VTK_BUILD_MINUTES="$minutes" \
    "$root/scripts/test-egl.sh" --no-setup "$@" || egl_status=$?
  case "$egl_status" in
    0) lane2="passed" ;;
    75)
      lane2="NOT RUN: its VTK 9.7 is not built yet: no source, or the build is unfinished (see above); run scripts/test.sh again to go on with it"
      [ "${DETAILMAPPING_REQUIRE_EGL_LANE:-0}" = 1 ] && status=1
      ;;
    *)
      lane2="FAILED"
      status=1
      ;;
  esac
fi
lane1="passed"
[ "$lane1_status" = 0 ] || lane1="FAILED"
echo "Lane 1 (VTK 9.1, Xvfb): $lane1"
echo "Lane 2 (VTK 9.7, EGL): $lane2"
echo "Lane 3 (sanitizers, fuzz corpus): $lane3"
echo "Lane 4 (ParaView 5.11 plugin): $lane4"
echo "Lane 5 (ASan and UBSan, rendering): $lane5"
exit "$status"
