# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The regression test of a ParaView example, run with pvpython as VTK's Python tests run:

    pvpython TestParaViewExample.py <Example> -D <Testing/Data> -B <baselines> -T <temp>

It runs Examples/ParaView/<Example>.py in this interpreter (its main(argv)) with
--screenshot, checks that the picture is not flat (a black or blank view fails, baseline or
not), then compares it with the baseline ParaView<Example>.png as VTK's tests compare
(vtkImageDifference, threshold 0.15); a missing baseline writes the picture to the
temporary folder and fails. The plugin comes from $DETAILMAPPING_PARAVIEW_PLUGIN."""
import importlib
import os
import sys

from vtkmodules.test import Testing
from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def read_png(file_name):
    reader = vtkPNGReader()
    reader.SetFileName(file_name)
    reader.Update()
    return reader


def drawn_fraction(image):
    """The fraction of pixels whose colour differs from the corner pixel's (the background)
    by more than 24 of 255 in some channel."""
    scalars = image.GetPointData().GetScalars()
    background = scalars.GetTuple3(0)
    count = scalars.GetNumberOfTuples()
    drawn = sum(1 for i in range(count)
                if max(abs(a - b) for a, b in zip(scalars.GetTuple3(i), background)) > 24)
    return drawn / float(count)


def check_example(test, name, main, min_drawn=0.05):
    """Runs main(["--screenshot", <temp>/<name>-run.png]) and compares the picture with the
    baseline <name>.png. `test` is the unittest.TestCase."""
    shot = os.path.join(Testing.VTK_TEMP_DIR, name + "-run.png")
    if os.path.exists(shot):
        os.remove(shot)
    test.assertEqual(main(["--screenshot", shot]), 0)
    test.assertTrue(os.path.isfile(shot), "no screenshot written")
    reader = read_png(shot)
    drawn = drawn_fraction(reader.GetOutput())
    test.assertGreater(drawn, min_drawn,
                       "only %.1f%% of the picture differs from the background" % (100 * drawn))
    Testing.compareImageWithSavedImage(reader, Testing.getAbsImagePath(name + ".png"))


EXAMPLE = sys.argv.pop(1) if len(sys.argv) > 1 else ""


class TestParaViewExample(Testing.vtkTest):
    def testScreenshot(self):
        example = importlib.import_module(EXAMPLE)
        try:
            check_example(self, "ParaView" + EXAMPLE, example.main)
        finally:
            # The views' windows go while ParaView is still whole: left for the
            # interpreter's exit, their OpenGL context is gone first (an X error, exit 1).
            from paraview import simple
            for view in simple.GetViews():
                simple.Delete(view)


if __name__ == "__main__":
    Testing.main([(TestParaViewExample, "test")])
