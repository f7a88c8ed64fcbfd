# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""BakePipeline: making a normal map from detailed geometry (Cignoni et al. 1998), end to end.

A dense, displaced sphere (vtkWarpByHeightMap on a subdivided sphere, about 590,000
triangles) is simplified to about 1,000 triangles with its UV seams kept
(vtkSeamPreservingDecimation), given MikkTSpace frames (vtkTangentFrames), and its detail is
baked into a normal map (vtkNormalMapBaker). Three views side by side: the dense mesh, the
simplified mesh, and the simplified mesh with the baked map (vtkDetailMappingMapper).

    /usr/bin/python3 BakePipeline.py                      interactive window
    /usr/bin/python3 BakePipeline.py --output F.png       render offscreen to a file
    /usr/bin/python3 BakePipeline.py --maps PREFIX        also write PREFIX-normal.png,
                                                           PREFIX-height.exr

Needs the detailmapping package on PYTHONPATH (see README.md).
"""
import argparse
import math
import sys

from vtkmodules.vtkCommonCore import VTK_FLOAT
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkImagingCore import vtkImageShiftScale
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper,
                                         vtkRenderWindow,
                                         vtkRenderer, vtkTextActor)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (the labels)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from detailmapping import (vtkDetailMappingMapper, vtkNormalMapBaker, vtkOIIOImageWriter,
                           vtkSeamPreservingDecimation, vtkTangentFrames, vtkWarpByHeightMap)

from ExampleOutput import finish


def ridges(width=1024, height=512):
    """A height map of wavy ridges and bumps, tileable around the sphere."""
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    image.AllocateScalars(VTK_FLOAT, 1)
    values = image.GetPointData().GetScalars()
    for j in range(height):
        v = (j + 0.5) / height
        for i in range(width):
            u = (i + 0.5) / width
            h = (0.5 + 0.3 * math.sin(2 * math.pi * (10 * u + 2 * math.sin(2 * math.pi * 3 * v)))
                 + 0.2 * math.sin(2 * math.pi * 24 * u) * math.sin(2 * math.pi * 12 * v))
            values.SetValue(j * width + i, h)
    return image


def build(target_triangles=1000, resolution=1024):
    """(dense mesh, low-poly mesh with frames, baker) of the pipeline."""
    sphere = vtkTexturedSphereSource()
    sphere.SetThetaResolution(192)
    sphere.SetPhiResolution(96)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(sphere.GetOutputPort())
    subdivide = vtkLinearSubdivisionFilter()
    subdivide.SetInputConnection(triangles.GetOutputPort())
    subdivide.SetNumberOfSubdivisions(2)
    dense = vtkWarpByHeightMap()
    dense.SetInputConnection(subdivide.GetOutputPort())
    dense.SetHeightMapData(ridges())
    dense.SetHeightScale(0.04)
    dense.SetMidLevel(0.5)
    dense.SetInterpolationToCubic()
    dense.Update()

    simplify = vtkSeamPreservingDecimation()
    simplify.SetInputConnection(dense.GetOutputPort())
    simplify.SetTargetNumberOfTriangles(target_triangles)
    frames = vtkTangentFrames()
    frames.SetInputConnection(simplify.GetOutputPort())
    frames.OutputDerivativesOn()
    frames.Update()

    baker = vtkNormalMapBaker()
    baker.SetLowPolyConnection(frames.GetOutputPort())
    baker.SetHighPolyConnection(dense.GetOutputPort())
    baker.SetResolution(resolution, resolution // 2)
    baker.SetMaxRayDistance(0.06)
    baker.SetSamplesPerTexel(2)
    baker.Update()
    return dense.GetOutput(), frames.GetOutput(), baker


def encoded_normals(baker):
    """The baked normals as a linear map, c = 0.5 n + 0.5."""
    encode = vtkImageShiftScale()
    encode.SetInputConnection(baker.GetOutputPort())
    encode.SetShift(1.0)
    encode.SetScale(0.5)
    encode.SetOutputScalarTypeToFloat()
    encode.Update()
    return encode


def make_scene(target_triangles=1000, width=900, offscreen=False, maps=None):
    """The render window of the three views, and the detail-mapping mapper."""
    dense, low, baker = build(target_triangles)
    encode = encoded_normals(baker)
    if maps:
        for suffix, port, bits in (("-normal.png", encode.GetOutputPort(), 16),):
            writer = vtkOIIOImageWriter()
            writer.SetInputConnection(port)
            writer.SetFileName(maps + suffix)
            writer.SetBitDepth(bits)
            writer.Write()
        height = vtkImageData()
        height.SetExtent(baker.GetOutput().GetExtent())
        height.GetPointData().SetScalars(baker.GetOutput().GetPointData().GetArray("Height"))
        writer = vtkOIIOImageWriter()
        writer.SetInputData(height)
        writer.SetFileName(maps + "-height.exr")
        writer.Write()

    plain = vtkPolyDataMapper()
    plain.SetInputData(low)
    detailed = vtkDetailMappingMapper()
    detailed.SetInputData(low)
    detailed.SetNormalMap(encode.GetOutput())
    detailed.SetTechniqueToNormalMap()
    truth = vtkPolyDataMapper()
    truth.SetInputData(dense)
    views = ((truth, "%d triangles" % dense.GetNumberOfPolys()),
             (plain, "%d triangles" % low.GetNumberOfPolys()),
             (detailed, "%d + baked map" % low.GetNumberOfPolys()))

    window = vtkRenderWindow()
    window.SetSize(width, int(width * 0.37))
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1 if offscreen else 0)
    camera = None
    for index, (mapper, text) in enumerate(views):
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.78, 0.74, 0.66)
        actor.GetProperty().SetSpecular(0.2)
        actor.GetProperty().SetSpecularPower(20)
        renderer = vtkRenderer()
        renderer.SetViewport(index / 3.0, 0.0, (index + 1) / 3.0, 1.0)
        renderer.SetBackground(0.1, 0.1, 0.13)
        renderer.AddActor(actor)
        renderer.AutomaticLightCreationOff()
        for position, intensity, kind in (((-1.0, -0.6, 0.5), 0.9, "scene"),
                                          (None, 0.3, "head")):
            light = vtkLight()
            if kind == "head":
                light.SetLightTypeToHeadlight()
            else:
                light.SetLightTypeToSceneLight()
                light.SetPositional(False)
                light.SetPosition(*position)
                light.SetFocalPoint(0.0, 0.0, 0.0)
            light.SetIntensity(intensity)
            renderer.AddLight(light)
        if camera is None:
            camera = renderer.GetActiveCamera()
            camera.SetPosition(0.3, -1.9, 0.7)
            camera.SetFocalPoint(0.0, 0.0, 0.0)
            camera.SetViewUp(0.0, 0.0, 1.0)
        else:
            renderer.SetActiveCamera(camera)  # one camera: the views turn together
        renderer.ResetCameraClippingRange()
        label = vtkTextActor()
        label.SetInput(text)
        label.GetTextProperty().SetFontSize(max(9, width // 60))
        label.SetPosition(6, 6)
        renderer.AddViewProp(label)
        window.AddRenderer(renderer)
    return window, detailed


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--triangles", type=int, default=1000, help="low-poly target")
    parser.add_argument("--width", type=int, default=900, help="window width")
    parser.add_argument("--output", help="render offscreen to this PNG file")
    parser.add_argument("--maps", help="write the baked maps with this prefix")
    args = parser.parse_args(argv)
    window, _ = make_scene(args.triangles, args.width, offscreen=bool(args.output),
                           maps=args.maps)
    return finish(window, args.output)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
