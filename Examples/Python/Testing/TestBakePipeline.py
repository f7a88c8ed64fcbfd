# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the BakePipeline example: the dense mesh, the simplified one and the
simplified one with its baked normal map, side by side; the simplification reaches its
target and the map is rendered as a normal map."""
from vtkmodules.test import Testing

import BakePipeline
from detailmapping import vtkDetailMappingMapper


class TestBakePipeline(Testing.vtkTest):
    def testPipeline(self):
        window, mapper = BakePipeline.make_scene(1000, width=400)
        window.Render()
        low = mapper.GetInput().GetNumberOfPolys()
        self.assertTrue(900 <= low <= 1100, low)
        self.assertEqual(mapper.GetRenderedTechnique(), vtkDetailMappingMapper.NORMAL_MAP)
        Testing.compareImage(window, Testing.getAbsImagePath("BakePipeline.png"))


if __name__ == "__main__":
    Testing.main([(TestBakePipeline, "test")])
