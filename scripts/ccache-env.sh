# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Sourced by the build scripts: when ccache is installed, compiles go through one cache
# outside the clone (~/.cache/ccache), with paths taken relative to the clone's root, so that
# fresh clones anywhere reuse it. Sets ccache_args, the CMake options that turn it on.
ccache_args=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
  ccache_args=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# Configures the build folder $2 from the source folder $1 with the CMake options after them,
# through ccache when there is one and with $VTK_DIR when it is set, then builds it.
configure_and_build() {
  local source="$1" build="$2"
  shift 2
  local options=(-S "$source" -B "$build" -G Ninja "$@" "${ccache_args[@]}")
  [ -n "${VTK_DIR:-}" ] && options+=("-DVTK_DIR=$VTK_DIR")
  cmake "${options[@]}" >/dev/null
  cmake --build "$build"
}
