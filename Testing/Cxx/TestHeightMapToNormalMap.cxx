// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkHeightMapToNormalMap against analytic normals, the exact discrete answer of each
// kernel, hand-computed border texels, the encodings and the bad inputs; and a regression
// image of the brick normal map.
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalMapToHeightMap.h"
#include "vtkOIIOImageReader.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkTesting.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int W = 256;
constexpr int H = 128;
constexpr double Kx = 2 * Pi * 3; // 3 periods across u
constexpr double Ky = 2 * Pi * 2; // 2 periods across v
constexpr double Amplitude = 0.4;

// h(u, v) = 0.5 + A sin(Kx u) cos(Ky v), tileable on the UV square.
double Height(double u, double v)
{
  return 0.5 + Amplitude * std::sin(Kx * u) * std::cos(Ky * v);
}

vtkSmartPointer<vtkImageData> MakeHeightMap(int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(W, H, 1);
  image->AllocateScalars(type, 1);
  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      double h = Height((i + 0.5) / W, (j + 0.5) / H);
      if (type == VTK_UNSIGNED_SHORT)
      {
        h = std::round(h * 65535.0);
      }
      image->SetScalarComponentFromDouble(i, j, 0, 0, h);
    }
  }
  return image;
}

glm::dvec3 NormalAt(vtkImageData* image, int i, int j, double range = 0.0)
{
  glm::dvec3 n;
  for (int c = 0; c < 3; ++c)
  {
    n[c] = image->GetScalarComponentAsDouble(i, j, 0, c);
    if (range > 0.0)
    {
      n[c] = 2.0 * n[c] / range - 1.0;
    }
  }
  return n;
}

double AngleDegrees(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::acos(std::min(1.0, glm::dot(glm::normalize(a), glm::normalize(b)))) * 180.0 / Pi;
}
}

int TestHeightMapToNormalMap(int argc, char* argv[])
{
  dmtest::Checker check;
  const double scale = 0.05;
  const double size[2] = { 2.0, 1.0 };
  auto heights = MakeHeightMap(VTK_FLOAT);

  // Every kernel: equal to its exact discrete answer, and close to the analytic normal.
  // For h = sin(Kx u) cos(Ky v) the central difference scales h_u by sin(Kx du) / (Kx du);
  // the cross-direction smoothing (a, b, a) scales it by b + 2 a cos(Ky dv).
  struct KernelCase
  {
    int Kernel;
    double Cross[2]; // (b, a)
    const char* Name;
  };
  const KernelCase kernels[] = { { vtkHeightMapToNormalMap::CENTRAL_DIFFERENCE, { 1, 0 },
                                   "central" },
    { vtkHeightMapToNormalMap::SOBEL, { 0.5, 0.25 }, "Sobel" },
    { vtkHeightMapToNormalMap::SCHARR, { 10.0 / 16, 3.0 / 16 }, "Scharr" } };
  const double du = 1.0 / W, dv = 1.0 / H;
  for (const KernelCase& k : kernels)
  {
    vtkNew<vtkHeightMapToNormalMap> filter;
    filter->SetInputData(heights);
    filter->SetHeightScale(scale);
    filter->SetSurfaceSize(size[0], size[1]);
    filter->SetKernel(k.Kernel);
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    vtkDataArray* normals = out->GetPointData()->GetScalars();
    if (!check(normals && normals->GetNumberOfComponents() == 3 &&
            normals->GetDataType() == VTK_FLOAT && std::string(normals->GetName()) == "Normals" &&
            out->GetNumberOfPoints() == W * H,
          std::string(k.Name) + ": a float 3-component \"Normals\" image of the input's size"))
    {
      continue;
    }
    const double cu =
      std::sin(Kx * du) / (Kx * du) * (k.Cross[0] + 2 * k.Cross[1] * std::cos(Ky * dv));
    const double cv =
      std::sin(Ky * dv) / (Ky * dv) * (k.Cross[0] + 2 * k.Cross[1] * std::cos(Kx * du));
    double worstDiscrete = 0.0, worstAnalytic = 0.0, sumAnalytic = 0.0, worstLength = 0.0;
    for (int j = 0; j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        const double u = (i + 0.5) / W, v = (j + 0.5) / H;
        const double hu = Amplitude * Kx * std::cos(Kx * u) * std::cos(Ky * v);
        const double hv = -Amplitude * Ky * std::sin(Kx * u) * std::sin(Ky * v);
        const glm::dvec3 analytic(-scale * hu / size[0], -scale * hv / size[1], 1.0);
        const glm::dvec3 discrete(-scale * cu * hu / size[0], -scale * cv * hv / size[1], 1.0);
        const glm::dvec3 n = NormalAt(out, i, j);
        worstLength = std::max(worstLength, std::abs(glm::length(n) - 1.0));
        worstDiscrete = std::max(worstDiscrete, glm::length(n - glm::normalize(discrete)));
        const double a = AngleDegrees(n, analytic);
        worstAnalytic = std::max(worstAnalytic, a);
        sumAnalytic += a;
      }
    }
    std::cout << k.Name << ": largest angle to the analytic normals " << worstAnalytic
              << " deg (mean " << sumAnalytic / (W * H) << "), to the kernel's exact answer "
              << worstDiscrete << std::endl;
    check(worstLength < 1e-6, std::string(k.Name) + ": unit normals");
    check(worstDiscrete < 1e-5, std::string(k.Name) + ": equal to the kernel's exact answer");
    // The kernels' factors differ from 1 by at most 1 - cu (about 0.7 % here) of a slope
    // of at most atan(0.05 * 0.4 * 6 pi / 2) = 10.7 degrees: under 0.1 degree.
    check(worstAnalytic < 0.1, std::string(k.Name) + ": within 0.1 degree of the analytic normals");
  }

  // Hand-computed border texels on a small ramp map: h(i, j) = i / 4 + j / 8 on 4 x 3
  // texels, HeightScale 1, SurfaceSize 1: n ~ (-W d_i h, -H d_j h, 1) with d the kernel's
  // difference in texels.
  {
    auto ramp = vtkSmartPointer<vtkImageData>::New();
    ramp->SetDimensions(4, 3, 1);
    ramp->AllocateScalars(VTK_FLOAT, 1);
    for (int j = 0; j < 3; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        ramp->SetScalarComponentFromDouble(i, j, 0, 0, i / 4.0 + j / 8.0);
      }
    }
    struct Expect
    {
      int Wrap;
      int I, J;
      double Di, Dj; // central differences in texels
    };
    const Expect expects[] = {
      // Repeat: texel (0, 0) sees column 3 on its left and row 2 below.
      { vtkHeightFieldSampler::REPEAT, 0, 0, (0.25 - 0.75) / 2, (0.125 - 0.25) / 2 },
      { vtkHeightFieldSampler::REPEAT, 1, 1, 0.25, 0.125 },
      // Clamp: the border texel is its own outer neighbour.
      { vtkHeightFieldSampler::CLAMP, 0, 0, 0.25 / 2, 0.125 / 2 },
      { vtkHeightFieldSampler::CLAMP, 3, 2, 0.25 / 2, 0.125 / 2 },
      // Mirror (OpenGL's MIRRORED_REPEAT): index -1 is texel 0, index 4 is texel 3.
      { vtkHeightFieldSampler::MIRROR, 3, 0, 0.25 / 2, 0.125 / 2 },
    };
    for (const Expect& e : expects)
    {
      vtkNew<vtkHeightMapToNormalMap> filter;
      filter->SetInputData(ramp);
      filter->SetWrap(e.Wrap);
      filter->Update();
      const glm::dvec3 want = glm::normalize(glm::dvec3(-4 * e.Di, -3 * e.Dj, 1.0));
      const glm::dvec3 got = NormalAt(filter->GetOutput(), e.I, e.J);
      check(glm::length(got - want) < 1e-6,
        "wrap " + std::to_string(e.Wrap) + ": texel (" + std::to_string(e.I) + ", " +
          std::to_string(e.J) + ") by hand");
    }
  }

  // DirectX stores -v in green; the rest is the same.
  {
    vtkNew<vtkHeightMapToNormalMap> gl, dx;
    for (auto* f : { gl.Get(), dx.Get() })
    {
      f->SetInputData(heights);
      f->SetHeightScale(scale);
    }
    dx->SetGreenConventionToDirectX();
    gl->Update();
    dx->Update();
    bool flipped = true;
    for (int t = 0; t < W * H; t += 97)
    {
      const int i = t % W, j = t / W;
      const glm::dvec3 a = NormalAt(gl->GetOutput(), i, j), b = NormalAt(dx->GetOutput(), i, j);
      flipped = flipped && a.x == b.x && a.y == -b.y && a.z == b.z && (a.y != 0.0 || i == 0);
    }
    check(flipped, "DirectX negates the green channel only");
  }

  // Encodings: c = 0.5 n + 0.5, exact to the quantization step; a 16-bit height map
  // gives the same normals as the float one up to its own quantization.
  {
    vtkNew<vtkHeightMapToNormalMap> reference;
    reference->SetInputData(heights);
    reference->SetHeightScale(scale);
    reference->Update();
    const std::pair<int, double> encodings[] = { { vtkHeightMapToNormalMap::UNSIGNED_CHAR, 255.0 },
      { vtkHeightMapToNormalMap::UNSIGNED_SHORT, 65535.0 } };
    for (const auto& encoding : encodings)
    {
      vtkNew<vtkHeightMapToNormalMap> filter;
      filter->SetInputData(heights);
      filter->SetHeightScale(scale);
      filter->SetOutputEncoding(encoding.first);
      filter->Update();
      const int type = filter->GetOutput()->GetScalarType();
      check(type == (encoding.second == 255.0 ? VTK_UNSIGNED_CHAR : VTK_UNSIGNED_SHORT),
        "encoded output type");
      double worst = 0.0;
      for (int j = 0; j < H; ++j)
      {
        for (int i = 0; i < W; ++i)
        {
          const glm::dvec3 decoded = NormalAt(filter->GetOutput(), i, j, encoding.second);
          const glm::dvec3 exact = NormalAt(reference->GetOutput(), i, j);
          worst = std::max(worst,
            std::max(std::abs(decoded.x - exact.x),
              std::max(std::abs(decoded.y - exact.y), std::abs(decoded.z - exact.z))));
        }
      }
      std::cout << "decoding " << encoding.second << " levels: largest error " << worst
                << std::endl;
      // Rounding to the nearest level is half a step of c, one step of n = 2c - 1 ... /range.
      check(worst <= 1.0 / encoding.second + 1e-7 && worst > 0.1 / encoding.second,
        "encode-decode exact to the quantization step");
    }
    vtkNew<vtkHeightMapToNormalMap> sixteen;
    sixteen->SetInputData(MakeHeightMap(VTK_UNSIGNED_SHORT));
    sixteen->SetHeightScale(scale);
    sixteen->Update();
    double worst = 0.0;
    for (int t = 0; t < W * H; ++t)
    {
      worst = std::max(worst,
        glm::length(NormalAt(sixteen->GetOutput(), t % W, t / W) -
          NormalAt(reference->GetOutput(), t % W, t / W)));
    }
    check(worst < 1e-4, "a 16-bit height map is read normalized, at full precision");
  }

  // Bad input: clear errors, empty output, no crash.
  {
    auto threeD = vtkSmartPointer<vtkImageData>::New();
    threeD->SetDimensions(4, 4, 4);
    threeD->AllocateScalars(VTK_FLOAT, 1);
    auto noScalars = vtkSmartPointer<vtkImageData>::New();
    noScalars->SetDimensions(4, 4, 1);
    struct Bad
    {
      vtkSmartPointer<vtkImageData> Image;
      double Size;
      int Component;
      std::string Needle;
    };
    const Bad bads[] = { { threeD, 1.0, 0, "2D" }, { noScalars, 1.0, 0, "scalars" },
      { heights, 1.0, 2, "HeightComponent 2" }, { heights, 0.0, 0, "SurfaceSize" },
      { heights, -1.0, 0, "SurfaceSize" } };
    for (const Bad& bad : bads)
    {
      vtkNew<vtkHeightMapToNormalMap> filter;
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(filter);
      filter->SetInputData(bad.Image);
      filter->SetSurfaceSize(bad.Size, 1.0);
      filter->SetHeightComponent(bad.Component);
      filter->Update();
      check(catcher->ErrorMentions({ bad.Needle }), "an error that mentions " + bad.Needle);
      check(filter->GetOutput()->GetNumberOfPoints() == 0, "empty output for " + bad.Needle);
    }
    auto nan = vtkSmartPointer<vtkImageData>::New();
    nan->DeepCopy(heights);
    nan->SetScalarComponentFromDouble(5, 5, 0, 0, std::nan(""));
    vtkNew<vtkHeightMapToNormalMap> filter;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(filter);
    filter->SetInputData(nan);
    filter->Update();
    bool finite = filter->GetOutput()->GetNumberOfPoints() == W * H;
    for (int t = 0; finite && t < W * H; ++t)
    {
      const glm::dvec3 n = NormalAt(filter->GetOutput(), t % W, t / W);
      finite = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
    }
    check(finite && catcher->WarningMentions({ "NaN" }), "NaN heights: a warning, finite normals");
  }

  // Regression image: the brick height map as an 8-bit normal map.
  {
    vtkNew<vtkOIIOImageReader> reader;
    const std::string file = dmtest::Argument(argc, argv, "-D") + "/bricks-height.png";
    reader->SetFileName(file.c_str());
    vtkNew<vtkHeightMapToNormalMap> filter;
    filter->SetInputConnection(reader->GetOutputPort());
    filter->SetHeightScale(0.02);
    filter->SetKernelToSobel();
    filter->SetOutputEncodingToUnsignedChar();
    filter->Update();
    vtkNew<vtkTesting> testing;
    for (int i = 0; i < argc; ++i)
    {
      testing->AddArgument(argv[i]);
    }
    check(testing->RegressionTest(filter, 0.15) == vtkTesting::PASSED,
      "the brick normal map matches its baseline");
  }

  // A piece of the output (a streamed or distributed request), from a source that makes just
  // the extent asked of it: the filters ask it for the whole map and give the piece of the
  // whole map's result, texel for texel. Differentiated from the piece alone, the normals
  // would be scaled by the piece's size and wrap at its edges.
  {
    // Source -> vtkHeightMapToNormalMap (-> vtkNormalMapToHeightMap), made anew each time, so
    // that the one asked for a piece has never run on the whole.
    struct Chain
    {
      vtkNew<vtkRTAnalyticSource> Source;
      vtkNew<vtkHeightMapToNormalMap> Normals;
      vtkNew<vtkNormalMapToHeightMap> Integrated;
      Chain()
      {
        this->Source->SetWholeExtent(0, 63, 0, 47, 0, 0);
        this->Normals->SetInputConnection(this->Source->GetOutputPort());
        this->Normals->SetHeightScale(0.001);
        this->Integrated->SetInputConnection(this->Normals->GetOutputPort());
        this->Integrated->SetHeightScale(0.001);
      }
      vtkImageAlgorithm* Last(bool integrate)
      {
        return integrate ? static_cast<vtkImageAlgorithm*>(this->Integrated)
                         : static_cast<vtkImageAlgorithm*>(this->Normals);
      }
    };
    for (bool integrate : { false, true })
    {
      Chain wholeChain, pieceChain;
      vtkImageAlgorithm* wholeFilter = wholeChain.Last(integrate);
      wholeFilter->Update();
      vtkImageData* whole = wholeFilter->GetOutput();
      const int piece[6] = { 0, 63, 20, 47, 0, 0 };
      vtkImageAlgorithm* pieceFilter = pieceChain.Last(integrate);
      pieceFilter->UpdateExtent(piece);
      vtkImageData* part = pieceFilter->GetOutput();
      const bool same = std::equal(piece, piece + 6, part->GetExtent());
      const double worst = dmtest::LargestPieceDifference(whole, part, nullptr);
      std::cout << pieceFilter->GetClassName() << ", a piece: extent " << (same ? "" : "not ")
                << "as asked, largest difference " << worst << "\n";
      check(same && worst >= 0.0 && worst <= 1e-6,
        "a piece of the output is that piece of the whole result");
    }
  }
  return check.Result();
}
