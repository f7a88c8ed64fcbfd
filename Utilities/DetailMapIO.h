// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing detailmap's meshes (.vtp, .vtk, .ply, .obj, chosen by the file's
// extension) and images (through OpenImageIO), each watched by a Watch. Every failure
// throws a Failure with BadInputStatus.
#ifndef DetailMapIO_h
#define DetailMapIO_h

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithmOutput;
class vtkImageData;
class vtkPolyData;

namespace detailmap
{
class Watch;

// The mesh in `file`, which must exist and hold at least one point.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& file, Watch& watch);

void WriteMesh(vtkPolyData* mesh, const std::string& file, Watch& watch);

// The image in `file`, which must exist.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& file, Watch& watch);

// Writes the image with vtkOIIOImageWriter's BitDepth `bits` (0: the image's own type).
void WriteImage(vtkAlgorithmOutput* image, const std::string& file, int bits, Watch& watch);
void WriteImage(vtkImageData* image, const std::string& file, int bits, Watch& watch);
}

#endif
