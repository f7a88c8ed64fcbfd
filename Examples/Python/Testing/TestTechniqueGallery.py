# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the TechniqueGallery example: the same scene and baseline as the
C++ TechniqueGallery example, and every technique rendered as itself."""
from vtkmodules.test import Testing

import TechniqueGallery


class TestTechniqueGallery(Testing.vtkTest):
    def testGallery(self):
        window = TechniqueGallery.make_gallery(Testing.VTK_DATA_ROOT, tile=100)
        self.assertIsNotNone(window)
        window.Render()
        renderers = window.GetRenderers()
        renderers.InitTraversal()
        for technique in TechniqueGallery.TECHNIQUES:
            mapper = renderers.GetNextItem().GetActors().GetLastActor().GetMapper()
            self.assertEqual(mapper.GetRenderedTechnique(), technique)
        Testing.compareImage(window, Testing.getAbsImagePath("TechniqueGallery.png"))

    def testMissingData(self):
        self.assertIsNone(TechniqueGallery.make_gallery("/no/such/folder"))


if __name__ == "__main__":
    Testing.main([(TestTechniqueGallery, "test")])
