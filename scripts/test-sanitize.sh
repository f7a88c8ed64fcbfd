#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The unit and image tests (C++ and the detailmap tool's) on Debian's VTK 9.1, built with
# AddressSanitizer and UndefinedBehaviorSanitizer; any UBSan report is fatal
# (-fno-sanitize-recover=undefined). Leaks are checked except those named, each with its
# reason, in scripts/sanitize-leaks.supp. Lane 5 of scripts/test.sh; its cold build is a
# full rebuild of the module set (22 minutes on 2 cores; a few with a warm ccache).
#   scripts/test-sanitize.sh [ctest arguments...]
# The build goes to $DETAILMAPPING_SANITIZE_BUILD_DIR (default: build-sanitize/). The Python
# tests are left out: /usr/bin/python3 would need libasan preloaded, and the unit tests
# cover the same filters.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"

# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
configure_and_build "$root" "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
  "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DDETAILMAPPING_WRAP_PYTHON=OFF -DDETAILMAPPING_BUILD_BENCHMARKS=OFF

# Mesa's DRI driver stays loaded for the whole run: preloaded into every process (harmless
# in ctest and Xvfb), with ASan told not to insist on coming first. Otherwise Mesa unloads it
# when the last GL context goes, and LeakSanitizer reports the 2 x 56 bytes the driver still
# holds in its globals as leaks "from an unknown module" in every test that opens a render
# window. Evidence that they are the driver's, not ours: a 15-line program with nothing of
# DetailMapping (a vtkRenderer in an offscreen vtkRenderWindow, one Render()) built with
# -fsanitize=address gives the same two 56-byte reports under Xvfb (gcc's and clang's ASan
# alike), and none with the driver preloaded. No suppression hides them: with the driver
# mapped, LeakSanitizer finds the blocks reachable.
dri="$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1)"
[ -n "$dri" ] && export LD_PRELOAD="$dri"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_odr_violation=0:verify_asan_link_order=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitize-leaks.supp:print_suppressions=0"
status=0
# The tests that open no OpenGL context with full malloc stacks, which let the suppressions
# name the library a leak comes from (with the fast unwinder, OpenImageIO's leak shows only
# operator new and std::string), as in scripts/test-fuzz.sh; the tests that render (label
# "rendering") with the fast unwinder: the slow one deadlocks in llvmpipe's JIT (LLVM
# registers its code's unwind tables from under libgcc's unwinder lock, and its allocation
# there unwinds again).
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" ctest --test-dir "$build" \
  --output-on-failure -j2 -L "unit|image" -LE "python|node|rendering" "$@" || status=1
"$root/scripts/with-xvfb.sh" ctest --test-dir "$build" --output-on-failure -j2 \
  -L rendering -LE "python|node" "$@" || status=1
exit "$status"
