#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Builds the EGL lane's VTK: Debian's own VTK 9.1 and GLEW 2.2 source packages, rebuilt for
# EGL (no X), into $DETAILMAPPING_EGL_PREFIX (default ~/.cache/detailmapping/egl). Debian's
# VTK is GLX-only and Debian's GLEW has no EGL entry points, so both are rebuilt.
# The result is cached, keyed by the two source versions, the compiler and the build options
# (the key is in $prefix/vtk/.detailmapping-egl-key): a run with the same key does nothing,
# a changed key rebuilds. The first build takes about 26 minutes on 2 cores; compiles go
# through ccache. The build's output goes to $prefix/build.log; if it fails, its tail is
# printed and the script fails.
# Afterwards: VTK_DIR=$prefix/vtk/lib/cmake/vtk-9.1, run with DISPLAY unset.
set -euo pipefail
prefix="${DETAILMAPPING_EGL_PREFIX:-$HOME/.cache/detailmapping/egl}"
work="$prefix/src"
stamp="$prefix/vtk/.detailmapping-egl-key"
log="$prefix/build.log"
jobs="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
# Source packages: a deb-src entry for the suites this machine installs from.
if ! grep -rqs "^[^#]*deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
  $sudo tee /etc/apt/sources.list.d/detailmapping-deb-src.sources >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  $sudo apt-get update -qq
fi

# The newest version of source package $1 that apt knows.
source_version() {
  apt-cache showsrc --only-source "$1" 2>/dev/null | awk '/^Version:/ {print $2}' | sort -V | tail -1
}
vtk_version="$(source_version vtk9)"
glew_version="$(source_version glew)"
if [ -z "$vtk_version" ] || [ -z "$glew_version" ]; then
  echo "build-egl-vtk: apt knows no source package vtk9 or glew (a deb-src entry is needed)" >&2
  exit 1
fi

launcher=()
command -v ccache >/dev/null 2>&1 &&
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
glew_args=(-G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_INSTALL_PREFIX=$prefix/glew" -DGLEW_EGL=ON
  -DOpenGL_GL_PREFERENCE=GLVND -DBUILD_UTILS=OFF)
# VTK: external libraries from Debian, the bundled-only ones kept internal, just the
# modules DetailMapping and its tests use, EGL instead of X, no Python.
vtk_args=(-G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_INSTALL_PREFIX=$prefix/vtk"
  -DBUILD_TESTING=OFF -DVTK_WRAP_PYTHON=OFF -DVTK_OPENGL_HAS_EGL=ON -DVTK_USE_X=OFF
  -DVTK_USE_EXTERNAL=ON)
for m in cgns cli11 diy2 exodusII exprtk fmt h5part ioss kissfft libharu loguru pegtl pugixml verdict xdmf2 zfp; do
  vtk_args+=("-DVTK_MODULE_USE_EXTERNAL_VTK_$m=OFF")
done
for g in Imaging MPI Qt Rendering StandAlone Views Web; do
  vtk_args+=("-DVTK_GROUP_ENABLE_$g=DONT_WANT")
done
for m in RenderingOpenGL2 FiltersModeling FiltersGeneral FiltersSources FiltersTexture IOImage IOPLY \
  IOXML IOGeometry IOLegacy TestingRendering InteractionStyle RenderingUI RenderingFreeType \
  RenderingAnnotation ImagingGeneral; do
  vtk_args+=("-DVTK_MODULE_ENABLE_VTK_$m=YES")
done
options_hash="$(printf '%s\n' "${glew_args[@]}" "${vtk_args[@]}" | sha256sum | cut -c1-16)"
key="vtk9 $vtk_version; glew $glew_version; $(c++ --version | head -1); options $options_hash"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$key" ]; then
  exit 0
fi
echo "build-egl-vtk: building the EGL VTK ($key) into $prefix; about 26 minutes on 2 cores" \
  "the first time; log: $log"

deps=(dpkg-dev libegl-dev libgl-dev libgles-dev zlib1g-dev libpng-dev libjpeg-dev libtiff-dev
  libexpat1-dev libfreetype-dev liblz4-dev liblzma-dev libdouble-conversion-dev libeigen3-dev
  libutfcpp-dev libjsoncpp-dev libxml2-dev libglew-dev)
missing=()
for package in "${deps[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
((${#missing[@]})) && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null

mkdir -p "$work"
: >"$log"
# The trap runs inside the redirections to the log: it reports on the saved stderr (fd 3).
exec 3>&2
failed() {
  echo "build-egl-vtk: FAILED; the last lines of $log:" >&3
  tail -n 60 "$log" >&3
}
trap failed ERR

# Source package $1 at version $2, unpacked in $work/$1-<upstream version>; an older
# version's folders and its build folder $3 are removed first. Prints the folder.
fetch() {
  local name="$1" version="$2" build="$3" upstream
  upstream="${version#*:}"
  upstream="${upstream%-*}"
  if [ ! -f "$work/${name}_${version#*:}.dsc" ]; then
    rm -rf "$work/$name"-[0-9]* "$work/${name}"_* "$build"
    (cd "$work" && apt-get source -qq "$name=$version") >>"$log" 2>&1
  fi
  echo "$work/$name-$upstream"
}
glew_build="$work/build-glew"
vtk_build="$work/build-vtk"
glew_src="$(fetch glew "$glew_version" "$glew_build")"
vtk_src="$(fetch vtk9 "$vtk_version" "$vtk_build")"

# GLEW with EGL entry points (seconds).
{
  cmake -S "$glew_src/build/cmake" -B "$glew_build" "${glew_args[@]}" "${launcher[@]}"
  cmake --build "$glew_build" -j "$jobs"
  cmake --install "$glew_build"
} >>"$log" 2>&1

glew_library="$(find "$prefix/glew" -name 'libGLEW.so' | head -1)"
{
  cmake -S "$vtk_src" -B "$vtk_build" "${vtk_args[@]}" "${launcher[@]}" \
    "-DGLEW_INCLUDE_DIR=$prefix/glew/include" "-DGLEW_LIBRARY=$glew_library"
  cmake --build "$vtk_build" -j "$jobs"
  cmake --install "$vtk_build"
} >>"$log" 2>&1
echo "$key" >"$stamp"
echo "build-egl-vtk: done; VTK_DIR=$prefix/vtk/lib/cmake/vtk-9.1"
