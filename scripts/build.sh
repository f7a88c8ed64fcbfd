#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Configures and builds DetailMapping in $DETAILMAPPING_BUILD_DIR (default: build/).
# Another VTK: VTK_DIR=/path/to/lib/cmake/vtk-9.x scripts/build.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"

# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
configure_and_build "$root" "$build" -DCMAKE_BUILD_TYPE=Release
