# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
"""The detailmapping package imports, its classes are VTK objects, a round trip
through the wrapped writer and reader keeps a 16-bit image exactly, and the block cache's
limit is a static setter, 0 by default."""
import os
import sys

from vtkmodules.test import Testing
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_SHORT
from vtkmodules.vtkCommonDataModel import vtkImageData

import detailmapping
from detailmapping import vtkDetailMappingBlockCache, vtkOIIOImageReader, vtkOIIOImageWriter


class TestPythonImport(Testing.vtkTest):
    def testClasses(self):
        for name in ("vtkOIIOImageReader", "vtkOIIOImageWriter"):
            self.assertIn(name, detailmapping.__all__ if hasattr(detailmapping, "__all__")
                          else dir(detailmapping))
            obj = getattr(detailmapping, name)()
            self.assertTrue(obj.IsA("vtkAlgorithm"))
            self.assertEqual(obj.GetClassName(), name)

    def testBlockCache(self):
        self.assertEqual(vtkDetailMappingBlockCache.GetLimit(), 0)
        vtkDetailMappingBlockCache.SetLimit(256 << 20)
        self.assertEqual(vtkDetailMappingBlockCache.GetLimit(), 256 << 20)
        vtkDetailMappingBlockCache.SetLimit(0)
        vtkDetailMappingBlockCache.Release()
        self.assertEqual(vtkDetailMappingBlockCache.GetCachedBytes(), 0)

    def testRoundTrip(self):
        image = vtkImageData()
        image.SetDimensions(3, 2, 1)
        image.AllocateScalars(VTK_UNSIGNED_SHORT, 1)
        values = [0, 1, 257, 32768, 65534, 65535]
        for index, value in enumerate(values):
            image.GetPointData().GetScalars().SetValue(index, value)
        path = os.path.join(Testing.VTK_TEMP_DIR, "TestPythonImport.png")
        writer = vtkOIIOImageWriter()
        writer.SetInputData(image)
        writer.SetFileName(path)
        self.assertEqual(writer.Write(), 1)
        reader = vtkOIIOImageReader()
        reader.SetFileName(path)
        reader.Update()
        scalars = reader.GetOutput().GetPointData().GetScalars()
        self.assertEqual(scalars.GetName(), "ImageFile")
        self.assertEqual(scalars.GetDataType(), VTK_UNSIGNED_SHORT)
        self.assertEqual([int(scalars.GetValue(i)) for i in range(6)], values)


if __name__ == "__main__":
    Testing.main([(TestPythonImport, "test")])
