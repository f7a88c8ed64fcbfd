# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Regression test of the DisplacedSphere example: run as a user runs it, with
--screenshot, and the picture compared with its baseline."""
import os
import subprocess
import sys

from vtkmodules.test import Testing
from vtkmodules.vtkIOImage import vtkPNGReader

EXAMPLE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                       "DisplacedSphere.py")


class TestDisplacedSphere(Testing.vtkTest):
    def testScreenshot(self):
        shot = os.path.join(Testing.VTK_TEMP_DIR, "DisplacedSphere-run.png")
        done = subprocess.run([sys.executable, EXAMPLE, "--screenshot", shot],
                              capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stderr)
        reader = vtkPNGReader()
        reader.SetFileName(shot)
        reader.Update()
        Testing.compareImageWithSavedImage(reader, Testing.getAbsImagePath("DisplacedSphere.png"))


if __name__ == "__main__":
    Testing.main([(TestDisplacedSphere, "test")])
