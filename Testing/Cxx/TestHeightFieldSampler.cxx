// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkHeightFieldSampler against hand-computed values: texel centres, the three
// interpolations and their derivatives, the three wrap modes at the borders, coordinates
// far outside [0, 1], integer normalization, component choice, NaN texels, and the
// images it must refuse.
#include "DetailMappingTestUtilities.h"

#include "vtkHeightFieldSampler.h"
#include "vtkNew.h"

#include <cmath>
#include <sstream>

namespace
{
// A 4 x 3 map, rows from the bottom (v = 0):
//   j = 2:  5   5   5  100
//   j = 1: 10  20  30   40
//   j = 0:  0   1   4    9
const double Map[3][4] = { { 0, 1, 4, 9 }, { 10, 20, 30, 40 }, { 5, 5, 5, 100 } };

struct Expect
{
  int Interpolation;
  int Wrap;
  double U, V;
  double H, Hu, Hv; // NaN: not checked
};

std::string Describe(const Expect& e)
{
  static const char* const modes[] = { "Nearest", "Linear", "Cubic" };
  static const char* const wraps[] = { "Repeat", "Clamp", "Mirror" };
  std::ostringstream s;
  s << modes[e.Interpolation] << "/" << wraps[e.Wrap] << " at (" << e.U << ", " << e.V << ")";
  return s.str();
}
}

int TestHeightFieldSampler(int, char*[])
{
  dmtest::Checker check;
  const double nan = std::nan("");
  const int N = vtkHeightFieldSampler::NEAREST, L = vtkHeightFieldSampler::LINEAR,
            C = vtkHeightFieldSampler::CUBIC;
  const int R = vtkHeightFieldSampler::REPEAT, K = vtkHeightFieldSampler::CLAMP,
            M = vtkHeightFieldSampler::MIRROR;
  // x = 4u - 0.5 and y = 3v - 0.5 are the texel coordinates; texel centres are integers.
  const Expect expectations[] = {
    // Nearest: the texel containing (u, v); derivatives are central differences there:
    // h_u = 4 (t[i+1] - t[i-1]) / 2, h_v = 3 (t[j+1] - t[j-1]) / 2.
    { N, R, 0.3, 0.5, 20, 4 * (30 - 10) / 2.0, 3 * (5 - 1) / 2.0 },
    { N, R, -0.1, 0.1, 9, nan, nan }, // column -1 wraps to 3
    { N, K, -0.1, 0.1, 0, nan, nan }, // clamps to column 0
    { N, M, -0.1, 0.1, 0, nan, nan }, // mirrors to column 0
    { N, R, 1.3, 0.1, 1, nan, nan },  // column 5 -> 1
    { N, K, 1.3, 0.1, 9, nan, nan },  // column 5 -> 3
    { N, M, 1.3, 0.1, 4, nan, nan },  // column 5 -> 8 - 1 - 5 = 2
    // Linear at a texel centre: the texel, and central differences.
    { L, R, 1.5 / 4, 1.5 / 3, 20, 40, 6 },
    // Linear halfway between texels (1,0), (2,0), (1,1), (2,1): the mean, 13.75. h_u is the
    // mean of the central differences (4-0)/2, (9-1)/2, (30-10)/2, (40-20)/2 times 4; h_v
    // that of (20-t[1,-1])/2, (30-t[2,-1])/2, (5-1)/2, (5-4)/2 times 3, where row -1 is
    // row 2 (Repeat: 5, 5) or row 0 (Clamp and Mirror: 1, 4).
    { L, R, 0.5, 1.0 / 3, 13.75, 26, 3 * (7.5 + 12.5 + 2 + 0.5) / 4 },
    { L, K, 0.5, 1.0 / 3, 13.75, 26, 3 * (9.5 + 13 + 2 + 0.5) / 4 },
    { L, M, 0.5, 1.0 / 3, 13.75, 26, 3 * (9.5 + 13 + 2 + 0.5) / 4 },
    // Linear on the left border (x = -0.5) of row 1: halfway between columns -1 and 0.
    { L, R, 0.0, 0.5, (40 + 10) / 2.0, nan, nan },
    { L, K, 0.0, 0.5, 10, nan, nan },
    { L, M, 0.0, 0.5, 10, nan, nan },
    // Linear on the right border (x = 3.5) of row 1: between column 3 and column 4.
    { L, R, 1.0, 0.5, (40 + 10) / 2.0, nan, nan },
    { L, K, 1.0, 0.5, 40, nan, nan },
    { L, M, 1.0, 0.5, 40, nan, nan },
    // Cubic interpolates: texels at their centres, with central-difference derivatives.
    { C, R, 1.5 / 4, 1.5 / 3, 20, 40, 6 },
    // Cubic at x = 1.5 on row 0 (values k^2 at columns k = 0..3): Catmull-Rom reproduces
    // quadratics, so h = 1.5^2 and h_u = 4 * 2 * 1.5. h_v at y = 0 is 3 (row 1 - row -1)/2 of
    // the rows interpolated at x = 1.5 with weights (-1, 9, 9, -1)/16: row 1 gives 25,
    // row -1 = row 2 (Repeat) gives -15/16, row -1 = row 0 (Clamp) gives 2.25.
    { C, R, 0.5, 0.5 / 3, 2.25, 12, 3 * (25 + 15.0 / 16) / 2 },
    { C, K, 0.5, 0.5 / 3, 2.25, 12, 3 * (25 - 2.25) / 2 },
    // Cubic halfway in both directions, (x, y) = (1.5, 0.5): rows -1..2 are rows 2, 0, 1, 2
    // (Repeat), which interpolate at x = 1.5 to -15/16, 2.25, 25, -15/16; then
    // (-1, 9, 9, -1)/16 of those.
    { C, R, 0.5, 1.0 / 3, (15.0 / 16 + 9 * 2.25 + 9 * 25 + 15.0 / 16) / 16, nan, nan },
  };

  vtkNew<vtkHeightFieldSampler> sampler;
  check(
    sampler->SetImage(dmtest::MakeImage(4, 3, VTK_FLOAT, [](int i, int j) { return Map[j][i]; })),
    "the 4 x 3 float map loads");
  check(sampler->GetWidth() == 4 && sampler->GetHeight() == 3, "the map is 4 x 3");
  for (const Expect& e : expectations)
  {
    sampler->SetInterpolation(e.Interpolation);
    sampler->SetWrap(e.Wrap);
    double r[3];
    sampler->SampleWithDerivatives(e.U, e.V, r);
    // Texels are exact in float; values and derivatives below 1e3 computed in double.
    const double tolerance = 1e-12;
    std::ostringstream got;
    got << " (got " << r[0] << ", " << r[1] << ", " << r[2] << ")";
    check(
      std::abs(r[0] - e.H) <= tolerance, Describe(e) + ": h = " + std::to_string(e.H) + got.str());
    check(std::isnan(e.Hu) || std::abs(r[1] - e.Hu) <= tolerance,
      Describe(e) + ": h_u = " + std::to_string(e.Hu) + got.str());
    check(std::isnan(e.Hv) || std::abs(r[2] - e.Hv) <= tolerance,
      Describe(e) + ": h_v = " + std::to_string(e.Hv) + got.str());
    check(sampler->Sample(e.U, e.V) == r[0], Describe(e) + ": Sample() agrees");
  }

  // Coordinates far outside [0, 1] wrap to the same samples (Repeat: period 1, Mirror:
  // period 2 and symmetric about 0; Clamp: the border texels).
  for (int mode : { N, L, C })
  {
    sampler->SetInterpolation(mode);
    // 0.3 + 1e6 is 0.3 up to 1e-10: h moves by at most its slope (< 1e3) times that.
    sampler->SetWrapToRepeat();
    double base = sampler->Sample(0.3, 0.4);
    check(std::abs(sampler->Sample(0.3 + 1e6, 0.4 - 3e6) - base) < 1e-6, "Repeat far outside");
    sampler->SetWrapToMirror();
    base = sampler->Sample(0.3, 0.4);
    check(std::abs(sampler->Sample(0.3 + 2e6, 0.4) - base) < 1e-6, "Mirror far outside (even)");
    check(std::abs(sampler->Sample(-0.3, -0.4) - base) < 1e-9, "Mirror about 0");
    check(std::abs(sampler->Sample(2.0 - 0.3, 0.4) - base) < 1e-9, "Mirror about 1");
    sampler->SetWrapToClamp();
    check(sampler->Sample(1e9, -1e9) == 9 && sampler->Sample(-1e300, 1e300) == 5,
      "Clamp far outside gives the corner texels");
    for (int wrap : { R, K, M })
    {
      sampler->SetWrap(wrap);
      double r[3];
      sampler->SampleWithDerivatives(1e300, -1e300, r);
      check(std::isfinite(r[0]) && std::isfinite(r[1]) && std::isfinite(r[2]), "1e300 is finite");
      sampler->SampleWithDerivatives(nan, 0.5, r);
      check(std::isnan(r[0]) && std::isnan(r[1]), "a NaN coordinate gives NaN");
    }
  }

  // Integer maps are normalized; the component is chosen; NaN texels are replaced.
  {
    check(
      sampler->SetImage(dmtest::MakeImage(2, 2, VTK_UNSIGNED_CHAR, [](int, int) { return 51; })) &&
        std::abs(sampler->Sample(0.5, 0.5) - 0.2) < 1e-7,
      "unsigned char 51 reads 51/255");
    check(sampler->SetImage(
            dmtest::MakeImage(2, 2, VTK_UNSIGNED_SHORT, [](int, int) { return 65535; })) &&
        std::abs(sampler->Sample(0.1, 0.9) - 1.0) < 1e-7,
      "unsigned short 65535 reads 1");
    vtkNew<vtkImageData> rgb;
    rgb->SetDimensions(2, 1, 1);
    rgb->AllocateScalars(VTK_FLOAT, 3);
    for (int c = 0; c < 3; ++c)
    {
      rgb->GetPointData()->GetScalars()->SetComponent(0, c, 10 * c);
      rgb->GetPointData()->GetScalars()->SetComponent(1, c, 10 * c + 1);
    }
    sampler->SetComponent(2);
    sampler->SetInterpolationToNearest();
    check(sampler->SetImage(rgb) && sampler->Sample(0.25, 0.5) == 20 &&
        sampler->Sample(0.75, 0.5) == 21,
      "component 2 is read");
    sampler->SetComponent(0);
    sampler->SetNaNReplacement(0.5);
    check(sampler->SetImage(
            dmtest::MakeImage(2, 1, VTK_FLOAT, [&](int i, int) { return i ? nan : 3.0; })) &&
        sampler->GetNumberOfNaNTexels() == 1 && sampler->Sample(0.75, 0.5) == 0.5 &&
        sampler->Sample(0.25, 0.5) == 3.0,
      "a NaN texel reads NaNReplacement and is counted");
    check(sampler->SetImage(dmtest::MakeImage(1, 1, VTK_FLOAT, [](int, int) { return 0.25; })),
      "a 1 x 1 map loads");
    for (int mode : { N, L, C })
    {
      sampler->SetInterpolation(mode);
      double r[3];
      sampler->SampleWithDerivatives(-7.3, 12.9, r);
      // Weights sum to 1 (0 for derivatives) up to double rounding.
      check(std::abs(r[0] - 0.25) < 1e-15 && std::abs(r[1]) < 1e-15 && std::abs(r[2]) < 1e-15,
        "a 1 x 1 map is constant");
    }
  }

  // Images it must refuse, each with a clear error and an empty sampler.
  {
    vtkNew<vtkImageData> noScalars;
    noScalars->SetDimensions(4, 4, 1);
    vtkNew<vtkImageData> volume;
    volume->SetDimensions(4, 4, 2);
    volume->AllocateScalars(VTK_FLOAT, 1);
    struct Refusal
    {
      vtkSmartPointer<vtkImageData> Image;
      int Component;
      std::string Needle;
    };
    const Refusal refusals[] = {
      { nullptr, 0, "No height map" },
      { noScalars.GetPointer(), 0, "no point scalars" },
      { dmtest::MakeImage(4, 4, VTK_FLOAT, [](int, int) { return 1; }), 1, "out of range" },
      { dmtest::MakeImage(4, 4, VTK_FLOAT, [](int, int) { return 1; }), -1, "out of range" },
      { volume.GetPointer(), 0, "2D" },
      { dmtest::MakeImage(4, 4, VTK_INT, [](int, int) { return 1; }), 0, "not supported" },
    };
    for (const Refusal& r : refusals)
    {
      vtkNew<vtkHeightFieldSampler> s;
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(s);
      s->SetComponent(r.Component);
      check(!s->SetImage(r.Image), "refused: " + r.Needle);
      check(catcher->ErrorMentions({ r.Needle }), "the error says: " + r.Needle);
      check(s->GetWidth() == 0 && std::isnan(s->Sample(0.5, 0.5)), "empty after: " + r.Needle);
    }
  }
  return check.Result();
}
