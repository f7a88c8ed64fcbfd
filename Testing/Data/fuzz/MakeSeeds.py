#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed inputs of the fuzz targets (Testing/Fuzz) into this folder:
seed-* files, small and valid, from which the fuzzers mutate. Inputs that once made a
target fail are kept beside them as regress-* files and are not written here.
Needs oiiotool (openimageio-tools) for the images.
  Testing/Data/fuzz/MakeSeeds.py"""
import os
import struct
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    os.makedirs(os.path.join(HERE, target), exist_ok=True)
    with open(os.path.join(HERE, target, name), "wb") as f:
        f.write(data)


def images():
    # FuzzImageToNormalMap: extension index, settings byte, float HeightScale, the file.
    extensions = [".png", ".exr", ".tif", ".tga", ".hdr", ".pnm", ".jpg", ".bmp"]
    kinds = {".png": ["uint8", "uint16"], ".exr": ["half", "float"], ".tif": ["uint16", "float"],
             ".tga": ["uint8"], ".hdr": ["float"], ".pnm": ["uint8"], ".jpg": ["uint8"],
             ".bmp": ["uint8"]}
    with tempfile.TemporaryDirectory() as temp:
        for index, ext in enumerate(extensions):
            for kind in kinds[ext]:
                channels = 3 if ext in (".hdr", ".jpg", ".bmp") else 1
                path = os.path.join(temp, "seed" + ext)
                subprocess.run(["oiiotool", "--pattern", "checker:width=2:height=2",
                                "4x4", str(channels), "-d", kind, "-o", path], check=True)
                with open(path, "rb") as f:
                    data = f.read()
                settings = 0 if kind != "half" else 0x80
                write("FuzzImageToNormalMap", "seed-%s-%s" % (ext[1:], kind),
                      bytes([index, settings]) + struct.pack("<f", 1.0) + data)


def meshes():
    # FuzzMeshToWarp: reader index (0 OBJ, 1 VTP, 2 PLY), settings byte, the file.
    quad_obj = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n")
    write("FuzzMeshToWarp", "seed-quad.obj", bytes([0, 0x62]) + quad_obj.encode())
    # The 11-line OBJ: an unused vertex makes VTK's reader give short arrays.
    unused = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\n"
              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n")
    write("FuzzMeshToWarp", "seed-unused-vertex.obj", bytes([0, 0x00]) + unused.encode())
    vtp = """<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="4" NumberOfPolys="2">
      <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">
        0 0 0 1 0 0 1 1 0.2 0 1 0</DataArray></Points>
      <PointData Normals="Normals" TCoords="UV" Scalars="h">
        <DataArray type="Float32" Name="Normals" NumberOfComponents="3" format="ascii">
          0 0 1 0 0 1 0 0 1 0 0 1</DataArray>
        <DataArray type="Float32" Name="UV" NumberOfComponents="2" format="ascii">
          0 0 1 0 1 1 0 1</DataArray>
        <DataArray type="Float32" Name="h" format="ascii">0 0.5 1 0.25</DataArray>
      </PointData>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 0 2 3</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3 6</DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
"""
    write("FuzzMeshToWarp", "seed-quad.vtp", bytes([1, 0x63]) + vtp.encode())
    ply = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
           "property float u\nproperty float v\nelement face 2\n"
           "property list uchar int vertex_indices\nend_header\n"
           "0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n1 1 0 0 0 1 1 1\n0 1 0 0 0 1 0 1\n"
           "3 0 1 2\n3 0 2 3\n")
    write("FuzzMeshToWarp", "seed-quad.ply", bytes([2, 0x22]) + ply.encode())


def bakes():
    # FuzzBaker: width, height, samples, padding, flags, 2-byte MaxRayDistance code, then the
    # low and the high mesh (point count, flags, points, arrays, triangle count, ids).
    def quad(z, with_uv, with_normals):
        flags = (0x02 if with_uv else 0) | (0x04 if with_normals else 0)
        data = bytes([4, flags])
        for x, y in ((0, 0), (32, 0), (32, 32), (0, 32)):  # fixed point: 32 is 1.0
            data += struct.pack("<bbb", x, y, z)
        if with_uv:
            data += bytes([4]) + struct.pack("<8b", 0, 0, 32, 0, 32, 32, 0, 32)
        if with_normals:
            data += bytes([4]) + struct.pack("<12b", *([0, 0, 32] * 4))
        # Two triangles; an id byte b means point b - 1.
        return data + bytes([2, 1, 2, 3, 1, 3, 4])
    settings = bytes([7, 7, 1, 2, 0]) + struct.pack("<H", 31)  # 8 x 8, MaxRayDistance 0.5
    write("FuzzBaker", "seed-quads", settings + quad(0, True, True) + quad(4, False, True))
    write("FuzzBaker", "seed-quads-computed-frames", bytes([3, 3, 2, 1, 0x05]) +
          struct.pack("<H", 31) + quad(0, True, False) + quad(-4, False, False))


images()
meshes()
bakes()
