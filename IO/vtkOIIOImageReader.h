// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOIIOImageReader
 * @brief   read any image file OpenImageIO reads into vtkImageData, at full precision
 *
 * vtkOIIOImageReader is a source that reads PNG, JPEG, TIFF, OpenEXR, TGA, HDR, PNM and
 * every other format OpenImageIO knows. The channel count and the bit depth are kept:
 * 8-bit files give unsigned char scalars, 16-bit files unsigned short, and half, float
 * and every other depth give float. Row 0 of the output is the bottom row of the
 * picture, as everywhere in VTK, so texel (i, j) has its centre at
 * u = (i + 0.5) / W, v = (j + 0.5) / H. The scalars are named "ImageFile".
 *
 * Pixel values are never colour-converted unless asked: height and normal maps are
 * data. GetColorSpace() reports what the file says it holds (for example "sRGB" or
 * "Linear"); with ConvertSRGBToLinear on, an sRGB file is decoded to linear float
 * (colour channels only, alpha untouched), which is what albedo maps need.
 *
 * SubImage and MipLevel pick another subimage (multi-part EXR, multi-page TIFF) or
 * MIP level of the file.
 *
 * Before anything is allocated, the reader refuses an image whose pixels would take more than
 * MaximumImageBytes in memory (width x height x depth x channels x bytes per channel of the
 * output type), with a vtkErrorMacro that states the image's size: one flipped byte in a
 * header can declare billions of pixels.
 *
 * On a file that cannot be read the reader reports OpenImageIO's message and the file
 * name through vtkErrorMacro, sets ErrorCode, and produces an empty image.
 *
 * It is a vtkImageReader2: the file is vtkImageReader2's FileName (FileNames, FilePrefix,
 * FilePattern and MemoryBuffer are not used), and after UpdateInformation() the
 * DataExtent, DataScalarType and NumberOfScalarComponents describe the output.
 * RegisterWithFactory() makes vtkImageReader2Factory return one for every file that
 * OpenImageIO reads and no reader registered before it claims (VTK's own readers come
 * first, so a PNG still gets vtkPNGReader; an OpenEXR file gets this reader).
 */
#ifndef vtkOIIOImageReader_h
#define vtkOIIOImageReader_h

#include "DetailMappingIOModule.h" // For export macro
#include "vtkImageReader2.h"

#include <string> // For std::string

class DETAILMAPPINGIO_EXPORT vtkOIIOImageReader : public vtkImageReader2
{
public:
  static vtkOIIOImageReader* New();
  vtkTypeMacro(vtkOIIOImageReader, vtkImageReader2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Which subimage and which MIP level to read (default 0 and 0).
   */
  vtkSetClampMacro(SubImage, int, 0, VTK_INT_MAX);
  vtkGetMacro(SubImage, int);
  vtkSetClampMacro(MipLevel, int, 0, VTK_INT_MAX);
  vtkGetMacro(MipLevel, int);
  ///@}

  ///@{
  /**
   * Decode sRGB-encoded colour to linear float (default off). Only files whose colour
   * space is sRGB are converted; the alpha channel is never converted.
   */
  vtkSetMacro(ConvertSRGBToLinear, bool);
  vtkGetMacro(ConvertSRGBToLinear, bool);
  vtkBooleanMacro(ConvertSRGBToLinear, bool);
  ///@}

  ///@{
  /**
   * The most memory, in bytes, that the pixels of an image may take in the output
   * (width x height x depth x channels x bytes per channel of the output type); larger
   * images are refused with an error before anything is allocated. The default,
   * 4 GiB (4294967296), fits a 64-bit desktop and holds a 16384 x 16384 image of 4 float
   * channels. At least 1.
   */
  vtkSetClampMacro(MaximumImageBytes, vtkTypeInt64, 1, VTK_TYPE_INT64_MAX);
  vtkGetMacro(MaximumImageBytes, vtkTypeInt64);
  ///@}

  /**
   * 3 when OpenImageIO can open the file for reading, 0 otherwise (a missing file, a
   * directory, a format OpenImageIO does not know).
   */
  int CanReadFile(VTK_FILEPATH const char* fileName) override;

  /**
   * The extensions of every format OpenImageIO reads, with their dots, separated by spaces
   * (".tif .tiff .jpg ... .exr ... .png ...").
   */
  const char* GetFileExtensions() override;

  /**
   * "OpenImageIO".
   */
  const char* GetDescriptiveName() override;

  /**
   * Registers a vtkOIIOImageReader with vtkImageReader2Factory, so that its
   * CreateImageReader2() and CreateImageReader2FromExtension() return one for the files
   * OpenImageIO reads. Calling it again does nothing. VTK 9.1's factory has no way to
   * remove a reader, so there is no counterpart.
   */
  static void RegisterWithFactory();

  ///@{
  /**
   * What the file holds, valid after UpdateInformation(): the colour space the file
   * declares ("sRGB", "Linear", ... or "" when it declares none), OpenImageIO's name of the
   * format ("png", "openexr", ...), the per-channel type in the file ("uint8", "uint16",
   * "half", "float", ...), and how many subimages and MIP levels (of the current
   * subimage) it has.
   */
  const char* GetColorSpace() { return this->ColorSpace.c_str(); }
  const char* GetFormatName() { return this->FormatName.c_str(); }
  const char* GetFileDataType() { return this->FileDataType.c_str(); }
  vtkGetMacro(NumberOfSubImages, int);
  vtkGetMacro(NumberOfMipLevels, int);
  ///@}

protected:
  vtkOIIOImageReader();
  ~vtkOIIOImageReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int SubImage = 0;
  int MipLevel = 0;
  bool ConvertSRGBToLinear = false;
  vtkTypeInt64 MaximumImageBytes = vtkTypeInt64(1) << 32;

  std::string ColorSpace;
  std::string FormatName;
  std::string FileDataType;
  int NumberOfSubImages = 0;
  int NumberOfMipLevels = 0;
  bool InformationValid = false;

private:
  vtkOIIOImageReader(const vtkOIIOImageReader&) = delete;
  void operator=(const vtkOIIOImageReader&) = delete;
};

#endif
