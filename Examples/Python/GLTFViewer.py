# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Load a glTF 2.0 asset (.gltf or .glb) and render it with vtkDetailMappingMapper.

vtkGLTFImporter loads the scene; vtkDetailMappingGLTFScene switches every actor with a
normal texture to vtkDetailMappingMapper in MikkTSpace frames (the frames glTF's normal
maps are made for). The same scene as the C++ GLTFViewer example.

  GLTFViewer.py asset.glb                      interactive window
  GLTFViewer.py asset.glb --output out.png     render offscreen (headless) to a file
"""
import argparse
import sys

from vtkmodules.vtkIOImport import vtkGLTFImporter
from vtkmodules.vtkRenderingCore import vtkRenderWindow
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL back end)

from detailmapping import vtkDetailMappingGLTFScene

from ExampleOutput import finish


def make_scene(file_name, offscreen=True, vtk_shading=False):
    """The render window showing `file_name`, or None when nothing could be imported."""
    window = vtkRenderWindow()
    window.SetSize(400, 200)
    window.SetMultiSamples(0)  # identical pictures on every OpenGL
    window.SetOffScreenRendering(1 if offscreen else 0)
    importer = vtkGLTFImporter()
    importer.SetFileName(file_name)
    importer.SetRenderWindow(window)
    importer.Update()
    renderer = importer.GetRenderer()
    if renderer is None or renderer.GetActors().GetNumberOfItems() == 0:
        print(f"{file_name}: nothing was imported", file=sys.stderr)
        return None
    if not vtk_shading:
        scene = vtkDetailMappingGLTFScene()
        print(f"switched {scene.Apply(importer)} actor(s) to vtkDetailMappingMapper")

    # The file's camera when it has one, else a front view; a light from the upper left
    # when it has none, so that the relief shows.
    vtkDetailMappingGLTFScene.AddDefaultViewAndLight(importer, renderer)
    renderer.SetBackground(0.12, 0.14, 0.18)
    window._importer = importer  # keep the importer as long as the window
    return window


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("asset", help="a .gltf or .glb file")
    parser.add_argument("--output", help="render offscreen to this PNG file")
    parser.add_argument("--vtk-shading", action="store_true",
                        help="keep VTK's own normalTex shading (to compare)")
    args = parser.parse_args(argv)
    window = make_scene(args.asset, offscreen=bool(args.output), vtk_shading=args.vtk_shading)
    if window is None:
        return 1
    return finish(window, args.output)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
