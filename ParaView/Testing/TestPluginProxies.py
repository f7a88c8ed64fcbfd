# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's proxies, each run on a small pipeline in pvpython:
    pvpython TestPluginProxies.py <DetailMappingParaView.so> <Testing/Data> <temporary folder>
Checks what each filter's output must hold, that the XML's defaults are the classes', that
the height map from a file and from the second input give the same surface, that a missing
height map file is an error with an empty output, and that the writer writes the baked map."""
import os
import sys
import unittest

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

PLUGIN, DATA, TEMP = sys.argv[1:4]
del sys.argv[1:4]
LoadPlugin(PLUGIN, remote=True, ns=globals())
HEIGHT_MAP = os.path.join(DATA, "bricks-height.png")


def point_array(data, name):
    return data.GetPointData().GetArray(name)


class TestPluginProxies(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sphere = Sphere(ThetaResolution=48, PhiResolution=24)
        cls.textured = TextureMaptoSphere(Input=cls.sphere, PreventSeam=1)

    def testTangentFrames(self):
        frames = TangentFrames(Input=self.textured)
        self.assertEqual(frames.TangentsArrayName, "MikkTSpaceTangents")
        self.assertEqual(frames.SplitVertices, 1)
        self.assertEqual(frames.GenerateVTKTangents, 1)
        output = servermanager.Fetch(frames)
        tangents = point_array(output, "MikkTSpaceTangents")
        self.assertIsNotNone(tangents)
        self.assertEqual(tangents.GetNumberOfComponents(), 4)
        self.assertEqual(output.GetPointData().GetTangents().GetNumberOfComponents(), 3)
        w = set(tangents.GetComponent(i, 3) for i in range(tangents.GetNumberOfTuples()))
        self.assertEqual(w, {-1.0, 1.0}, "the mirrored texture gives both handednesses")

    def testWarpByHeightMap(self):
        from_file = WarpByHeightMap(Input=self.textured, HeightMapFileName=HEIGHT_MAP,
                                    MidLevel=0.5)
        self.assertEqual(from_file.HeightScale, 1.0)
        from_file.HeightScale = 0.05
        self.assertEqual(from_file.RecomputeNormals, 1)
        self.assertEqual(from_file.GetProperty("Interpolation").GetData(), "Linear")
        reader = PNGSeriesReader(FileNames=[HEIGHT_MAP])
        from_input = WarpByHeightMap(Input=self.textured, HeightMap=reader,
                                     HeightScale=from_file.HeightScale, MidLevel=0.5)
        a, b = servermanager.Fetch(from_file), servermanager.Fetch(from_input)
        sphere = servermanager.Fetch(self.textured)
        self.assertEqual(a.GetNumberOfPoints(), sphere.GetNumberOfPoints())
        moved = max(abs(a.GetPoint(i)[k] - sphere.GetPoint(i)[k])
                    for i in range(a.GetNumberOfPoints()) for k in range(3))
        self.assertGreater(moved, 0.01)
        self.assertLess(moved, 0.05)
        self.assertEqual(a.GetNumberOfPoints(), b.GetNumberOfPoints())
        for i in range(a.GetNumberOfPoints()):
            for k in range(3):
                self.assertAlmostEqual(a.GetPoint(i)[k], b.GetPoint(i)[k], places=6)

    def testWarpByHeightMapMissingFile(self):
        warp = WarpByHeightMap(Input=self.textured,
                               HeightMapFileName=os.path.join(TEMP, "no-such-map.png"))
        output = servermanager.Fetch(warp)
        self.assertEqual(output.GetNumberOfPoints(), 0)

    def testHeightMapToNormalMapAndBack(self):
        reader = PNGSeriesReader(FileNames=[HEIGHT_MAP])
        normals = HeightMapToNormalMap(Input=reader, HeightScale=0.05)
        self.assertEqual(list(normals.SurfaceSize), [1.0, 1.0])
        normal_map = servermanager.Fetch(normals)
        self.assertEqual(normal_map.GetDimensions(), (256, 256, 1))
        self.assertEqual(point_array(normal_map, "Normals").GetNumberOfComponents(), 3)
        heights = NormalMapToHeightMap(Input=normals, HeightScale=0.05)
        height_map = servermanager.Fetch(heights)
        self.assertIsNotNone(point_array(height_map, "Height"))
        heights.UpdatePropertyInformation()
        self.assertGreater(heights.GetProperty("NumberOfIterations").GetData(), 0)
        # The bricks' heights span 0.1 to 1: the integral spans about 0.9.
        low, high = point_array(height_map, "Height").GetRange()
        self.assertAlmostEqual(low, 0.0, places=6)
        self.assertGreater(high, 0.7)
        self.assertLess(high, 1.1)

    def testSeamPreservingDecimation(self):
        decimated = SeamPreservingDecimation(Input=self.textured, TargetNumberOfTriangles=400)
        output = servermanager.Fetch(decimated)
        self.assertGreater(output.GetNumberOfCells(), 100)
        self.assertLessEqual(output.GetNumberOfCells(), 400)
        self.assertIsNotNone(output.GetPointData().GetTCoords())

    def testNormalMapBakerAndWriter(self):
        warp = WarpByHeightMap(Input=self.textured, HeightMapFileName=HEIGHT_MAP,
                               HeightScale=0.02, MidLevel=0.5)
        low = TangentFrames(Input=SeamPreservingDecimation(Input=self.textured,
                                                           TargetNumberOfTriangles=600))
        baker = NormalMapBaker(LowPoly=low, HighPoly=warp, Resolution=[64, 32])
        self.assertEqual(baker.GetProperty("NormalSpace").GetData(), "Tangent")
        self.assertEqual(baker.MaxRayDistance, 0.1)
        self.assertEqual(list(baker.Resolution), [64, 32])
        image = servermanager.Fetch(baker)
        self.assertEqual(image.GetDimensions(), (64, 32, 1))
        for name, components in (("Normals", 3), ("Height", 1), ("Coverage", 1)):
            self.assertEqual(point_array(image, name).GetNumberOfComponents(), components)
        baker.UpdatePropertyInformation()
        covered = baker.GetProperty("NumberOfCoveredTexels").GetData()
        # Texture Map to Sphere leaves the rows at the poles partly uncovered: 87% here.
        self.assertGreater(covered, 0.8 * 64 * 32)
        written = os.path.join(TEMP, "TestPluginProxies-normals.exr")
        if os.path.exists(written):
            os.remove(written)
        SaveData(written, proxy=baker)
        self.assertTrue(os.path.isfile(written))


if __name__ == "__main__":
    unittest.main(verbosity=2)
