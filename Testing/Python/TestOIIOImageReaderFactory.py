# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""vtkOIIOImageReader from Python as a vtkImageReader2: CanReadFile, GetFileExtensions, and
vtkImageReader2Factory, which gives it for an OpenEXR file once RegisterWithFactory() ran."""
import os

from vtkmodules.test import Testing
from vtkmodules.vtkCommonCore import VTK_FLOAT
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkImageReader2, vtkImageReader2Factory

from detailmapping import vtkOIIOImageReader, vtkOIIOImageWriter


class TestOIIOImageReaderFactory(Testing.vtkTest):
    def testFactory(self):
        temp = Testing.VTK_TEMP_DIR
        exr = os.path.join(temp, "TestOIIOImageReaderFactory.exr")
        image = vtkImageData()
        image.SetDimensions(3, 2, 1)
        image.AllocateScalars(VTK_FLOAT, 1)
        values = [0.0, 0.5, -1.25, 2.0, 0.125, 1024.5]  # exact in float
        for index, value in enumerate(values):
            image.GetPointData().GetScalars().SetValue(index, value)
        writer = vtkOIIOImageWriter()
        writer.SetInputData(image)
        writer.SetFileName(exr)
        self.assertEqual(writer.Write(), 1)
        text = os.path.join(temp, "TestOIIOImageReaderFactory.txt")
        with open(text, "w") as out:
            out.write("not an image\n")

        reader = vtkOIIOImageReader()
        self.assertTrue(isinstance(reader, vtkImageReader2))
        self.assertEqual(reader.CanReadFile(exr), 3)
        self.assertEqual(reader.CanReadFile(text), 0)
        self.assertEqual(reader.CanReadFile(os.path.join(temp, "missing.exr")), 0)
        extensions = reader.GetFileExtensions().split()
        self.assertIn(".exr", extensions)
        self.assertIn(".png", extensions)
        self.assertTrue(reader.GetDescriptiveName())

        self.assertIsNone(vtkImageReader2Factory.CreateImageReader2(exr))
        vtkOIIOImageReader.RegisterWithFactory()
        vtkOIIOImageReader.RegisterWithFactory()
        found = vtkImageReader2Factory.CreateImageReader2(exr)
        self.assertIsNotNone(found)
        self.assertEqual(found.GetClassName(), "vtkOIIOImageReader")
        found.SetFileName(exr)
        found.Update()
        scalars = found.GetOutput().GetPointData().GetScalars()
        self.assertEqual(found.GetOutput().GetDimensions(), (3, 2, 1))
        self.assertEqual(scalars.GetDataType(), VTK_FLOAT)
        self.assertEqual([scalars.GetValue(i) for i in range(6)], values)


if __name__ == "__main__":
    Testing.main([(TestOIIOImageReaderFactory, "test")])
