// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkTangentFrames' options and pipeline behaviour on meshes whose frames are known:
// array names and the active TANGENTS attribute, handedness and its flip, dP/du and dP/dv,
// vertex splitting along a mirror line (with every point array copied), verts and lines
// before the polygons, polygon and strip triangulation, computed normals, and the welding
// of points that are twins.
#include "DetailMappingTestMeshes.h"
#include "DetailMappingTestUtilities.h"
#include "DetailMappingTimerLog.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// A flat grid at z = 0 (normals +z) with texture coordinates uv(x, y) and a point array
// "PointId".
vtkSmartPointer<vtkPolyData> Plane(
  int nx, int ny, const std::function<void(double, double, double[2])>& uv)
{
  auto mesh = dmtest::Grid(
    nx, ny, [](double, double) { return 0.0; }, uv);
  vtkNew<vtkIntArray> ids;
  ids->SetName("PointId");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    ids->InsertNextValue(static_cast<int>(i));
  }
  mesh->GetPointData()->AddArray(ids);
  return mesh;
}

bool Near(const double* a, double x, double y, double z, double tolerance = 1e-6)
{
  return std::fabs(a[0] - x) < tolerance && std::fabs(a[1] - y) < tolerance &&
    std::fabs(a[2] - z) < tolerance;
}

vtkSmartPointer<vtkPolyData> Run(
  vtkPolyData* input, const std::function<void(vtkTangentFrames*)>& configure = {})
{
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputData(input);
  if (configure)
  {
    configure(frames);
  }
  frames->Update();
  return frames->GetOutput();
}

// Every tangent of `mesh` equals (x, y, z, w).
bool AllTangents(vtkPolyData* mesh, const char* name, double x, double y, double z, double w)
{
  vtkDataArray* t = mesh->GetPointData()->GetArray(name);
  if (!t || t->GetNumberOfComponents() != 4 || t->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
  {
    const double* v = t->GetTuple4(i);
    if (!Near(v, x, y, z) || v[3] != w)
    {
      return false;
    }
  }
  return true;
}
}

int TestTangentFrames(int, char*[])
{
  dmtest::Checker check;

  // Defaults and PrintSelf.
  {
    vtkNew<vtkTangentFrames> frames;
    check(std::string(frames->GetTangentsArrayName()) == "MikkTSpaceTangents", "default array name");
    check(frames->GetSplitVertices() && frames->GetGenerateVTKTangents() &&
        !frames->GetFlipHandedness() && !frames->GetOutputDerivatives(),
      "default options");
    std::ostringstream printed;
    frames->Print(printed);
    for (const char* field : { "TangentsArrayName: Tangents", "SplitVertices: 1",
           "GenerateVTKTangents: 1", "FlipHandedness: 0", "OutputDerivatives: 0" })
    {
      check(
        printed.str().find(field) != std::string::npos, std::string("PrintSelf shows ") + field);
    }
  }

  // u along x, v along y: T = +x, w = +1, bitangent w * cross(N, T) = +y.
  auto plane = Plane(6, 4,
    [](double x, double y, double t[2])
    {
      t[0] = 2 * x;
      t[1] = 0.5 * y;
    });
  {
    auto out = Run(plane, [](vtkTangentFrames* f) { f->OutputDerivativesOn(); });
    check(out->GetNumberOfPoints() == plane->GetNumberOfPoints(), "plane: no point is split");
    check(AllTangents(out, "MikkTSpaceTangents", 1, 0, 0, 1), "plane: every tangent is (1, 0, 0, +1)");
    vtkDataArray* vtkTangents = out->GetPointData()->GetTangents();
    check(vtkTangents && vtkTangents->GetNumberOfComponents() == 3 &&
        std::string(vtkTangents->GetName()) == "Tangents" &&
        Near(vtkTangents->GetTuple3(7), 1, 0, 0),
      "plane: active 3-component TANGENTS attribute Tangents");
    vtkDataArray* du = out->GetPointData()->GetArray("dPdu");
    vtkDataArray* dv = out->GetPointData()->GetArray("dPdv");
    bool derivatives =
      du && dv && du->GetNumberOfComponents() == 3 && dv->GetNumberOfComponents() == 3;
    for (vtkIdType i = 0; derivatives && i < out->GetNumberOfPoints(); ++i)
    {
      derivatives = Near(du->GetTuple3(i), 0.5, 0, 0) && Near(dv->GetTuple3(i), 0, 2, 0);
    }
    check(derivatives, "plane: dPdu = (0.5, 0, 0) and dPdv = (0, 2, 0), unnormalized");
    float t[4];
    vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("MikkTSpaceTangents"))->GetTypedTuple(3, t);
    const double n[3] = { 0, 0, 1 };
    double b[3];
    const double tangent[3] = { t[0], t[1], t[2] };
    vtkMath::Cross(n, tangent, b);
    check(Near(b, 0, t[3], 0), "plane: bitangent w * cross(N, T) runs along +v");
  }
  // With vtkTimerLog's logging on, each stage is an event, started and ended in order.
  {
    vtkTimerLog::ResetLog();
    vtkTimerLog::LoggingOn();
    Run(plane, [](vtkTangentFrames*) {});
    vtkTimerLog::LoggingOff();
    std::vector<std::string> events;
    for (const dmtest::TimerEvent& event : dmtest::TimerLogEvents("vtkTangentFrames: "))
    {
      events.push_back((event.Type == vtkTimerLogEntry::START
                           ? "start "
                           : (event.Type == vtkTimerLogEntry::END ? "end " : "other ")) +
        event.Name);
    }
    std::vector<std::string> expected;
    for (const char* stage : { "weld", "classify", "fans", "group", "evaluate" })
    {
      expected.push_back(std::string("start ") + stage);
      expected.push_back(std::string("end ") + stage);
    }
    check(events == expected,
      "timer log: weld, classify, fans, group and evaluate, each started and ended");
    vtkTimerLog::ResetLog();
  }
  {
    auto out = Run(plane,
      [](vtkTangentFrames* f)
      {
        f->FlipHandednessOn();
        f->GenerateVTKTangentsOff();
        f->SetTangentsArrayName("T4");
      });
    check(AllTangents(out, "T4", 1, 0, 0, -1),
      "FlipHandedness negates w; SetTangentsArrayName names it");
    check(!out->GetPointData()->GetTangents() && !out->GetPointData()->GetArray("MikkTSpaceTangents") &&
        !out->GetPointData()->GetArray("dPdu"),
      "GenerateVTKTangents and OutputDerivatives off: no extra arrays");
  }
  // v running the other way: left-handed mapping, w = -1.
  {
    auto flipped = Plane(6, 4,
      [](double x, double y, double t[2])
      {
        t[0] = x;
        t[1] = 1 - y;
      });
    check(AllTangents(Run(flipped), "MikkTSpaceTangents", 1, 0, 0, -1), "V down: w = -1");
  }

  // Mirrored u about x = 0.5: the middle column of points splits; the copies keep their
  // position and every other point array.
  {
    auto mirrored = Plane(8, 3,
      [](double x, double y, double t[2])
      {
        t[0] = std::fabs(x - 0.5);
        t[1] = y;
      });
    auto out = Run(mirrored, [](vtkTangentFrames* f) { f->OutputDerivativesOn(); });
    check(out->GetNumberOfPoints() == mirrored->GetNumberOfPoints() + 4,
      "mirrored: the 4 mirror-line points split");
    vtkDataArray* ids = out->GetPointData()->GetArray("PointId");
    vtkDataArray* uv = out->GetPointData()->GetTCoords();
    vtkDataArray* tangents = out->GetPointData()->GetArray("MikkTSpaceTangents");
    vtkDataArray* du = out->GetPointData()->GetArray("dPdu");
    bool copied = ids && uv && tangents && du;
    for (vtkIdType i = mirrored->GetNumberOfPoints(); copied && i < out->GetNumberOfPoints(); ++i)
    {
      const vtkIdType source = static_cast<vtkIdType>(ids->GetTuple1(i));
      double p[3], q[3];
      out->GetPoint(i, p);
      mirrored->GetPoint(source, q);
      copied = Near(p, q[0], q[1], q[2], 1e-12) && std::fabs(p[0] - 0.5) < 1e-9 &&
        uv->GetTuple2(i)[1] == mirrored->GetPointData()->GetTCoords()->GetTuple2(source)[1];
    }
    check(copied, "mirrored: new points copy position, texture coordinates and PointId");
    // Every triangle's corners carry the frame of its side: x < 0.5 gives T = -x (w = -1),
    // x > 0.5 gives T = +x (w = +1); dP/du points the same way.
    vtkNew<vtkIdList> cell;
    bool sides = true;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      out->GetCellPoints(c, cell);
      double centre = 0;
      for (vtkIdType k = 0; k < 3; ++k)
      {
        centre += out->GetPoint(cell->GetId(k))[0] / 3;
      }
      const double s = centre < 0.5 ? -1 : 1;
      for (vtkIdType k = 0; k < 3; ++k)
      {
        sides = sides && Near(tangents->GetTuple4(cell->GetId(k)), s, 0, 0) &&
          tangents->GetTuple4(cell->GetId(k))[3] == s &&
          Near(du->GetTuple3(cell->GetId(k)), s, 0, 0);
      }
    }
    check(sides, "mirrored: each side's corners have that side's frame and dPdu");
    auto unsplit = Run(mirrored, [](vtkTangentFrames* f) { f->SplitVerticesOff(); });
    check(unsplit->GetNumberOfPoints() == mirrored->GetNumberOfPoints() &&
        unsplit->GetPolys()->GetNumberOfCells() == mirrored->GetPolys()->GetNumberOfCells(),
      "SplitVertices off: no new points");
  }

  // Verts and lines before the polygons, a quad, a pentagon and a strip: verts and lines
  // pass through untouched with their cell data, the rest becomes triangles.
  {
    vtkNew<vtkPolyData> mixed;
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> tcoords;
    tcoords->SetNumberOfComponents(2);
    for (int i = 0; i < 12; ++i)
    {
      const double x = i % 6, y = i / 6;
      points->InsertNextPoint(x, y, 0);
      tcoords->InsertNextTuple2(x / 5, y);
    }
    mixed->SetPoints(points);
    mixed->GetPointData()->SetTCoords(tcoords);
    vtkNew<vtkCellArray> verts;
    const vtkIdType polyVertex[3] = { 0, 5, 11 };
    verts->InsertNextCell(3, polyVertex);
    verts->InsertNextCell(1, polyVertex);
    vtkNew<vtkCellArray> lines;
    const vtkIdType polyLine[4] = { 0, 1, 2, 8 };
    lines->InsertNextCell(4, polyLine);
    vtkNew<vtkCellArray> polys;
    const vtkIdType quad[4] = { 0, 1, 7, 6 };
    const vtkIdType pentagon[5] = { 1, 2, 3, 9, 7 };
    polys->InsertNextCell(4, quad);
    polys->InsertNextCell(5, pentagon);
    vtkNew<vtkCellArray> strips;
    const vtkIdType strip[4] = { 3, 4, 9, 10 };
    strips->InsertNextCell(4, strip);
    mixed->SetVerts(verts);
    mixed->SetLines(lines);
    mixed->SetPolys(polys);
    mixed->SetStrips(strips);
    vtkNew<vtkIntArray> cellIds;
    cellIds->SetName("CellId");
    for (int c = 0; c < 6; ++c)
    {
      cellIds->InsertNextValue(c);
    }
    mixed->GetCellData()->AddArray(cellIds);

    dmtest::MessageCatcher* catcher = dmtest::MessageCatcher::New();
    vtkNew<vtkTangentFrames> frames;
    catcher->Watch(frames);
    frames->SetInputData(mixed);
    frames->Update();
    vtkPolyData* out = frames->GetOutput();
    check(catcher->WarningMentions({ "normals" }) && catcher->Errors.empty(),
      "missing normals: a warning");
    catcher->Delete();
    check(out->GetPointData()->GetNormals() != nullptr, "missing normals are computed and output");
    vtkNew<vtkIdList> cell;
    out->GetVerts()->GetCellAtId(0, cell);
    check(out->GetNumberOfVerts() == 2 && cell->GetNumberOfIds() == 3 && cell->GetId(2) == 11,
      "verts pass through untouched");
    out->GetLines()->GetCellAtId(0, cell);
    check(
      out->GetNumberOfLines() == 1 && cell->GetNumberOfIds() == 4, "lines pass through untouched");
    check(out->GetNumberOfPolys() == 2 + 3 + 2 && out->GetNumberOfStrips() == 0 &&
        out->GetPolys()->IsHomogeneous() == 3,
      "quad, pentagon and strip become 7 triangles");
    vtkDataArray* ids = out->GetCellData()->GetArray("CellId");
    bool cellData = ids && ids->GetNumberOfTuples() == out->GetNumberOfCells();
    const int expected[10] = { 0, 1, 2, 3, 3, 4, 4, 4, 5, 5 };
    for (vtkIdType c = 0; cellData && c < out->GetNumberOfCells(); ++c)
    {
      cellData =
        ids->GetTuple1(c) == expected[c]; // verts 0, 1, line 2, quad 3, pentagon 4, strip 5
    }
    check(cellData, "cell data follows the cells: verts, lines, then each polygon's triangles");
    vtkDataArray* t = out->GetPointData()->GetArray("MikkTSpaceTangents");
    bool frames4 = t != nullptr;
    for (vtkIdType i = 0; frames4 && i < 12; ++i)
    {
      const bool unused = i == 5 || i == 8 || i == 11; // in verts and lines only
      frames4 = unused ? Near(t->GetTuple4(i), 0, 0, 0) && t->GetTuple4(i)[3] == 1
                       : Near(t->GetTuple4(i), 1, 0, 0) && t->GetTuple4(i)[3] == 1;
    }
    check(frames4, "mixed: (1, 0, 0, +1) on the triangles' points, (0, 0, 0, 1) on the others");
  }

  // A UV sphere: unit tangents orthogonal to the normals.
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    sphere->Update();
    auto out = Run(sphere->GetOutput());
    vtkDataArray* t = out->GetPointData()->GetArray("MikkTSpaceTangents");
    vtkDataArray* n = out->GetPointData()->GetNormals();
    bool orthonormal = t && n;
    for (vtkIdType i = 0; orthonormal && i < out->GetNumberOfPoints(); ++i)
    {
      const double* v = t->GetTuple4(i);
      const double tangent[3] = { v[0], v[1], v[2] };
      orthonormal = std::fabs(vtkMath::Norm(tangent) - 1) < 1e-5 &&
        std::fabs(vtkMath::Dot(tangent, n->GetTuple3(i))) < 1e-5 && std::fabs(v[3]) == 1;
    }
    check(orthonormal, "sphere: unit tangents orthogonal to the normals, w = +-1");
  }

  // Shared points given twins (same position, normal and texture coordinate) that some of
  // their triangles use instead: the twins weld, so every corner gets the frame it has
  // without them, and no point is split. There are fewer points than triangles, as in an
  // indexed mesh.
  {
    auto mesh = dmtest::Grid(
      40, 30, [](double x, double y) { return 0.1 * std::sin(5 * x) * std::cos(4 * y); },
      [](double x, double y, double t[2])
      {
        t[0] = x + 0.2 * y * y;
        t[1] = y - 0.1 * x;
      });
    vtkNew<vtkPolyData> twins;
    twins->DeepCopy(mesh);
    const vtkIdType n = mesh->GetNumberOfPoints();
    vtkPointData* pd = twins->GetPointData();
    std::vector<vtkIdType> twin(n, -1);
    for (vtkIdType p = 0; p < n; p += 3)
    {
      twin[p] = twins->GetPoints()->InsertNextPoint(mesh->GetPoint(p));
      pd->GetNormals()->InsertNextTuple(mesh->GetPointData()->GetNormals()->GetTuple(p));
      pd->GetTCoords()->InsertNextTuple(mesh->GetPointData()->GetTCoords()->GetTuple(p));
    }
    vtkCellArray* polys = twins->GetPolys();
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); c += 2)
    {
      polys->GetCellAtId(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        if (twin[ids->GetId(k)] >= 0)
        {
          ids->SetId(k, twin[ids->GetId(k)]);
        }
      }
      polys->ReplaceCellAtId(c, ids);
    }
    check(
      twins->GetNumberOfPoints() < twins->GetNumberOfPolys(), "twins: fewer points than triangles");
    auto plain = Run(mesh);
    auto welded = Run(twins);
    check(welded->GetNumberOfPoints() == twins->GetNumberOfPoints(), "twins: no point is split");
    vtkDataArray* a = plain->GetPointData()->GetArray("MikkTSpaceTangents");
    vtkDataArray* b = welded->GetPointData()->GetArray("MikkTSpaceTangents");
    bool same = a && b && plain->GetNumberOfPolys() == welded->GetNumberOfPolys();
    vtkNew<vtkIdList> pa;
    vtkNew<vtkIdList> pb;
    for (vtkIdType c = 0; same && c < plain->GetNumberOfPolys(); ++c)
    {
      plain->GetPolys()->GetCellAtId(c, pa);
      welded->GetPolys()->GetCellAtId(c, pb);
      for (vtkIdType k = 0; same && k < 3; ++k)
      {
        for (int j = 0; j < 4; ++j)
        {
          same = same && a->GetComponent(pa->GetId(k), j) == b->GetComponent(pb->GetId(k), j);
        }
      }
    }
    check(same, "twins: every corner's frame is the one it has without the twins");
  }
  return check.Result();
}
