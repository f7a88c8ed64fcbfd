#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the current-VTK lane's VTK once: the VTK 9.7.0 release source in
# ../shared/vtk/vtk-9.7.0.tar.xz (or $DETAILMAPPING_VTK_SOURCE), with X and EGL in one library
# (VTK >= 9.4 picks at run time and falls back to EGL when there is no DISPLAY), Python
# wrapping for /usr/bin/python3, vtkSMPTools on std::thread, and only the modules
# DetailMapping, its tests and examples use. The result goes to $DETAILMAPPING_VTK_PREFIX
# (default ~/.cache/detailmapping/vtk-9.7), keyed by the source's sha256, the compiler and
# the build options (the key is in $prefix/.detailmapping-vtk-key): a run with the same key
# does nothing, a changed key rebuilds. Compiles go through ccache (~/.cache/ccache). The
# first build takes about 2.5 to 3.5 hours on 2 cores (longer than CI's budget: see README.md,
# lane 2); its log is $prefix.log, and a failed build prints the log's tail and fails.
# DETAILMAPPING_VTK_BUILD_MINUTES=N stops the compile after N minutes (scripts/test.sh sets
# it so that a cold run stays within CI's time); the steps done so far are kept, the next
# run goes on from there, and the script exits 75 (EX_TEMPFAIL) saying how far it got.
# Afterwards: VTK_DIR=$prefix/lib/cmake/vtk-9.7, PYTHONPATH=$prefix/lib/python3/site-packages.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The source: $DETAILMAPPING_VTK_SOURCE, else the project's shared folder beside the clone
# (../shared/vtk), else /work/shared/vtk, where this project's machines keep it.
source_tar="${DETAILMAPPING_VTK_SOURCE:-}"
if [ -z "$source_tar" ]; then
  for candidate in "$root/../shared/vtk/vtk-9.7.0.tar.xz" /work/shared/vtk/vtk-9.7.0.tar.xz; do
    if [ -f "$candidate" ]; then
      source_tar="$candidate"
      break
    fi
  done
fi
prefix="${DETAILMAPPING_VTK_PREFIX:-$HOME/.cache/detailmapping/vtk-9.7}"
work="$prefix-build"
stamp="$prefix/.detailmapping-vtk-key"
log="$prefix.log"
jobs="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
minutes="${DETAILMAPPING_VTK_BUILD_MINUTES:-0}"
case "$minutes" in
  '' | *[!0-9]*)
    echo "build-vtk: DETAILMAPPING_VTK_BUILD_MINUTES must be a whole number of minutes" >&2
    exit 1
    ;;
esac

if [ ! -f "$source_tar" ]; then
  # Without the source the key cannot be checked: a VTK this script built before is used
  # as it is; with none, the lane cannot run (75, as for an unfinished build).
  if [ -f "$prefix/.detailmapping-vtk-key" ]; then
    echo "build-vtk: no VTK source found (set DETAILMAPPING_VTK_SOURCE); using the VTK" \
      "built before in $prefix ($(cat "$prefix/.detailmapping-vtk-key"))" >&2
    exit 0
  fi
  echo "build-vtk: no VTK 9.7 source at ${source_tar:-../shared/vtk/vtk-9.7.0.tar.xz or" \
    "/work/shared/vtk/vtk-9.7.0.tar.xz} (set DETAILMAPPING_VTK_SOURCE) and no VTK built" \
    "before in $prefix" >&2
  exit 75
fi

# The modules DetailMapping, its tests and examples use; VTK adds their dependencies.
modules=(RenderingOpenGL2 RenderingUI RenderingFreeType RenderingAnnotation InteractionStyle
  FiltersCore FiltersGeneral FiltersSources FiltersTexture FiltersModeling
  IOImage IOXML IOPLY IOGeometry IOLegacy IOImport ImagingGeneral TestingRendering)
vtk_args=(-G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_INSTALL_PREFIX=$prefix"
  -DBUILD_SHARED_LIBS=ON -DVTK_BUILD_TESTING=OFF -DVTK_BUILD_EXAMPLES=OFF
  -DVTK_ENABLE_REMOTE_MODULES=OFF -DVTK_VERSIONED_INSTALL=ON
  -DVTK_OPENGL_HAS_EGL=ON -DVTK_USE_X=ON -DVTK_USE_Wayland=OFF
  -DVTK_SMP_IMPLEMENTATION_TYPE=STDThread
  -DVTK_WRAP_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3
  -DVTK_MODULE_ENABLE_VTK_IOSQL=NO)
for g in Imaging MPI Qt Rendering StandAlone Views Web; do
  vtk_args+=("-DVTK_GROUP_ENABLE_$g=DONT_WANT")
done
for m in "${modules[@]}"; do
  vtk_args+=("-DVTK_MODULE_ENABLE_VTK_$m=YES")
done
source_hash="$(sha256sum "$source_tar" | cut -c1-16)"
options_hash="$(printf '%s\n' "${vtk_args[@]}" | sha256sum | cut -c1-16)"
key="vtk source $source_hash; $(c++ --version | head -1); options $options_hash"
# One build at a time: a second run waits for the first, then finds its result.
mkdir -p "$(dirname "$prefix")"
exec 9>"$prefix.lock"
flock 9
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$key" ]; then
  exit 0
fi
echo "build-vtk: building VTK 9.7 ($key) into $prefix; about 2.5 to 3.5 hours on 2 cores" \
  "the first time; log: $log"

# Its build dependencies (python3-dev, libx11-dev, ...) come from scripts/setup.sh.
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
# VTK compiles with precompiled headers; ccache reuses them only with this sloppiness.
export CCACHE_SLOPPINESS="pch_defines,time_macros,include_file_mtime,include_file_ctime"
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-8G}"

# A build of the same key that was stopped part-way (its key is in $work/key) goes on where
# it stopped; anything else starts afresh.
rm -rf "$prefix"
if [ ! -f "$work/key" ] || [ "$(cat "$work/key")" != "$key" ] || [ ! -f "$work/build/build.ninja" ]; then
  rm -rf "$work"
  mkdir -p "$work"
  : >"$log"
fi
exec 3>&2
failed() {
  echo "build-vtk: FAILED; the last lines of $log:" >&3
  tail -n 60 "$log" >&3
}
trap failed ERR
{
  if [ ! -f "$work/key" ]; then
    tar -xJf "$source_tar" -C "$work"
    src="$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'vtk-*' | head -1)"
    cmake -S "$src" -B "$work/build" "${vtk_args[@]}" "${ccache_args[@]}"
    echo "$key" >"$work/key"
  fi
} >>"$log" 2>&1
# ninja, not cmake --build, so that the time limit's SIGTERM reaches the process that stops
# its compiles cleanly and records the finished steps.
limit=()
[ "$minutes" = 0 ] || limit=(timeout --signal=TERM --kill-after=120 "${minutes}m")
built=0
"${limit[@]}" ninja -C "$work/build" -j "$jobs" >>"$log" 2>&1 || built=$?
if [ "$built" = 124 ]; then
  trap - ERR
  left="$(ninja -C "$work/build" -n 2>/dev/null | grep -c '^\[' || true)"
  echo "build-vtk: stopped at the $minutes-minute limit with $left build steps left; the" \
    "steps done are kept in $work and the next run goes on from there" >&2
  exit 75
fi
[ "$built" = 0 ] || false
cmake --install "$work/build" >>"$log" 2>&1
echo "$key" >"$stamp"
rm -rf "$work"
echo "build-vtk: done; VTK_DIR=$prefix/lib/cmake/vtk-9.7"
