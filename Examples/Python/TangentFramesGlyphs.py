# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""TangentFramesGlyphs: MikkTSpace tangent frames on the Stanford bunny, drawn as glyphs.

    /usr/bin/python3 TangentFramesGlyphs.py                  interactive window
    /usr/bin/python3 TangentFramesGlyphs.py --output F.png   render offscreen to a file

The bunny gets smooth normals and spherical texture coordinates (mirrored about the seam,
so both handednesses appear); vtkTangentFrames computes the frames. At every fourth point
an arrow shows the tangent T (red), the bitangent B = w * cross(N, T) (green) and the
normal N (blue). The bunny comes from the npm package `bunny`, through node and
Testing/node/bunny-mesh.js (scripts/setup.sh installs it). Needs the detailmapping package
on PYTHONPATH (see README.md).
"""
import argparse
import array
import os
import struct
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkMaskPoints, vtkPolyDataNormals
from vtkmodules.vtkFiltersSources import vtkArrowSource
from vtkmodules.vtkFiltersTexture import vtkTextureMapToSphere
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

from ExampleOutput import finish
from detailmapping import vtkTangentFrames

NODE_SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Testing", "node")


def load_bunny(node_scripts=NODE_SCRIPTS, node="node"):
    """The Stanford bunny as vtkPolyData (points and triangles), or None without node."""
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "bunny.bin")
        try:
            subprocess.run([node, os.path.join(node_scripts, "bunny-mesh.js"), path], check=True)
        except (OSError, subprocess.CalledProcessError):
            return None
        with open(path, "rb") as f:
            data = f.read()
    count, triangles = struct.unpack_from("<ii", data)
    positions = array.array("f", data[8:8 + 12 * count])
    ids = array.array("i", data[8 + 12 * count:8 + 12 * count + 12 * triangles])
    points = vtkPoints()
    points.SetNumberOfPoints(count)
    for p in range(count):
        points.SetPoint(p, positions[3 * p], positions[3 * p + 1], positions[3 * p + 2])
    polys = vtkCellArray()
    for t in range(triangles):
        polys.InsertNextCell(3, ids[3 * t:3 * t + 3])
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    return mesh


def frames(mesh):
    """The mesh with normals, spherical UVs, MikkTSpace tangents and bitangents."""
    normals = vtkPolyDataNormals()
    normals.SetInputData(mesh)
    normals.SplittingOff()
    uv = vtkTextureMapToSphere()
    uv.SetInputConnection(normals.GetOutputPort())
    tangents = vtkTangentFrames()
    tangents.SetInputConnection(uv.GetOutputPort())
    tangents.Update()
    out = tangents.GetOutput()
    t4 = out.GetPointData().GetArray("MikkTSpaceTangents")
    n = out.GetPointData().GetNormals()
    bitangents = vtkFloatArray()
    bitangents.SetName("Bitangents")
    bitangents.SetNumberOfComponents(3)
    bitangents.SetNumberOfTuples(out.GetNumberOfPoints())
    for i in range(out.GetNumberOfPoints()):
        tx, ty, tz, w = t4.GetTuple4(i)
        nx, ny, nz = n.GetTuple3(i)
        bitangents.SetTuple3(i, w * (ny * tz - nz * ty), w * (nz * tx - nx * tz), w * (nx * ty - ny * tx))
    out.GetPointData().AddArray(bitangents)
    return out


def arrows(surface, vectors, colour, scale):
    """An actor with an arrow along `vectors` at every fourth point of `surface`."""
    mask = vtkMaskPoints()
    mask.SetInputData(surface)
    mask.SetOnRatio(4)
    mask.GenerateVerticesOff()
    arrow = vtkArrowSource()
    arrow.SetTipResolution(6)
    arrow.SetShaftResolution(6)
    glyphs = vtkGlyph3D()
    glyphs.SetInputConnection(mask.GetOutputPort())
    glyphs.SetSourceConnection(arrow.GetOutputPort())
    glyphs.SetInputArrayToProcess(1, 0, 0, 0, vectors)  # array 1: the orientation vectors
    glyphs.SetVectorModeToUseVector()
    glyphs.SetScaleModeToDataScalingOff()
    glyphs.SetScaleFactor(scale)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(glyphs.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(colour)
    return actor


def make_scene(mesh, offscreen=False):
    """The render window showing the frames of `mesh` (vtkPolyData with triangles)."""
    surface = frames(mesh)
    xyz = vtkFloatArray()  # the unit tangents as a 3-component array, for the glyphs
    xyz.DeepCopy(surface.GetPointData().GetArray("Tangents"))
    xyz.SetName("T")
    surface.GetPointData().AddArray(xyz)
    bounds = surface.GetBounds()
    scale = 0.06 * max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.ScalarVisibilityOff()
    body = vtkActor()
    body.SetMapper(mapper)
    body.GetProperty().SetColor(0.85, 0.85, 0.8)

    renderer = vtkRenderer()
    renderer.AddActor(body)
    renderer.AddActor(arrows(surface, "T", (0.9, 0.15, 0.1), scale))
    renderer.AddActor(arrows(surface, "Bitangents", (0.1, 0.75, 0.15), scale))
    renderer.AddActor(arrows(surface, "Normals", (0.15, 0.3, 0.95), scale))
    renderer.SetBackground(0.12, 0.14, 0.18)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]))
    camera.SetPosition(camera.GetFocalPoint()[0] + 2, camera.GetFocalPoint()[1] + 3, camera.GetFocalPoint()[2] + 10)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    camera.Zoom(1.3)

    window = vtkRenderWindow()
    window.SetSize(400, 400)
    window.AddRenderer(renderer)
    window.SetMultiSamples(0)  # identical pictures on every OpenGL
    window.SetOffScreenRendering(1 if offscreen else 0)
    return window



def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", help="render offscreen to this PNG file")
    args = parser.parse_args(argv)
    mesh = load_bunny()
    if mesh is None:
        print("TangentFramesGlyphs: node could not write the bunny (run scripts/setup.sh)", file=sys.stderr)
        return 1
    window = make_scene(mesh, offscreen=bool(args.output))
    return finish(window, args.output)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
