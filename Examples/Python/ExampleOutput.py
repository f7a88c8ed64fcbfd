# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The ending the Python examples share: draw the first frame, then write it to a PNG file
(when one is given) or hand the window over to the user."""
from vtkmodules.vtkRenderingCore import vtkRenderWindowInteractor, vtkWindowToImageFilter
import vtkmodules.vtkInteractionStyle  # noqa: F401  (the default interactor style)

from detailmapping import vtkOIIOImageWriter


def write_png(window, file_name):
    """Write what `window` shows to `file_name`; True on success."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkOIIOImageWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(file_name)
    writer.Write()
    return writer.GetErrorCode() == 0


def finish(window, output=None):
    """Render `window`; write it to `output`, or interact. Returns the exit status."""
    window.Render()
    if output:
        return 0 if write_png(window, output) else 1
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.Initialize()
    interactor.Start()
    return 0
