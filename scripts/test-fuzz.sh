#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The sanitizer and fuzz lane, on Debian's VTK 9.1 with clang: Core, Filters and IO (no
# Rendering, no Python, no detailmap) built with AddressSanitizer, UndefinedBehaviorSanitizer
# (every report fatal) and libFuzzer's coverage; LeakSanitizer on, with the suppressions of
# scripts/sanitize-leaks.supp (OpenImageIO's, each with its reason).
#  1. every test that needs no OpenGL: the C++ unit tests of DetailMappingCoreTests and the
#     replay of the committed fuzz corpus (Testing/Data/fuzz/<target>/);
#  2. each fuzz target (Testing/Fuzz), starting from the committed corpus, for a bounded
#     run that is the same on every run and machine, so that CI cannot fail (or pass) by
#     luck: a crash it reports is found again by the same run. That takes
#      - libFuzzer's -seed=1 and a fixed number of executions a target (-runs, sized for
#        about 60 s each on 2 cores), no reloading of the corpus folder (-reload=0);
#      - no comparison-guided mutations (-use_cmp=0): their dictionary, which libFuzzer
#        takes from comparisons in every library (through the memcmp and strcmp
#        interceptors), differed between two runs under setarch -R;
#      - no address randomization (setarch -R): with it, the same inputs covered different
#        edges from one process to the next (the image corpus 759 to 788, one seed file up
#        to 3 more or less), which changes what the fuzzer keeps;
#      - no leak check between inputs (-detect_leaks=0): libFuzzer runs an input a second
#        time, to look for a leak, when its mallocs and frees do not match, and that shifted
#        FuzzBaker's executions by one from run to run. LeakSanitizer still checks at exit:
#        a leak still fails the lane, only without the input that leaked;
#      - VTK's SMP loops sequential inside the targets (Testing/Fuzz/FuzzCommon.h).
#     Two runs then print the same lines of progress (new inputs, coverage, features,
#     corpus, execution counts) and end with the same statistics.
#     Where setarch -R is not permitted, the bounded run is skipped, with a message.
#     DETAILMAPPING_FUZZ_SECONDS=<s> instead fuzzes each target for s seconds, with all of
#     libFuzzer's mutations (longer runs by hand, not repeatable; 0 skips this step).
#     Any crash, hang (10 s an input), leak or sanitizer report fails the lane, and the
#     input (but for a leak in the bounded run) is left in <build>/fuzz-artifacts/.
#   scripts/test-fuzz.sh [ctest arguments...]
# The bounded run's new inputs go to <build>/fuzz-bounded/<target>/ (emptied first), the
# timed run's to <build>/fuzz-corpus/<target>/ (kept), never into the committed corpus.
# Run a target longer by hand: <build>/bin/<target> -max_total_time=600 <dir>...
# The build goes to $DETAILMAPPING_FUZZ_BUILD_DIR (default: build-fuzz/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${DETAILMAPPING_FUZZ_SECONDS:-}"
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
# The bounded run's executions a target (about 60 s each on this project's 2-core machine).
declare -A runs=([FuzzImageToNormalMap]=2000 [FuzzMeshToWarp]=7500 [FuzzBaker]=7500)
targets=(FuzzImageToNormalMap FuzzMeshToWarp FuzzBaker)
[ "$seconds" != 0 ] || targets=()
fixed=(setarch "$(uname -m)" -R)
if [ -z "$seconds" ] && [ "${#targets[@]}" -gt 0 ] && ! "${fixed[@]}" true 2>/dev/null; then
  echo "NOT RUN: the bounded fuzz runs (setarch -R, no address randomization, is not" \
    "permitted here, and without it the runs are not repeatable)"
  targets=()
fi
for target in "${targets[@]}"; do
  if [ -z "$seconds" ]; then
    corpus="$build/fuzz-bounded/$target"
    rm -rf "$corpus"
    run=("${fixed[@]}")
    bound=(-seed=1 "-runs=${runs[$target]}" -reload=0 -use_cmp=0 -detect_leaks=0)
    echo "Fuzzing $target: ${runs[$target]} executions, seed 1"
  else
    corpus="$build/fuzz-corpus/$target"
    run=()
    bound=(-max_total_time="$seconds")
    echo "Fuzzing $target for $seconds s"
  fi
  mkdir -p "$corpus"
  start=$SECONDS
  if ! "${run[@]}" "$build/bin/$target" "${bound[@]}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
    "$corpus" "$root/Testing/Data/fuzz/$target" >"$build/$target.log" 2>&1; then
    echo "$target failed; the input is in $artifacts:"
    tail -n 40 "$build/$target.log"
    status=1
  fi
  grep -E "DONE|stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb" \
    "$build/$target.log" || true
  echo "$target: $((SECONDS - start)) s"
done
exit "$status"
