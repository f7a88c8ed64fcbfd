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

# Installed without their recommendations:
# - ParaView 5.11 (its own VTK 9.2, MPI) for the plugin lane, scripts/test-paraview.sh:
#   paraview-dev recommends python3-paraview, which conflicts with python3-vtk9 (both ship
#   vtkmodules), and apt would remove Debian's VTK to install it;
# - Blender 3.4 (Cycles, headless with `blender -b`), the independent baker of
#   Testing/Python/TestBlenderBake.py and BenchNormalMapBaker's anchor (its recommendations
#   are desktop extras).
lean_packages=(paraview paraview-dev mpi-default-bin blender)

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
missing=()
for package in "${packages[@]}"; do
  installed "$package" || missing+=("$package")
done
missing_lean=()
for package in "${lean_packages[@]}"; do
  installed "$package" || missing_lean+=("$package")
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if ((${#missing[@]} + ${#missing_lean[@]})); then
  echo "setup: installing ${missing[*]} ${missing_lean[*]}"
  $sudo apt-get update -qq
  export DEBIAN_FRONTEND=noninteractive
  ((${#missing[@]} == 0)) || $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
  ((${#missing_lean[@]} == 0)) ||
    $sudo apt-get install -y -qq --no-install-recommends "${missing_lean[@]}" >/dev/null
fi

# Node packages the tests use (reference implementations, test meshes).
if [ -f "$root/Testing/node/package.json" ] &&
  ! (cd "$root/Testing/node" && npm ls --depth=0 >/dev/null 2>&1); then
  echo "setup: installing node packages in Testing/node"
  (cd "$root/Testing/node" && npm install --no-audit --no-fund --loglevel=error >/dev/null)
fi

# python3-paraview (pvpython, ParaView's Python modules and its wrapping hierarchy files) is
# unpacked, never installed, into a private root outside the clone (scripts/paraview-env.sh
# names it), next to links to every file of the installed paraview and paraview-dev:
# ParaView's CMake package, found in that root, checks that each file it imports exists
# relative to it, its Python modules included; pvpython and pvbatch, started through that
# root, find ParaView's Python modules there rather than Debian's VTK 9.1 ones in
# /usr/lib/python3/dist-packages.
# shellcheck source=paraview-env.sh
source "$root/scripts/paraview-env.sh"
paraview_version="$(dpkg-query -W -f='${Version}' paraview)"
if [ "$(cat "$DETAILMAPPING_PARAVIEW_ROOT/.version" 2>/dev/null)" != "$paraview_version" ]; then
  echo "setup: unpacking python3-paraview $paraview_version into $DETAILMAPPING_PARAVIEW_ROOT"
  download="$(mktemp -d)"
  chmod a+rwx "$download" # apt's _apt user downloads into it
  (cd "$download" && apt-get download -qq "python3-paraview=$paraview_version" 2>/dev/null) || {
    $sudo apt-get update -qq
    (cd "$download" && apt-get download -qq "python3-paraview=$paraview_version")
  }
  rm -rf "$DETAILMAPPING_PARAVIEW_ROOT"
  mkdir -p "$DETAILMAPPING_PARAVIEW_ROOT"
  dpkg-deb -x "$download"/python3-paraview_*.deb "$DETAILMAPPING_PARAVIEW_ROOT"
  rm -rf "$download"
  dpkg-query -L paraview paraview-dev | while read -r path; do
    # Files and links only: the listing also has folders and a blank line between packages.
    if [ -f "$path" ] || [ -L "$path" ]; then printf '%s\0' "$path"; fi
  done | xargs -0 cp -s --parents -t "$DETAILMAPPING_PARAVIEW_ROOT"
  echo "$paraview_version" >"$DETAILMAPPING_PARAVIEW_ROOT/.version"
fi
exit 0
