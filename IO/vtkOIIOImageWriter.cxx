// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOIIOImageWriter.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <OpenImageIO/imageio.h>

#include <string>

vtkStandardNewMacro(vtkOIIOImageWriter);

namespace
{
// OpenImageIO's name for the type of a VTK array; UNKNOWN for types it has no name for.
OIIO::TypeDesc TypeDescForArray(int scalarType)
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      return OIIO::TypeDesc::UINT8;
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
      return OIIO::TypeDesc::INT8;
    case VTK_UNSIGNED_SHORT:
      return OIIO::TypeDesc::UINT16;
    case VTK_SHORT:
      return OIIO::TypeDesc::INT16;
    case VTK_UNSIGNED_INT:
      return OIIO::TypeDesc::UINT32;
    case VTK_INT:
      return OIIO::TypeDesc::INT32;
    case VTK_FLOAT:
      return OIIO::TypeDesc::FLOAT;
    case VTK_DOUBLE:
      return OIIO::TypeDesc::DOUBLE;
    default:
      return OIIO::TypeDesc::UNKNOWN;
  }
}
}

//------------------------------------------------------------------------------
vtkOIIOImageWriter::vtkOIIOImageWriter() = default;

//------------------------------------------------------------------------------
vtkOIIOImageWriter::~vtkOIIOImageWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkImageData* vtkOIIOImageWriter::GetInput()
{
  return vtkImageData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
int vtkOIIOImageWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkOIIOImageWriter::WriteImage()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  const char* name = this->FileName ? this->FileName : "";
  if (!*name)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return false;
  }
  vtkImageData* input = this->GetInput();
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (input)
  {
    input->GetDimensions(dims);
  }
  if (dims[0] <= 0 || dims[1] <= 0 || !scalars || scalars->GetNumberOfTuples() == 0)
  {
    vtkErrorMacro("Cannot write \"" << name << "\": the input image is empty (" << dims[0] << "x"
                                    << dims[1] << ") or has no point scalars.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return false;
  }
  if (dims[2] != 1)
  {
    vtkErrorMacro("Cannot write \"" << name << "\": the input is a 3D image with " << dims[2]
                                    << " slices; only 2D images can be written.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return false;
  }
  const int channels = scalars->GetNumberOfComponents();
  if (channels < 1 || channels > 4)
  {
    vtkErrorMacro("Cannot write \"" << name << "\": the image has " << channels
                                    << " components; 1 to 4 can be written.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return false;
  }
  const OIIO::TypeDesc memFormat = TypeDescForArray(scalars->GetDataType());
  if (memFormat == OIIO::TypeDesc::UNKNOWN)
  {
    vtkErrorMacro("Cannot write \"" << name << "\": scalars of type "
                                    << scalars->GetDataTypeAsString() << " are not supported.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return false;
  }
  OIIO::TypeDesc fileFormat = memFormat;
  switch (this->BitDepth)
  {
    case 0:
      break;
    case 8:
      fileFormat = OIIO::TypeDesc::UINT8;
      break;
    case 16:
      fileFormat = OIIO::TypeDesc::UINT16;
      break;
    case 32:
      fileFormat = OIIO::TypeDesc::FLOAT;
      break;
    default:
      vtkErrorMacro("Cannot write \"" << name << "\": BitDepth " << this->BitDepth
                                      << " is not one of 0, 8, 16 or 32.");
      this->SetErrorCode(vtkErrorCode::UnknownError);
      return false;
  }

  auto output = OIIO::ImageOutput::create(name);
  if (!output)
  {
    vtkErrorMacro("Cannot write \"" << name << "\": " << OIIO::geterror());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return false;
  }
  if (std::string(output->format_name()) == "pnm" && fileFormat != OIIO::TypeDesc::UINT8 &&
    fileFormat != OIIO::TypeDesc::FLOAT)
  {
    // Seen with OpenImageIO 2.4.7: its PNM writer scrambles the bytes of 16-bit samples.
    vtkErrorMacro("Cannot write \"" << name << "\": 16-bit PNM output is corrupted by this "
                                    << "OpenImageIO (" << OIIO_VERSION_STRING << "); write 8 bits "
                                    << "(BitDepth 8), or 16 bits to PNG or TIFF.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return false;
  }
  OIIO::ImageSpec spec(dims[0], dims[1], channels, fileFormat);
  // The pixels are written as they are: alpha is not associated with colour, and integer
  // formats get the bits asked for (PNM writes 8 bits unless told).
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (fileFormat == OIIO::TypeDesc::UINT8 || fileFormat == OIIO::TypeDesc::UINT16)
  {
    spec.attribute("oiio:BitsPerSample", static_cast<int>(fileFormat.size() * 8));
  }
  if (!output->open(name, spec))
  {
    vtkErrorMacro("Cannot write \"" << name << "\": " << output->geterror());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return false;
  }
  // VTK's row 0 is the bottom of the picture; files store the top row first.
  const OIIO::stride_t pixelBytes = static_cast<OIIO::stride_t>(memFormat.size()) * channels;
  const OIIO::stride_t rowBytes = pixelBytes * dims[0];
  const char* base = static_cast<const char*>(scalars->GetVoidPointer(0));
  auto progress = [](void* self, float done) -> bool
  {
    auto* writer = static_cast<vtkOIIOImageWriter*>(self);
    writer->UpdateProgress(done);
    return writer->GetAbortExecute();
  };
  const bool written = output->write_image(memFormat, base + rowBytes * (dims[1] - 1), pixelBytes,
    -rowBytes, OIIO::AutoStride, progress, this);
  const bool closed = output->close();
  if (!written || !closed)
  {
    vtkErrorMacro("Cannot write \"" << name << "\": " << output->geterror());
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return false;
  }
  this->UpdateProgress(1.0);
  return true;
}

//------------------------------------------------------------------------------
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 7, 0)
bool vtkOIIOImageWriter::WriteDataAndReturn()
{
  return this->WriteImage();
}
#else
void vtkOIIOImageWriter::WriteData()
{
  this->WriteImage();
}
#endif

//------------------------------------------------------------------------------
void vtkOIIOImageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "BitDepth: " << this->BitDepth << "\n";
}
