# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Normal-map baking in ParaView: from a dense, displaced mesh to a decimated one, then the
baked tangent-space normal map shown as an image.

    Sphere -> Texture Map to Sphere -> Warp By Height Map                   (high poly)
           -> Seam Preserving Decimation -> Tangent Frames                  (low poly)
    Normal Map Baker (LowPoly, HighPoly) -> Calculator (0.5 n + 0.5) -> image view

The baker casts rays from the low-poly surface along its normals onto the high-poly one
and stores the high-poly normals in the low-poly's MikkTSpace frames, the frames every
tool that decodes tangent-space maps uses. The map is shown as colours, encoded as a normal
map file stores it: flat regions are (0.5, 0.5, 1), light blue. Save it with
File > Save Data (a Detail Mapping image: EXR keeps the float normals).

    pvpython BakeNormalMap.py [--plugin DetailMappingParaView.so] [--height-map FILE]
        [--triangles 2000] [--resolution 256] [--screenshot out.png]
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (paraview.simple style)

from ParaViewExample import (DATA, argument_parser, finish, load_plugin, look_from,
                             render_view, textured_sphere)


def main(argv=None):
    parser = argument_parser(__doc__.split("\n")[0])
    parser.add_argument("--height-map", default=os.path.join(DATA, "bricks-height.png"),
                        help="any image OpenImageIO reads (default: the bricks' heights)")
    parser.add_argument("--triangles", type=int, default=2000, help="the low-poly's triangles")
    parser.add_argument("--resolution", type=int, default=256,
                        help="the map's height in texels (its width is twice that)")
    args = parser.parse_args(argv)
    load_plugin(args, globals())

    textured = textured_sphere(256)
    high = WarpByHeightMap(Input=textured, HeightMapFileName=args.height_map,
                           HeightScale=0.02, MidLevel=0.5, Interpolation="Cubic")
    low = TangentFrames(Input=SeamPreservingDecimation(Input=high,
                                                       TargetNumberOfTriangles=args.triangles))
    baker = NormalMapBaker(LowPoly=low, HighPoly=high, MaxRayDistance=0.05, SamplesPerTexel=2,
                           Resolution=[2 * args.resolution, args.resolution])
    encoded = Calculator(Input=baker, ResultArrayName="EncodedNormals",
                         Function="0.5 * Normals + 0.5 * (iHat + jHat + kHat)")

    view = render_view(args.size)
    display = Show(encoded, view)
    display.SetRepresentationType("Slice")
    ColorBy(display, ("POINTS", "EncodedNormals"))
    display.MapScalars = 0
    view.InteractionMode = "2D"
    look_from(view, [0.0, 0.0, 1.0], view_up=[0.0, 1.0, 0.0])
    return finish(view, args)


if __name__ == "__main__":
    sys.exit(main())
