# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the project's procedural test textures (tileable, 256x256):

  bricks-albedo.png  8-bit sRGB colour
  bricks-height.png  16-bit height, 1 on brick faces, 0.1 in the mortar, bevelled edges

Running bond: 4 bricks across, 8 courses, every other course shifted by half a brick.
Run with /usr/bin/python3 and the built package on PYTHONPATH:
  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Testing/Data/MakeBrickTextures.py
"""
import math
import os
import sys

from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT
from vtkmodules.vtkCommonDataModel import vtkImageData

from detailmapping import vtkOIIOImageWriter

SIZE = 256
BRICK_W, BRICK_H = 64, 32
MORTAR = 4.0   # mortar width in texels
BEVEL = 5.0    # width of the rounded brick edge in texels


def hash01(*values):
    """A deterministic pseudo-random number in [0, 1) for integer arguments."""
    h = 2166136261
    for v in values:
        h = ((h ^ (v & 0xffffffff)) * 16777619) & 0xffffffff
    h ^= h >> 13
    h = (h * 1274126177) & 0xffffffff
    return (h & 0xffffff) / float(1 << 24)


def value_noise(x, y, cell):
    """Tileable smooth noise on a lattice of `cell` texels."""
    n = SIZE // cell
    gx, gy = x / cell, y / cell
    ix, iy = int(math.floor(gx)), int(math.floor(gy))
    fx, fy = gx - ix, gy - iy
    sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    def v(i, j):
        return hash01(i % n, j % n, cell)
    top = v(ix, iy) * (1 - sx) + v(ix + 1, iy) * sx
    bottom = v(ix, iy + 1) * (1 - sx) + v(ix + 1, iy + 1) * sx
    return top * (1 - sy) + bottom * sy


def brick_at(x, y):
    """(brick column, course, distance to the nearest mortar line centre edge) at texel centre."""
    course = int(y // BRICK_H)
    shift = (BRICK_W // 2) * (course % 2)
    column = int(((x + shift) % SIZE) // BRICK_W)
    local_x = (x + shift) % BRICK_W
    local_y = y % BRICK_H
    # distance from the brick's own border (half the mortar lies on each side)
    edge = min(local_x, BRICK_W - local_x, local_y, BRICK_H - local_y)
    return column, course, edge


def main(out_dir):
    height = vtkImageData()
    height.SetDimensions(SIZE, SIZE, 1)
    height.AllocateScalars(VTK_UNSIGNED_SHORT, 1)
    albedo = vtkImageData()
    albedo.SetDimensions(SIZE, SIZE, 1)
    albedo.AllocateScalars(VTK_UNSIGNED_CHAR, 3)
    h_values = height.GetPointData().GetScalars()
    a_values = albedo.GetPointData().GetScalars()
    for j in range(SIZE):
        for i in range(SIZE):
            x, y = i + 0.5, j + 0.5
            column, course, edge = brick_at(x, y)
            rough = 0.6 * value_noise(x, y, 16) + 0.4 * value_noise(x, y, 4)
            inside = edge - MORTAR / 2
            if inside <= 0:
                h = 0.1 + 0.05 * rough
                colour = [200 - 20 * rough] * 3
            else:
                t = min(1.0, inside / BEVEL)
                bevel = math.sin(0.5 * math.pi * t)
                h = 0.1 + (0.85 + 0.1 * rough) * bevel
                tint = hash01(column, course, 7)
                base = (150 + 50 * tint, 60 + 25 * tint, 45 + 10 * tint)
                shade = 0.85 + 0.3 * rough
                colour = [min(255.0, c * shade) for c in base]
            p = j * SIZE + i
            h_values.SetValue(p, int(round(max(0.0, min(1.0, h)) * 65535)))
            for c in range(3):
                a_values.SetValue(3 * p + c, int(round(colour[c])))
    for image, name in ((albedo, "bricks-albedo.png"), (height, "bricks-height.png")):
        writer = vtkOIIOImageWriter()
        writer.SetInputData(image)
        writer.SetFileName(os.path.join(out_dir, name))
        if writer.Write() != 1:
            sys.exit("cannot write " + name)


if __name__ == "__main__":
    main(os.path.dirname(os.path.abspath(__file__)))
