#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs whatever DetailMapping needs and this machine lacks: Debian packages through
# apt-get and node packages through npm. Safe to run any number of times; prints nothing
# when everything is already there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(
  cmake ninja-build g++ ccache pkg-config git
  libvtk9-dev python3-vtk9             # VTK 9.1 (X/GLX build) and its Python wrapping
  libopenimageio-dev openimageio-tools # texture I/O; oiiotool writes independent test images
  libopencv-core-dev                   # OpenImageIO's CMake config names /usr/include/opencv4
  libglm-dev                           # CPU-side vector math
  libembree-dev                        # the baker's ray casts
  libmeshoptimizer-dev                 # simplification that keeps UV seams
  libegl-dev libegl-mesa0 libgl1-mesa-dri xvfb xauth  # headless OpenGL (Mesa llvmpipe)
  clang libclang-rt-14-dev             # scripts/test-fuzz.sh: ASan, UBSan and libFuzzer
  python3-dev libgl-dev libx11-dev libxcursor-dev       # what scripts/build-vtk.sh builds VTK 9.7 with
)
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# Node packages the tests use (reference implementations, test meshes).
if [ -f "$root/Testing/node/package.json" ] &&
  ! (cd "$root/Testing/node" && npm ls --depth=0 >/dev/null 2>&1); then
  echo "setup: installing node packages in Testing/node"
  (cd "$root/Testing/node" && npm install --no-audit --no-fund --loglevel=error >/dev/null)
fi
exit 0
