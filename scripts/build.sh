#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Configures and builds DetailMapping in $DETAILMAPPING_BUILD_DIR (default: build/).
# Another VTK: VTK_DIR=/path/to/lib/cmake/vtk-9.x scripts/build.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"

args=(-S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release)
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
args+=("${ccache_args[@]}")
[ -n "${VTK_DIR:-}" ] && args+=("-DVTK_DIR=$VTK_DIR")
cmake "${args[@]}" >/dev/null
cmake --build "$build"
