# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The Detail Mapping Surface representation in ParaView: the relief of a height map on a
coarse sphere, by parallax-occlusion mapping with self-shadowing.

    Sphere -> Texture Map to Sphere -> Tangent Frames -> Show as "Detail Mapping Surface"

Tangent Frames gives the MikkTSpace frames and the dP/du and dP/dv arrays the march steps
through; the representation reads the height map from a file and renders every block of the
surface with vtkDetailMappingMapper. The relief imitated is the one Warp By Height Map would
build with the same HeightScale and MidLevel (WarpSphere.py), from far fewer triangles.

    pvpython DetailMappingSurface.py [--plugin DetailMappingParaView.so] [--height-map FILE]
        [--technique "Parallax Occlusion"] [--height-scale 0.04] [--mid-level 0.5]
        [--resolution 48] [--screenshot out.png]
"""
import sys

from paraview.simple import *  # noqa: F401,F403  (paraview.simple style)

from ParaViewExample import (add_height_map_arguments, argument_parser, finish, load_plugin,
                             look_from, render_view, show_solid, textured_sphere)


def main(argv=None):
    parser = argument_parser(__doc__.split("\n")[0], resolution=48)
    add_height_map_arguments(parser)
    parser.add_argument("--technique", default="Parallax Occlusion",
                        help="the representation's Technique")
    args = parser.parse_args(argv)
    load_plugin(args, globals())

    textured = textured_sphere(args.resolution)
    frames = TangentFrames(Input=textured, OutputDerivatives=1)

    view = render_view(args.size)
    display = show_solid(frames, view, [0.72, 0.45, 0.35])
    display.SetRepresentationType("Detail Mapping Surface")
    display.Technique = args.technique
    display.HeightMapFileName = args.height_map
    display.HeightScale = args.height_scale
    display.MidLevel = args.mid_level
    display.SelfShadowing = 1
    display.Specular = 0.2
    # A light from the side, so that the bricks cast shadows on the joints.
    light = AddLight(view=view)
    light.Coords = "Scene"
    light.Type = "Directional"
    light.Position = [-1.0, -0.4, 0.9]
    light.FocalPoint = [0.0, 0.0, 0.0]
    light.Intensity = 0.7
    look_from(view, [1.2, -1.6, 1.0])
    return finish(view, args)


if __name__ == "__main__":
    sys.exit(main())
