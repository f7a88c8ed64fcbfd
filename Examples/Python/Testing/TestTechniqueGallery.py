# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the TechniqueGallery example: the same scene and baseline as the
C++ TechniqueGallery example, and every technique rendered as itself (Tessellation before
VTK 9.4 as its fallback, ParallaxOcclusion; the baseline is then TechniqueGallery_1.png)."""
from vtkmodules.test import Testing
from vtkmodules.vtkCommonCore import vtkVersion

import TechniqueGallery


class TestTechniqueGallery(Testing.vtkTest):
    def testGallery(self):
        window = TechniqueGallery.make_gallery(Testing.VTK_DATA_ROOT, tile=100)
        self.assertIsNotNone(window)
        window.Render()
        renderers = window.GetRenderers()
        renderers.InitTraversal()
        tessellation = (vtkVersion.GetVTKMajorVersion(), vtkVersion.GetVTKMinorVersion()) >= (9, 4)
        for technique in TechniqueGallery.TECHNIQUES:
            mapper = renderers.GetNextItem().GetActors().GetLastActor().GetMapper()
            if technique == mapper.TESSELLATION and not tessellation:
                technique = mapper.PARALLAX_OCCLUSION
            self.assertEqual(mapper.GetRenderedTechnique(), technique)
        Testing.compareImage(window, Testing.getAbsImagePath("TechniqueGallery.png"))

    def testMissingData(self):
        self.assertIsNone(TechniqueGallery.make_gallery("/no/such/folder"))


if __name__ == "__main__":
    Testing.main([(TestTechniqueGallery, "test")])
