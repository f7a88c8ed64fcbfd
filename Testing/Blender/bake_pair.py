# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Run by Blender (blender -b --factory-startup --python bake_pair.py -- <outdir> <size>):
makes a low/high pair, exports both as OBJ (positions, smooth normals, UVs) and bakes the
high-poly's normals into a tangent-space map of the low-poly with Cycles (MikkTSpace, OpenGL
green, selected to active), saved as linear float OpenEXR. Texels no ray hit stay (0, 0, 0)."""
import math
import sys

import bmesh
import bpy

out, size = sys.argv[sys.argv.index("--") + 1], int(sys.argv[sys.argv.index("--") + 2])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 1
# Debian's Blender is built without OpenImageDenoise: with denoising on (the default),
# Cycles bakes nothing and renders fail ("Build without OpenImageDenoiser").
scene.cycles.use_denoising = False


def triangulated_sphere(name, segments, rings, subdivisions=0, bumps=0.0):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bm.loops.layers.uv.new("UVMap")
    bmesh.ops.create_uvsphere(bm, u_segments=segments, v_segments=rings, radius=1.0, calc_uvs=True)
    if subdivisions:
        bmesh.ops.subdivide_edges(bm, edges=bm.edges[:], cuts=subdivisions, use_grid_fill=True)
    for v in bm.verts:
        p = v.co.normalized()
        r = 1.0 + bumps * math.sin(7.0 * p.x) * math.sin(6.0 * p.y + 0.5) * math.sin(5.0 * p.z + 1.0)
        v.co = p * r
    bmesh.ops.triangulate(bm, faces=bm.faces[:])
    bm.to_mesh(mesh)
    bm.free()
    for polygon in mesh.polygons:
        polygon.use_smooth = True
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    scene.collection.objects.link(obj)
    return obj


low = triangulated_sphere("low", 12, 8)
high = triangulated_sphere("high", 192, 128, bumps=0.04)

image = bpy.data.images.new("bake", size, size, float_buffer=True, alpha=False)
image.colorspace_settings.name = "Non-Color"
image.generated_color = (0.0, 0.0, 0.0, 1.0)
material = bpy.data.materials.new("bake")
material.use_nodes = True
node = material.node_tree.nodes.new("ShaderNodeTexImage")
node.image = image
material.node_tree.nodes.active = node
low.data.materials.append(material)
surface = bpy.data.materials.new("surface")
surface.use_nodes = True  # a Principled BSDF: Cycles bakes the shading normal of a closure
high.data.materials.append(surface)

for obj in (low, high):
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.wm.obj_export(filepath=f"{out}/{obj.name}.obj", export_selected_objects=True,
                          export_normals=True, export_uv=True, export_materials=False,
                          export_triangulated_mesh=True, apply_modifiers=True)

bpy.ops.object.select_all(action="DESELECT")
high.select_set(True)
low.select_set(True)
bpy.context.view_layer.objects.active = low
bake = scene.render.bake
bake.use_selected_to_active = True
bake.cage_extrusion = 0.1
bake.max_ray_distance = 0.2
bake.margin = 0
bake.normal_space = "TANGENT"
bake.normal_r, bake.normal_g, bake.normal_b = "POS_X", "POS_Y", "POS_Z"
bpy.ops.object.bake(type="NORMAL")
image.filepath_raw = f"{out}/blender-normals.exr"
image.file_format = "OPEN_EXR"
image.save()
print("baked", f"{out}/blender-normals.exr")
