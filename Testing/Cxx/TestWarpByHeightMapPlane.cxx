// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkWarpByHeightMap on a 256 x 256 plane grid with UV = xy and a 1024 x 1024 float map
// sampled from an analytic, periodic h(u, v) (a sum of sines):
// - displaced positions are within the interpolation error bound of s (h - m), for
//   Linear (bilinear bound) and Cubic (Catmull-Rom bound);
// - recomputed normals are within 0.5 degrees (mean) of the analytic normals and better
//   than vtkPolyDataNormals on the warped mesh (both errors printed);
// - dPdu/dPdv given as arrays (as vtkTangentFrames writes them) give the same normals as
//   the ones derived from the triangles; the displaced tangent frames are consistent;
// - every other array passes through; output points keep the input's precision;
// - float arrays with more components than read, and double arrays, warp bit for bit as
//   packed float arrays of the same values do.
#include "DetailMappingTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkHeightFieldSampler.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkWarpByHeightMap.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
const double TwoPi = 2.0 * vtkMath::Pi();

// h = 0.5 + sum of a sin(2 pi (p u + q v) + phase): periodic on [0, 1]^2, as Repeat needs.
struct Wave
{
  double A, P, Q, Phase;
};
const Wave Waves[] = { { 0.2, 4, 0, 0.0 }, { 0.15, 3, 5, 0.7 }, { 0.1, 0, 9, 1.9 } };

double H(double u, double v)
{
  double h = 0.5;
  for (const Wave& w : Waves)
  {
    h += w.A * std::sin(TwoPi * (w.P * u + w.Q * v) + w.Phase);
  }
  return h;
}

glm::dvec2 Gradient(double u, double v)
{
  glm::dvec2 g(0.0);
  for (const Wave& w : Waves)
  {
    const double c = w.A * TwoPi * std::cos(TwoPi * (w.P * u + w.Q * v) + w.Phase);
    g += c * glm::dvec2(w.P, w.Q);
  }
  return g;
}

// Upper bounds of |d^k h / du^k| and |d^k h / dv^k|, and of |h|.
double MaxDerivativeU(int k)
{
  double m = 0.0;
  for (const Wave& w : Waves)
  {
    m += w.A * std::pow(TwoPi * w.P, k);
  }
  return m;
}
double MaxDerivativeV(int k)
{
  double m = 0.0;
  for (const Wave& w : Waves)
  {
    m += w.A * std::pow(TwoPi * w.Q, k);
  }
  return m;
}

// For Catmull-Rom on unit spacing: the Lebesgue constant max_t sum |w_k(t)|, and the
// constant B = max_t sum |w_k(t)| |x_k - t|^3 / 6 of the error bound |f - I f| <= B |f'''|
// (it reproduces quadratics; Taylor's remainder at t gives the bound).
void CatmullRomConstants(double& lebesgue, double& b)
{
  lebesgue = b = 0.0;
  for (int s = 0; s <= 1000; ++s)
  {
    const double t = s / 1000.0;
    double w[4], dw[4];
    detailmapping::HeightField::CatmullRom(t, w, dw);
    double l = 0.0, e = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      l += std::abs(w[k]);
      e += std::abs(w[k]) * std::pow(std::abs(k - 1 - t), 3) / 6.0;
    }
    lebesgue = std::max(lebesgue, l);
    b = std::max(b, e);
  }
}

double AngleDegrees(const glm::dvec3& a, const glm::dvec3& b)
{
  return vtkMath::DegreesFromRadians(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// Mean angle between the point normals of `mesh` and the analytic normals.
double MeanNormalError(vtkPolyData* mesh, vtkDataArray* tcoords, double s)
{
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  double sum = 0.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const glm::dvec2 g = Gradient(tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1));
    sum += AngleDegrees(dmtest::Tuple3(normals, i), glm::dvec3(-s * g.x, -s * g.y, 1.0));
  }
  return sum / mesh->GetNumberOfPoints();
}

// Adds the point arrays "dPdu" and "dPdv" (ArrayT, 3 components) to `mesh`, with du(i) and
// dv(i) (glm::dvec3) at point i.
template <typename ArrayT, typename DuFunction, typename DvFunction>
void AddDerivatives(vtkPolyData* mesh, DuFunction du, DvFunction dv)
{
  vtkNew<ArrayT> dPdu, dPdv;
  dPdu->SetName("dPdu");
  dPdv->SetName("dPdv");
  dPdu->SetNumberOfComponents(3);
  dPdv->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const glm::dvec3 u = du(i), v = dv(i);
    dPdu->InsertNextTuple3(u.x, u.y, u.z);
    dPdv->InsertNextTuple3(v.x, v.y, v.z);
  }
  mesh->GetPointData()->AddArray(dPdu);
  mesh->GetPointData()->AddArray(dPdv);
}
}

int TestWarpByHeightMapPlane(int, char*[])
{
  dmtest::Checker check;
  const int mapSize = 1024;
  const double s = 0.05, m = 0.5;
  auto map = dmtest::MakeImage(mapSize, mapSize, VTK_FLOAT,
    [&](int i, int j) { return H((i + 0.5) / mapSize, (j + 0.5) / mapSize); });

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(1, 0, 0);
  plane->SetPoint2(0, 1, 0);
  plane->SetResolution(255, 255);
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  plane->Update();
  vtkNew<vtkPolyData> input;
  input->DeepCopy(plane->GetOutput());
  const vtkIdType n = input->GetNumberOfPoints();
  check(n == 256 * 256, "the plane has 256 x 256 points");
  // Double texture coordinates equal to xy, so that the triangles' dP/du and dP/dv are
  // (1, 0, 0) and (0, 1, 0) to double precision (float ones would be off by 255 * 2^-24).
  vtkNew<vtkDoubleArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    tcoords->SetTuple2(i, input->GetPoint(i)[0], input->GetPoint(i)[1]);
  }
  input->GetPointData()->SetTCoords(tcoords);
  // Arrays that must pass through.
  vtkNew<vtkFloatArray> extra;
  extra->SetName("Extra");
  extra->SetNumberOfTuples(n);
  extra->Fill(7.0);
  input->GetPointData()->AddArray(extra);
  vtkNew<vtkFloatArray> cellExtra;
  cellExtra->SetName("CellExtra");
  cellExtra->SetNumberOfTuples(input->GetNumberOfCells());
  cellExtra->Fill(3.0);
  input->GetCellData()->AddArray(cellExtra);

  // Interpolation error bounds, in height units, plus the float rounding of the texels.
  const double d = 1.0 / mapSize;
  double lebesgue, crConstant;
  CatmullRomConstants(lebesgue, crConstant);
  const double texelRounding = std::ldexp(1.0, -24) * (0.5 + 0.45);
  const double linearBound = d * d / 8 * (MaxDerivativeU(2) + MaxDerivativeV(2)) + texelRounding;
  const double cubicBound =
    crConstant * d * d * d * (MaxDerivativeU(3) + lebesgue * MaxDerivativeV(3)) +
    lebesgue * lebesgue * texelRounding;
  const double arithmetic = 1e-13; // double arithmetic on values below 1

  for (const int mode : { vtkHeightFieldSampler::LINEAR, vtkHeightFieldSampler::CUBIC })
  {
    const bool cubic = mode == vtkHeightFieldSampler::CUBIC;
    vtkNew<vtkWarpByHeightMap> warp;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(warp);
    warp->SetInputData(input);
    warp->SetHeightMapData(map);
    warp->SetHeightScale(s);
    warp->SetMidLevel(m);
    warp->SetInterpolation(mode);
    warp->OutputTangentFramesOn();
    warp->OutputHeightOn();
    warp->Update();
    vtkPolyData* out = warp->GetOutput();
    check(catcher->Errors.empty() && catcher->Warnings.empty(), "no messages");
    check(out->GetNumberOfPoints() == n, "every point is output");
    check(out->GetPoints()->GetDataType() == VTK_DOUBLE, "double points stay double");

    // Positions.
    double maxError = 0.0, maxLateral = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const glm::dvec3 p = dmtest::Tuple3(input->GetPoints()->GetData(), i);
      const glm::dvec3 q = dmtest::Tuple3(out->GetPoints()->GetData(), i);
      const double u = tcoords->GetComponent(i, 0), v = tcoords->GetComponent(i, 1);
      maxError = std::max(maxError, std::abs(q.z - s * (H(u, v) - m)));
      maxLateral = std::max(maxLateral, std::max(std::abs(q.x - p.x), std::abs(q.y - p.y)));
    }
    const double bound = s * ((cubic ? cubicBound : linearBound) + arithmetic);
    std::printf(
      "%s: max |z - s (h - m)| = %.3g, bound %.3g\n", cubic ? "Cubic" : "Linear", maxError, bound);
    check(maxError <= bound, "positions within the interpolation error bound");
    check(maxLateral == 0.0, "points move along the normal only");

    // Normals: ours and vtkPolyDataNormals' on the same warped mesh.
    const double ours = MeanNormalError(out, tcoords, s);
    vtkNew<vtkPolyData> warpedOnly;
    warpedOnly->CopyStructure(out);
    vtkNew<vtkPolyDataNormals> pdn;
    pdn->SetInputData(warpedOnly);
    pdn->SplittingOff();
    pdn->Update();
    const double theirs = MeanNormalError(pdn->GetOutput(), tcoords, s);
    std::printf("%s: mean normal error: vtkWarpByHeightMap %.4f deg, vtkPolyDataNormals %.4f deg\n",
      cubic ? "Cubic" : "Linear", ours, theirs);
    check(ours < 0.5, "recomputed normals within 0.5 degrees (mean) of the analytic normals");
    check(ours < theirs, "recomputed normals are better than vtkPolyDataNormals'");

    // The displaced frames: unit tangent normal to N', w = +1 (UV = xy is right-handed),
    // dPdu = (1, 0, s h_u) and dPdv = (0, 1, s h_v), whose cross product is along N'.
    vtkPointData* pd = out->GetPointData();
    vtkDataArray* tangents = pd->GetArray("MikkTSpaceTangents");
    vtkDataArray* dPdu = pd->GetArray("dPdu");
    vtkDataArray* dPdv = pd->GetArray("dPdv");
    vtkDataArray* height = pd->GetArray("Height");
    check(tangents && tangents->GetNumberOfComponents() == 4 && dPdu && dPdv && height,
      "Tangents, dPdu, dPdv and Height are output");
    if (tangents && dPdu && dPdv && height)
    {
      double worstFrame = 0.0, worstHeight = 0.0;
      bool handed = true;
      for (vtkIdType i = 0; i < n; ++i)
      {
        const glm::dvec3 normal = dmtest::Tuple3(pd->GetNormals(), i);
        const glm::dvec3 t = dmtest::Tuple3(tangents, i);
        const glm::dvec3 a = dmtest::Tuple3(dPdu, i), b = dmtest::Tuple3(dPdv, i);
        handed = handed && tangents->GetComponent(i, 3) == 1.0;
        worstFrame = std::max({ worstFrame, std::abs(glm::length(t) - 1.0),
          std::abs(glm::dot(t, normal)), std::abs(a.x - 1.0), std::abs(a.y), std::abs(b.x),
          std::abs(b.y - 1.0), glm::length(glm::cross(glm::normalize(glm::cross(a, b)), normal)) });
        const glm::dvec3 q = dmtest::Tuple3(out->GetPoints()->GetData(), i);
        worstHeight = std::max(worstHeight, std::abs(s * (height->GetComponent(i, 0) - m) - q.z));
      }
      // float storage of unit vectors: a few times 2^-24.
      check(worstFrame < 1e-6, "the displaced frames are consistent");
      check(handed, "w = +1 for UV = xy");
      check(worstHeight < 1e-7, "Height holds the sampled h (float)");
    }

    // dPdu/dPdv arrays in the input give the same normals as the triangles' averages.
    vtkNew<vtkPolyData> withFrames;
    withFrames->ShallowCopy(input);
    AddDerivatives<vtkDoubleArray>(
      withFrames, [](vtkIdType) { return glm::dvec3(1, 0, 0); },
      [](vtkIdType) { return glm::dvec3(0, 1, 0); });
    vtkNew<vtkWarpByHeightMap> warp2;
    warp2->SetInputData(withFrames);
    warp2->SetHeightMapData(map);
    warp2->SetHeightScale(s);
    warp2->SetMidLevel(m);
    warp2->SetInterpolation(mode);
    warp2->Update();
    double worst = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      worst = std::max(worst,
        glm::length(dmtest::Tuple3(warp2->GetOutput()->GetPointData()->GetNormals(), i) -
          dmtest::Tuple3(pd->GetNormals(), i)));
    }
    check(worst < 1e-6, "input dPdu/dPdv give the normals derived from the triangles");
    check(warp2->GetOutput()->GetPointData()->GetArray("dPdu") &&
        !warp2->GetOutput()->GetPointData()->GetArray("MikkTSpaceTangents"),
      "without OutputTangentFrames the input dPdu passes through and no Tangents appear");

    // Stale frames: the 3-component active TANGENTS that vtkTangentFrames adds ("Tangents")
    // describe the undisplaced plane, (1, 0, 0); with OutputTangentFrames they come out as
    // the xyz of the new 4-component tangents, still the active TANGENTS.
    {
      vtkNew<vtkPolyData> withVTKTangents;
      withVTKTangents->ShallowCopy(input);
      vtkNew<vtkFloatArray> flat;
      flat->SetName("Tangents");
      flat->SetNumberOfComponents(3);
      for (vtkIdType i = 0; i < n; ++i)
      {
        flat->InsertNextTuple3(1, 0, 0);
      }
      withVTKTangents->GetPointData()->SetTangents(flat);
      vtkNew<vtkWarpByHeightMap> warp3;
      warp3->SetInputData(withVTKTangents);
      warp3->SetHeightMapData(map);
      warp3->SetHeightScale(s);
      warp3->SetMidLevel(m);
      warp3->SetInterpolation(mode);
      warp3->OutputTangentFramesOn();
      warp3->Update();
      vtkPointData* pd3 = warp3->GetOutput()->GetPointData();
      vtkDataArray* vtkTangents = pd3->GetTangents();
      vtkDataArray* mikkt = pd3->GetArray("MikkTSpaceTangents");
      double worstStale = 0.0, tilt = 0.0;
      if (vtkTangents && mikkt && vtkTangents->GetNumberOfComponents() == 3)
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          worstStale = std::max(
            worstStale, glm::length(dmtest::Tuple3(vtkTangents, i) - dmtest::Tuple3(mikkt, i)));
          tilt = std::max(tilt, std::abs(vtkTangents->GetComponent(i, 2)));
        }
      }
      std::printf("active TANGENTS after the warp: max |T3 - T4.xyz| = %.3g, max |T3.z| = %.3g\n",
        worstStale, tilt);
      check(vtkTangents && std::string(vtkTangents->GetName()) == "Tangents" &&
          vtkTangents->GetNumberOfComponents() == 3 && mikkt && worstStale == 0.0 && tilt > 1e-3,
        "the active 3-component Tangents are recomputed from the displaced frames");
    }

    // Pass-through.
    check(pd->GetArray("Extra") && pd->GetArray("Extra")->GetComponent(n / 2, 0) == 7.0 &&
        out->GetCellData()->GetArray("CellExtra") && pd->GetTCoords() == tcoords,
      "other point and cell arrays pass through");
  }

  // Float points stay float.
  {
    vtkNew<vtkPlaneSource> floatPlane;
    floatPlane->SetResolution(7, 7);
    vtkNew<vtkWarpByHeightMap> warp;
    warp->SetInputConnection(floatPlane->GetOutputPort());
    warp->SetHeightMapData(map);
    warp->Update();
    check(warp->GetOutput()->GetPoints()->GetDataType() == VTK_FLOAT, "float points stay float");
  }

  // Float arrays with more components than read (texture coordinates with w, 4-component
  // dPdu and dPdv; VTK takes normals of 3 only) and double arrays give, bit for bit, the output of
  // packed float arrays of the same values: the loops for packed float input read with a fixed
  // stride.
  {
    vtkNew<vtkPlaneSource> floatPlane;
    floatPlane->SetResolution(61, 37);
    floatPlane->Update();
    vtkPolyData* packed = floatPlane->GetOutput();
    const vtkIdType count = packed->GetNumberOfPoints();
    AddDerivatives<vtkFloatArray>(
      packed, [](vtkIdType i) { return glm::dvec3(1.0, 0.01 * (i % 7), 0.0); },
      [](vtkIdType i) { return glm::dvec3(0.02 * (i % 5), 1.0, 0.0); });
    vtkDataArray* du = packed->GetPointData()->GetArray("dPdu");
    vtkDataArray* dv = packed->GetPointData()->GetArray("dPdv");
    // A copy of `array` as `components` components of `type`, the extra ones 9.
    auto widened = [&](vtkDataArray* array, int type, int components)
    {
      vtkSmartPointer<vtkDataArray> wide;
      wide.TakeReference(vtkDataArray::CreateDataArray(type));
      wide->SetName(array->GetName());
      wide->SetNumberOfComponents(components);
      wide->SetNumberOfTuples(count);
      for (vtkIdType i = 0; i < count; ++i)
      {
        for (int c = 0; c < components; ++c)
        {
          wide->SetComponent(
            i, c, c < array->GetNumberOfComponents() ? array->GetComponent(i, c) : 9.0);
        }
      }
      return wide;
    };
    std::vector<vtkSmartPointer<vtkPolyData>> inputs;
    for (const int type : { VTK_FLOAT, VTK_DOUBLE })
    {
      const int more = type == VTK_FLOAT ? 1 : 0;
      auto wide = vtkSmartPointer<vtkPolyData>::New();
      wide->ShallowCopy(packed);
      vtkPointData* wpd = wide->GetPointData();
      wpd->SetTCoords(widened(packed->GetPointData()->GetTCoords(), type, 2 + more));
      wpd->SetNormals(widened(packed->GetPointData()->GetNormals(), type, 3));
      wpd->AddArray(widened(du, type, 3 + more));
      wpd->AddArray(widened(dv, type, 3 + more));
      inputs.push_back(wide);
    }
    for (const bool given : { false, true })
    {
      std::vector<vtkSmartPointer<vtkPolyData>> outputs;
      for (vtkPolyData* in : { packed, inputs[0].Get(), inputs[1].Get() })
      {
        vtkNew<vtkPolyData> copy;
        copy->ShallowCopy(in);
        if (!given)
        {
          copy->GetPointData()->RemoveArray("dPdu");
          copy->GetPointData()->RemoveArray("dPdv");
        }
        vtkNew<vtkWarpByHeightMap> warp;
        warp->SetInputData(copy);
        warp->SetHeightMapData(map);
        warp->SetHeightScale(0.2);
        warp->OutputTangentFramesOn();
        warp->Update();
        outputs.push_back(warp->GetOutput());
      }
      bool same = true;
      for (size_t o = 1; o < outputs.size(); ++o)
      {
        for (const char* name : { "Normals", "MikkTSpaceTangents", "dPdu", "dPdv" })
        {
          vtkDataArray* a = outputs[0]->GetPointData()->GetArray(name);
          vtkDataArray* b = outputs[o]->GetPointData()->GetArray(name);
          same = same && a && b && a->GetNumberOfComponents() <= b->GetNumberOfComponents();
          for (vtkIdType i = 0; same && i < count; ++i)
          {
            for (int c = 0; c < a->GetNumberOfComponents(); ++c)
            {
              same = same && a->GetComponent(i, c) == b->GetComponent(i, c);
            }
          }
        }
        for (vtkIdType i = 0; same && i < count; ++i)
        {
          same = dmtest::Tuple3(outputs[0]->GetPoints()->GetData(), i) ==
            dmtest::Tuple3(outputs[o]->GetPoints()->GetData(), i);
        }
      }
      check(same,
        given ? "wide float and double arrays (dPdu, dPdv given) warp as packed float ones do"
              : "wide float and double arrays warp as packed float ones do");
    }
  }
  return check.Result();
}
