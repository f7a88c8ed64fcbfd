# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the TexturedPlane example: the same scene and baseline as the C++
TexturedPlane example."""
import os

from vtkmodules.test import Testing

import TexturedPlane


class TestTexturedPlane(Testing.vtkTest):
    def testTexturedPlane(self):
        window = TexturedPlane.make_scene(
            os.path.join(Testing.VTK_DATA_ROOT, "bricks-albedo.png"))
        self.assertIsNotNone(window)
        window.Render()
        Testing.compareImage(window, Testing.getAbsImagePath("TexturedPlane.png"))

    def testUnreadableTexture(self):
        self.assertIsNone(TexturedPlane.make_scene(
            os.path.join(Testing.VTK_DATA_ROOT, "no-such-texture.png")))


if __name__ == "__main__":
    Testing.main([(TestTexturedPlane, "test")])
