# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""vtkDetailMappingMapper from Python: the class and its constants are wrapped, and it
renders parallax-occlusion mapping on a plane with analytic tangents, falling back with a
warning when the height map is unusable."""
import math

from vtkmodules.test import Testing
from vtkmodules.vtkCommonCore import VTK_FLOAT, vtkCommand, vtkFloatArray, vtkVersion
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderWindow, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from detailmapping import vtkDetailMappingMapper


def height_map(size, components=1):
    image = vtkImageData()
    image.SetDimensions(size, size, 1)
    image.AllocateScalars(VTK_FLOAT, components)
    scalars = image.GetPointData().GetScalars()
    for j in range(size):
        for i in range(size):
            h = 0.5 + 0.5 * math.sin(8 * math.pi * i / size) * math.sin(8 * math.pi * j / size)
            for c in range(components):
                scalars.SetComponent(j * size + i, c, h)
    return image


def plane():
    source = vtkPlaneSource()
    source.Update()
    mesh = source.GetOutput()
    tangents = vtkFloatArray()
    tangents.SetName("MikkTSpaceTangents")
    tangents.SetNumberOfComponents(4)
    for _ in range(mesh.GetNumberOfPoints()):
        tangents.InsertNextTuple4(1.0, 0.0, 0.0, 1.0)
    mesh.GetPointData().AddArray(tangents)
    return mesh


# One window for the whole test: each window is an X connection.
WINDOW = vtkRenderWindow()
WINDOW.SetOffScreenRendering(1)
WINDOW.SetSize(48, 48)


class TestDetailMappingMapper(Testing.vtkTest):
    def render(self, mapper):
        warnings = []
        mapper.AddObserver(vtkCommand.WarningEvent, lambda obj, event: warnings.append(event))
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer = vtkRenderer()
        renderer.AddActor(actor)
        renderer.GetActiveCamera().SetPosition(0.0, -1.5, 1.5)
        renderer.ResetCamera()
        WINDOW.AddRenderer(renderer)
        WINDOW.Render()
        WINDOW.RemoveRenderer(renderer)
        return warnings

    def testClass(self):
        mapper = vtkDetailMappingMapper()
        self.assertTrue(mapper.IsA("vtkOpenGLPolyDataMapper"))
        mapper.SetTechniqueToRelief()
        self.assertEqual(mapper.GetTechnique(), vtkDetailMappingMapper.RELIEF)
        self.assertEqual(vtkDetailMappingMapper.GetTechniqueAsString(mapper.GetTechnique()), "Relief")
        self.assertEqual(mapper.GetTangentsArrayName(), "MikkTSpaceTangents")

    def testRender(self):
        mapper = vtkDetailMappingMapper()
        mapper.SetInputData(plane())
        mapper.SetHeightMap(height_map(32))
        mapper.SetHeightScale(0.05)
        mapper.SetTechniqueToParallaxOcclusion()
        self.assertEqual(self.render(mapper), [])
        self.assertEqual(mapper.GetRenderedTechnique(), vtkDetailMappingMapper.PARALLAX_OCCLUSION)
        # The substitutions it made are listed, and none matched nothing.
        applied = mapper.GetAppliedSubstitutions()
        applied = [applied.GetValue(i) for i in range(applied.GetNumberOfValues())]
        self.assertIn("Normal: FS //VTK::DetailMapping::Impl", applied)
        self.assertEqual(mapper.GetFailedSubstitutions().GetNumberOfValues(), 0)
        self.assertGreaterEqual(vtkDetailMappingMapper.GetMaximumStepsLimit(), mapper.GetMaxSteps())

    def testTessellation(self):
        mesh = plane()
        for name, direction in (("dPdu", (1.0, 0.0, 0.0)), ("dPdv", (0.0, 1.0, 0.0))):
            derivative = vtkFloatArray()
            derivative.SetName(name)
            derivative.SetNumberOfComponents(3)
            for _ in range(mesh.GetNumberOfPoints()):
                derivative.InsertNextTuple3(*direction)
            mesh.GetPointData().AddArray(derivative)
        mapper = vtkDetailMappingMapper()
        mapper.SetInputData(mesh)
        mapper.SetHeightMap(height_map(32))
        mapper.SetHeightScale(0.05)
        mapper.SetTechniqueToTessellation()
        mapper.SetTessellationEdgeLength(4.0)
        mapper.ClipToTextureBoundsOn()  # the parallax techniques only: no effect here
        self.assertEqual(vtkDetailMappingMapper.GetTechniqueAsString(mapper.GetTechnique()),
                         "Tessellation")
        warnings = self.render(mapper)
        version = (vtkVersion.GetVTKMajorVersion(), vtkVersion.GetVTKMinorVersion())
        if version >= (9, 4):
            self.assertEqual(warnings, [])
            self.assertEqual(mapper.GetRenderedTechnique(), vtkDetailMappingMapper.TESSELLATION)
        else:
            # No tessellation shaders before VTK 9.4: POM with depth correction, said once.
            self.assertEqual(len(warnings), 1)
            self.assertEqual(mapper.GetRenderedTechnique(),
                             vtkDetailMappingMapper.PARALLAX_OCCLUSION)

    def testFallback(self):
        mapper = vtkDetailMappingMapper()
        mapper.SetInputData(plane())
        mapper.SetHeightMap(height_map(8, 3))
        mapper.SetHeightComponent(3)
        mapper.SetTechniqueToBump()
        self.assertEqual(len(self.render(mapper)), 1)
        self.assertEqual(mapper.GetRenderedTechnique(), vtkDetailMappingMapper.NONE)


if __name__ == "__main__":
    Testing.main([(TestDetailMappingMapper, "test")])
