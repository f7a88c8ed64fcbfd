// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Sampling of a height field (a W x H grid of float texels), header only, for the hot loops
// of Filters and of the CPU checks of Rendering. vtkHeightFieldSampler makes one from a
// vtkImageData and is the wrapped, VTK-facing side.
//
// Conventions (VTK's and OpenGL's): texel (i, j) has its centre at u = (i + 0.5) / W,
// v = (j + 0.5) / H, and row 0 is the bottom of the picture (v = 0).
//
// Interpolation and derivatives (h_u = dh/du, h_v = dh/dv, in per-UV-unit):
// - Nearest: the nearest texel; derivatives are the central differences of the texels
//   at that texel (the piecewise-constant interpolant itself has none).
// - Linear: bilinear interpolation of the 2 x 2 texels around (u, v); derivatives are the
//   bilinear interpolation of the texels' central differences, which equals central
//   differences one texel apart of the bilinear interpolant (what a shader computes with
//   four bilinear lookups). They are continuous and second-order accurate, unlike the
//   derivative of the bilinear interpolant itself.
// - Cubic: Catmull-Rom (Keys, a = -1/2) on the 4 x 4 texels around (u, v); interpolating,
//   C1; derivatives are the analytic derivatives of that interpolant.
// Wrap modes act on texel indices as OpenGL's REPEAT, CLAMP_TO_EDGE and MIRRORED_REPEAT.
#ifndef DetailMappingHeightField_h
#define DetailMappingHeightField_h

#include "DetailMappingVectorized.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace detailmapping
{
enum class Interpolation
{
  Nearest = 0,
  Linear = 1,
  Cubic = 2
};

enum class Wrap
{
  Repeat = 0,
  Clamp = 1,
  Mirror = 2
};

struct HeightField
{
  const float* Texels = nullptr; // Width * Height values, row by row from the bottom
  int Width = 0;
  int Height = 0;
  Interpolation Mode = Interpolation::Linear;
  Wrap WrapMode = Wrap::Repeat;

  using LinearMode = std::integral_constant<Interpolation, Interpolation::Linear>;
  using RepeatWrap = std::integral_constant<Wrap, Wrap::Repeat>;

  // A texel index in [0, n) for any integer index i.
  int WrapIndex(int i, int n) const
  {
    return this->WithModes([&](auto, auto wrap) { return WrapIndex<decltype(wrap)::value>(i, n); });
  }

  // Calls f(mode, wrap) with this field's interpolation and wrap mode as
  // std::integral_constant values, so that hot loops can be compiled for each pair.
  template <typename Functor>
  auto WithModes(Functor&& f) const -> decltype(f(LinearMode(), RepeatWrap()))
  {
    switch (this->WrapMode)
    {
      case Wrap::Clamp:
        return this->WithMode<Wrap::Clamp>(f);
      case Wrap::Mirror:
        return this->WithMode<Wrap::Mirror>(f);
      case Wrap::Repeat:
      default:
        return this->WithMode<Wrap::Repeat>(f);
    }
  }

  // (h, h_u, h_v) at texture coordinates (u, v), which must be finite.
  glm::dvec3 SampleWithDerivatives(double u, double v) const
  {
    return this->WithModes([&](auto mode, auto wrap)
      { return this->SampleWithDerivatives<decltype(mode)::value, decltype(wrap)::value>(u, v); });
  }

  // The same, for Mode and WrapMode given at compile time (they must be this field's).
  template <Interpolation Mode, Wrap WrapMode>
  glm::dvec3 SampleWithDerivatives(double u, double v) const
  {
    const double x = ReduceCoordinate<WrapMode>(u) * this->Width - 0.5;
    const double y = ReduceCoordinate<WrapMode>(v) * this->Height - 0.5;
    if constexpr (Mode == Interpolation::Nearest)
    {
      int c[3], r[3];
      WrapIndices<WrapMode>(Floor(x + 0.5) - 1, this->Width, c);
      WrapIndices<WrapMode>(Floor(y + 0.5) - 1, this->Height, r);
      return glm::dvec3(this->Texel(c[1], r[1]),
        0.5 * this->Width * (this->Texel(c[2], r[1]) - this->Texel(c[0], r[1])),
        0.5 * this->Height * (this->Texel(c[1], r[2]) - this->Texel(c[1], r[0])));
    }

    // The 4 x 4 texels around (x, y): columns i0 - 1 .. i0 + 2, rows j0 - 1 .. j0 + 2.
    const int i0 = Floor(x);
    const int j0 = Floor(y);
    const double tx = x - i0;
    const double ty = y - j0;
    int c[4], r[4];
    WrapIndices<WrapMode>(i0 - 1, this->Width, c);
    WrapIndices<WrapMode>(j0 - 1, this->Height, r);
    const float* rows[4];
    for (int b = 0; b < 4; ++b)
    {
      rows[b] = this->Texels + static_cast<size_t>(r[b]) * this->Width;
    }

    if constexpr (Mode == Interpolation::Linear)
    {
      // Value: bilinear in the inner 2 x 2. Derivatives: the bilinear blend of the central
      // differences d/dx at columns 1 and 2 (rows 1 and 2) and d/dy at rows 1 and 2.
      const double sx = 1.0 - tx, sy = 1.0 - ty;
      double value[4]; // each row interpolated at x
      for (int b = 0; b < 4; ++b)
      {
        value[b] = sx * rows[b][c[1]] + tx * rows[b][c[2]];
      }
      double slope[2]; // d/dx of rows 1 and 2, times 2
      for (int b = 1; b < 3; ++b)
      {
        const float* row = rows[b];
        slope[b - 1] = sx * (row[c[2]] - row[c[0]]) + tx * (row[c[3]] - row[c[1]]);
      }
      return glm::dvec3(sy * value[1] + ty * value[2],
        0.5 * this->Width * (sy * slope[0] + ty * slope[1]),
        0.5 * this->Height * (sy * (value[2] - value[0]) + ty * (value[3] - value[1])));
    }

    // Cubic: Catmull-Rom weights on the 4 x 4 texels.
    double wx[4], wy[4], dx[4], dy[4];
    CatmullRom(tx, wx, dx);
    CatmullRom(ty, wy, dy);
    double h = 0.0, hx = 0.0, hy = 0.0;
    for (int b = 0; b < 4; ++b)
    {
      double rowValue = 0.0, rowDx = 0.0;
      for (int a = 0; a < 4; ++a)
      {
        const double t = rows[b][c[a]];
        rowValue += wx[a] * t;
        rowDx += dx[a] * t;
      }
      h += wy[b] * rowValue;
      hx += wy[b] * rowDx;
      hy += dy[b] * rowValue;
    }
    return glm::dvec3(h, hx * this->Width, hy * this->Height);
  }

  // The samples at count <= BatchSize texture coordinates (u[k], v[k]), which must be
  // finite, the same as SampleWithDerivatives<Mode, WrapMode>(u[k], v[k]) gives, in h[k],
  // hu[k] and hv[k]. Linear gathers the texels of all points first, then interpolates
  // them in a loop that the compiler vectorizes.
  static constexpr int BatchSize = 32;
  template <Interpolation Mode, Wrap WrapMode>
  DETAILMAPPING_VECTORIZED void SampleWithDerivatives(
    int count, const double* u, const double* v, double* h, double* hu, double* hv) const
  {
    if constexpr (Mode != Interpolation::Linear)
    {
      for (int k = 0; k < count; ++k)
      {
        const glm::dvec3 s = this->SampleWithDerivatives<Mode, WrapMode>(u[k], v[k]);
        h[k] = s.x, hu[k] = s.y, hv[k] = s.z;
      }
      return;
    }
    // The texels around each point: Inner[b][a] at column 1 + a of row b, and Outer[b][a]
    // at column 3a of row b + 1 (the 4 x 4 block as in the point-wise Linear).
    double tx[BatchSize], ty[BatchSize];
    float inner[4][2][BatchSize], outer[2][2][BatchSize];
    for (int k = 0; k < count; ++k)
    {
      const double x = ReduceCoordinate<WrapMode>(u[k]) * this->Width - 0.5;
      const double y = ReduceCoordinate<WrapMode>(v[k]) * this->Height - 0.5;
      const int i0 = Floor(x);
      const int j0 = Floor(y);
      tx[k] = x - i0;
      ty[k] = y - j0;
      int c[4], r[4];
      WrapIndices<WrapMode>(i0 - 1, this->Width, c);
      WrapIndices<WrapMode>(j0 - 1, this->Height, r);
      for (int b = 0; b < 4; ++b)
      {
        const float* row = this->Texels + static_cast<size_t>(r[b]) * this->Width;
        inner[b][0][k] = row[c[1]];
        inner[b][1][k] = row[c[2]];
      }
      for (int b = 0; b < 2; ++b)
      {
        const float* row = this->Texels + static_cast<size_t>(r[b + 1]) * this->Width;
        outer[b][0][k] = row[c[0]];
        outer[b][1][k] = row[c[3]];
      }
    }
    const double halfWidth = 0.5 * this->Width, halfHeight = 0.5 * this->Height;
    for (int k = 0; k < count; ++k)
    {
      const double sx = 1.0 - tx[k], sy = 1.0 - ty[k];
      double value[4]; // each row interpolated at x
      for (int b = 0; b < 4; ++b)
      {
        value[b] = sx * inner[b][0][k] + tx[k] * inner[b][1][k];
      }
      double slope[2]; // d/dx of rows 1 and 2, times 2
      for (int b = 0; b < 2; ++b)
      {
        slope[b] = sx * (inner[b + 1][1][k] - outer[b][0][k]) +
          tx[k] * (outer[b][1][k] - inner[b + 1][0][k]);
      }
      h[k] = sy * value[1] + ty[k] * value[2];
      hu[k] = halfWidth * (sy * slope[0] + ty[k] * slope[1]);
      hv[k] = halfHeight * (sy * (value[2] - value[0]) + ty[k] * (value[3] - value[1]));
    }
  }

  double Texel(int i, int j) const
  {
    return this->Texels[static_cast<size_t>(j) * this->Width + i];
  }

  // Catmull-Rom weights w[0..3] of the samples at -1, 0, 1, 2 for a point t in [0, 1]
  // from sample 0, and their derivatives dw/dt.
  static void CatmullRom(double t, double w[4], double dw[4])
  {
    const double t2 = t * t;
    const double t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
    w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
    w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
    w[3] = 0.5 * (t3 - t2);
    dw[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
    dw[1] = 0.5 * (9.0 * t2 - 10.0 * t);
    dw[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
    dw[3] = 0.5 * (3.0 * t2 - 2.0 * t);
  }

private:
  template <Wrap WrapMode, typename Functor>
  auto WithMode(Functor& f) const -> decltype(f(LinearMode(), RepeatWrap()))
  {
    using W = std::integral_constant<Wrap, WrapMode>;
    switch (this->Mode)
    {
      case Interpolation::Nearest:
        return f(std::integral_constant<Interpolation, Interpolation::Nearest>(), W());
      case Interpolation::Cubic:
        return f(std::integral_constant<Interpolation, Interpolation::Cubic>(), W());
      case Interpolation::Linear:
      default:
        return f(LinearMode(), W());
    }
  }

  template <Wrap WrapMode>
  static int WrapIndex(int i, int n)
  {
    if (i >= 0 && i < n)
    {
      return i;
    }
    if constexpr (WrapMode == Wrap::Clamp)
    {
      return std::min(std::max(i, 0), n - 1);
    }
    else if constexpr (WrapMode == Wrap::Mirror)
    {
      const int period = 2 * n;
      int k = i % period;
      k = k < 0 ? k + period : k;
      return k < n ? k : period - 1 - k;
    }
    else
    {
      const int k = i % n;
      return k < 0 ? k + n : k;
    }
  }

  // The texel indices first .. first + count - 1, wrapped.
  template <Wrap WrapMode, int Count>
  static void WrapIndices(int first, int n, int (&indices)[Count])
  {
    const bool inside = first >= 0 && first + Count <= n;
    for (int k = 0; k < Count; ++k)
    {
      indices[k] = inside ? first + k : WrapIndex<WrapMode>(first + k, n);
    }
  }

  // floor(x) for |x| < 2^31, without a call into libm.
  static int Floor(double x)
  {
    const int i = static_cast<int>(x);
    return i - (x < i ? 1 : 0);
  }

  // A coordinate brought into a small range with the same samples, so that texel indices
  // stay far from integer overflow for coordinates far outside [0, 1].
  template <Wrap WrapMode>
  static double ReduceCoordinate(double s)
  {
    if (s >= 0.0 && s <= 1.0)
    {
      return s;
    }
    if constexpr (WrapMode == Wrap::Clamp)
    {
      return std::min(std::max(s, -1.0), 2.0);
    }
    else if constexpr (WrapMode == Wrap::Mirror)
    {
      return s - 2.0 * std::floor(0.5 * s);
    }
    else
    {
      return s - std::floor(s);
    }
  }
};
}

#endif
