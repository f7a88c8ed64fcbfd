# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Run by Blender (blender -b --factory-startup --python bake_pair.py -- <outdir> <size>
[--pair <low.obj> <high.obj>] [--distance <d>] [--threads <n>...]): makes a low/high pair,
exports both as OBJ (positions, smooth normals, UVs) and bakes the high-poly's normals into
a tangent-space map of the low-poly with Cycles (MikkTSpace, OpenGL green, selected to
active, 1 sample a texel), saved as linear float OpenEXR. Texels no ray hit stay (0, 0, 0).

--pair imports the two meshes from OBJ files instead (smooth-shaded with the files'
normals), and exports nothing. --distance gives the rays' reach: a cage extruded by d, rays
of 2d (default 0.1; vtkNormalMapBaker's MaxRayDistance d, both ways). --threads (for
Benchmarks/BenchNormalMapBaker) bakes once on each thread count given, in turn, and prints
"bake_seconds <threads> <seconds>" for each: the time of the bake operator alone (scene
sync, BVH build and the bake), not Blender's start-up or the meshes' making."""
import math
import sys
import time

import bmesh
import bpy

args = sys.argv[sys.argv.index("--") + 1:]
out, size = args[0], int(args[1])
pair = args[args.index("--pair") + 1:args.index("--pair") + 3] if "--pair" in args else None
distance = float(args[args.index("--distance") + 1]) if "--distance" in args else 0.1
thread_counts = []
if "--threads" in args:
    thread_counts = [int(t) for t in args[args.index("--threads") + 1:] if t.isdigit()]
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


def imported(name, path):
    bpy.ops.wm.obj_import(filepath=path, forward_axis="Y", up_axis="Z")
    obj = bpy.context.selected_objects[0]
    obj.name = name
    mesh = obj.data
    mesh.polygons.foreach_set("use_smooth", [True] * len(mesh.polygons))
    mesh.update()
    return obj


if pair:
    low, high = imported("low", pair[0]), imported("high", pair[1])
else:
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

for obj in (low, high) if not pair else ():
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
bake.cage_extrusion = distance
bake.max_ray_distance = 2 * distance
bake.margin = 0
bake.normal_space = "TANGENT"
bake.normal_r, bake.normal_g, bake.normal_b = "POS_X", "POS_Y", "POS_Z"
for threads in thread_counts:
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    start = time.perf_counter()
    bpy.ops.object.bake(type="NORMAL")
    print("bake_seconds", threads, time.perf_counter() - start, flush=True)
if not thread_counts:
    bpy.ops.object.bake(type="NORMAL")
image.filepath_raw = f"{out}/blender-normals.exr"
image.file_format = "OPEN_EXR"
image.save()
print("baked", f"{out}/blender-normals.exr")
