// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Round trips through vtkOIIOImageWriter and vtkOIIOImageReader: exact for every lossless
// format and depth, bounded error for the lossy ones, and the documented conversions.
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOIIOImageReader.h"
#include "vtkOIIOImageWriter.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace
{
// A deterministic image whose values cover the whole range of the type, extremes included,
// and differ in every texel and channel.
vtkSmartPointer<vtkImageData> MakeImage(int type, int channels, int w = 37, int h = 23)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(type, channels);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  std::uint32_t state = 12345u + 7u * type + 131u * channels;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < channels; ++c)
    {
      state = state * 1664525u + 1013904223u;
      const double r = (state >> 8) / double(1 << 24); // [0, 1)
      double v = 0;
      switch (type)
      {
        case VTK_UNSIGNED_CHAR:
          v = t == 0 ? 0.0 : t == 1 ? 255.0 : std::floor(r * 256.0);
          break;
        case VTK_UNSIGNED_SHORT:
          v = t == 0 ? 0.0 : t == 1 ? 65535.0 : std::floor(r * 65536.0);
          break;
        default:
          // Values a height map may hold: negative, above one, tiny and large.
          v = t == 0 ? -3.5 : t == 1 ? 1.0e-6 : t == 2 ? 1234.5678 : (r * 4.0 - 1.5);
          v = static_cast<float>(v);
      }
      a->SetComponent(t, c, v);
    }
  }
  return image;
}

std::string Describe(const std::string& file, int type, int channels)
{
  std::ostringstream s;
  s << file << " (" << vtkImageScalarTypeNameMacro(type) << ", " << channels << " channels)";
  return s.str();
}

bool Write(vtkImageData* image, const std::string& file, int bitDepth = 0)
{
  vtkNew<vtkOIIOImageWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  writer->SetBitDepth(bitDepth);
  return writer->Write() == 1 && writer->GetErrorCode() == 0;
}

vtkSmartPointer<vtkImageData> Read(const std::string& file, bool toLinear = false)
{
  vtkNew<vtkOIIOImageReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetConvertSRGBToLinear(toLinear);
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

// Largest absolute difference of two images of the same shape, or infinity if the
// shapes, types or channel counts differ.
double MaxDifference(vtkImageData* a, vtkImageData* b, bool sameType = true)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  if (!sa || !sb || da[0] != db[0] || da[1] != db[1] || da[2] != db[2] ||
    sa->GetNumberOfComponents() != sb->GetNumberOfComponents() ||
    (sameType && sa->GetDataType() != sb->GetDataType()))
  {
    return HUGE_VAL;
  }
  double worst = 0;
  for (vtkIdType t = 0; t < sa->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < sa->GetNumberOfComponents(); ++c)
    {
      worst = std::max(worst, std::abs(sa->GetComponent(t, c) - sb->GetComponent(t, c)));
    }
  }
  return worst;
}

struct Case
{
  const char* Extension;
  int Type;
  std::vector<int> Channels;
};
}

int TestOIIOImageRoundTrip(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::Argument(argc, argv, "-T");
  if (!check(!temp.empty(), "a temporary directory is given with -T"))
  {
    return check.Result();
  }
  const std::string prefix = temp + "/TestOIIOImageRoundTrip";

  // Lossless formats: every depth each one stores, every channel count it stores.
  const std::vector<Case> lossless = {
    { ".png", VTK_UNSIGNED_CHAR, { 1, 2, 3, 4 } },
    { ".png", VTK_UNSIGNED_SHORT, { 1, 2, 3, 4 } },
    { ".tif", VTK_UNSIGNED_CHAR, { 1, 2, 3, 4 } },
    { ".tif", VTK_UNSIGNED_SHORT, { 1, 2, 3, 4 } },
    { ".tif", VTK_FLOAT, { 1, 2, 3, 4 } },
    { ".exr", VTK_FLOAT, { 1, 2, 3, 4 } },
    { ".tga", VTK_UNSIGNED_CHAR, { 1, 3, 4 } },
    { ".pgm", VTK_UNSIGNED_CHAR, { 1 } },
    { ".ppm", VTK_UNSIGNED_CHAR, { 3 } },
    { ".bmp", VTK_UNSIGNED_CHAR, { 3 } },
  };
  for (const Case& c : lossless)
  {
    for (int channels : c.Channels)
    {
      auto image = MakeImage(c.Type, channels);
      std::ostringstream file;
      file << prefix << "_" << vtkImageScalarTypeNameMacro(c.Type) << "_" << channels
           << c.Extension;
      const std::string what = Describe(file.str(), c.Type, channels);
      if (!check(Write(image, file.str()), "write " + what))
      {
        continue;
      }
      auto back = Read(file.str());
      check(MaxDifference(image, back) == 0.0, "exact round trip of " + what);
    }
  }

  // Lossy formats: bounded error.
  {
    auto image = MakeImage(VTK_FLOAT, 3);
    // RGBE keeps 8 mantissa bits per pixel relative to the largest channel; use positive data.
    vtkDataArray* a = image->GetPointData()->GetScalars();
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        a->SetComponent(t, c, 0.25 + 0.5 * ((t * 3 + c) % 17) / 16.0);
      }
    }
    const std::string file = prefix + "_float_3.hdr";
    if (check(Write(image, file), "write " + file))
    {
      auto back = Read(file);
      check(back->GetScalarType() == VTK_FLOAT, "HDR reads as float");
      check(MaxDifference(image, back) < 0.75 / 128.0, "HDR round trip within RGBE precision");
    }
  }
  for (int channels : { 1, 3 })
  {
    // A smooth image: JPEG's error on it is a few levels.
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(64, 48, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, channels);
    for (int j = 0; j < 48; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        for (int c = 0; c < channels; ++c)
        {
          image->SetScalarComponentFromDouble(i, j, 0, c, 20 + 2 * i + j + 20 * c);
        }
      }
    }
    const std::string file = prefix + "_jpeg_" + std::to_string(channels) + ".jpg";
    if (check(Write(image, file), "write " + file))
    {
      auto back = Read(file);
      check(back->GetScalarType() == VTK_UNSIGNED_CHAR, "JPEG reads as unsigned char");
      const double error = MaxDifference(image, back);
      check(error <= 8.0, "JPEG round trip within 8 levels, got " + std::to_string(error));
    }
  }

  // A 16-bit PNG and a float EXR keep values an 8-bit path would lose.
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(3, 1, 1);
    image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
    const double values[3] = { 1, 32769, 65534 };
    for (int i = 0; i < 3; ++i)
    {
      image->SetScalarComponentFromDouble(i, 0, 0, 0, values[i]);
    }
    const std::string file = prefix + "_sixteen.png";
    check(Write(image, file), "write 16-bit PNG");
    auto back = Read(file);
    check(back->GetScalarType() == VTK_UNSIGNED_SHORT, "16-bit PNG reads as unsigned short");
    for (int i = 0; i < 3 && back->GetNumberOfPoints() == 3; ++i)
    {
      check(back->GetScalarComponentAsDouble(i, 0, 0, 0) == values[i], "16-bit PNG value kept");
    }
  }
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(3, 1, 1);
    image->AllocateScalars(VTK_FLOAT, 1);
    const float values[3] = { 0.1f, 1.0f / 3.0f, -1.0e-7f };
    for (int i = 0; i < 3; ++i)
    {
      image->SetScalarComponentFromFloat(i, 0, 0, 0, values[i]);
    }
    const std::string file = prefix + "_float.exr";
    check(Write(image, file), "write float EXR");
    auto back = Read(file);
    check(back->GetScalarType() == VTK_FLOAT, "float EXR reads as float");
    for (int i = 0; i < 3 && back->GetNumberOfPoints() == 3; ++i)
    {
      check(back->GetScalarComponentAsFloat(i, 0, 0, 0) == values[i], "float EXR value kept");
    }
  }

  // BitDepth: normalized conversions.
  {
    auto image = MakeImage(VTK_UNSIGNED_CHAR, 1);
    const std::string file = prefix + "_uchar_as_16.png";
    check(Write(image, file, 16), "write unsigned char as 16-bit");
    auto back = Read(file);
    check(back->GetScalarType() == VTK_UNSIGNED_SHORT, "BitDepth 16 gives unsigned short");
    vtkDataArray* a = image->GetPointData()->GetScalars();
    vtkDataArray* b = back->GetPointData()->GetScalars();
    bool scaled = b && b->GetNumberOfTuples() == a->GetNumberOfTuples();
    for (vtkIdType t = 0; scaled && t < a->GetNumberOfTuples(); ++t)
    {
      scaled = b->GetComponent(t, 0) == 257.0 * a->GetComponent(t, 0);
    }
    check(scaled, "8-bit values become v * 257 at 16 bits");
  }
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(4, 1, 1);
    image->AllocateScalars(VTK_FLOAT, 1);
    const float values[4] = { -0.5f, 0.0f, 0.5f, 2.0f };
    const double expected[4] = { 0, 0, 128, 255 };
    for (int i = 0; i < 4; ++i)
    {
      image->SetScalarComponentFromFloat(i, 0, 0, 0, values[i]);
    }
    const std::string file = prefix + "_float_as_8.tif";
    check(Write(image, file, 8), "write float as 8-bit");
    auto back = Read(file);
    check(back->GetScalarType() == VTK_UNSIGNED_CHAR, "BitDepth 8 gives unsigned char");
    for (int i = 0; i < 4 && back->GetNumberOfPoints() == 4; ++i)
    {
      check(back->GetScalarComponentAsDouble(i, 0, 0, 0) == expected[i],
        "float to 8-bit is clamped and normalized");
    }
  }

  // Colour space: reported, and decoded to linear only on request.
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(4, 1, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    const double levels[4] = { 0, 10, 128, 255 };
    for (int i = 0; i < 4; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        image->SetScalarComponentFromDouble(i, 0, 0, c, levels[(i + c) % 4]);
      }
    }
    const std::string file = prefix + "_srgb.png";
    check(Write(image, file), "write sRGB PNG");
    vtkNew<vtkOIIOImageReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    check(std::string(reader->GetColorSpace()) == "sRGB", "PNG reports sRGB");
    check(std::string(reader->GetFormatName()) == "png", "format name png");
    check(std::string(reader->GetFileDataType()) == "uint8", "file data type uint8");
    check(MaxDifference(image, reader->GetOutput()) == 0.0, "no conversion unless asked");
    auto linear = Read(file, true);
    check(linear->GetScalarType() == VTK_FLOAT, "sRGB to linear gives float");
    bool decoded = linear->GetNumberOfPoints() == 4;
    for (int i = 0; decoded && i < 4; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        const double s = levels[(i + c) % 4] / 255.0;
        const double expected =
          c == 3 ? s : (s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
        decoded =
          decoded && std::abs(linear->GetScalarComponentAsDouble(i, 0, 0, c) - expected) < 1e-6;
      }
    }
    check(decoded, "sRGB decoded to linear, alpha untouched");

    auto exr = MakeImage(VTK_FLOAT, 3);
    const std::string exrFile = prefix + "_linear.exr";
    check(Write(exr, exrFile), "write linear EXR");
    vtkNew<vtkOIIOImageReader> exrReader;
    exrReader->SetFileName(exrFile.c_str());
    exrReader->ConvertSRGBToLinearOn();
    exrReader->Update();
    check(std::string(exrReader->GetColorSpace()) == "Linear", "EXR reports Linear");
    check(MaxDifference(exr, exrReader->GetOutput()) == 0.0, "a linear file is never converted");
  }
  return check.Result();
}
