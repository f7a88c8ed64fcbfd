# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""An independent baker: Blender (Debian's `blender`, 3.4, Cycles) bakes a tangent-space
normal map of a low/high pair (Testing/Blender/bake_pair.py writes both meshes as OBJ), and
vtkNormalMapBaker bakes the same pair from those files. Over the texels where both bakers
hit, the angle between the two maps' tangent-space normals is reported (mean, 95th
percentile) and must be small: both encode in the MikkTSpace standard frame. The same maps
re-encoded in the old per-pixel orthonormal frame are reported too, for comparison.
Skips (exit code 125) when blender is not installed."""
import math
import os
import shutil
import subprocess
import sys

SKIP = 125
HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 256


def temp_dir():
    if "-T" in sys.argv:
        return sys.argv[sys.argv.index("-T") + 1]
    return "."


def angle(a, b):
    la = math.sqrt(sum(x * x for x in a))
    lb = math.sqrt(sum(x * x for x in b))
    d = sum(x * y for x, y in zip(a, b)) / (la * lb)
    return math.degrees(math.acos(max(-1.0, min(1.0, d))))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def normalize(a):
    length = math.sqrt(dot(a, a))
    return tuple(x / length for x in a)


def stats(values):
    values = sorted(values)
    return sum(values) / len(values), values[int(0.95 * (len(values) - 1))], values[-1]


def main():
    blender = shutil.which("blender")
    if not blender:
        print("SKIP: blender is not installed (apt-get install blender): no independent bake")
        return SKIP
    from vtkmodules.vtkIOGeometry import vtkOBJReader

    from detailmapping import vtkNormalMapBaker, vtkOIIOImageReader, vtkTangentFrames

    out = os.path.join(temp_dir(), "TestBlenderBake")
    os.makedirs(out, exist_ok=True)
    run = subprocess.run([blender, "-b", "--factory-startup", "--python",
                          os.path.join(HERE, "..", "Blender", "bake_pair.py"), "--", out,
                          str(SIZE)], capture_output=True, text=True, timeout=600)
    exr = os.path.join(out, "blender-normals.exr")
    if run.returncode != 0 or not os.path.exists(exr):
        print(run.stdout[-3000:], run.stderr[-3000:])
        print("FAILED: blender did not bake")
        return 1

    readers = {}
    for name in ("low", "high"):
        reader = vtkOBJReader()
        reader.SetFileName(os.path.join(out, name + ".obj"))
        reader.Update()
        readers[name] = reader
    frames = vtkTangentFrames()
    frames.SetInputConnection(readers["low"].GetOutputPort())
    baker = vtkNormalMapBaker()
    baker.SetLowPolyConnection(frames.GetOutputPort())
    baker.SetHighPolyConnection(readers["high"].GetOutputPort())
    baker.SetResolution(SIZE, SIZE)
    baker.SetMaxRayDistance(0.1)
    baker.SetPadding(0)
    baker.OutputTangentFramesOn()
    baker.Update()
    ours = baker.GetOutput().GetPointData()
    normals, coverage = ours.GetArray("Normals"), ours.GetArray("Coverage")
    frame_n, frame_t = ours.GetArray("FrameNormals"), ours.GetArray("FrameTangents")

    image = vtkOIIOImageReader()
    image.SetFileName(exr)
    image.Update()
    theirs = image.GetOutput().GetPointData().GetScalars()
    dims = image.GetOutput().GetDimensions()
    if dims[0] != SIZE or dims[1] != SIZE:
        print("FAILED: Blender's map is", dims)
        return 1

    standard, orthonormal = [], []
    for t in range(SIZE * SIZE):
        if coverage.GetValue(t) < 1.0:
            continue
        c = [theirs.GetComponent(t, k) for k in range(3)]
        b = tuple(2.0 * x - 1.0 for x in c)
        if abs(math.sqrt(dot(b, b)) - 1.0) > 0.05:
            continue  # Blender's ray missed (background 0, 0, 0)
        n = normals.GetTuple3(t)
        standard.append(angle(n, b))
        # The same normal in the old frame: decode ours in the MikkTSpace frame, then
        # re-encode with N normalized, T Gram-Schmidt'ed, B = w cross(N, T).
        vn, vt4 = frame_n.GetTuple3(t), frame_t.GetTuple4(t)
        vt, w = vt4[:3], (-1.0 if vt4[3] < 0.0 else 1.0)
        vb = tuple(w * x for x in cross(vn, vt))
        obj = normalize(tuple(n[0] * vt[k] + n[1] * vb[k] + n[2] * vn[k] for k in range(3)))
        on = normalize(vn)
        ot = normalize(tuple(vt[k] - on[k] * dot(on, vt) for k in range(3)))
        ob = tuple(w * x for x in cross(on, ot))
        orthonormal.append(angle((dot(obj, ot), dot(obj, ob), dot(obj, on)), b))
    if len(standard) < 0.5 * SIZE * SIZE:
        print("FAILED: only", len(standard), "texels where both bakers hit")
        return 1
    mean, p95, worst = stats(standard)
    omean, op95, oworst = stats(orthonormal)
    print(f"{len(standard)} texels where both hit; vtkNormalMapBaker vs Blender 3.4: "
          f"mean {mean:.3f} deg, p95 {p95:.3f} deg, max {worst:.3f} deg")
    print(f"the old orthonormal frame vs Blender: mean {omean:.3f} deg, p95 {op95:.3f} deg, "
          f"max {oworst:.3f} deg")
    # Measured (256x256, 57344 texels): 0.014 deg mean, 0.005 deg p95 (a few texels near the
    # poles, where the two bakers' rays meet the high-poly at different points, reach 9.6);
    # the old frame: 0.109 deg mean, 0.247 deg p95, which these bounds reject.
    ok = mean < 0.05 and p95 < 0.05
    if not ok:
        print("FAILED: the bakes differ more than 0.05 deg mean or at the 95th percentile")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
