# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Dense displacement mapping: a textured sphere, subdivided, displaced by a height map.

The pipeline a user copies for true geometric detail (silhouettes included):

    vtkTexturedSphereSource -> vtkTriangleFilter -> vtkLinearSubdivisionFilter
        -> vtkWarpByHeightMap (+ height map on port 1) -> mapper

Each linear subdivision splits every triangle in four. Displacement needs about one
vertex per texel across the features that should show in the silhouette; shading
detail between vertices comes from the recomputed normals. Try --adaptive for
vtkAdaptiveSubdivisionFilter, which splits until no edge is longer than --max-edge.

    /usr/bin/python3 DisplacedSphere.py [--height-map FILE] [--height-scale 0.15]
        [--mid-level 0.5] [--subdivisions 2 | --adaptive --max-edge 0.02]
        [--screenshot out.png]

Without --height-map a procedural rock map (fractal value noise) is used. Any image
vtkOIIOImageReader reads works; 16-bit and float maps keep their precision.
"""
import argparse
import math
import sys

from vtkmodules.vtkCommonCore import VTK_FLOAT
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersModeling import vtkAdaptiveSubdivisionFilter, vtkLinearSubdivisionFilter
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from ExampleOutput import finish
from detailmapping import vtkOIIOImageReader, vtkWarpByHeightMap


def rock_map(width=512, height=256, octaves=5, seed=7):
    """Fractal value noise in [0, 1], periodic in u so the sphere's seam does not show,
    and 0.5 at the poles."""
    def lattice(i, j, o):
        n = (i * 374761393 + j * 668265263 + o * 2147483647 + seed * 144665) & 0xFFFFFFFF
        n = ((n ^ (n >> 13)) * 1274126177) & 0xFFFFFFFF
        return (n & 0xFFFF) / 65535.0

    def noise(u, v, cells, o):
        x, y = u * cells, v * cells / 2
        i, j = int(math.floor(x)), int(math.floor(y))
        fx, fy = x - i, y - j
        sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
        a, b = lattice(i % cells, j, o), lattice((i + 1) % cells, j, o)
        c, d = lattice(i % cells, j + 1, o), lattice((i + 1) % cells, j + 1, o)
        return (a + (b - a) * sx) * (1 - sy) + (c + (d - c) * sx) * sy

    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    image.AllocateScalars(VTK_FLOAT, 1)
    scalars = image.GetPointData().GetScalars()
    for j in range(height):
        v = (j + 0.5) / height  # texel centres, as DetailMapping samples them
        for i in range(width):
            u = (i + 0.5) / width
            h, amplitude, total = 0.0, 1.0, 0.0
            for o in range(octaves):
                h += amplitude * noise(u, v, 8 << o, o)
                total += amplitude
                amplitude *= 0.5
            # Fade to the mid level at the poles, where the sphere's UVs are singular and
            # points of the same position have different u.
            fade = min(1.0, 3.0 * math.sin(math.pi * v))
            scalars.SetValue(j * width + i, 0.5 + fade * ((h / total) ** 1.5 - 0.5))
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--height-map", help="image file; default: a procedural rock map")
    parser.add_argument("--height-scale", type=float, default=0.15, help="HeightScale")
    parser.add_argument("--mid-level", type=float, default=0.5, help="MidLevel")
    parser.add_argument("--subdivisions", type=int, default=2, help="linear subdivisions")
    parser.add_argument("--adaptive", action="store_true", help="use vtkAdaptiveSubdivisionFilter")
    parser.add_argument("--max-edge", type=float, default=0.02, help="adaptive: longest edge")
    parser.add_argument("--screenshot", help="render off screen to this PNG and exit")
    args = parser.parse_args()

    if args.height_map:
        reader = vtkOIIOImageReader()
        reader.SetFileName(args.height_map)
        reader.Update()
        height_map = reader.GetOutput()
    else:
        height_map = rock_map()

    sphere = vtkTexturedSphereSource()
    sphere.SetThetaResolution(96)
    sphere.SetPhiResolution(48)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(sphere.GetOutputPort())
    if args.adaptive:
        subdivide = vtkAdaptiveSubdivisionFilter()
        subdivide.SetMaximumEdgeLength(args.max_edge)
    else:
        subdivide = vtkLinearSubdivisionFilter()
        subdivide.SetNumberOfSubdivisions(args.subdivisions)
    subdivide.SetInputConnection(triangles.GetOutputPort())

    warp = vtkWarpByHeightMap()
    warp.SetInputConnection(subdivide.GetOutputPort())
    warp.SetHeightMapData(height_map)
    warp.SetHeightScale(args.height_scale)
    warp.SetMidLevel(args.mid_level)
    warp.SetInterpolationToCubic()
    warp.Update()
    print("%d points, %d triangles" % (warp.GetOutput().GetNumberOfPoints(),
                                      warp.GetOutput().GetNumberOfCells()))

    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(warp.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.62, 0.58, 0.52)
    actor.RotateX(-75)  # the UV poles (z axis) up and down, not facing the camera
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.1, 0.1, 0.12)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Zoom(1.4)
    window = vtkRenderWindow()
    window.SetSize(400, 400)
    window.AddRenderer(renderer)
    window.SetMultiSamples(0)  # identical pictures on every OpenGL
    window.SetOffScreenRendering(1 if args.screenshot else 0)
    return finish(window, args.screenshot)


if __name__ == "__main__":
    sys.exit(main())
