# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The pipeline TestDistributed.py runs once serially and once on several ranks, in pvbatch:

    [mpiexec -np N] pvbatch --symmetric DistributedPipeline.py <DetailMappingParaView.so>
        <input.vtp> <height map> <heights.vti> <output prefix> [--no-redistribute]
        [--paraview-ghost-levels G] [--bake] [--render]

    XML PolyData Reader (input.vtp: one piece, so rank 0 reads all of it)
      -> Redistribute DataSet -> Extract Surface (the surface split across the ranks)
      -> Ghost Cells Generator (BuildIfRequired: only the ghost levels asked downstream)
      -> Tangent Frames -> Warp By Height Map (RecomputeNormals: the fan of every point)
      -> (from the ghost cells generator) Seam Preserving Decimation to 2,000 triangles
    XML Image Data Reader (the height map as heights.vti: it reads the piece of the image it is
      asked for) -> Height Map To Normal Map -> Normal Map To Height Map
    with --bake: XML PolyData Reader -> Seam Preserving Decimation -> Tangent Frames (low
      poly), and XML PolyData Reader -> Warp By Height Map (high poly) -> Normal Map Baker

Each filter's output is written, a piece a rank (ghost cells included, marked in vtkGhostType),
to <output prefix>-frames.pvtp, <output prefix>-warp.pvtp and <output prefix>-decimated.pvtp,
and the images to <output prefix>-normals.pvti, <output prefix>-heights.pvti and
<output prefix>-baked.pvti (a piece of the image a rank, as the pipeline splits images). (servermanager.Fetch would
gather them through VTK's legacy format, which drops the 3-component Tangents.) With --no-redistribute
the reader's pieces go on as they are: rank 0 holds everything, the other ranks nothing.
With --render, Tangent Frames' output is also shown as "Detail Mapping Surface" (parallax
occlusion with self-shadowing, the height map from a PNG reader in the pipeline) and saved to <output prefix>-render.png: each rank renders
its piece, and ParaView composites them (IceT).

ParaView itself asks every surface pipeline it updates in parallel for G ghost levels, 1 by
default (vtkProcessModule's DefaultMinimumGhostLevelsToRequestForUnstructuredPipelines);
--paraview-ghost-levels sets G on every rank (hence --symmetric), and with G = 0 the only
ghost levels are those the filters ask for, as in a VTK pipeline of one's own.
Run by pvbatch, which puts Debian's VTK 9.1 modules ahead of PYTHONPATH: the folders of
PYTHONPATH (ParaView's Python modules, scripts/paraview-env.sh) go first again."""
import os
import sys

for folder in reversed(os.environ.get("PYTHONPATH", "").split(os.pathsep)):
    if folder:
        sys.path.insert(0, folder)

from paraview.simple import *  # noqa: E402,F401,F403


# Seam Preserving Decimation's TargetNumberOfTriangles (TestDistributed.py reads it).
DECIMATED = 2000


def bake(input_file, height_map, file_name):
    # The baker asks for both meshes whole: from the reader, every rank reads all of them.
    # (The mirrored texture coordinates overlap: the baker warns of contested texels.)
    reader = XMLPolyDataReader(FileName=[input_file])
    low = TangentFrames(Input=SeamPreservingDecimation(Input=reader, TargetNumberOfTriangles=600))
    high = WarpByHeightMap(Input=reader, HeightMapFileName=height_map, HeightScale=0.02,
                           MidLevel=0.5)
    baker = NormalMapBaker(LowPoly=low, HighPoly=high, Resolution=[64, 32], MaxRayDistance=0.05)
    SaveData(file_name, proxy=baker)


def render(frames, height_map, file_name):
    view = CreateRenderView()
    view.ViewSize = [200, 200]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    display = Show(frames, view)
    display.ColorArrayName = ["POINTS", ""]
    display.DiffuseColor = [0.72, 0.45, 0.35]
    display.SetRepresentationType("Detail Mapping Surface")
    display.Technique = "Parallax Occlusion"
    # From the pipeline: the reader would give each rank a piece of the image, were the
    # whole not asked for.
    display.HeightMap = PNGSeriesReader(FileNames=[height_map])
    display.HeightScale = 0.04
    display.MidLevel = 0.5
    display.SelfShadowing = 1
    view.CameraPosition = [1.2, -1.6, 1.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    SaveScreenshot(file_name, view, ImageResolution=[200, 200])
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    local = frames.GetClientSideObject().GetOutputDataObject(0)
    print("rank %d rendered %d cells" % (vtkProcessModule.GetProcessModule().GetPartitionId(),
                                         local.GetNumberOfCells()))
    Delete(view)


def main(argv):
    plugin, input_file, height_map, height_image, prefix = argv[:5]
    options = argv[5:]
    redistribute = "--no-redistribute" not in options
    if "--paraview-ghost-levels" in options:
        from paraview.modules.vtkRemotingCore import vtkProcessModule
        levels = int(options[options.index("--paraview-ghost-levels") + 1])
        vtkProcessModule.SetDefaultMinimumGhostLevelsToRequestForUnstructuredPipelines(levels)
    LoadPlugin(plugin, remote=True, ns=globals())
    surface = XMLPolyDataReader(FileName=[input_file])
    if redistribute:
        surface = ExtractSurface(Input=RedistributeDataSet(Input=surface))
    ghosts = GhostCellsGenerator(Input=surface, BuildIfRequired=1, MinimumNumberOfGhosts=0)
    frames = TangentFrames(Input=ghosts)
    warp = WarpByHeightMap(Input=frames, HeightMapFileName=height_map, HeightScale=0.05,
                           MidLevel=0.5, Interpolation="Cubic")
    decimated = SeamPreservingDecimation(Input=ghosts, TargetNumberOfTriangles=DECIMATED)
    if "--render" in options:
        render(frames, height_map, prefix + "-render.png")
    normals = HeightMapToNormalMap(Input=XMLImageDataReader(FileName=[height_image]),
                                   HeightScale=0.05)
    heights = NormalMapToHeightMap(Input=normals, HeightScale=0.05)
    SaveData(prefix + "-normals.pvti", proxy=normals)
    SaveData(prefix + "-heights.pvti", proxy=heights)
    if "--bake" in options:
        bake(input_file, height_map, prefix + "-baked.pvti")

    for name, proxy in (("frames", frames), ("warp", warp), ("decimated", decimated)):
        # No ghost level from the writer (ParaView's asks for one by default): the ghost cells
        # in the files are those the filters asked for.
        SaveData("%s-%s.pvtp" % (prefix, name), proxy=proxy, GhostLevel=0)
    return 0


if __name__ == "__main__":
    # sys.exit(0) would leave rank 0 before pvbatch finalizes MPI: the other ranks would wait
    # in its barrier until mpiexec kills them.
    if main(sys.argv[1:]) != 0:
        sys.exit(1)
