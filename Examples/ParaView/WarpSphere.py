# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Warp By Height Map on a sphere, in ParaView: true geometric detail, silhouette included.

    Sphere -> Texture Map to Sphere -> Warp By Height Map (the height map from a file)

ParaView's sphere has no texture coordinates: Texture Map to Sphere gives it some (u around
the z axis, mirrored so the texture has no seam; v from pole to pole). Every point then moves
along its normal by HeightScale (h - MidLevel), and the normals are those of the displaced
surface. Displacement is only as fine as the mesh: about one point per texel across the
features that should show.

    pvpython WarpSphere.py [--plugin DetailMappingParaView.so] [--height-map FILE]
        [--height-scale 0.04] [--mid-level 0.5] [--resolution 256] [--screenshot out.png]
"""
import sys

from paraview.simple import *  # noqa: F401,F403  (paraview.simple style)

from ParaViewExample import (add_height_map_arguments, argument_parser, finish, load_plugin,
                             look_from, render_view, show_solid, textured_sphere)


def main(argv=None):
    parser = argument_parser(__doc__.split("\n")[0], resolution=256)
    add_height_map_arguments(parser)
    args = parser.parse_args(argv)
    load_plugin(args, globals())

    textured = textured_sphere(args.resolution)
    warp = WarpByHeightMap(Input=textured, HeightMapFileName=args.height_map,
                           HeightScale=args.height_scale, MidLevel=args.mid_level,
                           Interpolation="Cubic")

    view = render_view(args.size)
    display = show_solid(warp, view, [0.72, 0.45, 0.35])
    display.Specular = 0.2
    look_from(view, [1.2, -1.6, 1.0])
    return finish(view, args)


if __name__ == "__main__":
    sys.exit(main())
