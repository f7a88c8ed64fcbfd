# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The "Detail Mapping Surface" representation, in pvpython:

    pvpython TestDetailMappingRepresentation.py <DetailMappingParaView.so> <Testing/Data> <temp>

Checks that polygonal, composite and unstructured data offer it; that its XML defaults are
vtkDetailMappingMapper's; that parallax-occlusion mapping on a coarse sphere comes closer to
the displaced dense sphere (Warp By Height Map, the truth it imitates) than ParaView's plain
Surface does, and that a normal map from a file changes the shading as the height map does;
that composite data render block by block with ParaView's block visibility and colours; and
that a missing map file, a map of the wrong kind and a surface without tangents each give a
clear message and a lit fallback picture, never a black one."""
import os
import sys
import unittest

import numpy
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkIOImage import vtkPNGReader

PLUGIN, DATA, TEMP = sys.argv[1:4]
del sys.argv[1:4]
LoadPlugin(PLUGIN, remote=True, ns=globals())
HEIGHT_MAP = os.path.join(DATA, "bricks-height.png")
SIZE = 160
HEIGHT_SCALE = 0.04
# The technique numbers of vtkDetailMappingMapper::Techniques.
NONE, NORMAL_MAP, PARALLAX_OCCLUSION = 0, 2, 7
# The representation's properties, each with how vtkDetailMappingMapper::PrintSelf (which
# prints them under the same names) writes its XML default.
DEFAULTS = {
    "Technique": lambda p: p.GetData(),
    "HeightScale": lambda p: "%g" % p.GetData(),
    "MidLevel": lambda p: "%g" % p.GetData(),
    "NormalSpace": lambda p: p.GetData(),
    "GreenConvention": lambda p: p.GetData(),
    "MinSteps": lambda p: str(p.GetData()),
    "MaxSteps": lambda p: str(p.GetData()),
    "RefinementSteps": lambda p: str(p.GetData()),
    "SelfShadowing": lambda p: str(p.GetData()),
    "DepthCorrection": lambda p: str(p.GetData()),
    "VertexDisplacement": lambda p: str(p.GetData()),
    "ClipToTextureBounds": lambda p: str(p.GetData()),
    "HeightComponent": lambda p: str(p.GetData()),
    "Wrap": lambda p: p.GetData(),
    "TessellationEdgeLength": lambda p: "%g" % p.GetData(),
    "TangentsArrayName": lambda p: p.GetData(),
}


def textured_sphere(resolution):
    return TextureMaptoSphere(Input=Sphere(ThetaResolution=resolution,
                                           PhiResolution=resolution // 2), PreventSeam=1)


def new_view():
    view = CreateRenderView()
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    view.CameraPosition = [1.2, -1.6, 1.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 0
    return view


def show(source, view, detail=None):
    """Shows `source` in one colour, as "Detail Mapping Surface" with the properties in
    `detail` where given, else as ParaView's Surface."""
    display = Show(source, view)
    display.ColorArrayName = ["POINTS", ""]
    display.DiffuseColor = [0.72, 0.45, 0.35]
    if detail is not None:
        display.SetRepresentationType("Detail Mapping Surface")
        for name, value in detail.items():
            setattr(display, name, value)
    return display


def grab(view, name):
    """The view's picture, as a height x width x 3 float array (it is also written to
    <temp>/TestDetailMappingRepresentation-<name>.png)."""
    view.ResetCamera()
    view.CameraViewAngle = 30.0
    Render(view)
    file_name = os.path.join(TEMP, "TestDetailMappingRepresentation-%s.png" % name)
    SaveScreenshot(file_name, view, ImageResolution=[SIZE, SIZE])
    reader = vtkPNGReader()
    reader.SetFileName(file_name)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    return pixels.reshape(height, width, -1)[:, :, :3]


def psnr(truth, image):
    error = numpy.mean((truth - image) ** 2)
    return 10.0 * numpy.log10(255.0 ** 2 / error)


def rendered_technique(display):
    """The representation's RenderedTechnique (an information property)."""
    display.UpdatePropertyInformation()
    return display.GetProperty("RenderedTechnique").GetData()


class Messages(object):
    """VTK's messages while the block runs (ParaView's output window prints them)."""

    def __enter__(self):
        self.previous = vtkOutputWindow.GetInstance()
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        return self

    def __exit__(self, *exception):
        self.text = self.window.GetOutput()
        vtkOutputWindow.SetInstance(self.previous)
        return False


class TestDetailMappingRepresentation(unittest.TestCase):
    def tearDown(self):
        for view in GetViews():
            Delete(view)
        for source in list(GetSources().values()):
            Delete(source)

    def testOffered(self):
        frames = TangentFrames(Input=textured_sphere(24))
        view = new_view()
        for source in (frames, GroupDatasets(Input=[frames]), AppendDatasets(Input=[frames])):
            display = Show(source, view)
            self.assertIn("Detail Mapping Surface", display.Representation.Available,
                          display.GetXMLName())

    def testDefaultsAreTheMappers(self):
        view = new_view()
        display = show(TangentFrames(Input=textured_sphere(24)), view, {})
        representation = display.GetClientSideObject().GetActiveRepresentation()
        self.assertEqual(representation.GetClassName(), "vtkDetailMappingRepresentation")
        printed = {}
        for line in str(representation).splitlines():
            name, _, value = line.strip().partition(": ")
            printed.setdefault(name, value)
        for name, text in DEFAULTS.items():
            expected = printed[name]
            # Enumerations: the XML's text has spaces where the mapper's name has none.
            given = str(text(display.GetProperty(name))).replace(" ", "")
            self.assertEqual(given, expected, name)

    def testCloserToTheTruth(self):
        """Parallax occlusion on 48 x 24 quads against Warp By Height Map on 256 x 128."""
        view = new_view()
        frames = TangentFrames(Input=textured_sphere(48), OutputDerivatives=1)
        truth = WarpByHeightMap(Input=textured_sphere(256), HeightMapFileName=HEIGHT_MAP,
                                HeightScale=HEIGHT_SCALE, MidLevel=0.5, Interpolation="Cubic")
        display = show(truth, view)
        truth_image = grab(view, "truth")
        Hide(truth, view)
        display = show(frames, view)
        plain = grab(view, "surface")
        display = show(frames, view, {"Technique": "Parallax Occlusion",
                                      "HeightMapFileName": HEIGHT_MAP,
                                      "HeightScale": HEIGHT_SCALE, "MidLevel": 0.5})
        with Messages() as messages:
            relief = grab(view, "parallax-occlusion")
        self.assertEqual(messages.text, "")
        self.assertEqual(rendered_technique(display), PARALLAX_OCCLUSION)
        gain = psnr(truth_image, relief) - psnr(truth_image, plain)
        print("PSNR against the warped sphere: Surface %.2f dB, Parallax Occlusion %.2f dB"
              % (psnr(truth_image, plain), psnr(truth_image, relief)))
        self.assertGreater(gain, 1.5, "parallax occlusion is not closer to the truth")

        # The same relief's normal map, from a file, shades as the height map does (Bump).
        # The map spans half the sphere's circumference both ways (u is mirrored): its
        # slopes are those of a surface pi/2 on a side. Encoded (0.5 n + 0.5) in 16 bits:
        # the mapper decodes every map so, as Blender and glTF do.
        normals = HeightMapToNormalMap(Input=PNGSeriesReader(FileNames=[HEIGHT_MAP]),
                                       HeightScale=HEIGHT_SCALE,
                                       SurfaceSize=[numpy.pi / 2, numpy.pi / 2],
                                       OutputEncoding="Unsigned Short")
        normal_file = os.path.join(TEMP, "TestDetailMappingRepresentation-normals.png")
        SaveData(normal_file, proxy=normals)
        display.Technique = "Normal Map"
        display.HeightMapFileName = ""
        display.NormalMapFileName = normal_file
        with Messages() as messages:
            normal_mapped = grab(view, "normal-map")
        self.assertEqual(messages.text, "")
        self.assertEqual(rendered_technique(display), NORMAL_MAP)
        shown = numpy.mean(numpy.abs(normal_mapped - plain))
        self.assertGreater(shown, 1.0, "the normal map does not show")
        display.GreenConvention = "DirectX"
        flipped = grab(view, "normal-map-directx")
        display.GreenConvention = "OpenGL"
        display.Technique = "Bump"
        display.NormalMapFileName = ""
        display.HeightMapFileName = HEIGHT_MAP
        bump = grab(view, "bump")
        print("mean difference from Bump: normal map %.2f, read as DirectX %.2f, Surface %.2f"
              % (numpy.mean(numpy.abs(normal_mapped - bump)),
                 numpy.mean(numpy.abs(flipped - bump)), numpy.mean(numpy.abs(plain - bump))))
        self.assertLess(numpy.mean(numpy.abs(normal_mapped - bump)), 0.25 * shown,
                        "the normal map's shading is not the height map's")
        self.assertGreater(numpy.mean(numpy.abs(flipped - bump)), shown,
                           "GreenConvention does not reach the mapper")

    def testMapsFromThePipeline(self):
        """Maps connected from the pipeline render as their files do, and win over them."""
        view = new_view()
        frames = TangentFrames(Input=textured_sphere(48), OutputDerivatives=1)
        detail = {"Technique": "Relief", "HeightScale": HEIGHT_SCALE, "MidLevel": 0.5}
        display = show(frames, view, dict(detail, HeightMapFileName=HEIGHT_MAP))
        from_file = grab(view, "height-from-file")
        Delete(display)
        heights = PNGSeriesReader(FileNames=[HEIGHT_MAP])
        missing = os.path.join(TEMP, "no-such-height-map.png")
        with Messages() as messages:
            display = show(frames, view, dict(detail, HeightMap=heights,
                                              HeightMapFileName=missing))
            from_pipeline = grab(view, "height-from-pipeline")
        self.assertEqual(messages.text, "", "the file was read although a map is connected")
        self.assertEqual(rendered_technique(display), 6)
        self.assertLess(numpy.max(numpy.abs(from_pipeline - from_file)), 1.0)
        # Disconnected, the file (missing here) is used again: no height map.
        display.HeightMap = None
        with Messages() as messages:
            grab(view, "height-disconnected")
        self.assertIn("no-such-height-map.png", messages.text)
        self.assertEqual(rendered_technique(display), NONE)

    def testBlocks(self):
        """Two spheres in one multiblock: each block is detail-mapped; hiding one and
        colouring the other go through ParaView's block properties."""
        left = Transform(Input=textured_sphere(32))
        left.Transform.Translate = [-0.6, 0.0, 0.0]
        right = Transform(Input=textured_sphere(32))
        right.Transform.Translate = [0.6, 0.0, 0.0]
        group = GroupDatasets(Input=[TangentFrames(Input=left), TangentFrames(Input=right)])
        view = new_view()
        view.CameraPosition = [0.0, -3.0, 0.0]
        detail = {"Technique": "Parallax Occlusion", "HeightMapFileName": HEIGHT_MAP,
                  "HeightScale": HEIGHT_SCALE, "MidLevel": 0.5}
        display = show(group, view)
        plain = grab(view, "blocks-surface")
        display = show(group, view, detail)
        both = grab(view, "blocks")
        half = SIZE // 2
        for name, columns in (("left", slice(0, half)), ("right", slice(half, SIZE))):
            self.assertGreater(numpy.mean(numpy.abs(both - plain)[:, columns]), 2.0,
                               "the %s block is not detail-mapped" % name)
        display.BlockSelectors = ["/Root/TangentFrames1"]
        one = grab(view, "blocks-one-hidden")
        lit = [numpy.mean(one[:, columns]) for columns in (slice(0, half), slice(half, SIZE))]
        self.assertGreater(max(lit), 5.0, "no block is drawn")
        self.assertLess(min(lit), 1.0, "the hidden block is drawn")
        display.BlockSelectors = ["/Root"]
        display.BlockColors = ["/Root/TangentFrames1", "0", "1", "0"]
        coloured = grab(view, "blocks-coloured")
        green = [numpy.mean(coloured[:, columns, 1] - coloured[:, columns, 0])
                 for columns in (slice(0, half), slice(half, SIZE))]
        self.assertGreater(max(green), 10.0, "the block colour is not used")
        self.assertLess(min(green), 0.0, "the other block is coloured too")
        self.assertGreater(numpy.std(coloured[:, :, 1]), 10.0, "the coloured block is flat")

    def assertFallsBack(self, source, detail, technique, words):
        view = new_view()
        display = show(source, view, detail)
        with Messages() as messages:
            image = grab(view, "bad-input")
        for word in words:
            self.assertIn(word, messages.text)
        self.assertEqual(rendered_technique(display), technique)
        self.assertGreater(numpy.mean(image), 10.0, "the fallback picture is black")
        Delete(display)

    def testMissingMapFile(self):
        missing = os.path.join(TEMP, "no-such-height-map.png")
        self.assertFallsBack(TangentFrames(Input=textured_sphere(24)),
                             {"Technique": "Relief", "HeightMapFileName": missing},
                             NONE, ["no-such-height-map.png", "Relief", "height map"])

    def testMapOfTheWrongKind(self):
        # A one-channel image is no normal map.
        self.assertFallsBack(TangentFrames(Input=textured_sphere(24)),
                             {"Technique": "Normal Map", "NormalMapFileName": HEIGHT_MAP},
                             NONE, ["normal map has 1 components"])

    def testMeshAsMap(self):
        # A mesh connected where an image belongs: it is reported and left out, and the
        # surface renders without it.
        self.assertFallsBack(TangentFrames(Input=textured_sphere(24)),
                             {"Technique": "Bump", "HeightMap": Sphere()},
                             NONE, ["HeightMap is a vtkPolyData, not an image", "Bump",
                                    "height map"])

    def testNoTangents(self):
        # Texture coordinates but no MikkTSpace tangents: frames from screen-space
        # derivatives, with a warning.
        self.assertFallsBack(textured_sphere(24),
                             {"Technique": "Parallax Occlusion",
                              "HeightMapFileName": HEIGHT_MAP, "HeightScale": HEIGHT_SCALE},
                             PARALLAX_OCCLUSION, ["MikkTSpaceTangents"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
