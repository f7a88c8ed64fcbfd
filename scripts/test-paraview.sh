#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView lane: the DetailMapping plugin (ParaView/) built against Debian's ParaView 5.11
# and the VTK 9.2 inside it, in a build folder of its own ($DETAILMAPPING_PARAVIEW_BUILD_DIR,
# default build-paraview/; the VTK 9.1 lane's build/ is not touched), then its tests (the
# plugin's proxies, the pvpython examples of Examples/ParaView as regression image tests)
# under one virtual X server. ParaView's Python comes from the private root scripts/setup.sh
# unpacks python3-paraview into (scripts/paraview-env.sh), since installing it would remove
# Debian's VTK.
#   scripts/test-paraview.sh [--no-setup] [ctest arguments...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_PARAVIEW_BUILD_DIR:-$root/build-paraview}"

if [ "${1:-}" = "--no-setup" ]; then
  shift
else
  "$root/scripts/setup.sh"
fi
# shellcheck source=paraview-env.sh
source "$root/scripts/paraview-env.sh"
args=(-S "$root/ParaView" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  "-DParaView_DIR=$ParaView_DIR")
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
args+=("${ccache_args[@]}")
cmake "${args[@]}" >/dev/null
cmake --build "$build"
"$root/scripts/with-xvfb.sh" ctest --test-dir "$build" --output-on-failure -j2 "$@"
