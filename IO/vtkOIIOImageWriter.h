// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOIIOImageWriter
 * @brief   write vtkImageData to any image format OpenImageIO writes
 *
 * vtkOIIOImageWriter writes a 2D vtkImageData with 1 to 4 components to the file named
 * by FileName; the format follows the file's extension (.png, .jpg, .tif, .exr, .tga,
 * .hdr, .ppm/.pgm, ...). Rows are written top-down, as files store them, so a picture
 * read with vtkOIIOImageReader comes back the same way up.
 *
 * BitDepth chooses the per-channel type in the file: 0 (the default) keeps the input's
 * (unsigned char, unsigned short or float), 8 and 16 write unsigned integers, and 32
 * writes float. Conversions between integer and float types are normalized: 0..255 and
 * 0..65535 map to 0..1, and floats are clamped to [0, 1] when written as integers. A
 * format that cannot hold the requested depth gets the nearest one it can (JPEG is
 * always 8-bit).
 *
 * Pixel values are written as they are: no colour-space conversion is ever applied, and
 * a fourth channel is written as unassociated alpha (colour is not divided by it).
 *
 * OpenImageIO 2.4's PNM writer scrambles 16-bit samples, so 16-bit .pgm/.ppm output is
 * refused with an error; PNG and TIFF hold 16 bits exactly.
 *
 * Errors (no input, no scalars, an empty image, 0 or more than 4 components, a 3D image,
 * an extension OpenImageIO does not know, a failed write) are reported with the file name
 * through vtkErrorMacro and set ErrorCode; nothing is written then.
 */
#ifndef vtkOIIOImageWriter_h
#define vtkOIIOImageWriter_h

#include "DetailMappingIOModule.h" // For export macro
#include "vtkVersionMacros.h" // For VTK_VERSION_CHECK
#include "vtkWriter.h"

class vtkImageData;

class DETAILMAPPINGIO_EXPORT vtkOIIOImageWriter : public vtkWriter
{
public:
  static vtkOIIOImageWriter* New();
  vtkTypeMacro(vtkOIIOImageWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write; its extension picks the format.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Per-channel type in the file: 0 = as the input, 8, 16 (unsigned integers) or
   * 32 (float). Default 0.
   */
  vtkSetMacro(BitDepth, int);
  vtkGetMacro(BitDepth, int);
  ///@}

  /**
   * The input image.
   */
  vtkImageData* GetInput();

protected:
  vtkOIIOImageWriter();
  ~vtkOIIOImageWriter() override;

  // VTK 9.7 replaced vtkWriter::WriteData with WriteDataAndReturn, and its default
  // implementation fails for a writer that overrides only WriteData.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 7, 0)
  bool WriteDataAndReturn() override;
#else
  void WriteData() override;
#endif
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int BitDepth = 0;

private:
  vtkOIIOImageWriter(const vtkOIIOImageWriter&) = delete;
  void operator=(const vtkOIIOImageWriter&) = delete;

  // Writes the input to FileName; false (with ErrorCode set) on failure.
  bool WriteImage();
};

#endif
