# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""TechniqueGallery: every technique of vtkDetailMappingMapper side by side, a labelled
viewport each, on the brick maps: a flat plane of 32 triangles, lit by a grazing
directional light and the headlight, the brick colour texture on top.

    /usr/bin/python3 TechniqueGallery.py DATA                 interactive window
    /usr/bin/python3 TechniqueGallery.py DATA --output F.png  render offscreen to a file

DATA is the folder with bricks-height.png and bricks-albedo.png (Testing/Data). The same
scene as Examples/Cxx/TechniqueGallery.cxx. Needs the detailmapping package on PYTHONPATH.
"""
import argparse
import os
import sys

from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkRenderWindow,
                                         vtkRenderer, vtkTextActor,
                                         vtkTexture)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (the labels)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from detailmapping import (vtkDetailMappingMapper, vtkHeightMapToNormalMap,
                           vtkOIIOImageReader, vtkTangentFrames)

from ExampleOutput import finish

HEIGHT_SCALE = 0.05  # world height of h = 1 on the unit plane
MID_LEVEL = 1.0      # the brick faces stay in the plane; mortar sinks
TECHNIQUES = (vtkDetailMappingMapper.NONE, vtkDetailMappingMapper.BUMP,
              vtkDetailMappingMapper.NORMAL_MAP, vtkDetailMappingMapper.PARALLAX,
              vtkDetailMappingMapper.PARALLAX_OFFSET_LIMITED,
              vtkDetailMappingMapper.STEEP_PARALLAX, vtkDetailMappingMapper.RELIEF,
              vtkDetailMappingMapper.PARALLAX_OCCLUSION,
              vtkDetailMappingMapper.TESSELLATION)  # VTK >= 9.4, else its fallback


def set_up_view(renderer):
    """The camera, the grazing light and the headlight of one viewport."""
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.05, 0.0)
    camera.SetPosition(0.0, -1.05, 0.95)  # about 48 degrees from the normal
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.SetViewAngle(36.0)
    renderer.ResetCameraClippingRange()
    renderer.SetBackground(0.12, 0.13, 0.17)
    renderer.AutomaticLightCreationOff()
    grazing = vtkLight()
    grazing.SetLightTypeToSceneLight()
    grazing.SetPositional(False)
    grazing.SetPosition(-1.0, -0.4, 0.35)  # 18 degrees above the plane, from the left
    grazing.SetFocalPoint(0.0, 0.0, 0.0)
    grazing.SetIntensity(0.9)
    headlight = vtkLight()
    headlight.SetLightTypeToHeadlight()
    headlight.SetIntensity(0.35)
    renderer.AddLight(grazing)
    renderer.AddLight(headlight)


def read(path):
    reader = vtkOIIOImageReader()
    reader.SetFileName(path)
    reader.Update()
    return reader if reader.GetErrorCode() == 0 else None


def make_gallery(data, tile=256, offscreen=False):
    """The render window of the gallery, or None if the maps can't be read."""
    heights = read(os.path.join(data, "bricks-height.png"))
    albedo = read(os.path.join(data, "bricks-albedo.png"))
    if heights is None or albedo is None:
        return None
    normals = vtkHeightMapToNormalMap()
    normals.SetInputConnection(heights.GetOutputPort())
    normals.SetHeightScale(HEIGHT_SCALE)
    normals.SetKernelToSobel()
    normals.SetOutputEncodingToUnsignedChar()
    normals.Update()
    colour = vtkTexture()
    colour.SetInputConnection(albedo.GetOutputPort())
    colour.InterpolateOn()
    colour.MipmapOn()
    colour.RepeatOn()

    # A unit plane of 4 x 4 quads, with MikkTSpace frames and dP/du, dP/dv.
    plane = vtkPlaneSource()
    plane.SetOrigin(-0.5, -0.5, 0.0)
    plane.SetPoint1(0.5, -0.5, 0.0)
    plane.SetPoint2(-0.5, 0.5, 0.0)
    plane.SetResolution(4, 4)  # 32 triangles: Tessellation divides each edge 64 times at most
    frames = vtkTangentFrames()
    frames.SetInputConnection(plane.GetOutputPort())
    frames.OutputDerivativesOn()
    frames.Update()

    window = vtkRenderWindow()
    window.SetSize(3 * tile, 3 * tile)
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1 if offscreen else 0)
    for i, technique in enumerate(TECHNIQUES):
        mapper = vtkDetailMappingMapper()
        mapper.SetInputData(frames.GetOutput())
        mapper.SetTechnique(technique)
        mapper.SetHeightMap(heights.GetOutput())
        mapper.SetNormalMap(normals.GetOutput())
        mapper.SetHeightScale(HEIGHT_SCALE)
        mapper.SetMidLevel(MID_LEVEL)
        mapper.SetMaxSteps(48)
        mapper.SetTessellationEdgeLength(2.0)  # segments of 2 pixels resolve the bevels
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.SetTexture(colour)
        actor.GetProperty().SetSpecular(0.15)
        actor.GetProperty().SetSpecularPower(24.0)

        label = vtkTextActor()
        label.SetInput(vtkDetailMappingMapper.GetTechniqueAsString(technique))
        label.GetTextProperty().SetColor(1.0, 1.0, 1.0)
        label.GetTextProperty().ShadowOn()
        # The text fits a box along the tile's top: the longest name, ParallaxOffsetLimited,
        # fills its width on small tiles, the others its height.
        label.SetTextScaleModeToProp()
        label.SetPosition(0.04 * tile, 0.88 * tile)
        label.SetPosition2(0.92, 0.09)

        renderer = vtkRenderer()
        column, row = i % 3, 2 - i // 3
        renderer.SetViewport(column / 3.0, row / 3.0, (column + 1) / 3.0, (row + 1) / 3.0)
        renderer.AddActor(actor)
        renderer.AddViewProp(label)
        set_up_view(renderer)
        window.AddRenderer(renderer)
    return window


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", help="folder with bricks-height.png and bricks-albedo.png")
    parser.add_argument("--tile", type=int, default=256, help="size of each viewport")
    parser.add_argument("--output", help="render offscreen to this PNG file")
    args = parser.parse_args(argv)
    window = make_gallery(args.data, max(32, args.tile), offscreen=bool(args.output))
    if window is None:
        return 1
    return finish(window, args.output)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
