#!/usr/bin/env bash
# Builds the EGL lane's VTK: Debian's own VTK 9.1 and GLEW 2.2 sources, rebuilt for EGL
# (no X), into $DETAILMAPPING_EGL_PREFIX (default ~/.cache/detailmapping/egl). Debian's VTK
# is GLX-only and Debian's GLEW has no EGL entry points, so both are rebuilt. Compiles go
# through ccache, so a rebuild after the first (about 26 minutes on 2 cores) is quick.
# Safe to run again: a finished build is kept (its stamp file says so).
# Afterwards: VTK_DIR=$prefix/vtk/lib/cmake/vtk-9.1, run with DISPLAY unset.
set -euo pipefail
prefix="${DETAILMAPPING_EGL_PREFIX:-$HOME/.cache/detailmapping/egl}"
work="$prefix/src"
stamp="$prefix/vtk/.detailmapping-egl-built"
jobs="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
[ -f "$stamp" ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
# Source packages: a deb-src entry for the suites this machine installs from.
if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
  $sudo tee /etc/apt/sources.list.d/detailmapping-deb-src.sources >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  $sudo apt-get update -qq
fi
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
cd "$work"
[ -d glew-2.2.0 ] || apt-get source -qq glew >/dev/null
vtk_src="$(find . -maxdepth 1 -type d -name 'vtk9-*' | head -1)"
if [ -z "$vtk_src" ]; then
  apt-get source -qq vtk9 >/dev/null
  vtk_src="$(find . -maxdepth 1 -type d -name 'vtk9-*' | head -1)"
fi
launcher=()
command -v ccache >/dev/null 2>&1 &&
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# GLEW with EGL entry points (seconds).
cmake -S glew-2.2.0/build/cmake -B build-glew -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix/glew" -DGLEW_EGL=ON -DOpenGL_GL_PREFERENCE=GLVND \
  -DBUILD_UTILS=OFF "${launcher[@]}" >/dev/null
cmake --build build-glew -j "$jobs" >/dev/null
cmake --install build-glew >/dev/null

# VTK: external libraries from Debian, the bundled-only ones kept internal, just the
# modules DetailMapping and its tests use, EGL instead of X, no Python.
args=(-S "$vtk_src" -B build-vtk -G Ninja -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_INSTALL_PREFIX=$prefix/vtk" -DBUILD_TESTING=OFF -DVTK_WRAP_PYTHON=OFF
  -DVTK_OPENGL_HAS_EGL=ON -DVTK_USE_X=OFF -DVTK_USE_EXTERNAL=ON
  "-DGLEW_INCLUDE_DIR=$prefix/glew/include" "-DGLEW_LIBRARY=$(find "$prefix/glew" -name 'libGLEW.so' | head -1)")
for m in cgns cli11 diy2 exodusII exprtk fmt h5part ioss kissfft libharu loguru pegtl pugixml verdict xdmf2 zfp; do
  args+=("-DVTK_MODULE_USE_EXTERNAL_VTK_$m=OFF")
done
for g in Imaging MPI Qt Rendering StandAlone Views Web; do
  args+=("-DVTK_GROUP_ENABLE_$g=DONT_WANT")
done
for m in RenderingOpenGL2 FiltersModeling FiltersGeneral FiltersSources FiltersTexture IOImage IOPLY \
  IOXML IOGeometry IOLegacy TestingRendering InteractionStyle RenderingUI RenderingFreeType \
  RenderingAnnotation ImagingGeneral; do
  args+=("-DVTK_MODULE_ENABLE_VTK_$m=YES")
done
cmake "${args[@]}" "${launcher[@]}" >/dev/null
cmake --build build-vtk -j "$jobs"
cmake --install build-vtk >/dev/null
touch "$stamp"
echo "EGL VTK: VTK_DIR=$prefix/vtk/lib/cmake/vtk-9.1"
