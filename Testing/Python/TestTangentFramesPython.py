# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""vtkTangentFrames from Python: its options are wrapped and its arrays arrive."""
from vtkmodules.test import Testing
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource

from detailmapping import vtkTangentFrames


class TestTangentFramesPython(Testing.vtkTest):
    def run(self, flip):
        sphere = vtkTexturedSphereSource()
        frames = vtkTangentFrames()
        frames.SetInputConnection(sphere.GetOutputPort())
        frames.SetTangentsArrayName("T4")
        frames.OutputDerivativesOn()
        frames.SetFlipHandedness(flip)
        frames.Update()
        return frames.GetOutput().GetPointData()

    def testArrays(self):
        pd = self.run(False)
        self.assertEqual(pd.GetArray("T4").GetNumberOfComponents(), 4)
        self.assertEqual(pd.GetTangents().GetName(), "T4XYZ")
        self.assertEqual(pd.GetArray("dPdu").GetNumberOfComponents(), 3)
        self.assertEqual(pd.GetArray("dPdv").GetNumberOfComponents(), 3)

    def testFlipHandedness(self):
        plain = self.run(False).GetArray("T4")
        flipped = self.run(True).GetArray("T4")
        self.assertEqual(plain.GetNumberOfTuples(), flipped.GetNumberOfTuples())
        for i in range(plain.GetNumberOfTuples()):
            a, b = plain.GetTuple4(i), flipped.GetTuple4(i)
            self.assertEqual(a[:3], b[:3])
            self.assertEqual(a[3], -b[3])

if __name__ == "__main__":
    Testing.main([(TestTangentFramesPython, "test")])
