# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the glTF 2.0 test asset gltf/MirroredBricks.gltf (and gltf/bricks-normal.png):
two unit quads side by side in the xy plane, the right one mirrored in U, textured with the
brick albedo (../bricks-albedo.png) and a tangent-space normal map of the brick height
(OpenGL green, as glTF wants). glTF's V runs down the image: v = 0 on the quads' top edge.
The buffer is a base64 data URI. Run after MakeBrickTextures.py:
  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Testing/Data/MakeGLTFAsset.py
"""
import base64
import json
import os
import struct
import sys

from detailmapping import vtkHeightMapToNormalMap, vtkOIIOImageReader, vtkOIIOImageWriter

data = os.path.dirname(os.path.abspath(__file__)) if len(sys.argv) < 2 else sys.argv[1]
folder = os.path.join(data, "gltf")
os.makedirs(folder, exist_ok=True)

reader = vtkOIIOImageReader()
reader.SetFileName(os.path.join(data, "bricks-height.png"))
normals = vtkHeightMapToNormalMap()
normals.SetInputConnection(reader.GetOutputPort())
normals.SetHeightScale(0.02)
normals.SetSurfaceSize(1.0, 1.0)
normals.SetOutputEncodingToUnsignedChar()
writer = vtkOIIOImageWriter()
writer.SetInputConnection(normals.GetOutputPort())
writer.SetFileName(os.path.join(folder, "bricks-normal.png"))
writer.Write()

positions = [-1, -0.5, 0, 0, -0.5, 0, 0, 0.5, 0, -1, 0.5, 0,
             0, -0.5, 0, 1, -0.5, 0, 1, 0.5, 0, 0, 0.5, 0]
normal = [0, 0, 1] * 8
uvs = [0, 1, 1, 1, 1, 0, 0, 0,   # left: u left to right
       1, 1, 0, 1, 0, 0, 1, 0]   # right: mirrored
indices = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]
chunks = [struct.pack("24f", *positions), struct.pack("24f", *normal),
          struct.pack("16f", *uvs), struct.pack("12H", *indices)]
buffer = b"".join(chunks)
views, offset = [], 0
for chunk in chunks:
    views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(chunk)})
    offset += len(chunk)
document = {
    "asset": {"version": "2.0", "generator": "DetailMapping MakeGLTFAsset.py"},
    "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "MirroredBricks"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                "indices": 3, "material": 0}]}],
    "materials": [{"name": "bricks", "normalTexture": {"index": 0, "scale": 1.0},
                   "pbrMetallicRoughness": {"baseColorTexture": {"index": 1},
                                            "metallicFactor": 0.0, "roughnessFactor": 0.8}}],
    "textures": [{"source": 0}, {"source": 1}],
    "images": [{"uri": "bricks-normal.png"}, {"uri": "../bricks-albedo.png"}],
    "buffers": [{"byteLength": len(buffer),
                 "uri": "data:application/octet-stream;base64,"
                        + base64.b64encode(buffer).decode()}],
    "bufferViews": views,
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
         "min": [-1, -0.5, 0], "max": [1, 0.5, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 8, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 8, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5123, "count": 12, "type": "SCALAR"}],
}
with open(os.path.join(folder, "MirroredBricks.gltf"), "w") as out:
    json.dump(document, out, indent=1)
    out.write("\n")
