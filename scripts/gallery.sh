#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The main job: sets up what is missing, builds, and renders the gallery of what
# DetailMapping can render, on the built-in procedural data (Testing/Data), to PNG files
# in gallery/ (or $DETAILMAPPING_GALLERY_DIR). Headless: it provides its own Xvfb
# (scripts/with-xvfb.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DETAILMAPPING_BUILD_DIR:-$root/build}"
out="${DETAILMAPPING_GALLERY_DIR:-$root/gallery}"
data="$root/Testing/Data"

"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null

# The examples, built against the build tree's package as a downstream project.
examples_args=(-S "$root/Examples" -B "$build/examples-gallery" -G Ninja -DCMAKE_BUILD_TYPE=Release
  "-DDetailMapping_DIR=$build/lib/cmake/DetailMapping")
[ -n "${VTK_DIR:-}" ] && examples_args+=("-DVTK_DIR=$VTK_DIR")
# shellcheck source=ccache-env.sh
source "$root/scripts/ccache-env.sh"
examples_args+=("${ccache_args[@]}")
cmake "${examples_args[@]}" >/dev/null
cmake --build "$build/examples-gallery" >/dev/null

mkdir -p "$out"
export PYTHONPATH="$build/lib/python3/dist-packages:$root/Examples/Python${PYTHONPATH:+:$PYTHONPATH}"
bin="$build/examples-gallery"
py="/usr/bin/python3 $root/Examples/Python"
pictures=(
  "technique-gallery.png|$bin/TechniqueGallery $data --output"
  "technique-gallery-python.png|$py/TechniqueGallery.py $data --output"
  "detail-viewer-pom.png|$bin/DetailViewer $data --output"
  "detail-viewer-relief-shadows.png|$bin/DetailViewer $data --keys 7++s --output"
  "bake-pipeline.png|$py/BakePipeline.py --maps $out/bake-pipeline --output"
  "displaced-sphere.png|$py/DisplacedSphere.py --screenshot"
  "tangent-frames.png|$py/TangentFramesGlyphs.py --output"
  "textured-plane.png|$bin/TexturedPlane $data/bricks-albedo.png --output"
)
for entry in "${pictures[@]}"; do
  name="${entry%%|*}"
  command="${entry#*|}"
  # shellcheck disable=SC2086 # the command line is split on purpose
  "$root/scripts/with-xvfb.sh" $command "$out/$name"
  echo "gallery: $out/$name"
done
echo "The gallery is in $out"
