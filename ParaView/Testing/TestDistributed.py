# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""Tangent Frames and Warp By Height Map on a surface split across MPI ranks give, at every
point, the arrays of the serial run:

    pvpython TestDistributed.py <DetailMappingParaView.so> <Testing/Data> <temporary folder>
        <pvbatch> <mpiexec>

It writes a textured sphere (one piece) with a point array "SourceId", each point's index in
that file: the global id the comparison maps points by, the same in every run (the ids
vtkGenerateGlobalIds gives depend on the partition). Then DistributedPipeline.py runs in
pvbatch serially and under `mpiexec -np 2`, each run under a timeout, with ParaView's
default request of one ghost level for surface pipelines turned off (the only ghost levels
are then those the filters ask for) and left on. Each point used by a
cell that is not a ghost (the points on the partition boundaries, on both sides of it,
included) must have the arrays and coordinates of a serial point with its SourceId, within
1e-6, and each serial point must be matched so; the cells that are not ghosts must be the
serial ones, once each. Without ghost levels asked upstream the points on the partition
boundaries have half their fans and fail. The second test puts the whole surface on rank 0
(no redistribution): rank 1's piece is empty, and the run must give the serial arrays with
no error or warning, and end. In every run Seam Preserving Decimation's pieces must meet,
with no open edge between them, and hold the target's triangles between them, and the image filters and
the baker give the serial image texel for texel. The last test
renders the surface as "Detail Mapping Surface" on 2 ranks, composited by IceT, and the
picture must match the serial one as VTK's regression tests compare pictures."""
import os
import re
import subprocess
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkFeatureEdges
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkFiltersTexture import vtkTextureMapToSphere
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import (vtkXMLImageDataWriter, vtkXMLPImageDataReader,
                                 vtkXMLPPolyDataReader, vtkXMLPolyDataReader,
                                 vtkXMLPolyDataWriter)
from vtkmodules.vtkImagingCore import vtkImageDifference

PLUGIN, DATA, TEMP, PVBATCH, MPIEXEC = sys.argv[1:6]
del sys.argv[1:6]
PIPELINE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "DistributedPipeline.py")
HEIGHT_MAP = os.path.join(DATA, "bricks-height.png")
# The height map as a VTK image file, whose reader reads the piece it is asked for.
HEIGHT_IMAGE = os.path.join(TEMP, "TestDistributed-heights.vti")
TIMEOUT = 180  # seconds a run may take (a few here) before it counts as a hang
TOLERANCE = 1e-6  # float32 arrays: the runs differ by 6e-8 (one rounding) here
GHOST_ARRAY = vtkDataSetAttributes.GhostArrayName()
DECIMATED = 2000  # DistributedPipeline.py's TargetNumberOfTriangles


def write_sphere(file_name, theta, phi):
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(theta)
    sphere.SetPhiResolution(phi)
    textured = vtkTextureMapToSphere()
    textured.SetInputConnection(sphere.GetOutputPort())
    textured.PreventSeamOn()
    textured.AutomaticSphereGenerationOff()  # the centre of each piece would differ
    textured.SetCenter(0.0, 0.0, 0.0)
    textured.Update()
    surface = textured.GetOutput()
    ids = vtkIdTypeArray()
    ids.SetName("SourceId")
    ids.SetNumberOfTuples(surface.GetNumberOfPoints())
    for i in range(surface.GetNumberOfPoints()):
        ids.SetValue(i, i)
    surface.GetPointData().AddArray(ids)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(file_name)
    writer.SetInputData(surface)
    assert writer.Write()


def launch_environment():
    """This process's environment without the MPI singleton's variables: pvpython started
    MPI for itself, and an mpiexec that inherits them exits at once."""
    keep = ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM")
    return {k: v for k, v in os.environ.items()
            if k in keep or not k.startswith(("OMPI_", "PMIX_", "OPAL_", "ORTE_"))}


def run_pipeline(prefix, input_file, ranks, *options):
    """Runs DistributedPipeline.py on `ranks` ranks (1: plain pvbatch); returns its output."""
    command = [PVBATCH, "--symmetric", PIPELINE, PLUGIN, input_file, HEIGHT_MAP, HEIGHT_IMAGE,
               prefix] + list(options)
    if ranks > 1:
        command = [MPIEXEC, "-np", str(ranks)] + command
    for name in ("frames.pvtp", "warp.pvtp", "decimated.pvtp", "normals.pvti", "heights.pvti",
                 "baked.pvti", "render.png"):
        if os.path.exists("%s-%s" % (prefix, name)):
            os.remove("%s-%s" % (prefix, name))
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         timeout=TIMEOUT, universal_newlines=True, env=launch_environment())
    if run.returncode != 0:
        raise AssertionError("%s exited with %d:\n%s" % (" ".join(command), run.returncode,
                                                          run.stdout[-4000:]))
    return run.stdout


def read(file_name):
    """All the pieces of a .pvtp file, in one vtkPolyData."""
    reader = vtkXMLPPolyDataReader()
    reader.SetFileName(file_name)
    reader.Update()
    return reader.GetOutput()


def is_ghost_cell(ghosts, cell):
    return ghosts is not None and \
        int(ghosts.GetValue(cell)) & vtkDataSetAttributes.DUPLICATECELL != 0


def compared_arrays(surface):
    """The point arrays both runs must agree on: all but the ghost marks."""
    data = surface.GetPointData()
    return sorted(data.GetArrayName(i) for i in range(data.GetNumberOfArrays())
                  if data.GetArrayName(i) != GHOST_ARRAY)


def point_values(surface, names, point):
    values = list(surface.GetPoint(point))
    for name in names:
        values += surface.GetPointData().GetArray(name).GetTuple(point)
    return values


def points_by_id(surface, names):
    """{SourceId: [values of each point with that id that a cell that is no ghost uses]},
    and the number of cells that are no ghosts, with their sorted SourceIds."""
    ghosts = surface.GetCellData().GetArray(GHOST_ARRAY)
    ids = surface.GetPointData().GetArray("SourceId")
    used, cells = set(), []
    for cell in range(surface.GetNumberOfCells()):
        if is_ghost_cell(ghosts, cell):
            continue
        points = surface.GetCell(cell).GetPointIds()
        corners = [points.GetId(k) for k in range(points.GetNumberOfIds())]
        used.update(corners)
        cells.append(tuple(sorted(int(ids.GetValue(p)) for p in corners)))
    table = {}
    for point in used:
        table.setdefault(int(ids.GetValue(point)), []).append(
            point_values(surface, names, point))
    return table, sorted(cells)


def worst_mismatch(values, candidates):
    """The largest difference between `values` and the closest of `candidates`."""
    return min(max(abs(a - b) for a, b in zip(values, other)) for other in candidates)


def open_edges(surface):
    """The edges of `surface` that are not shared by exactly two triangles, once points at
    the same place (the two sides of a partition boundary) are merged."""
    merged = vtkCleanPolyData()
    merged.SetInputData(surface)
    merged.SetTolerance(0.0)
    edges = vtkFeatureEdges()
    edges.SetInputConnection(merged.GetOutputPort())
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    return edges.GetOutput().GetNumberOfCells()


class TestDistributed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        png = vtkPNGReader()
        png.SetFileName(HEIGHT_MAP)
        image_writer = vtkXMLImageDataWriter()
        image_writer.SetFileName(HEIGHT_IMAGE)
        image_writer.SetInputConnection(png.GetOutputPort())
        assert image_writer.Write()
        cls.input_file = os.path.join(TEMP, "TestDistributed-input.vtp")
        write_sphere(cls.input_file, 96, 48)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(cls.input_file)
        reader.Update()
        cls.input_points = reader.GetOutput()
        cls.serial = os.path.join(TEMP, "TestDistributed-serial")
        run_pipeline(cls.serial, cls.input_file, 1, "--bake")

    def testSerialDecimation(self):
        self.assertDecimatedWhole(self.serial)

    def assertSameArrays(self, parallel_prefix):
        for name in ("frames", "warp"):
            serial = read("%s-%s.pvtp" % (self.serial, name))
            parallel = read("%s-%s.pvtp" % (parallel_prefix, name))
            names = compared_arrays(serial)
            self.assertEqual(compared_arrays(parallel), names, name)
            self.assertIn("MikkTSpaceTangents", names)
            expected, expected_cells = points_by_id(serial, names)
            found, found_cells = points_by_id(parallel, names)
            self.assertEqual(found_cells, expected_cells,
                             "%s: the cells that are not ghosts are not the serial ones" % name)
            self.assertEqual(set(found), set(expected), name)
            bad = []
            for source_id, points in found.items():
                for values in points:  # every parallel point has a serial twin...
                    error = worst_mismatch(values, expected[source_id])
                    if error > TOLERANCE:
                        bad.append((error, source_id))
                for values in expected[source_id]:  # ...and every serial point one
                    error = worst_mismatch(values, points)
                    if error > TOLERANCE:
                        bad.append((error, source_id))
            if bad:
                self.fail("%s: %d point(s) differ from the serial run by more than %g; the "
                          "worst (difference, SourceId): %s" % (name, len(bad), TOLERANCE,
                                                                sorted(bad)[-5:]))

    def assertDecimatedWhole(self, prefix):
        """Seam Preserving Decimation's pieces meet (no open edge between them), hold the
        target's triangles between them, and keep input points only."""
        decimated = read(prefix + "-decimated.pvtp")
        self.assertEqual(open_edges(decimated), 0, "the decimated pieces do not meet")
        triangles = decimated.GetNumberOfCells()
        self.assertGreater(triangles, 0.9 * DECIMATED)
        self.assertLess(triangles, 1.1 * DECIMATED)
        ids = decimated.GetPointData().GetArray("SourceId")
        for point in range(decimated.GetNumberOfPoints()):
            original = self.input_points.GetPoint(int(ids.GetValue(point)))
            self.assertEqual(decimated.GetPoint(point), original)

    def assertSameImages(self, prefix):
        """Height Map To Normal Map, Normal Map To Height Map and Normal Map Baker give the
        serial image, texel for texel, however the image is split."""
        for name, tolerance in (("normals", 1e-6), ("heights", 1e-5), ("baked", 1e-6)):
            images = []
            for run in (self.serial, prefix):
                reader = vtkXMLPImageDataReader()
                reader.SetFileName("%s-%s.pvti" % (run, name))
                reader.Update()
                images.append(reader.GetOutput())
            serial, parallel = images
            self.assertEqual(parallel.GetExtent(), serial.GetExtent(), name)
            if prefix != self.serial and "no-redistribute" not in prefix:
                pieces = vtkXMLPImageDataReader()
                pieces.SetFileName("%s-%s.pvti" % (prefix, name))
                pieces.UpdateInformation()
                self.assertEqual(pieces.GetNumberOfPieces(), 2, name)
            a = serial.GetPointData().GetScalars()
            b = parallel.GetPointData().GetScalars()
            worst = max(abs(a.GetComponent(t, c) - b.GetComponent(t, c))
                        for t in range(a.GetNumberOfTuples())
                        for c in range(a.GetNumberOfComponents()))
            print("%s: largest difference from the serial image %g" % (name, worst))
            self.assertLessEqual(worst, tolerance * max(1.0, max(abs(v) for v in a.GetRange())),
                                 name)

    def assertTwoRanks(self, prefix, *options):
        run_pipeline(prefix, self.input_file, 2, "--bake", *options)
        self.assertSameArrays(prefix)
        self.assertDecimatedWhole(prefix)
        self.assertSameImages(prefix)
        # The run did split the surface: two pieces, each with cells of its own.
        reader = vtkXMLPPolyDataReader()
        reader.SetFileName(prefix + "-warp.pvtp")
        reader.UpdateInformation()
        self.assertEqual(reader.GetNumberOfPieces(), 2)
        for piece in range(2):
            reader.UpdatePiece(piece, 2, 0)
            self.assertGreater(reader.GetOutput().GetNumberOfCells(), 1000)

    def testTwoRanks(self):
        """Only the ghost levels the filters ask for: none without their requests."""
        self.assertTwoRanks(os.path.join(TEMP, "TestDistributed-2ranks"),
                            "--paraview-ghost-levels", "0")

    def testTwoRanksParaViewGhostLevel(self):
        """ParaView's own request (one ghost level for surfaces) on top of the filters'."""
        self.assertTwoRanks(os.path.join(TEMP, "TestDistributed-2ranks-pv"))

    def testEmptyRank(self):
        prefix = os.path.join(TEMP, "TestDistributed-empty-rank")
        output = run_pipeline(prefix, self.input_file, 2, "--no-redistribute",
                              "--paraview-ghost-levels", "0")
        # VTK's messages, as ParaView's log prints them and as VTK does.
        for word in ("ERR|", "WARN|", "ERROR", "Warning"):
            self.assertNotIn(word, output)
        self.assertSameArrays(prefix)
        self.assertDecimatedWhole(prefix)

    def testRepresentationTwoRanks(self):
        """The representation on 2 ranks, composited, against the serial picture."""
        pictures = []
        for ranks in (1, 2):
            prefix = os.path.join(TEMP, "TestDistributed-render-%d" % ranks)
            output = run_pipeline(prefix, self.input_file, ranks, "--render")
            # Each rank rendered a piece of its own.
            # (The ranks' lines can interleave in the output.)
            cells = [int(n) for n in re.findall(r"rank \d+ rendered (\d+) cells", output)]
            self.assertEqual(len(cells), ranks, output[-2000:])
            self.assertGreater(min(cells), 1000 if ranks > 1 else 8000, output[-2000:])
            print("%d rank(s): cells rendered per rank %s" % (ranks, cells))
            reader = vtkPNGReader()
            reader.SetFileName(prefix + "-render.png")
            reader.Update()
            pictures.append(reader)
        scalars = pictures[1].GetOutput().GetPointData().GetScalars()
        lit = sum(1 for i in range(scalars.GetNumberOfTuples()) if max(scalars.GetTuple3(i)) > 24)
        self.assertGreater(lit, 0.2 * scalars.GetNumberOfTuples(), "the picture is black")
        difference = vtkImageDifference()
        difference.SetInputConnection(pictures[1].GetOutputPort())
        difference.SetImageConnection(pictures[0].GetOutputPort())
        difference.Update()
        print("2 ranks against 1: thresholded error %g, error %g"
              % (difference.GetThresholdedError(), difference.GetError()))
        self.assertLess(difference.GetThresholdedError(), 0.15)


if __name__ == "__main__":
    unittest.main(verbosity=2)
