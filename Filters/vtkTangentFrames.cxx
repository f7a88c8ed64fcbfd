// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTangentFrames.h"

#include "vtkTangentFramesFans.h"

#include "DetailMappingGhostLevels.h"
#include "DetailMappingLargeArray.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingValidate.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkTangentFrames);

namespace
{
using namespace detailmapping::tangentframes;

// Point ids, and the weld's table slots (twice as many), must fit in an Index.
constexpr vtkIdType MaxPoints = std::numeric_limits<Index>::max() / 2;
// Corner ids (3 * triangle + corner) must fit in an Index.
constexpr vtkIdType MaxCorners = std::numeric_limits<Index>::max();

// Step 2 of RequestData: the input's polys and strips as triangles, and the output's cell data: the
// verts' and lines', then the triangles'.
struct Surface
{
  vtkSmartPointer<vtkCellArray> Triangles;
  vtkSmartPointer<vtkCellData> CellData; // verts, lines, then triangles
};

Surface Triangulate(vtkPolyData* input)
{
  Surface surface;
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType strips = input->GetNumberOfStrips();
  if (strips == 0 && (polys->GetNumberOfCells() == 0 || polys->IsHomogeneous() == 3))
  {
    surface.Triangles = polys;
    surface.CellData = input->GetCellData();
    return surface;
  }
  const vtkIdType before = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType faces = polys->GetNumberOfCells() + strips;
  vtkNew<vtkPolyData> faceMesh;
  faceMesh->SetPoints(input->GetPoints());
  faceMesh->SetPolys(polys);
  faceMesh->SetStrips(input->GetStrips());
  faceMesh->GetCellData()->CopyAllocate(input->GetCellData(), faces);
  faceMesh->GetCellData()->CopyData(input->GetCellData(), 0, faces, before);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(faceMesh);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  surface.Triangles = triangles->GetPolys();
  surface.CellData = vtkSmartPointer<vtkCellData>::New();
  const vtkIdType count = triangles->GetNumberOfCells();
  surface.CellData->CopyAllocate(input->GetCellData(), before + count);
  surface.CellData->CopyData(input->GetCellData(), 0, before, 0);
  surface.CellData->CopyData(triangles->GetCellData(), before, count, 0);
  return surface;
}

// Step 1 of RequestData: whether the input can have frames. False when RequestData is
// done (the output then is empty or the input passed through), with the reason reported.
bool CheckInput(vtkTangentFrames* self, vtkPolyData* input, vtkPolyData* output)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (numberOfPoints == 0)
  {
    vtkWarningWithObjectMacro(self, "The input mesh is empty: the output is empty too.");
    return false;
  }
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  if (!tcoords || tcoords->GetNumberOfComponents() < 2)
  {
    vtkErrorWithObjectMacro(self,
      "The input has no 2-component point texture coordinates: tangent frames "
      "need them. The output is empty.");
    return false;
  }
  if (tcoords->GetNumberOfComponents() > 2)
  {
    vtkWarningWithObjectMacro(self,
      "The texture coordinates have " << tcoords->GetNumberOfComponents()
                                      << " components: using the first two.");
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkWarningWithObjectMacro(self,
      "The input has no polygons or strips: nothing to compute tangent frames "
      "on. It passes through unchanged.");
    output->ShallowCopy(input);
    return false;
  }
  if (numberOfPoints >= MaxPoints)
  {
    vtkErrorWithObjectMacro(self, "The input has too many points (" << numberOfPoints << ").");
    return false;
  }
  return true;
}

// Step 3: the input's point normals, or smooth ones (with a warning) where it has none.
vtkSmartPointer<vtkDataArray> PointNormals(
  vtkTangentFrames* self, vtkPolyData* input, const Surface& surface)
{
  vtkSmartPointer<vtkDataArray> normals = input->GetPointData()->GetNormals();
  if (!normals)
  {
    vtkWarningWithObjectMacro(self, "The input has no point normals: computing smooth ones.");
    vtkNew<vtkPolyData> triangles;
    triangles->SetPoints(input->GetPoints());
    triangles->SetPolys(surface.Triangles);
    vtkNew<vtkPolyDataNormals> smooth;
    smooth->SetInputData(triangles);
    smooth->SplittingOff();
    smooth->ConsistencyOff();
    smooth->AutoOrientNormalsOff();
    smooth->ComputePointNormalsOn();
    smooth->ComputeCellNormalsOff();
    smooth->Update();
    normals = smooth->GetOutput()->GetPointData()->GetNormals();
  }
  return normals;
}

// The stages' results: values per point (the input's points, then the extra ones once
// AppendExtraPoints has run) in blocks of DetailMappingLargeArray.h, which the output
// arrays adopt (Frames frees those not adopted), and the points to add.
struct Frames
{
  Frames() = default;
  Frames(const Frames&) = delete;
  Frames& operator=(const Frames&) = delete;
  ~Frames() { this->Free(); }

  vtkIdType NumberOfPoints = 0; // the input's
  float* Tangents = nullptr;
  float* XYZ = nullptr; // null unless GenerateVTKTangents
  float* Du = nullptr;  // these two null unless OutputDerivatives
  float* Dv = nullptr;
  std::vector<ExtraPoint> Extras;
  std::vector<SplitCorner> Splits;
  vtkIdType NonFinitePoints = 0;
  vtkIdType TexturedTriangles = 0;

  vtkIdType Total() const
  {
    return this->NumberOfPoints + static_cast<vtkIdType>(this->Extras.size());
  }
  void Free()
  {
    detailmapping::FreeLarge(this->Tangents);
    detailmapping::FreeLarge(this->XYZ);
    detailmapping::FreeLarge(this->Du);
    detailmapping::FreeLarge(this->Dv);
    this->Tangents = this->XYZ = this->Du = this->Dv = nullptr;
  }
};

// Step 4: MikkTSpace on the triangles. False when the filter was aborted (the arrays are
// freed then).
bool ComputeFrames(vtkTangentFrames* self, vtkPolyData* input, const Surface& surface,
  vtkDataArray* normals, Frames& frames)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  const FloatView points(input->GetPoints()->GetData(), 3);
  const FloatView normalView(normals, 3);
  const FloatView tcoordView(input->GetPointData()->GetTCoords(), 2);
  const bool derivatives = self->GetOutputDerivatives();

  auto allocate = [numberOfPoints](int components)
  { return NewLargeArray<float>(static_cast<size_t>(components) * numberOfPoints).release(); };
  frames.NumberOfPoints = numberOfPoints;
  frames.Tangents = allocate(4);
  frames.XYZ = self->GetGenerateVTKTangents() ? allocate(3) : nullptr;
  frames.Du = derivatives ? allocate(3) : nullptr;
  frames.Dv = derivatives ? allocate(3) : nullptr;
  if (!frames.Tangents || (self->GetGenerateVTKTangents() && !frames.XYZ) ||
    (derivatives && (!frames.Du || !frames.Dv)))
  {
    vtkErrorWithObjectMacro(self,
      "Out of memory for the frames of " << numberOfPoints << " points. The output is empty.");
    frames.Free();
    return false;
  }

  auto run = [&](auto* connectivity)
  {
    using IdT = std::remove_const_t<std::remove_pointer_t<decltype(connectivity)>>;
    MikkTSpace<IdT> mikk;
    mikk.Mesh.NumberOfPoints = numberOfPoints;
    mikk.Mesh.NumberOfTriangles = surface.Triangles->GetNumberOfCells();
    mikk.Mesh.Points = &points;
    mikk.Mesh.Normals = &normalView;
    mikk.Mesh.TCoords = &tcoordView;
    mikk.Connectivity = connectivity;
    mikk.Filter = self;
    mikk.Split = self->GetSplitVertices();
    mikk.Derivatives = derivatives;
    mikk.Handedness = self->GetFlipHandedness() ? -1.0f : 1.0f;
    mikk.Tangents = frames.Tangents;
    mikk.VTKTangents = frames.XYZ;
    mikk.Du = frames.Du;
    mikk.Dv = frames.Dv;
    const bool done = mikk.Execute();
    frames.Extras = std::move(mikk.Extras);
    frames.Splits = std::move(mikk.Splits);
    frames.NonFinitePoints = mikk.NonFinitePoints;
    frames.TexturedTriangles = mikk.TexturedTriangles;
    return done;
  };
  const bool done = surface.Triangles->IsStorage64Bit()
    ? run(surface.Triangles->GetConnectivityArray64()->GetPointer(0))
    : run(surface.Triangles->GetConnectivityArray32()->GetPointer(0));
  if (!done)
  {
    frames.Free();
  }
  return done;
}

// Step 5: warnings about input that gave no frames of its own.
void ReportInputFaults(vtkTangentFrames* self, const Frames& frames)
{
  if (frames.NonFinitePoints > 0)
  {
    vtkWarningWithObjectMacro(
      self, << frames.NonFinitePoints
            << " points have NaN or infinite coordinates, normals or texture "
               "coordinates: the frames around them are arbitrary unit tangents.");
  }
  if (frames.TexturedTriangles == 0)
  {
    vtkWarningWithObjectMacro(self,
      "No triangle has both an area and a texture mapping (all are degenerate or "
      "have collinear texture coordinates): every frame is the default one.");
  }
}

// Step 6: the arrays grown by the extra points' values. False when out of memory (the
// arrays are freed then).
bool AppendExtraPoints(Frames& frames)
{
  bool grown = true;
  const vtkIdType numberOfPoints = frames.NumberOfPoints;
  const vtkIdType extra = static_cast<vtkIdType>(frames.Extras.size());
  const vtkIdType total = frames.Total();
  auto grow = [&](float*& data, int components, auto member)
  {
    if (!data)
    {
      return;
    }
    float* larger = static_cast<float*>(detailmapping::ReallocateLarge(
      data, sizeof(float) * components * numberOfPoints, sizeof(float) * components * total));
    if (!larger)
    {
      grown = false;
      return;
    }
    data = larger;
    for (vtkIdType e = 0; e < extra; ++e)
    {
      const float* value = &(frames.Extras[e].*member)[0];
      std::memcpy(data + components * (numberOfPoints + e), value, components * sizeof(float));
    }
  };
  grow(frames.Tangents, 4, &ExtraPoint::Frame);
  grow(frames.XYZ, 3, &ExtraPoint::Frame);
  grow(frames.Du, 3, &ExtraPoint::Du);
  grow(frames.Dv, 3, &ExtraPoint::Dv);
  if (!grown)
  {
    frames.Free();
  }
  return grown;
}

// Step 7: the point data to copy: the input's, less the arrays this filter writes (which
// replace the input's of the same names), with the normals that step 3 computed.
vtkSmartPointer<vtkPointData> SourcePointData(
  vtkPolyData* input, vtkDataArray* normals, const std::string& name, const std::string& xyzName)
{
  auto source = vtkSmartPointer<vtkPointData>::New();
  source->ShallowCopy(input->GetPointData());
  for (const std::string& replaced : { name, xyzName, std::string("dPdu"), std::string("dPdv") })
  {
    source->RemoveArray(replaced.c_str());
  }
  if (normals != input->GetPointData()->GetNormals())
  {
    source->SetNormals(normals);
  }
  return source;
}

// Step 8: the output mesh: the input's verts and lines, the triangles, the points and their
// data (from `source`), with the extra points appended and the split corners moved to them.
// False when out of memory for the points or the triangles (reported).
bool BuildOutputMesh(vtkTangentFrames* self, vtkPolyData* input, const Surface& surface,
  vtkPointData* source, const Frames& frames, vtkPolyData* output)
{
  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->GetCellData()->ShallowCopy(surface.CellData);
  const std::vector<ExtraPoint>& extras = frames.Extras;
  const std::vector<SplitCorner>& splits = frames.Splits;
  const vtkIdType numberOfPoints = frames.NumberOfPoints;
  const vtkIdType extra = static_cast<vtkIdType>(extras.size());
  const vtkIdType total = frames.Total();
  if (extra == 0)
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->ShallowCopy(source);
    output->SetPolys(surface.Triangles);
    return true;
  }
  vtkNew<vtkIdList> from;
  vtkNew<vtkIdList> to;
  from->SetNumberOfIds(extra);
  to->SetNumberOfIds(extra);
  for (vtkIdType e = 0; e < extra; ++e)
  {
    from->SetId(e, extras[e].Point);
    to->SetId(e, numberOfPoints + e);
  }
  const vtkSmartPointer<vtkDataArray> pointArray =
    detailmapping::NewLargeDataArray(input->GetPoints()->GetDataType(), "Points", 3, total);
  if (!pointArray)
  {
    vtkErrorWithObjectMacro(
      self, "Out of memory for the " << total << " output points. The output is empty.");
    return false;
  }
  vtkNew<vtkPoints> newPoints;
  newPoints->SetData(pointArray);
  newPoints->GetData()->InsertTuples(0, numberOfPoints, 0, input->GetPoints()->GetData());
  newPoints->GetData()->InsertTuples(to, from, input->GetPoints()->GetData());
  output->SetPoints(newPoints);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(source, total);
  outPD->CopyData(source, 0, numberOfPoints, 0);
  outPD->CopyData(source, from, to);

  // The corners of split points move to the new points.
  auto lookup = [&](const SplitCorner& c)
  {
    const auto it = std::lower_bound(extras.begin(), extras.end(), c,
      [](const ExtraPoint& e, const SplitCorner& k)
      { return e.Point < k.Point || (e.Point == k.Point && e.Class < k.Class); });
    return numberOfPoints + (it - extras.begin());
  };
  vtkNew<vtkCellArray> polys;
  polys->DeepCopy(surface.Triangles);
  if (polys->GetNumberOfConnectivityIds() != surface.Triangles->GetNumberOfConnectivityIds())
  {
    // VTK reported the allocation that failed and left the copy short.
    vtkErrorWithObjectMacro(self, "Out of memory for the output triangles. The output is empty.");
    return false;
  }
  auto remap = [&](auto* connectivity)
  {
    detailmapping::For(0, static_cast<vtkIdType>(splits.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          connectivity[splits[i].Corner] = lookup(splits[i]);
        }
      });
  };
  if (polys->IsStorage64Bit())
  {
    remap(polys->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    remap(polys->GetConnectivityArray32()->GetPointer(0));
  }
  output->SetPolys(polys);
  return true;
}

// Step 9: the frame arrays, adopted by the output's point data (the blocks are its own
// from then on).
void AttachArrays(
  const std::string& name, const std::string& xyzName, Frames& frames, vtkPointData* outPD)
{
  const vtkIdType total = frames.Total();
  // Each block is the array's (no longer frames') as soon as the array has it, before
  // anything else that may throw.
  auto adopt = [total](float*& block, int components, const char* arrayName)
  {
    vtkSmartPointer<vtkFloatArray> array =
      detailmapping::AdoptLarge<vtkFloatArray>(block, total, components, arrayName);
    block = nullptr;
    return array;
  };
  outPD->AddArray(adopt(frames.Tangents, 4, name.c_str()));
  if (frames.XYZ)
  {
    outPD->SetTangents(adopt(frames.XYZ, 3, xyzName.c_str()));
  }
  if (frames.Du)
  {
    outPD->AddArray(adopt(frames.Du, 3, "dPdu"));
    outPD->AddArray(adopt(frames.Dv, 3, "dPdv"));
  }
}
}

//------------------------------------------------------------------------------
vtkTangentFrames::vtkTangentFrames()
{
  this->SetTangentsArrayName("MikkTSpaceTangents");
  try
  {
    this->SetVTKTangentsArrayName("Tangents");
  }
  catch (const std::bad_alloc&)
  {
    // No destructor runs for a constructor that throws (the baker makes one in its
    // RequestData, where memory may run out).
    this->SetTangentsArrayName(nullptr);
    throw;
  }
}

vtkTangentFrames::~vtkTangentFrames()
{
  this->SetTangentsArrayName(nullptr);
  this->SetVTKTangentsArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkTangentFrames::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return this->Superclass::RequestUpdateExtent(request, inputVector, outputVector) &&
    detailmapping::RequestOneMoreGhostLevel(inputVector[0], outputVector);
}

//------------------------------------------------------------------------------
int vtkTangentFrames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
try
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const std::string why = detailmapping::CheckPolyData(input);
  if (!why.empty())
  {
    vtkErrorMacro(<< why << " The output is empty.");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0 && detailmapping::IsPieceOfSeveral(outputVector))
  {
    return 1; // a rank that holds no part of the surface
  }
  if (!CheckInput(this, input, output))
  {
    // An empty or cell-less input passes through (a warning); anything else is an error.
    return output->GetNumberOfPoints() > 0 || input->GetNumberOfPoints() == 0 ? 1 : 0;
  }

  const Surface surface = Triangulate(input);
  const vtkIdType numberOfTriangles = surface.Triangles->GetNumberOfCells();
  if (3 * numberOfTriangles >= MaxCorners)
  {
    vtkErrorMacro("The input has too many triangles (" << numberOfTriangles << ").");
    return 0;
  }
  this->UpdateProgress(0.1);

  const vtkSmartPointer<vtkDataArray> normals = PointNormals(this, input, surface);
  const std::string badNormals =
    detailmapping::CheckPointArray(normals, input->GetNumberOfPoints(), 3, "normals");
  if (!normals || !badNormals.empty())
  {
    vtkErrorMacro(<< (normals ? badNormals : std::string("No point normals could be computed."))
                  << " The output is empty.");
    return 0;
  }
  this->UpdateProgress(0.2);

  Frames frames;
  if (!ComputeFrames(this, input, surface, normals, frames))
  {
    output->Initialize();
    return this->AbortExecute ? 1 : 0; // aborted, or out of memory (reported)
  }
  ReportInputFaults(this, frames);
  if (!AppendExtraPoints(frames))
  {
    vtkErrorMacro("Out of memory for the frames of the split points. The output is empty.");
    output->Initialize();
    return 0;
  }

  const std::string name = this->TangentsArrayName ? this->TangentsArrayName : "MikkTSpaceTangents";
  const std::string xyzName = this->VTKTangentsArrayName ? this->VTKTangentsArrayName : "Tangents";
  if (!BuildOutputMesh(
        this, input, surface, SourcePointData(input, normals, name, xyzName), frames, output))
  {
    output->Initialize();
    return 0;
  }
  AttachArrays(name, xyzName, frames, output->GetPointData());
  this->UpdateProgress(1.0);
  return 1;
}
catch (const std::bad_alloc&)
{
  return detailmapping::ReportOutOfMemory(this, outputVector);
}

//------------------------------------------------------------------------------
void vtkTangentFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "(none)")
     << "\n";
  os << indent << "SplitVertices: " << this->SplitVertices << "\n";
  os << indent << "GenerateVTKTangents: " << this->GenerateVTKTangents << "\n";
  os << indent << "VTKTangentsArrayName: "
     << (this->VTKTangentsArrayName ? this->VTKTangentsArrayName : "(none)") << "\n";
  os << indent << "FlipHandedness: " << this->FlipHandedness << "\n";
  os << indent << "OutputDerivatives: " << this->OutputDerivatives << "\n";
}
