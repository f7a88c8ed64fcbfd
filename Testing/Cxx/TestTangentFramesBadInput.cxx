// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkTangentFrames: each case gives an error or a warning that says what is
// wrong, a sensible output (empty, or passed through) and no NaN.
#include "DetailMappingTestMeshes.h"
#include "DetailMappingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTangentFrames.h"

#include <cmath>
#include <limits>

namespace
{
struct Result
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  bool ErrorMentions(const std::string& text) const { return Mentions(this->Errors, text); }
  bool WarningMentions(const std::string& text) const { return Mentions(this->Warnings, text); }
  static bool Mentions(const std::vector<std::string>& messages, const std::string& text)
  {
    for (const auto& m : messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};

Result Run(vtkPolyData* input)
{
  vtkNew<vtkTangentFrames> frames;
  frames->OutputDerivativesOn();
  vtkSmartPointer<dmtest::MessageCatcher> catcher =
    vtkSmartPointer<dmtest::MessageCatcher>::Take(dmtest::MessageCatcher::New());
  catcher->Watch(frames);
  frames->SetInputData(input);
  frames->Update();
  Result r;
  r.Output = frames->GetOutput();
  r.Errors = catcher->Errors;
  r.Warnings = catcher->Warnings;
  return r;
}

// No NaN or Inf in any float array of the output, and every tangent of unit length (or
// zero) with w = +-1.
bool Clean(vtkPolyData* out)
{
  vtkPointData* pd = out->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    const std::string name = array && array->GetName() ? array->GetName() : "";
    if (name != "MikkTSpaceTangents" && name != "Tangents" && name != "dPdu" && name != "dPdv")
    {
      continue;
    }
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      if (!std::isfinite(array->GetVariantValue(i).ToDouble()))
      {
        return false;
      }
    }
  }
  vtkDataArray* t = pd->GetArray("MikkTSpaceTangents");
  for (vtkIdType i = 0; t && i < t->GetNumberOfTuples(); ++i)
  {
    const double* v = t->GetTuple4(i);
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(std::fabs(length - 1) < 1e-5 || length == 0) || std::fabs(v[3]) != 1)
    {
      return false;
    }
  }
  return t != nullptr;
}
}

int TestTangentFramesBadInput(int, char*[])
{
  dmtest::Checker check;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  // No texture coordinates: an error, an empty output.
  {
    auto mesh = dmtest::TexturedSphere(12, 8);
    mesh->GetPointData()->SetTCoords(nullptr);
    const Result r = Run(mesh);
    check(r.ErrorMentions("texture coordinates"), "no tcoords: error names texture coordinates");
    check(r.Output->GetNumberOfPoints() == 0 && r.Output->GetNumberOfCells() == 0,
      "no tcoords: empty output");
  }

  // 3-component texture coordinates: the first two are used, with a warning.
  {
    auto mesh = dmtest::TexturedSphere(12, 8);
    const Result plain = Run(mesh);
    vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
    vtkNew<vtkFloatArray> uvw;
    uvw->SetNumberOfComponents(3);
    for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
    {
      uvw->InsertNextTuple3(uv->GetComponent(i, 0), uv->GetComponent(i, 1), 0.25 * i);
    }
    mesh->GetPointData()->SetTCoords(uvw);
    const Result r = Run(mesh);
    check(r.WarningMentions("first two") && r.Errors.empty(), "3-component tcoords: a warning");
    vtkDataArray* a = plain.Output->GetPointData()->GetArray("MikkTSpaceTangents");
    vtkDataArray* b = r.Output->GetPointData()->GetArray("MikkTSpaceTangents");
    bool same = a && b && a->GetNumberOfTuples() == b->GetNumberOfTuples();
    for (vtkIdType i = 0; same && i < a->GetNumberOfValues(); ++i)
    {
      same = a->GetVariantValue(i) == b->GetVariantValue(i);
    }
    check(same, "3-component tcoords: the same frames as with their first two components");
  }

  // An empty mesh.
  {
    vtkNew<vtkPolyData> empty;
    const Result r = Run(empty);
    check(r.WarningMentions("empty") && r.Errors.empty(), "empty mesh: a warning");
    check(r.Output->GetNumberOfPoints() == 0, "empty mesh: empty output");
  }

  // NaN and Inf in the points, the normals and the texture coordinates.
  for (const char* where : { "points", "normals", "tcoords" })
  {
    for (double bad : { nan, inf })
    {
      auto mesh = dmtest::TexturedSphere(12, 8);
      vtkDataArray* array = std::string(where) == "points" ? mesh->GetPoints()->GetData()
        : std::string(where) == "normals"                  ? mesh->GetPointData()->GetNormals()
                                                           : mesh->GetPointData()->GetTCoords();
      for (vtkIdType i : { 5, 17, 40 })
      {
        array->SetComponent(i, 1, bad);
      }
      const Result r = Run(mesh);
      const std::string what = std::string(std::isnan(bad) ? "NaN" : "Inf") + " in " + where;
      check(r.WarningMentions("NaN or infinite") && r.Errors.empty(), what + ": a warning");
      check(r.Output->GetNumberOfCells() == mesh->GetNumberOfCells() && Clean(r.Output),
        what + ": every cell kept, no NaN in the output");
    }
  }

  // All triangles degenerate (repeated points, or collapsed positions).
  {
    auto mesh = dmtest::TexturedSphere(12, 8);
    vtkNew<vtkCellArray> polys;
    for (vtkIdType i = 0; i + 1 < mesh->GetNumberOfPoints(); i += 2)
    {
      const vtkIdType ids[3] = { i, i, i + 1 };
      polys->InsertNextCell(3, ids);
    }
    mesh->SetPolys(polys);
    const Result r = Run(mesh);
    check(r.WarningMentions("No triangle") && r.Errors.empty(), "all degenerate: a warning");
    check(Clean(r.Output) && r.Output->GetNumberOfPolys() == polys->GetNumberOfCells(),
      "all degenerate: cells kept, finite frames");
  }

  // Only lines: passed through, with a warning.
  {
    auto mesh = dmtest::TexturedSphere(12, 8);
    vtkNew<vtkCellArray> lines;
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    lines->InsertNextCell(4, ids);
    mesh->SetPolys(nullptr);
    mesh->SetLines(lines);
    const Result r = Run(mesh);
    check(r.WarningMentions("no polygons") && r.Errors.empty(), "only lines: a warning");
    check(r.Output->GetNumberOfLines() == 1 &&
        r.Output->GetNumberOfPoints() == mesh->GetNumberOfPoints(),
      "only lines: passed through");
  }

  // An input that already has a 4-component Tangents array: it is replaced.
  {
    auto mesh = dmtest::TexturedSphere(12, 8);
    vtkNew<vtkFloatArray> stale;
    stale->SetName("MikkTSpaceTangents");
    stale->SetNumberOfComponents(4);
    stale->SetNumberOfTuples(mesh->GetNumberOfPoints());
    stale->Fill(7);
    mesh->GetPointData()->AddArray(stale);
    const Result r = Run(mesh);
    int named = 0;
    for (int a = 0; a < r.Output->GetPointData()->GetNumberOfArrays(); ++a)
    {
      const char* name = r.Output->GetPointData()->GetArrayName(a);
      named += name && std::string(name) == "MikkTSpaceTangents";
    }
    check(named == 1 && r.Output->GetPointData()->GetArray("MikkTSpaceTangents") != stale.Get() &&
        Clean(r.Output),
      "existing Tangents: replaced by fresh unit tangents");
    check(r.Errors.empty() && r.Warnings.empty(), "existing Tangents: no message needed");
  }
  return check.Result();
}
