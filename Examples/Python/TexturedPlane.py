# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""TexturedPlane: read a texture with vtkOIIOImageReader and show it on a plane.

    /usr/bin/python3 TexturedPlane.py TEXTURE                 interactive window
    /usr/bin/python3 TexturedPlane.py TEXTURE --output F.png  render offscreen to a file

Needs the detailmapping package on PYTHONPATH (see README.md).
"""
import argparse
import sys

from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkTexture)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from ExampleOutput import finish
from detailmapping import vtkOIIOImageReader


def make_scene(texture_file, offscreen=False):
    """The render window showing `texture_file` on a plane, or None if it can't be read."""
    reader = vtkOIIOImageReader()
    reader.SetFileName(texture_file)
    reader.Update()
    if reader.GetErrorCode() != 0:
        return None
    width, height, _ = reader.GetOutput().GetDimensions()
    aspect = width / height

    # A plane with the picture's aspect ratio; vtkPlaneSource makes texture coordinates.
    plane = vtkPlaneSource()
    plane.SetOrigin(-0.5 * aspect, -0.5, 0.0)
    plane.SetPoint1(0.5 * aspect, -0.5, 0.0)
    plane.SetPoint2(-0.5 * aspect, 0.5, 0.0)

    texture = vtkTexture()
    texture.SetInputConnection(reader.GetOutputPort())
    texture.InterpolateOn()
    texture.MipmapOn()

    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(plane.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.SetTexture(texture)
    actor.GetProperty().SetDiffuse(0.9)
    actor.GetProperty().SetAmbient(0.1)

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.12, 0.14, 0.18)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.0, -1.25, 1.7)
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    renderer.ResetCameraClippingRange()

    window = vtkRenderWindow()
    window.SetSize(300, 300)
    window.AddRenderer(renderer)
    window.SetMultiSamples(0)  # identical pictures on every OpenGL
    window.SetOffScreenRendering(1 if offscreen else 0)
    return window



def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("texture")
    parser.add_argument("--output", help="render offscreen to this PNG file")
    args = parser.parse_args(argv)
    window = make_scene(args.texture, offscreen=bool(args.output))
    if window is None:
        return 1
    return finish(window, args.output)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
