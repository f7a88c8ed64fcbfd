#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The unit and image tests (C++ and the detailmap tool's) on Debian's VTK 9.1, built with
# AddressSanitizer and UndefinedBehaviorSanitizer; any UBSan report is fatal
# (-fno-sanitize-recover=undefined). Leaks are checked except those named, each with its
# reason, in scripts/sanitize-leaks.supp. Not part of scripts/test.sh (yet): a cold build is
# a full rebuild of the module set.
#   scripts/test-sanitize.sh [ctest arguments...]
# The build goes to $DETAILMAPPING_SANITIZE_BUILD_DIR (default: build-sanitize/). The Python
# tests are left out: /usr/bin/python3 would need libasan preloaded, and the unit tests
# cover the same filters.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"

args=(-S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
  "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
  -DDETAILMAPPING_WRAP_PYTHON=OFF -DDETAILMAPPING_BUILD_BENCHMARKS=OFF)
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
args+=("${ccache_args[@]}")
[ -n "${VTK_DIR:-}" ] && args+=("-DVTK_DIR=$VTK_DIR")
cmake "${args[@]}" >/dev/null
cmake --build "$build"

# fast_unwind_on_malloc=0: with the fast unwinder, LSan reports 2 x 56 bytes from an unloaded
# module (the GL driver) in every test that opens a render window; with full unwinding it
# finds them reachable.
export ASAN_OPTIONS="detect_leaks=1:fast_unwind_on_malloc=0:halt_on_error=1:detect_odr_violation=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitize-leaks.supp:print_suppressions=0"
"$root/scripts/with-xvfb.sh" ctest --test-dir "$build" --output-on-failure -j2 \
  -L "unit|image" -LE "python|node" "$@"
