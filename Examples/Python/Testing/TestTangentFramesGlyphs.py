# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the TangentFramesGlyphs example: MikkTSpace frames on the bunny."""
import os

from vtkmodules.test import Testing

import TangentFramesGlyphs


class TestTangentFramesGlyphs(Testing.vtkTest):
    def testGlyphs(self):
        # The bunny comes through node, from <Testing>/node (Testing/Data is -D).
        scripts = os.path.join(os.path.dirname(os.path.abspath(Testing.VTK_DATA_ROOT)), "node")
        mesh = TangentFramesGlyphs.load_bunny(scripts)
        self.assertIsNotNone(mesh, "node could not write the bunny (run scripts/setup.sh)")
        window = TangentFramesGlyphs.make_scene(mesh, offscreen=True)
        window.Render()
        Testing.compareImage(window, Testing.getAbsImagePath("TangentFramesGlyphs.png"))


if __name__ == "__main__":
    Testing.main([(TestTangentFramesGlyphs, "test")])
