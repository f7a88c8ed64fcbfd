// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkTangentFrames' triangle classification and grouping (vtkTangentFramesClassify.h,
// vtkTangentFramesGrouping.h) on small meshes whose groups are worked out by hand: which
// corners of a vertex fan form a group, the split where the handedness changes (mirrored
// texture coordinates), a triangle without a texture mapping that takes the handedness of
// the group that reaches it first, degenerate triangles in no group, and a fan of 40
// corners (paired by sorting its edges).
#include "DetailMappingTestUtilities.h"

#include "vtkTangentFramesGrouping.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
using namespace detailmapping::tangentframes;

// A triangle mesh given point by point (normal +z everywhere) and triangle by triangle.
struct Mesh
{
  vtkNew<vtkFloatArray> Positions;
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkFloatArray> TCoords;
  std::vector<vtkIdType> Triangles;

  Mesh()
  {
    this->Positions->SetNumberOfComponents(3);
    this->Normals->SetNumberOfComponents(3);
    this->TCoords->SetNumberOfComponents(2);
  }
  vtkIdType Add(double x, double y, double u, double v)
  {
    this->Positions->InsertNextTuple3(x, y, 0);
    this->Normals->InsertNextTuple3(0, 0, 1);
    this->TCoords->InsertNextTuple2(u, v);
    return this->TCoords->GetNumberOfTuples() - 1;
  }
  void Triangle(vtkIdType a, vtkIdType b, vtkIdType c)
  {
    this->Triangles.insert(this->Triangles.end(), { a, b, c });
  }
};

// The stages up to the grouping, on a Mesh.
struct Grouped
{
  FloatView Positions;
  FloatView Normals;
  FloatView TCoords;
  FanGrouping<vtkIdType> Grouping;

  explicit Grouped(Mesh& mesh)
    : Positions(mesh.Positions, 3)
    , Normals(mesh.Normals, 3)
    , TCoords(mesh.TCoords, 2)
  {
    this->Grouping.Mesh.NumberOfPoints = mesh.Positions->GetNumberOfTuples();
    this->Grouping.Mesh.NumberOfTriangles = static_cast<vtkIdType>(mesh.Triangles.size() / 3);
    this->Grouping.Mesh.Points = &this->Positions;
    this->Grouping.Mesh.Normals = &this->Normals;
    this->Grouping.Mesh.TCoords = &this->TCoords;
    this->Grouping.Connectivity = mesh.Triangles.data();
    this->Grouping.Weld();
    this->Grouping.ClassifyTriangles();
    this->Grouping.BuildFans();
    this->Grouping.Group();
  }

  // The group of each corner of point p's fan, in fan (triangle) order, with the fan's
  // corners as 3 * triangle + corner.
  std::vector<Index> Groups(vtkIdType p, std::vector<Index>* corners = nullptr)
  {
    FanScratch s;
    const Index v = this->Grouping.Representative(static_cast<Index>(p));
    this->Grouping.GroupFan(v, s);
    std::vector<Index> groups;
    for (const Slot& slot : s.Slots)
    {
      groups.push_back(slot.Group);
      if (corners)
      {
        corners->push_back(3 * slot.Triangle + slot.Corner);
      }
    }
    return groups;
  }
};

std::string Text(const std::vector<Index>& values)
{
  std::string text = "(";
  for (size_t i = 0; i < values.size(); ++i)
  {
    text += (i ? " " : "") + std::to_string(values[i]);
  }
  return text + ")";
}

void CheckGroups(dmtest::Checker& check, const std::vector<Index>& found,
  const std::vector<Index>& expected, const std::string& what)
{
  check(found == expected, what + ": groups " + Text(found) + ", expected " + Text(expected));
}

// Two triangles across the edge (b, c): a, b, c with texture coordinates (0,0), (1,0),
// (0,1), and b, d, c, with d's texture coordinate `dUV`.
void TwoTriangles(Mesh& mesh, double du, double dv)
{
  const vtkIdType a = mesh.Add(0, 0, 0, 0);
  const vtkIdType b = mesh.Add(1, 0, 1, 0);
  const vtkIdType c = mesh.Add(0, 1, 0, 1);
  const vtkIdType d = mesh.Add(1, 1, du, dv);
  mesh.Triangle(a, b, c);
  mesh.Triangle(b, d, c);
}

void TestSameHandedness(dmtest::Checker& check)
{
  Mesh mesh;
  TwoTriangles(mesh, 1, 1);
  Grouped g(mesh);
  check(g.Grouping.FlagsOf(0) == OrientPreserving && g.Grouping.FlagsOf(1) == OrientPreserving,
    "two triangles with positive texture area are OrientPreserving");
  std::vector<Index> corners;
  CheckGroups(check, g.Groups(1, &corners), { 0, 0 }, "shared vertex b, one handedness");
  check(corners == std::vector<Index>({ 1, 3 }),
    "b's fan is corner 1 of triangle 0, then corner 0 of triangle 1");
  CheckGroups(check, g.Groups(2), { 0, 0 }, "shared vertex c, one handedness");
  CheckGroups(check, g.Groups(0), { 0 }, "vertex a");
  CheckGroups(check, g.Groups(3), { 0 }, "vertex d");
}

void TestMirrored(dmtest::Checker& check)
{
  // d at (0, 0) mirrors the second triangle's texture: negative texture area.
  Mesh mesh;
  TwoTriangles(mesh, 0, 0);
  Grouped g(mesh);
  check(g.Grouping.FlagsOf(0) == OrientPreserving, "the first triangle is OrientPreserving");
  check(g.Grouping.FlagsOf(1) == 0, "the mirrored triangle is not OrientPreserving");
  const Directions& first = g.Grouping.DirectionsOf(0);
  const Directions& second = g.Grouping.DirectionsOf(1);
  check(first.Os == glm::vec3(1, 0, 0) && first.Ot == glm::vec3(0, 1, 0),
    "the first triangle's directions are +x and +y");
  // Mirrored: u = 1 - y and v = 1 - x there, so dP/du = -y and dP/dv = -x. MikkTSpace's
  // unnormalized vectors are those times the texture area (-1); folding in its sign gives
  // the directions back: (0, -1, 0) and (-1, 0, 0).
  check(second.Os == glm::vec3(0, -1, 0) && second.Ot == glm::vec3(-1, 0, 0),
    "the mirrored triangle's directions, sign folded in, are -y and -x");
  CheckGroups(check, g.Groups(1), { 0, 1 }, "shared vertex b splits by handedness");
  CheckGroups(check, g.Groups(2), { 0, 1 }, "shared vertex c splits by handedness");
}

void TestWithoutTexture(dmtest::Checker& check)
{
  // d at (0.5, 0.5) is on the line through b's and c's texture coordinates: the second
  // triangle has no texture mapping (GroupWithAny). It joins the group that reaches it
  // first, at b (the first corner of a good triangle next to it, in triangle order) and
  // takes that group's handedness; at d no good triangle reaches it.
  Mesh mesh;
  TwoTriangles(mesh, 0.5, 0.5);
  // A second good triangle of the other handedness at c, after the others: it does not
  // change the GroupWithAny triangle's handedness, which the first group decided.
  const vtkIdType e = mesh.Add(-1, 1, 1, 1);
  mesh.Triangle(2, e, 0);
  Grouped g(mesh);
  check(g.Grouping.FlagsOf(2) == 0, "the triangle (c, e, a) is not OrientPreserving");
  check(g.Grouping.FlagsOf(1) == (GroupWithAny | OrientPreserving),
    "the triangle without texture mapping is GroupWithAny and takes the first group's "
    "handedness (OrientPreserving), flags " +
      std::to_string(g.Grouping.FlagsOf(1)));
  CheckGroups(check, g.Groups(1), { 0, 0 }, "b: the GroupWithAny triangle joins");
  CheckGroups(check, g.Groups(3), { -1 }, "d: no group reaches the GroupWithAny corner");
  // c: triangle 0 corner 2 (group 0), triangle 1 corner 2 (joined to group 0, across edge
  // (b, c)), triangle 2 corner 0 (the other handedness: its own group).
  CheckGroups(check, g.Groups(2), { 0, 0, 1 }, "c: the mirrored triangle is a group of its own");
}

void TestDegenerate(dmtest::Checker& check)
{
  Mesh mesh;
  const vtkIdType a = mesh.Add(0, 0, 0, 0);
  const vtkIdType b = mesh.Add(1, 0, 1, 0);
  const vtkIdType c = mesh.Add(0, 1, 0, 1);
  const vtkIdType a2 = mesh.Add(0, 0, 0.5, 0.5); // a's position, another texture coordinate
  mesh.Triangle(a, b, c);
  mesh.Triangle(a2, a, b); // two corners at one position: degenerate
  Grouped g(mesh);
  check(g.Grouping.FlagsOf(1) == Degenerate, "a triangle with a repeated position is Degenerate");
  CheckGroups(check, g.Groups(a), { 0, -1 }, "a: the degenerate corner is in no group");
  CheckGroups(check, g.Groups(a2), { -1 }, "a2: only a degenerate corner");
  CheckGroups(check, g.Groups(b), { 0, -1 }, "b: the degenerate corner is in no group");
}

// A closed fan of 40 triangles around a centre, with texture coordinates on a circle; with
// `mirror` the left half (ring points 11 to 29) is mirrored in u = 0.5, so triangles 10 to
// 29 have negative texture area, and the fan's cycle has two runs: triangles 30..39, 0..9
// (one group, across the wrap) and 10..29.
void TestLargeFan(dmtest::Checker& check, bool mirror)
{
  constexpr int N = 40;
  const double pi = std::acos(-1.0);
  Mesh mesh;
  const vtkIdType centre = mesh.Add(0, 0, 0.5, 0.5);
  for (int i = 0; i < N; ++i)
  {
    const double a = 2 * pi * i / N;
    const double c = std::cos(a);
    mesh.Add(c, std::sin(a), 0.5 + 0.4 * (mirror ? std::fabs(c) : c), 0.5 + 0.4 * std::sin(a));
  }
  for (int i = 0; i < N; ++i)
  {
    mesh.Triangle(centre, 1 + i, 1 + (i + 1) % N);
  }
  Grouped g(mesh);
  std::vector<Index> expected(N, 0);
  if (mirror)
  {
    for (int i = 10; i < 30; ++i)
    {
      expected[i] = 1;
    }
  }
  const std::string what = mirror ? "mirrored fan of 40" : "fan of 40";
  CheckGroups(check, g.Groups(centre), expected, what + ", centre");
  if (mirror)
  {
    // Ring point 11 (between triangles 10 and 11, both mirrored): one group; ring point 10
    // (between triangle 9 and the mirrored triangle 10): split.
    CheckGroups(check, g.Groups(1 + 11), { 0, 0 }, what + ", ring point 11");
    CheckGroups(check, g.Groups(1 + 10), { 0, 1 }, what + ", ring point 10");
  }
}
}

int TestTangentFramesGrouping(int, char*[])
{
  dmtest::Checker check;
  TestSameHandedness(check);
  TestMirrored(check);
  TestWithoutTexture(check);
  TestDegenerate(check);
  TestLargeFan(check, false);
  TestLargeFan(check, true);
  return check.Result();
}
