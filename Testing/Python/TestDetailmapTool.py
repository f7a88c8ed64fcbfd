# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The detailmap command-line tool, run as a user runs it: every subcommand's output
checked against the filters it wraps, --help, progress lines, and one-line failures with a
non-zero exit status for bad input."""
import os
import subprocess

from vtkmodules.test import Testing
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from detailmapping import (vtkHeightMapToNormalMap, vtkOIIOImageReader, vtkTangentFrames,
                           vtkWarpByHeightMap)

TOOL = os.environ["DETAILMAP"]
COMMANDS = ("height2normal", "bake", "tangents", "displace", "render")


def run(*args):
    """(exit status, stdout, stderr) of detailmap ARGS."""
    done = subprocess.run([TOOL] + list(args), capture_output=True, text=True, timeout=300)
    return done.returncode, done.stdout, done.stderr


def temp(name):
    return os.path.join(Testing.VTK_TEMP_DIR, "TestDetailmapTool-" + name)


def data(name):
    return os.path.join(Testing.VTK_DATA_ROOT, name)


def read_image(path):
    reader = vtkOIIOImageReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def read_mesh(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write_plane(path, resolution=1, tcoords=True):
    plane = vtkPlaneSource()
    plane.SetResolution(resolution, resolution)
    plane.Update()
    mesh = plane.GetOutput()
    if not tcoords:
        mesh.GetPointData().SetTCoords(None)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    writer.Write()


class TestDetailmapTool(Testing.vtkTest):
    def assertFails(self, args, needle, status=1):
        code, _, err = run(*args)
        self.assertEqual(code, status, err)
        last = err.strip().splitlines()[-1]
        self.assertTrue(last.startswith("detailmap "), err)
        self.assertIn(needle, last)

    def testHelp(self):
        for command in COMMANDS:
            for flag in ("--help", "-h"):
                code, out, err = run(command, flag)
                self.assertEqual(code, 0, err)
                self.assertTrue(out.startswith("usage: detailmap " + command), out)
                self.assertEqual(err, "")
        code, _, err = run()
        self.assertEqual(code, 2)
        self.assertIn("usage", err)
        code, out, err = run("--help")
        self.assertEqual(code, 0, err)
        self.assertEqual(out, "usage: detailmap " + "|".join(COMMANDS) +
                         " ... (detailmap COMMAND --help)\n")
        code, _, err = run("nope")
        self.assertEqual(code, 2)
        self.assertTrue(err.startswith("usage: detailmap "), err)

    def testUnknownOption(self):
        # Every subcommand: exit status 2 and exactly one line, before --help is looked at.
        for command in COMMANDS:
            for args in (["--nope"], ["--nope", "--help"], ["--help", "--nope"]):
                code, out, err = run(command, *args)
                self.assertEqual(code, 2, err)
                self.assertEqual(out, "")
                self.assertEqual(err, "detailmap %s: unknown option --nope\n" % command)

    def testHeightToNormal(self):
        out = temp("normal.png")
        code, _, err = run("height2normal", data("bricks-height.png"), out, "--height-scale", "0.02",
                           "--kernel", "sobel", "--bits", "16")
        self.assertEqual(code, 0, err)
        # Not on a terminal: plain progress lines.
        self.assertIn("height2normal: vtkHeightMapToNormalMap 100%", err)
        expected = vtkHeightMapToNormalMap()
        expected.SetInputData(read_image(data("bricks-height.png")))
        expected.SetHeightScale(0.02)
        expected.SetKernelToSobel()
        expected.SetOutputEncodingToUnsignedShort()
        expected.Update()
        got = read_image(out).GetPointData().GetScalars()
        want = expected.GetOutput().GetPointData().GetScalars()
        self.assertEqual(got.GetNumberOfTuples(), want.GetNumberOfTuples())
        self.assertEqual(got.GetDataTypeAsString(), "unsigned short")
        for t in range(0, want.GetNumberOfTuples(), 97):
            self.assertEqual(got.GetTuple3(t), want.GetTuple3(t))

    def testRender(self):
        # The glTF asset, offscreen: the same picture as the GLTFViewer examples' baseline.
        out = temp("render.png")
        code, _, err = run("render", data(os.path.join("gltf", "MirroredBricks.gltf")), out)
        self.assertEqual(code, 0, err)
        self.assertIn("1 actor(s) drawn by vtkDetailMappingMapper", err)
        got = read_image(out)
        want = read_image(os.path.join(Testing.VTK_BASELINE_ROOT, "GLTFViewer.png"))
        self.assertEqual(got.GetDimensions(), want.GetDimensions())
        g, w = got.GetPointData().GetScalars(), want.GetPointData().GetScalars()
        worst = max(abs(g.GetComponent(t, c) - w.GetComponent(t, c))
                    for t in range(0, w.GetNumberOfTuples(), 7) for c in range(3))
        self.assertLessEqual(worst, 8, "differs from GLTFViewer.png by %g" % worst)
        self.assertFails(["render", temp("no-such.gltf"), out], "no such file")
        code, _, err = run("render", data(os.path.join("gltf", "MirroredBricks.gltf")), out,
                           "--size", "64", "32")
        self.assertEqual(code, 0, err)
        self.assertEqual(read_image(out).GetDimensions()[:2], (64, 32))

    def testMeshCommands(self):
        plane = temp("plane.vtp")
        write_plane(plane, resolution=4)
        framed = temp("framed.vtp")
        code, _, err = run("tangents", plane, framed)
        self.assertEqual(code, 0, err)
        tangents = read_mesh(framed).GetPointData().GetArray("MikkTSpaceTangents")
        self.assertIsNotNone(tangents)
        self.assertEqual(tangents.GetNumberOfComponents(), 4)
        for t in range(tangents.GetNumberOfTuples()):
            self.assertAlmostEqual(tangents.GetComponent(t, 0), 1.0, places=6)
            self.assertEqual(tangents.GetComponent(t, 3), 1.0)

        displaced = temp("displaced.vtp")
        code, _, err = run("displace", plane, data("bricks-height.png"), displaced,
                           "--height-scale", "0.1", "--mid-level", "0.5", "--subdivide", "2")
        self.assertEqual(code, 0, err)
        mesh = read_mesh(displaced)
        self.assertEqual(mesh.GetNumberOfPolys(), 4 * 4 * 2 * 16)
        warp = vtkWarpByHeightMap()
        warp.SetInputData(read_mesh(plane))
        warp.SetHeightMapData(read_image(data("bricks-height.png")))
        warp.SetHeightScale(0.1)
        warp.SetMidLevel(0.5)
        warp.Update()
        # The plane's own points are kept by the subdivision: they moved as the filter moves them.
        z = {}
        for p in range(warp.GetOutput().GetNumberOfPoints()):
            x, y, zz = warp.GetOutput().GetPoint(p)
            z[(round(x, 6), round(y, 6))] = zz
        matched = 0
        for p in range(mesh.GetNumberOfPoints()):
            x, y, zz = mesh.GetPoint(p)
            key = (round(x, 6), round(y, 6))
            if key in z:
                self.assertAlmostEqual(zz, z[key], places=6)
                matched += 1
        self.assertEqual(matched, 25)

        # Bake the displaced plane onto the flat one.
        prefix = temp("bake")
        code, out, err = run("bake", "--low", framed, "--high", displaced, "--out", prefix,
                             "--size", "64", "--max-distance", "0.2", "--padding", "2")
        self.assertEqual(code, 0, err)
        self.assertIn("4096 of 4096 texels covered", out)
        normals = read_image(prefix + "-normal.png")
        heights = read_image(prefix + "-height.exr")
        self.assertEqual(normals.GetDimensions(), (64, 64, 1))
        self.assertEqual(normals.GetPointData().GetScalars().GetDataTypeAsString(), "unsigned short")
        self.assertEqual(heights.GetPointData().GetScalars().GetDataTypeAsString(), "float")
        low, high = heights.GetPointData().GetScalars().GetRange()
        self.assertGreaterEqual(low, -0.05 - 1e-6)  # 0.1 * (h - 0.5) with h in [0, 1]
        self.assertLessEqual(high, 0.05 + 1e-6)
        self.assertGreater(high - low, 0.05)

    def testBadInput(self):
        self.assertFails(["height2normal", data("no-such.png"), temp("x.png")], "no such file")
        noise = temp("noise.png")
        with open(noise, "wb") as f:
            f.write(os.urandom(2048))
        self.assertFails(["height2normal", noise, temp("x.png")], noise)
        self.assertFails(["height2normal", data("bricks-height.png"), temp("x.png"),
                          "--size", "0", "1"], "SurfaceSize")
        self.assertFails(["height2normal", data("bricks-height.png"), temp("x.png"),
                          "--bits", "12"], "--bits", status=2)
        self.assertFails(["height2normal", data("bricks-height.png")], "IN and OUT", status=2)
        self.assertFails(["tangents", temp("no-such.vtp"), temp("x.vtp")], "no such file")
        bare = temp("bare.vtp")
        write_plane(bare, tcoords=False)
        self.assertFails(["tangents", bare, temp("x.vtp")], "texture coordinates")
        plane = temp("plane1.vtp")
        write_plane(plane)
        self.assertFails(["bake", "--low", bare, "--high", plane, "--out", temp("b")],
                         "texture coordinates")
        self.assertFails(["bake", "--low", plane, "--high", plane, "--out", temp("b"),
                          "--size", "0"], "Resolution")
        self.assertFails(["bake", "--low", plane, "--high", plane, "--out", temp("b"),
                          "--size", "20000"], "Resolution")
        self.assertFails(["bake", "--low", plane, "--high", plane, "--out", temp("b"),
                          "--max-distance", "0"], "MaxRayDistance")
        self.assertFails(["bake", "--low", plane, "--out", temp("b")], "--high", status=2)
        self.assertFails(["displace", plane, noise, temp("x.vtp")], noise)
        self.assertFails(["displace", plane, data("bricks-height.png"), temp("x.stl")],
                         "unknown mesh format")
        self.assertFails(["bake", "--nope"], "unknown option", status=2)

    def testHostileInput(self):
        """Inconsistent files and non-finite options: one line, no pipeline dump."""
        def one_line(args, needle, status=1):
            code, _, err = run(*args)
            self.assertEqual(code, status, err)
            last = err.strip().splitlines()[-1]
            self.assertTrue(last.startswith("detailmap "), err)
            self.assertIn(needle, last)
            for word in ("vtkInformation", "ERR|", "ERROR:", "Request:"):
                self.assertNotIn(word, err)

        # VTK's OBJ reader makes 4 texture coordinates for 5 points (one vertex unused).
        obj = temp("unused-vertex.obj")
        with open(obj, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\n"
                    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n")
        reader = vtkOBJReader()
        reader.SetFileName(obj)
        reader.Update()
        read = reader.GetOutput()
        if read.GetPointData().GetTCoords().GetNumberOfTuples() != read.GetNumberOfPoints():
            one_line(["tangents", obj, temp("x.vtp")], "4 tuples for 5 points")
        else:  # VTK 9.7's reader gives every point its coordinates: nothing hostile is left
            code, _, err = run("tangents", obj, temp("x.vtp"))
            self.assertEqual(code, 0, err)

        plane = vtkPlaneSource()
        plane.Update()
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(plane.GetOutput())
        writer.SetDataModeToAscii()
        ascii = temp("ascii.vtp")
        writer.SetFileName(ascii)
        writer.Write()
        with open(ascii) as f:
            text = f.read()
        # NumberOfComponents="-1": VTK's XML reader throws std::length_error.
        negative = temp("negative-components.vtp")
        with open(negative, "w") as f:
            f.write(text.replace('NumberOfComponents="2"', 'NumberOfComponents="-1"'))
        one_line(["tangents", negative, temp("x.vtp")], "error")
        # A triangle's point id past the end.
        polys = text.index("<Polys>")
        start = text.index(">", text.index('Name="connectivity"', polys)) + 1
        end = text.index("<", start)
        ids = text[start:end].split()
        ids[1] = "99"
        broken = temp("cell-past-end.vtp")
        with open(broken, "w") as f:
            f.write(text[:start] + " ".join(ids) + text[end:])
        one_line(["tangents", broken, temp("x.vtp")], "point id 99")
        one_line(["displace", broken, data("bricks-height.png"), temp("x.vtp")], "point id 99")
        one_line(["bake", "--low", broken, "--high", ascii, "--out", temp("b"), "--size", "8"],
                 "point id 99")

        height = data("bricks-height.png")
        for value in ("nan", "inf", "-inf"):
            one_line(["displace", ascii, height, temp("x.vtp"), "--height-scale", value],
                     "--height-scale", status=2)
            one_line(["displace", ascii, height, temp("x.vtp"), "--mid-level", value],
                     "--mid-level", status=2)
            one_line(["height2normal", height, temp("x.png"), "--height-scale", value],
                     "--height-scale", status=2)
            one_line(["bake", "--low", ascii, "--high", ascii, "--out", temp("b"),
                      "--max-distance", value], "--max-distance", status=2)
        one_line(["displace", ascii, height, temp("x.vtp"), "--height-scale", "1e30"],
                 "--height-scale", status=2)
        # Finite as a double, infinite as a ray's float.
        one_line(["bake", "--low", ascii, "--high", ascii, "--out", temp("b"), "--size", "8",
                  "--max-distance", "1e30"], "MaxRayDistance")
        one_line(["bake", "--low", ascii, "--high", ascii, "--out", temp("b"), "--size", "8",
                  "--padding", "-1"], "--padding", status=2)


if __name__ == "__main__":
    Testing.main([(TestDetailmapTool, "test")])
