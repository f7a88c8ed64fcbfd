// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkTangentFrames against the MikkTSpace reference (the npm package `mikktspace`, run on
// node): on the same unindexed triangles, every corner's frame must match, within
// 1e-3 rad and with the same sign. Each mesh runs indexed (shared points, which the filter
// splits) and unindexed (one point per corner, which the filter welds as the reference
// does), and with SplitVertices off (each point keeps its first corner's frame).
//
// The reference has one ordering flaw: when it pairs triangles across edges it sorts the
// edges by their first vertex, then each run of equal first vertices by the second, but
// never sorts the last run. Edges in that run can stay unpaired, which splits the corner
// groups at one vertex (the one its weld numbers last among edge starts). Which vertex
// that is depends on the triangle order, so the reference also runs on the triangles in
// reverse order: a corner may match that run instead only where the two runs disagree, and
// all such corners must lie at one vertex.
//
//   -NODE <node executable> -JS <Testing/node> -T <temporary folder>
#include "DetailMappingTestMeshes.h"
#include "DetailMappingTestUtilities.h"
#include "MikkTSpaceReference.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkTangentFrames.h"
#include "vtkTextureMapToSphere.h"
#include "vtkTexturedSphereSource.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <set>
#include <vtksys/SystemTools.hxx>

namespace
{
double Wave(double x, double y)
{
  return 0.15 * std::sin(3 * x + 1) * std::cos(2 * y);
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  return sphere->GetOutput();
}

// u mirrored about x = 0.5, v mirrored about y = 0.3: four quadrants of alternating
// handedness, on a wavy surface.
vtkSmartPointer<vtkPolyData> Mirrored()
{
  return dmtest::Grid(16, 12, Wave,
    [](double x, double y, double t[2])
    {
      t[0] = 2 * std::fabs(x - 0.5);
      t[1] = std::fabs(y - 0.3) + 0.1 * x;
    });
}

// Every kind of trouble MikkTSpace handles specially, on one wavy grid.
vtkSmartPointer<vtkPolyData> Degenerate()
{
  auto mesh = dmtest::Grid(10, 10, Wave,
    [](double x, double y, double t[2])
    {
      t[0] = x + 0.2 * y * y;
      t[1] = y - 0.1 * x;
    });
  vtkPoints* points = mesh->GetPoints();
  auto* tcoords = vtkFloatArray::SafeDownCast(mesh->GetPointData()->GetTCoords());
  auto* normals = vtkFloatArray::SafeDownCast(mesh->GetPointData()->GetNormals());
  auto id = [](int i, int j) { return static_cast<vtkIdType>(j * 11 + i); };
  auto copyPoint = [&](vtkIdType to, vtkIdType from)
  {
    points->SetPoint(to, points->GetPoint(from));
    normals->SetTuple(to, normals->GetTuple(from));
  };
  // Zero-area triangles: point (3,3) moved onto (4,3), so the triangles between them repeat
  // a position (with different texture coordinates: not welded).
  copyPoint(id(3, 3), id(4, 3));
  // Zero texture area: three neighbours share one texture coordinate.
  for (vtkIdType p : { id(6, 6), id(7, 6), id(7, 7) })
  {
    tcoords->SetTuple(p, tcoords->GetTuple(id(6, 7)));
  }
  // Collinear texture coordinates: (2,7) on the line through (1,7) and (2,6).
  {
    const double* a = tcoords->GetTuple(id(1, 7));
    const double a0 = a[0], a1 = a[1];
    const double* b = tcoords->GetTuple(id(2, 6));
    tcoords->SetTuple2(id(2, 7), 2 * b[0] - a0, 2 * b[1] - a1);
  }
  // Texture coordinates collinear along a whole row (a strip of zero-area UV triangles).
  for (int i = 0; i <= 10; ++i)
  {
    tcoords->SetTuple2(id(i, 9), 0.05 * i, 0.9);
    tcoords->SetTuple2(id(i, 10), 0.05 * i + 0.01, 0.9);
  }

  vtkCellArray* polys = mesh->GetPolys();
  auto addPoint = [&](vtkIdType like, double dx, double du)
  {
    double p[3];
    points->GetPoint(like, p);
    p[0] += dx;
    const vtkIdType added = points->InsertNextPoint(p);
    normals->InsertNextTuple(normals->GetTuple(like));
    const double* t = tcoords->GetTuple(like);
    tcoords->InsertNextTuple2(t[0] + du, t[1]);
    return added;
  };
  auto triangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    const vtkIdType ids[3] = { a, b, c };
    polys->InsertNextCell(3, ids);
  };
  // A triangle repeating a point id.
  triangle(id(5, 5), id(5, 5), id(6, 5));
  // Collinear positions, all distinct: zero area, yet not degenerate for MikkTSpace.
  {
    double p[3], q[3];
    points->GetPoint(id(8, 2), p);
    points->GetPoint(id(9, 2), q);
    const vtkIdType mid =
      points->InsertNextPoint(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]));
    normals->InsertNextTuple(normals->GetTuple(id(8, 2)));
    tcoords->InsertNextTuple2(0.85, 0.05);
    triangle(id(8, 2), mid, id(9, 2));
  }
  // A degenerate triangle whose vertices no good triangle uses.
  {
    const vtkIdType a = addPoint(id(0, 0), -0.5, 0.3);
    const vtkIdType b = addPoint(id(0, 0), -0.5, 0.6);
    const vtkIdType c = addPoint(id(0, 1), -0.5, 0.6);
    triangle(a, b, c);
  }
  // A fin: a third triangle on an interior edge (a non-manifold edge), and a triangle
  // wound the other way on another.
  {
    const vtkIdType tip = addPoint(id(4, 5), 0.03, 0.2);
    points->SetPoint(tip, 0.42, 0.5, 0.4);
    triangle(id(4, 5), id(5, 6), tip);
    triangle(id(5, 4), id(6, 5), id(5, 5));
  }
  // Duplicated points: triangles on copies of existing points with identical data, which
  // MikkTSpace welds to the originals.
  {
    const vtkIdType a = addPoint(id(2, 2), 0, 0);
    const vtkIdType b = addPoint(id(3, 2), 0, 0);
    const vtkIdType c = addPoint(id(3, 1), 0, 0);
    triangle(a, c, b);
  }
  points->Modified();
  tcoords->Modified();
  return mesh;
}

// A cone of 40 wedges around one apex (a vertex with more corners than the filter pairs
// by its small-fan path), with u mirrored about x = 0: two groups meet at the apex.
vtkSmartPointer<vtkPolyData> Cone()
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkCellArray> polys;
  const int wedges = 40;
  points->InsertNextPoint(0, 0, 0.5);
  normals->InsertNextTuple3(0, 0, 1);
  tcoords->InsertNextTuple2(0, 0.5);
  for (int i = 0; i < wedges; ++i)
  {
    const double a = 2 * vtkMath::Pi() * (i + 0.25) / wedges;
    const double x = std::cos(a), y = std::sin(a);
    points->InsertNextPoint(x, y, 0);
    double n[3] = { x, y, 2 };
    vtkMath::Normalize(n);
    normals->InsertNextTuple(n);
    tcoords->InsertNextTuple2(std::fabs(x), 0.5 + 0.5 * y);
    const vtkIdType ids[3] = { 0, 1 + i, 1 + (i + 1) % wedges };
    polys->InsertNextCell(3, ids);
  }
  return dmtest::SurfaceMesh(points, polys, normals, tcoords);
}

vtkSmartPointer<vtkPolyData> Bunny(const std::string& path, bool preventSeam)
{
  auto bunny = dmtest::ReadBunny(path);
  if (!bunny)
  {
    return nullptr;
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(bunny);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->Update();
  vtkNew<vtkTextureMapToSphere> map;
  map->SetInputConnection(normals->GetOutputPort());
  map->SetPreventSeam(preventSeam);
  map->Update();
  return map->GetPolyDataOutput();
}

// Compares the filter's frame of every corner with the reference's.
class Comparison
{
public:
  // `reversed`: the reference on the triangles in reverse order, in the original order.
  Comparison(dmtest::Checker& check, const std::string& name, const std::vector<float>& reference,
    const std::vector<float>& reversed)
    : Check(check)
    , Name(name)
    , Reference(reference)
    , Reversed(reversed)
  {
  }

  // With `split` off, each point's frame is compared with its first corner's only.
  void Run(vtkPolyData* input, const std::string& mode, bool split)
  {
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(input);
    frames->SetSplitVertices(split);
    frames->Update();
    vtkPolyData* out = frames->GetOutput();
    auto* tangents = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("MikkTSpaceTangents"));
    const std::string what = this->Name + " (" + mode + ")";
    if (!this->Check(
          tangents && tangents->GetNumberOfComponents() == 4, what + ": 4-component Tangents") ||
      !this->Check(
        out->GetPolys()->GetNumberOfCells() * 12 == static_cast<vtkIdType>(this->Reference.size()),
        what + ": as many triangles as the reference"))
    {
      return;
    }
    vtkNew<vtkIdList> ids;
    std::set<vtkIdType> seen;
    int mismatches = 0;
    int compared = 0;
    double worst = 0;
    std::set<std::array<float, 3>>
      orderDependent; // positions of corners matched to the reversed run
    for (vtkIdType cell = 0; cell < out->GetPolys()->GetNumberOfCells(); ++cell)
    {
      out->GetPolys()->GetCellAtId(cell, ids);
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType p = ids->GetId(k);
        if (!split && !seen.insert(p).second)
        {
          continue; // not this point's first corner
        }
        float ours[4];
        tangents->GetTypedTuple(p, ours);
        const float* ref = &this->Reference[12 * cell + 4 * k];
        const float* rev = &this->Reversed[12 * cell + 4 * k];
        double angle = Angle(ours, ref);
        ++compared;
        if (!Same(ours, ref) && !Same(ref, rev) && Same(ours, rev))
        {
          double x[3];
          out->GetPoint(p, x);
          orderDependent.insert({ float(x[0]), float(x[1]), float(x[2]) });
          angle = Angle(ours, rev);
        }
        worst = std::max(worst, angle);
        if (!(angle < 1e-3) || (!Same(ours, ref) && !Same(ours, rev)))
        {
          if (++mismatches <= 5)
          {
            std::cerr << what << ": corner " << k << " of triangle " << cell << ": ours ("
                      << ours[0] << ", " << ours[1] << ", " << ours[2] << ", " << ours[3]
                      << "), reference (" << ref[0] << ", " << ref[1] << ", " << ref[2] << ", "
                      << ref[3] << ")" << std::endl;
          }
        }
      }
    }
    std::cout << what << ": " << compared << " corners, " << input->GetNumberOfPoints() << " -> "
              << out->GetNumberOfPoints() << " points, worst angle " << worst << " rad, "
              << mismatches << " mismatches, " << orderDependent.size()
              << " vertex where only the reversed run matches" << std::endl;
    this->Check(mismatches == 0, what + ": every corner matches the reference");
    this->Check(orderDependent.size() <= 1,
      what + ": corners that only the reversed run matches lie at one vertex");
  }

private:
  static bool Same(const float a[4], const float b[4])
  {
    return Angle(a, b) < 1e-3 && a[3] == b[3];
  }

  // The angle between two tangents; 0 for two zero vectors, pi for a zero and a non-zero.
  static double Angle(const float a[4], const float b[4])
  {
    const double la = std::sqrt(double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]);
    const double lb = std::sqrt(double(b[0]) * b[0] + double(b[1]) * b[1] + double(b[2]) * b[2]);
    if (la < 1e-6 || lb < 1e-6)
    {
      return la < 1e-6 && lb < 1e-6 ? 0.0 : vtkMath::Pi();
    }
    const double c = (double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2]) / (la * lb);
    return std::acos(std::max(-1.0, std::min(1.0, c)));
  }

  dmtest::Checker& Check;
  std::string Name;
  const std::vector<float>& Reference;
  const std::vector<float>& Reversed;
};

dmtest::UnindexedTriangles Reverse(const dmtest::UnindexedTriangles& u)
{
  dmtest::UnindexedTriangles r = u;
  for (std::int32_t t = 0; t < u.Count; ++t)
  {
    const std::int32_t s = u.Count - 1 - t;
    std::copy_n(&u.Positions[9 * t], 9, &r.Positions[9 * s]);
    std::copy_n(&u.Normals[9 * t], 9, &r.Normals[9 * s]);
    std::copy_n(&u.UVs[6 * t], 6, &r.UVs[6 * s]);
  }
  return r;
}

// The reference's tangents of `triangles`, or empty.
std::vector<float> RunReference(dmtest::Checker& check, const std::string& node,
  const std::string& js, const std::string& base, const dmtest::UnindexedTriangles& triangles)
{
  check(dmtest::WriteUnindexed(triangles, base + ".in"), base + ": input written");
  check(!dmtest::RunNode(node, js + "/mikktspace-reference.js", { base + ".in", base + ".out" })
           .empty(),
    base + ": the reference ran");
  std::vector<float> reference = dmtest::ReadReferenceTangents(base + ".out");
  return check(
           reference.size() == 12 * static_cast<size_t>(triangles.Count), base + ": reference read")
    ? reference
    : std::vector<float>();
}
}

int TestTangentFramesReference(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string node = dmtest::Argument(argc, argv, "-NODE");
  const std::string js = dmtest::Argument(argc, argv, "-JS");
  const std::string temp = dmtest::TemporaryDirectory(argc, argv, "TestTangentFramesReference");
  if (!check(!node.empty() && !js.empty(), "-NODE and -JS are given"))
  {
    return check.Result();
  }
  const std::string bunnyFile = temp + "/bunny.bin";
  check(!dmtest::RunNode(node, js + "/bunny-mesh.js", { bunnyFile }).empty(),
    "node writes the bunny (run scripts/setup.sh if Testing/node/node_modules is missing)");

  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> cases = {
    { "sphere", Sphere() },
    { "mirrored", Mirrored() },
    { "degenerate", Degenerate() },
    { "cone", Cone() },
    { "bunny-seam", Bunny(bunnyFile, false) },
    { "bunny-mirrored", Bunny(bunnyFile, true) },
  };
  for (const auto& [name, mesh] : cases)
  {
    if (!check(mesh != nullptr, name + ": mesh made"))
    {
      continue;
    }
    const dmtest::UnindexedTriangles triangles = dmtest::Unindex(mesh);
    const std::vector<float> reference =
      RunReference(check, node, js, temp + "/" + name, triangles);
    const std::vector<float> backwards =
      RunReference(check, node, js, temp + "/" + name + "-reversed", Reverse(triangles));
    if (reference.empty() || backwards.empty())
    {
      continue;
    }
    std::vector<float> reversed(reference.size());
    for (std::int32_t t = 0; t < triangles.Count; ++t)
    {
      std::copy_n(&backwards[12 * (triangles.Count - 1 - t)], 12, &reversed[12 * t]);
    }
    // The cases must exercise what they are for: both handednesses where UVs are mirrored.
    std::set<float> signs;
    for (size_t i = 3; i < reference.size(); i += 4)
    {
      signs.insert(reference[i]);
    }
    if (name != "sphere" && name != "bunny-seam")
    {
      check(signs.size() == 2, name + ": the reference has both handednesses");
    }

    Comparison compare(check, name, reference, reversed);
    compare.Run(mesh, "indexed", true);
    compare.Run(dmtest::ToPolyData(triangles), "unindexed", true);
    compare.Run(mesh, "indexed, not split", false);
  }
  return check.Result();
}
