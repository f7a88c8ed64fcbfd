#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The sanitizer and fuzz lane, on Debian's VTK 9.1 with clang: Core, Filters and IO (no
# Rendering, no Python, no detailmap) built with AddressSanitizer, UndefinedBehaviorSanitizer
# (every report fatal) and libFuzzer's coverage; LeakSanitizer on, with the suppressions of
# scripts/sanitize-leaks.supp (OpenImageIO's, each with its reason).
#  1. every test that needs no OpenGL: the C++ unit tests of DetailMappingCoreTests and the
#     replay of the committed fuzz corpus (Testing/Data/fuzz/<target>/);
#  2. each fuzz target (Testing/Fuzz) for $DETAILMAPPING_FUZZ_SECONDS seconds (default 60,
#     as scripts/test.sh runs it; 0 skips this step), starting from the corpus; any crash,
#     hang (10 s an input), leak or sanitizer report fails the lane, and the input is left
#     in <build>/fuzz-artifacts/.
#   scripts/test-fuzz.sh [ctest arguments...]
# New inputs the fuzzers find go to <build>/fuzz-corpus/<target>/, not into the committed
# corpus. Run a target longer by hand: <build>/bin/<target> -max_total_time=600 <dir>...
# The build goes to $DETAILMAPPING_FUZZ_BUILD_DIR (default: build-fuzz/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${DETAILMAPPING_FUZZ_SECONDS:-60}"
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
flags+=" -fno-omit-frame-pointer -g"

# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
configure_and_build "$root" "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
  "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DDETAILMAPPING_LIBFUZZER=ON -DDETAILMAPPING_WRAP_PYTHON=OFF \
  -DDETAILMAPPING_BUILD_BENCHMARKS=OFF \
  -DVTK_MODULE_ENABLE_DetailMapping_Rendering=NO -DVTK_MODULE_ENABLE_DetailMapping_Scene=NO

# The full malloc stacks let the suppressions name the library a leak comes from, in the
# tests and in the fuzz runs alike (with the fast unwinder, OpenImageIO's leak shows only
# operator new and std::string, and the fuzz runs reported it as a finding).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_odr_violation=0:fast_unwind_on_malloc=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitize-leaks.supp:print_suppressions=0"
status=0
ctest --test-dir "$build" --output-on-failure -j2 -L unit "$@" || status=1

artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
targets=(FuzzImageToNormalMap FuzzMeshToWarp FuzzBaker)
[ "$seconds" != 0 ] || targets=()
for target in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$target"
  mkdir -p "$corpus"
  echo "Fuzzing $target for $seconds s"
  if ! "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
    "$corpus" "$root/Testing/Data/fuzz/$target" >"$build/$target.log" 2>&1; then
    echo "$target failed; the input is in $artifacts:"
    tail -n 40 "$build/$target.log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$target.log" || true
done
exit "$status"
