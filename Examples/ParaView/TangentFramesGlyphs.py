# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Tangent Frames in ParaView: MikkTSpace frames on a sphere with a mirrored texture, shown
as arrows along each point's tangent, coloured by the frame's handedness.

    Sphere -> Texture Map to Sphere (mirrored) -> Tangent Frames -> Glyph (arrows)

Texture Map to Sphere mirrors u on one half of the sphere so the texture has no seam there:
the frames on that half are left-handed (w = -1, blue arrows) and on the other right-handed
(w = +1, red). A frame without handedness, such as VTK's own 3-component tangents, shades
one of the halves with a flipped bitangent. Tangent Frames splits the points on the mirror
line, so each side keeps its own frame. The view looks at the mirror line on the +x side.

    pvpython TangentFramesGlyphs.py [--plugin DetailMappingParaView.so] [--resolution 24]
        [--screenshot out.png]
"""
import sys

from paraview.simple import *  # noqa: F401,F403  (paraview.simple style)

from ParaViewExample import (argument_parser, finish, load_plugin, look_from,
                             render_view, show_solid, textured_sphere)


def main(argv=None):
    parser = argument_parser(__doc__.split("\n")[0], resolution=24)
    args = parser.parse_args(argv)
    load_plugin(args, globals())

    textured = textured_sphere(args.resolution)
    frames = TangentFrames(Input=textured)
    # Arrows along the 3-component copy of the tangents (Tangent Frames' VTK tangents); the
    # 4-component MikkTSpaceTangents travel with them and colour them by their w.
    arrows = Glyph(Input=frames, GlyphType="Arrow", OrientationArray=["POINTS", "Tangents"],
                   ScaleArray=["POINTS", "No scale array"], ScaleFactor=0.12,
                   GlyphMode="All Points")

    view = render_view(args.size)
    show_solid(frames, view, [0.8, 0.8, 0.8])
    glyphs = Show(arrows, view)
    ColorBy(glyphs, ("POINTS", "MikkTSpaceTangents"))
    handedness = GetColorTransferFunction("MikkTSpaceTangents")
    handedness.VectorMode = "Component"
    handedness.VectorComponent = 3
    handedness.ApplyPreset("Cool to Warm", True)
    handedness.RescaleTransferFunction(-1.0, 1.0)
    glyphs.SetScalarBarVisibility(view, False)
    look_from(view, [2.4, 0.0, 1.0])
    return finish(view, args)


if __name__ == "__main__":
    sys.exit(main())
