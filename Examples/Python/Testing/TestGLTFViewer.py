# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the GLTFViewer example: the same asset and baseline as the C++
GLTFViewer example."""
import os

from vtkmodules.test import Testing

import GLTFViewer


class TestGLTFViewer(Testing.vtkTest):
    def testMirroredBricks(self):
        window = GLTFViewer.make_scene(
            os.path.join(Testing.VTK_DATA_ROOT, "gltf", "MirroredBricks.gltf"))
        self.assertIsNotNone(window)
        window.Render()
        Testing.compareImage(window, Testing.getAbsImagePath("GLTFViewer.png"))

    def testMissingFile(self):
        self.assertIsNone(GLTFViewer.make_scene(
            os.path.join(Testing.VTK_DATA_ROOT, "gltf", "no-such-asset.gltf")))


if __name__ == "__main__":
    Testing.main([(TestGLTFViewer, "test")])
