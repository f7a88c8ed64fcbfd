# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""vtkWarpByHeightMap and vtkHeightFieldSampler from Python: the wrapped API, a constant
displacement of s (h - m) along the normals, texel-centre sampling, and the Height array."""
from vtkmodules.test import Testing
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_SHORT
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkPlaneSource

from detailmapping import vtkHeightFieldSampler, vtkWarpByHeightMap


def make_map(values, width, height):
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    image.AllocateScalars(VTK_UNSIGNED_SHORT, 1)
    for index, value in enumerate(values):
        image.GetPointData().GetScalars().SetValue(index, value)
    return image


class TestWarpByHeightMap(Testing.vtkTest):
    def testSampler(self):
        # 2 x 1 map of 0 and 65535 (0 and 1): texel centres at u = 0.25 and 0.75; halfway
        # between them (u = 0.5) Linear gives 0.5.
        sampler = vtkHeightFieldSampler()
        self.assertTrue(sampler.SetImage(make_map([0, 65535], 2, 1)))
        sampler.SetWrapToClamp()
        self.assertAlmostEqual(sampler.Sample(0.25, 0.5), 0.0, places=12)
        self.assertAlmostEqual(sampler.Sample(0.75, 0.5), 1.0, places=6)
        self.assertAlmostEqual(sampler.Sample(0.5, 0.5), 0.5, places=6)
        result = [0.0, 0.0, 0.0]
        sampler.SampleWithDerivatives(0.5, 0.5, result)
        # Central differences with Clamp: (1 - 0) / 2 at both texels, times W = 2.
        self.assertAlmostEqual(result[1], 1.0, places=6)
        self.assertAlmostEqual(result[2], 0.0, places=12)
        sampler.SetInterpolationToNearest()
        self.assertEqual(sampler.GetInterpolation(), vtkHeightFieldSampler.NEAREST)
        self.assertAlmostEqual(sampler.Sample(0.49, 0.5), 0.0, places=12)

    def testConstantDisplacement(self):
        plane = vtkPlaneSource()
        plane.SetResolution(4, 4)
        warp = vtkWarpByHeightMap()
        warp.SetInputConnection(plane.GetOutputPort())
        warp.SetHeightMapData(make_map([52428] * 9, 3, 3))  # 52428 / 65535 = 0.8
        warp.SetHeightScale(0.5)
        warp.SetMidLevel(0.2)
        warp.OutputHeightOn()
        warp.SetInterpolationToCubic()
        warp.SetWrapToMirror()
        warp.Update()
        out = warp.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), 25)
        for i in range(out.GetNumberOfPoints()):
            self.assertAlmostEqual(out.GetPoint(i)[2], 0.5 * (0.8 - 0.2), places=6)
            self.assertAlmostEqual(out.GetPointData().GetArray("Height").GetValue(i), 0.8,
                                   places=6)
            self.assertAlmostEqual(out.GetPointData().GetNormals().GetComponent(i, 2), 1.0,
                                   places=6)
        self.assertIn("HeightScale: 0.5", str(warp))


if __name__ == "__main__":
    Testing.main([(TestWarpByHeightMap, "test")])
