// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOIIOImageReader.h"

#include "DetailMappingOutOfMemory.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkImageReader2Collection.h"
#include "vtkImageReader2Factory.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <set>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkOIIOImageReader);

namespace
{
// The VTK scalar type that keeps a file's per-channel type without loss.
int ScalarTypeFor(const OIIO::TypeDesc& format)
{
  if (format == OIIO::TypeDesc::UINT8)
  {
    return VTK_UNSIGNED_CHAR;
  }
  if (format == OIIO::TypeDesc::UINT16)
  {
    return VTK_UNSIGNED_SHORT;
  }
  return VTK_FLOAT;
}

OIIO::TypeDesc TypeDescFor(int scalarType)
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      return OIIO::TypeDesc::UINT8;
    case VTK_UNSIGNED_SHORT:
      return OIIO::TypeDesc::UINT16;
    default:
      return OIIO::TypeDesc::FLOAT;
  }
}

// IEC 61966-2-1 sRGB decoding.
float SRGBToLinear(float c)
{
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

bool IsSRGB(const std::string& colorSpace)
{
  return OIIO::Strutil::iequals(colorSpace, "sRGB");
}

// OpenEXR 3.1 allocates a header attribute at the size the file states before reading it,
// and a preview image or a string of a string vector at the size its value states: one
// flipped byte asks for gigabytes. For an EXR file (by its magic number, whatever its
// name), a reason when an attribute or such a part of one is larger than the bytes left
// in the file; else an empty string (other damage is OpenEXR's to report).
std::string CheckEXRHeader(const char* fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  unsigned char magic[8] = {};
  if (!in.read(reinterpret_cast<char*>(magic), 8) || magic[0] != 0x76 || magic[1] != 0x2f ||
    magic[2] != 0x31 || magic[3] != 0x01)
  {
    return {};
  }
  in.seekg(0, std::ios::end);
  const long long fileSize = in.tellg();
  in.seekg(8);
  const bool multipart = (magic[5] & 0x10) != 0; // version flag bit 12
  const auto readInt = [&in](long long& value)
  {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4))
    {
      return false;
    }
    value = static_cast<int32_t>(static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 |
      static_cast<uint32_t>(b[2]) << 16 | static_cast<uint32_t>(b[3]) << 24);
    return true;
  };
  bool emptyHeader = true;
  for (std::string name, type; std::getline(in, name, '\0');)
  {
    if (name.empty())
    {
      // The end of a header; a multipart file ends its headers with an empty one.
      if (!multipart || emptyHeader)
      {
        break;
      }
      emptyHeader = true;
      continue;
    }
    emptyHeader = false;
    long long size = 0;
    if (!std::getline(in, type, '\0') || !readInt(size))
    {
      break;
    }
    const long long start = in.tellg();
    if (size < 0 || size > fileSize - start)
    {
      return "its header attribute \"" + name + "\" states " + std::to_string(size) +
        " bytes, more than the file holds";
    }
    if (type == "preview" || type == "stringvector")
    {
      // A preview: width, height, then 4 bytes a pixel. A string vector: sized strings.
      long long width = 0, height = 0, length = 0;
      if (type == "preview" && readInt(width) && readInt(height) &&
        static_cast<unsigned long long>(static_cast<uint32_t>(width)) *
            static_cast<uint32_t>(height) * 4 >
          static_cast<unsigned long long>(size))
      {
        return "its preview image is larger than its header attribute";
      }
      for (long long read = 0; type == "stringvector" && read + 4 <= size; read += 4 + length)
      {
        if (!readInt(length) || length < 0 || length > size - read - 4)
        {
          return "a string of its header attribute \"" + name + "\" is larger than the attribute";
        }
        in.seekg(length, std::ios::cur);
      }
    }
    in.seekg(start + size);
  }
  return {};
}

// Opens a file so that pixels come back as stored: OpenImageIO would otherwise
// premultiply colour by an unassociated alpha (PNG, TGA, TIFF), which destroys data maps.
std::unique_ptr<OIIO::ImageInput> OpenAsStored(const char* fileName)
{
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageInput::open(fileName, &config);
}
}

//------------------------------------------------------------------------------
vtkOIIOImageReader::vtkOIIOImageReader() = default;

//------------------------------------------------------------------------------
vtkOIIOImageReader::~vtkOIIOImageReader() = default;

//------------------------------------------------------------------------------
int vtkOIIOImageReader::CanReadFile(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    return 0;
  }
  if (!CheckEXRHeader(fileName).empty())
  {
    return 0;
  }
  auto input = OpenAsStored(fileName);
  OIIO::geterror(); // discard the message of a failed open
  return input ? 3 : 0;
}

//------------------------------------------------------------------------------
const char* vtkOIIOImageReader::GetFileExtensions()
{
  // OpenImageIO lists "format:ext,ext,...;format:ext,...", one entry a format it reads or
  // writes; the list does not change while the program runs.
  static const std::string extensions = []()
  {
    std::string result;
    std::set<std::string> seen;
    const std::string list = OIIO::get_string_attribute("extension_list");
    for (const auto& format : OIIO::Strutil::splits(list, ";"))
    {
      const size_t colon = format.find(':');
      const std::string exts = colon == std::string::npos ? format : format.substr(colon + 1);
      for (const auto& ext : OIIO::Strutil::splits(exts, ","))
      {
        if (!ext.empty() && seen.insert(ext).second)
        {
          result += (result.empty() ? "." : " .") + ext;
        }
      }
    }
    return result;
  }();
  return extensions.c_str();
}

//------------------------------------------------------------------------------
const char* vtkOIIOImageReader::GetDescriptiveName()
{
  return "OpenImageIO";
}

//------------------------------------------------------------------------------
void vtkOIIOImageReader::RegisterWithFactory()
{
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  vtkNew<vtkImageReader2Collection> readers;
  vtkImageReader2Factory::GetRegisteredReaders(readers);
  vtkCollectionSimpleIterator it;
  readers->InitTraversal(it);
  while (vtkImageReader2* reader = readers->GetNextImageReader2(it))
  {
    if (reader->IsA("vtkOIIOImageReader"))
    {
      return;
    }
  }
  vtkNew<vtkOIIOImageReader> reader;
  vtkImageReader2Factory::RegisterReader(reader);
}

//------------------------------------------------------------------------------
int vtkOIIOImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->InformationValid = false;
  this->ColorSpace.clear();
  this->FormatName.clear();
  this->FileDataType.clear();
  this->NumberOfSubImages = 0;
  this->NumberOfMipLevels = 0;
  this->SetErrorCode(vtkErrorCode::NoError);

  int emptyExtent[6] = { 0, -1, 0, -1, 0, -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), emptyExtent, 6);

  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 1;
  }

  const std::string exr = CheckEXRHeader(this->FileName);
  if (!exr.empty())
  {
    vtkErrorMacro("Cannot read image file \"" << this->FileName << "\": " << exr << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  auto input = OpenAsStored(this->FileName);
  if (!input)
  {
    vtkErrorMacro("Cannot read image file \"" << this->FileName << "\": " << OIIO::geterror());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 1;
  }
  while (input->seek_subimage(this->NumberOfSubImages, 0))
  {
    ++this->NumberOfSubImages;
  }
  if (this->SubImage >= this->NumberOfSubImages)
  {
    vtkErrorMacro("Image file \"" << this->FileName << "\" has " << this->NumberOfSubImages
                                  << " subimage(s); SubImage " << this->SubImage
                                  << " does not exist.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  while (input->seek_subimage(this->SubImage, this->NumberOfMipLevels))
  {
    ++this->NumberOfMipLevels;
  }
  if (this->MipLevel >= this->NumberOfMipLevels)
  {
    vtkErrorMacro("Image file \"" << this->FileName << "\" has " << this->NumberOfMipLevels
                                  << " MIP level(s) in subimage " << this->SubImage << "; MipLevel "
                                  << this->MipLevel << " does not exist.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  input->geterror(); // seeking past the last subimage or level is not an error
  input->seek_subimage(this->SubImage, this->MipLevel);
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.depth <= 0 || spec.nchannels <= 0)
  {
    vtkErrorMacro("Image file \"" << this->FileName << "\" holds an empty image.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }

  this->ColorSpace = spec.get_string_attribute("oiio:ColorSpace");
  this->FormatName = input->format_name();
  this->FileDataType = spec.format.c_str();

  int scalarType = ScalarTypeFor(spec.format);
  if (this->ConvertSRGBToLinear && IsSRGB(this->ColorSpace))
  {
    scalarType = VTK_FLOAT;
  }
  // Each factor is below 2^31 and the product is formed in double (exact to 2^53, far
  // above any limit; above that it only rounds), so nothing overflows.
  const int channelBytes = static_cast<int>(TypeDescFor(scalarType).size());
  const double bytes =
    static_cast<double>(spec.width) * spec.height * spec.depth * spec.nchannels * channelBytes;
  if (bytes > static_cast<double>(this->MaximumImageBytes))
  {
    std::ostringstream size;
    size << std::fixed << std::setprecision(0) << bytes;
    vtkErrorMacro("Image file \"" << this->FileName << "\" is " << spec.width << " x "
                                  << spec.height << " x " << spec.depth << " pixels of "
                                  << spec.nchannels << " channel(s) of " << channelBytes
                                  << " byte(s): " << size.str()
                                  << " bytes, above MaximumImageBytes (" << this->MaximumImageBytes
                                  << "); not read.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 1;
  }
  int extent[6] = { 0, spec.width - 1, 0, spec.height - 1, 0, spec.depth - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  double spacing[3] = { 1.0, 1.0, 1.0 };
  double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, scalarType, spec.nchannels);
  // vtkImageReader2's description of the output (set directly: this is no modification).
  std::copy(extent, extent + 6, this->DataExtent);
  std::copy(spacing, spacing + 3, this->DataSpacing);
  std::copy(origin, origin + 3, this->DataOrigin);
  this->DataScalarType = scalarType;
  this->NumberOfScalarComponents = spec.nchannels;
  this->InformationValid = true;
  return 1;
}

//------------------------------------------------------------------------------
int vtkOIIOImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
try
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  if (!this->InformationValid)
  {
    return 1; // RequestInformation has reported the error.
  }

  auto input = OpenAsStored(this->FileName);
  if (!input || !input->seek_subimage(this->SubImage, this->MipLevel))
  {
    vtkErrorMacro("Cannot read image file \"" << this->FileName << "\": " << OIIO::geterror());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return 1;
  }
  const OIIO::ImageSpec spec = input->spec();
  const bool toLinear = this->ConvertSRGBToLinear && IsSRGB(this->ColorSpace);
  const int scalarType = toLinear ? VTK_FLOAT : ScalarTypeFor(spec.format);

  output->SetExtent(0, spec.width - 1, 0, spec.height - 1, 0, spec.depth - 1);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  output->AllocateScalars(scalarType, spec.nchannels);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfTuples() != output->GetNumberOfPoints())
  {
    // VTK reported the allocation that failed and left the array short.
    vtkErrorMacro("Out of memory for the "
      << output->GetNumberOfPoints() << " pixels of image file \"" << this->FileName << "\".");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    output->Initialize();
    return 1;
  }
  scalars->SetName("ImageFile");

  // Files store rows top-down; VTK's row 0 is the bottom one. Read with a negative row
  // stride, starting at the last row of the first slice.
  const OIIO::TypeDesc memFormat = TypeDescFor(scalarType);
  const OIIO::stride_t pixelBytes = static_cast<OIIO::stride_t>(memFormat.size()) * spec.nchannels;
  const OIIO::stride_t rowBytes = pixelBytes * spec.width;
  const OIIO::stride_t sliceBytes = rowBytes * spec.height;
  char* base = static_cast<char*>(scalars->GetVoidPointer(0));
  auto progress = [](void* self, float done) -> bool
  {
    auto* reader = static_cast<vtkOIIOImageReader*>(self);
    reader->UpdateProgress(done);
    return reader->GetAbortExecute(); // true asks OpenImageIO to stop
  };
  if (!input->read_image(this->SubImage, this->MipLevel, 0, spec.nchannels, memFormat,
        base + rowBytes * (spec.height - 1), pixelBytes, -rowBytes, sliceBytes, progress, this))
  {
    if (!this->GetAbortExecute())
    {
      vtkErrorMacro(
        "Cannot read the pixels of image file \"" << this->FileName << "\": " << input->geterror());
      this->SetErrorCode(vtkErrorCode::PrematureEndOfFileError);
    }
    output->Initialize();
    return 1;
  }

  if (toLinear)
  {
    float* values = static_cast<float*>(static_cast<void*>(base));
    const int channels = spec.nchannels;
    const int alpha = spec.alpha_channel;
    const vtkIdType count = output->GetNumberOfPoints();
    detailmapping::For(0, count,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType p = begin; p < end; ++p)
        {
          for (int c = 0; c < channels; ++c)
          {
            if (c != alpha)
            {
              float& v = values[p * channels + c];
              v = SRGBToLinear(v);
            }
          }
        }
      });
  }
  this->UpdateProgress(1.0);
  return 1;
}
catch (const std::bad_alloc&)
{
  this->SetErrorCode(vtkErrorCode::UnknownError);
  return detailmapping::ReportOutOfMemory(this, outputVector);
}

//------------------------------------------------------------------------------
void vtkOIIOImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SubImage: " << this->SubImage << "\n";
  os << indent << "MipLevel: " << this->MipLevel << "\n";
  os << indent << "ConvertSRGBToLinear: " << this->ConvertSRGBToLinear << "\n";
  os << indent << "MaximumImageBytes: " << this->MaximumImageBytes << "\n";
  os << indent << "ColorSpace: " << this->ColorSpace << "\n";
  os << indent << "FormatName: " << this->FormatName << "\n";
  os << indent << "FileDataType: " << this->FileDataType << "\n";
  os << indent << "NumberOfSubImages: " << this->NumberOfSubImages << "\n";
  os << indent << "NumberOfMipLevels: " << this->NumberOfMipLevels << "\n";
}
