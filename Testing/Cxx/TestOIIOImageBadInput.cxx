// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkOIIOImageReader and vtkOIIOImageWriter: each case gives an ErrorEvent
// that names the file, an empty output (or no file), and no crash.
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOIIOImageReader.h"
#include "vtkOIIOImageWriter.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <random>
#include <vtksys/SystemTools.hxx>

namespace
{
void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

vtkSmartPointer<vtkImageData> MakeImage(int w, int h, int channels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  if (channels > 0) // a VTK array has at least one component: 0 means no scalars at all
  {
    image->AllocateScalars(VTK_UNSIGNED_CHAR, channels);
    image->GetPointData()->GetScalars()->Fill(7);
  }
  return image;
}
}

int TestOIIOImageBadInput(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::TemporaryDirectory(argc, argv, "TestOIIOImageBadInput");

  // Files the reader must refuse.
  const std::string directory = temp + "/a-directory.png";
  vtksys::SystemTools::MakeDirectory(directory);
  const std::string empty = temp + "/empty.png";
  WriteBytes(empty, "");
  std::mt19937 random(42);
  std::string noise(4096, '\0');
  for (char& c : noise)
  {
    c = static_cast<char>(random() & 0xff);
  }
  WriteBytes(temp + "/noise.png", noise);
  WriteBytes(temp + "/noise.exr", noise);

  // A truncated PNG: a valid file cut in half.
  const std::string whole = temp + "/whole.png";
  {
    auto image = MakeImage(64, 64, 3);
    vtkDataArray* a = image->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      a->SetComponent(i / 3, i % 3, random() & 0xff); // incompressible
    }
    vtkNew<vtkOIIOImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(whole.c_str());
    writer->Write();
  }
  const std::string bytes = ReadBytes(whole);
  check(bytes.size() > 4096, "the whole PNG was written");
  WriteBytes(temp + "/truncated.png", bytes.substr(0, bytes.size() / 2));

  const std::string unreadable[] = { temp + "/missing.png", directory, empty,
    temp + "/truncated.png", temp + "/noise.png", temp + "/noise.exr" };
  for (const std::string& path : unreadable)
  {
    vtkNew<vtkOIIOImageReader> reader;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    check(!catcher->Errors.empty(), "an error for " + path);
    check(catcher->ErrorMentions({ path }), "the error names " + path);
    check(reader->GetErrorCode() != 0, "ErrorCode is set for " + path);
    check(reader->GetOutput()->GetNumberOfPoints() == 0, "empty output for " + path);
    check(!reader->CanReadFile(path.c_str()) || path.find("truncated") != std::string::npos,
      "CanReadFile refuses " + path);
  }
  {
    // The truncated file must also fail when its header alone is good: OpenImageIO's
    // message must come through.
    vtkNew<vtkOIIOImageReader> reader;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(reader);
    const std::string path = temp + "/truncated.png";
    reader->SetFileName(path.c_str());
    reader->Update();
    check(!catcher->Errors.empty() && catcher->Errors[0].size() > path.size() + 30,
      "the truncated PNG's error carries OpenImageIO's message");
  }
  {
    vtkNew<vtkOIIOImageReader> reader;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(reader);
    reader->Update();
    check(catcher->ErrorMentions({ "FileName" }), "no file name is an error");
    reader->SetFileName(whole.c_str());
    reader->SetSubImage(3);
    reader->Update();
    check(catcher->ErrorMentions({ whole, "SubImage" }), "a missing subimage is an error");
    check(reader->GetOutput()->GetNumberOfPoints() == 0, "empty output for a missing subimage");
    reader->SetSubImage(0);
    reader->SetMipLevel(5);
    reader->Update();
    check(catcher->ErrorMentions({ whole, "MipLevel" }), "a missing MIP level is an error");
    reader->SetMipLevel(0);
    catcher->Clear();
    reader->Update();
    check(catcher->Errors.empty() && reader->GetOutput()->GetNumberOfPoints() == 64 * 64,
      "the reader recovers once the request is valid");
  }

  // MaximumImageBytes: refused before anything is allocated, with the size in the message.
  {
    vtkNew<vtkOIIOImageReader> reader;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(reader);
    check(reader->GetMaximumImageBytes() == (vtkTypeInt64(1) << 32),
      "MaximumImageBytes is 4 GiB by default");
    reader->SetFileName(whole.c_str());
    reader->SetMaximumImageBytes(64 * 64 * 3 - 1);
    reader->Update();
    check(catcher->ErrorMentions({ whole, "64 x 64 x 1 pixels of 3 channel(s) of 1 byte(s)",
            "12288 bytes", "MaximumImageBytes (12287)" }),
      "an image one byte above MaximumImageBytes is refused, with its size");
    check(reader->GetOutput()->GetNumberOfPoints() == 0, "empty output above the limit");
    catcher->Clear();
    reader->SetMaximumImageBytes(64 * 64 * 3);
    reader->Update();
    check(catcher->Errors.empty() && reader->GetOutput()->GetNumberOfPoints() == 64 * 64,
      "an image of exactly MaximumImageBytes is read");
  }
  {
    // Changed numbers in an OpenEXR header (the attribute has no checksum) declare a data
    // window of 8,323,088 x 130 pixels, 4.3 GB as float: refused under the default limit,
    // at once. (Zeros appended give OpenEXR the line offset table such a window needs;
    // without them OpenEXR refuses the file itself.)
    const std::string small = temp + "/small.exr";
    vtkNew<vtkOIIOImageWriter> writer;
    writer->SetInputData(MakeImage(4, 4, 1));
    writer->SetFileName(small.c_str());
    writer->Write();
    std::string exr = ReadBytes(small);
    const std::string attribute = std::string("dataWindow\0box2i\0", 17);
    const size_t at = exr.find(attribute);
    check(at != std::string::npos, "the EXR header has a dataWindow");
    if (at != std::string::npos)
    {
      const int32_t window[4] = { 0, 0, 8323087, 129 };
      exr.replace(at + attribute.size() + 4, sizeof(window),
        std::string(reinterpret_cast<const char*>(window), sizeof(window)));
      const std::string huge = temp + "/huge-window.exr";
      WriteBytes(huge, exr + std::string(4096, '\0'));
      vtkNew<vtkOIIOImageReader> reader;
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(reader);
      reader->SetFileName(huge.c_str());
      reader->Update();
      check(catcher->ErrorMentions({ huge, "8323088 x 130 x 1 pixels", "4328005760 bytes",
              "MaximumImageBytes (4294967296)" }),
        "a header declaring 8,323,088 x 130 pixels is refused under the default limit");
      check(reader->GetOutput()->GetNumberOfPoints() == 0, "empty output for the huge header");
    }
  }

  {
    // A header attribute that states more bytes than the file holds: OpenEXR 3.1 allocates
    // what it states before reading it, inside OpenImageIO's open, before MaximumImageBytes
    // can be checked. FuzzImageToNormalMap's regress-exr-huge-attribute (its first 6 bytes
    // are the target's settings, the rest is the file): a 595-byte file whose string
    // attribute states 1.76 GB.
    const std::string input = ReadBytes(
      dmtest::Argument(argc, argv, "-D") + "/fuzz/FuzzImageToNormalMap/regress-exr-huge-attribute");
    check(input.size() == 601, "read regress-exr-huge-attribute");
    const std::string huge = temp + "/huge-attribute.exr";
    WriteBytes(huge, input.substr(std::min<size_t>(6, input.size())));
    vtkNew<vtkOIIOImageReader> reader;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(reader);
    check(reader->CanReadFile(huge.c_str()) == 0, "CanReadFile refuses the huge attribute");
    reader->SetFileName(huge.c_str());
    reader->Update();
    check(catcher->ErrorMentions({ huge,
            "its header attribute \"Exif:ImageHistory\" states 1761607766 bytes, more than "
            "the file holds" }),
      "an EXR header attribute larger than the file is refused, with its size");
    check(reader->GetErrorCode() != 0 && reader->GetOutput()->GetNumberOfPoints() == 0,
      "ErrorCode and empty output for the huge attribute");
  }

  // Images and files the writer must refuse.
  struct WriteCase
  {
    std::string File;
    vtkSmartPointer<vtkImageData> Image;
    std::string Needle;
  };
  const WriteCase writes[] = {
    { temp + "/unknown.nosuchformat", MakeImage(4, 4, 3), "" },
    { temp + "/zero-components.png", MakeImage(4, 4, 0), "no point scalars" },
    { temp + "/five-components.tif", MakeImage(4, 4, 5), "5 components" },
    { temp + "/zero-size.png", MakeImage(0, 0, 3), "empty" },
    { temp + "/no-such-dir/x.png", MakeImage(4, 4, 3), "" },
    { temp + "/sixteen-bit.pgm", MakeImage(4, 4, 1), "16-bit PNM" },
  };
  for (const WriteCase& w : writes)
  {
    vtkNew<vtkOIIOImageWriter> writer;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(writer);
    writer->SetInputData(w.Image);
    writer->SetFileName(w.File.c_str());
    writer->SetBitDepth(w.File.find(".pgm") != std::string::npos ? 16 : 0);
    writer->Write();
    check(catcher->ErrorMentions({ w.File, w.Needle }), "a clear error for writing " + w.File);
    check(writer->GetErrorCode() != 0, "ErrorCode is set for " + w.File);
    check(!vtksys::SystemTools::FileExists(w.File), "nothing written for " + w.File);
  }
  {
    vtkNew<vtkOIIOImageWriter> writer;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(writer);
    const std::string file = temp + "/bad-depth.png";
    writer->SetInputData(MakeImage(4, 4, 3));
    writer->SetFileName(file.c_str());
    writer->SetBitDepth(12);
    writer->Write();
    check(catcher->ErrorMentions({ file, "BitDepth 12" }), "an unsupported BitDepth is an error");
  }
  return check.Result();
}
