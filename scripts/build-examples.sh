#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs the DetailMapping build in $1 into a fresh prefix ($1/install) and builds Examples/
# against that install, as a downstream project would, in $1/examples. The project's Testing/
# folder is passed in, so each example is also a regression image test there. Extra
# arguments go to the examples' cmake.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$1"
shift
prefix="$build/install"

rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
args=(-S "$root/Examples" -B "$build/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release
  "-DDetailMapping_DIR=$prefix/lib/cmake/DetailMapping" "-DDETAILMAPPING_TESTING_DIR=$root/Testing")
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
args+=("${ccache_args[@]}")
cmake "${args[@]}" "$@" >/dev/null
cmake --build "$build/examples"
