# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""What the ParaView examples share: the DetailMapping plugin's loading, a render view set
up for pictures that compare across runs, and the ending (a screenshot, or an interactive
window)."""
import argparse
import os

from paraview import simple

# Where the examples find their data when run from the repository: Testing/Data.
DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__)))), "Testing", "Data")


def argument_parser(description, resolution=None):
    """An argparse parser with the options every example takes, and --resolution (of
    textured_sphere) when given its default."""
    parser = argparse.ArgumentParser(description=description)
    if resolution:
        parser.add_argument(
            "--resolution", type=int, default=resolution,
            help="the sphere's resolution around its axis (half that pole to pole)")
    parser.add_argument(
        "--plugin", default=os.environ.get("DETAILMAPPING_PARAVIEW_PLUGIN"),
        help="the plugin's library, DetailMappingParaView.so (default: "
             "$DETAILMAPPING_PARAVIEW_PLUGIN; none: already loaded, e.g. from PV_PLUGIN_PATH)")
    parser.add_argument("--screenshot", help="save the view to this PNG file and exit")
    parser.add_argument("--size", type=int, default=400, help="the view's width and height")
    return parser


def add_height_map_arguments(parser):
    """--height-map, --height-scale and --mid-level: the relief of the bricks' heights on
    ParaView's sphere, as WarpSphere.py displaces it."""
    parser.add_argument("--height-map", default=os.path.join(DATA, "bricks-height.png"),
                        help="any image OpenImageIO reads (default: the bricks' heights)")
    parser.add_argument("--height-scale", type=float, default=0.04, help="HeightScale")
    parser.add_argument("--mid-level", type=float, default=0.5, help="MidLevel")


def load_plugin(args, ns):
    """Loads the plugin named by --plugin, on the client and the server, and adds its
    filters to the namespace `ns` (the example's globals())."""
    if args.plugin:
        simple.LoadPlugin(args.plugin, remote=True, ns=ns)
    if not hasattr(simple, "TangentFrames") and "TangentFrames" not in ns:
        raise SystemExit("the DetailMapping plugin is not loaded: pass --plugin "
                         "path/to/DetailMappingParaView.so or set PV_PLUGIN_PATH")


def textured_sphere(resolution):
    """ParaView's sphere (radius 0.5) with texture coordinates: Texture Map to Sphere, u
    around the z axis, mirrored on one half so that the texture has no seam, v from pole to
    pole."""
    sphere = simple.Sphere(ThetaResolution=resolution, PhiResolution=resolution // 2)
    return simple.TextureMaptoSphere(Input=sphere, PreventSeam=1)


def render_view(size):
    """The active render view, size x size, with a fixed background and no orientation
    axes, anti-aliasing or colour palette, so that pictures compare across runs."""
    view = simple.GetActiveViewOrCreate("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.12]
    view.UseFXAA = 0
    return view


def show_solid(source, view, color):
    """Shows `source` in `view` in one colour, not coloured by an array."""
    display = simple.Show(source, view)
    display.ColorArrayName = ["POINTS", ""]
    display.DiffuseColor = list(color)
    return display


def look_from(view, position, view_up=(0.0, 0.0, 1.0)):
    """Points the view's camera at the origin from `position`, then fits the data in."""
    view.CameraPosition = list(position)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = list(view_up)
    view.ResetCamera()


def finish(view, args):
    """Saves the view to --screenshot, or lets the user interact with it. Returns the exit
    status."""
    simple.Render(view)
    if args.screenshot:
        ok = simple.SaveScreenshot(args.screenshot, view, ImageResolution=[args.size] * 2)
        return 0 if ok else 1
    simple.Interact(view)
    return 0
