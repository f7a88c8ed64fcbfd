#include "vtkWarpByHeightMap.h"

#include "DetailMappingHeightField.h"
#include "DetailMappingTangentSpace.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#ifdef __linux__
#include <sys/mman.h>
#endif

vtkStandardNewMacro(vtkWarpByHeightMap);

namespace
{
// Reads the tuples of a float or double array without virtual calls; any other array is
// converted to double once.
class TupleReader
{
public:
  TupleReader() = default;
  explicit TupleReader(vtkDataArray* array)
  {
    if (!array)
    {
      return;
    }
    if (auto* floats = vtkFloatArray::SafeDownCast(array))
    {
      this->Floats = floats->GetPointer(0);
    }
    else if (auto* doubles = vtkDoubleArray::SafeDownCast(array))
    {
      this->Doubles = doubles->GetPointer(0);
    }
    else
    {
      this->Converted = vtkSmartPointer<vtkDoubleArray>::New();
      this->Converted->DeepCopy(array);
      this->Doubles = this->Converted->GetPointer(0);
    }
    this->Components = array->GetNumberOfComponents();
  }

  explicit operator bool() const { return this->Floats || this->Doubles; }

  double Get(vtkIdType tuple, int component) const
  {
    const vtkIdType k = tuple * this->Components + component;
    return this->Floats ? this->Floats[k] : this->Doubles[k];
  }
  glm::dvec2 Vec2(vtkIdType tuple) const { return { this->Get(tuple, 0), this->Get(tuple, 1) }; }
  glm::dvec3 Vec3(vtkIdType tuple) const
  {
    return { this->Get(tuple, 0), this->Get(tuple, 1), this->Get(tuple, 2) };
  }

private:
  const float* Floats = nullptr;
  const double* Doubles = nullptr;
  int Components = 0;
  vtkSmartPointer<vtkDoubleArray> Converted;
};

// The point array if it has at least `components` components and a tuple for every point.
vtkDataArray* ValidPointArray(vtkDataArray* array, int components, vtkIdType numberOfPoints)
{
  return array && array->GetNumberOfComponents() >= components &&
      array->GetNumberOfTuples() >= numberOfPoints
    ? array
    : nullptr;
}

// Memory for `count` values of T, to be released with free(). On Linux, large blocks are
// aligned to 2 MiB and marked for transparent huge pages: filling fresh memory costs one
// page fault per page, and in a virtual machine a 4 KiB fault can cost more than the
// work done on the page (about 17 us a fault where this was measured).
template <typename T>
T* AllocateLarge(size_t count)
{
  const size_t bytes = std::max<size_t>(count * sizeof(T), 1);
#ifdef __linux__
  const size_t huge = size_t(2) << 20;
  if (bytes >= huge)
  {
    if (void* block = std::aligned_alloc(huge, (bytes + huge - 1) / huge * huge))
    {
      madvise(block, bytes, MADV_HUGEPAGE);
      return static_cast<T*>(block);
    }
  }
#endif
  return static_cast<T*>(std::malloc(bytes));
}

struct FreeDeleter
{
  void operator()(void* block) const { std::free(block); }
};

using Derivatives = std::unique_ptr<glm::dvec4[], FreeDeleter>;

// The area-weighted average, over the triangles (of polygons and strips) around each
// point, of the triangles' derivatives d/du and d/dv of (P, h); h is 0 without heights.
// Points without a triangle of non-degenerate UVs get zeros. False when out of memory.
// The points are split into one contiguous range per thread; each thread reads every
// cell but works only on the triangles that touch its range, and adds only to its points,
// so no two threads write the same point.
bool AverageTriangleDerivatives(vtkPolyData* input, const TupleReader& points,
  const TupleReader& tcoords, const TupleReader& heights, double midLevel, Derivatives& du,
  Derivatives& dv)
{
  const vtkIdType n = input->GetNumberOfPoints();
  du.reset(AllocateLarge<glm::dvec4>(n));
  dv.reset(AllocateLarge<glm::dvec4>(n));
  std::unique_ptr<double[], FreeDeleter> weights(AllocateLarge<double>(n));
  if (!du || !dv || !weights)
  {
    return false;
  }
  auto vertex = [&](vtkIdType id) {
    double h = 0.0;
    if (heights)
    {
      h = heights.Get(id, 0);
      h = std::isfinite(h) ? h : midLevel;
    }
    return glm::dvec4(points.Vec3(id), h);
  };
  const vtkIdType pieces = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  vtkSMPTools::For(0, pieces, 1, [&](vtkIdType firstPiece, vtkIdType lastPiece) {
    for (vtkIdType piece = firstPiece; piece < lastPiece; ++piece)
    {
      const vtkIdType lo = n * piece / pieces, hi = n * (piece + 1) / pieces;
      auto mine = [lo, hi](vtkIdType id) { return id >= lo && id < hi; };
      std::fill(du.get() + lo, du.get() + hi, glm::dvec4(0.0));
      std::fill(dv.get() + lo, dv.get() + hi, glm::dvec4(0.0));
      std::fill(weights.get() + lo, weights.get() + hi, 0.0);
      auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
        if (!mine(a) && !mine(b) && !mine(c))
        {
          return;
        }
        const glm::dvec4 p0 = vertex(a), p1 = vertex(b), p2 = vertex(c);
        glm::dvec4 dPdu, dPdv;
        if (!detailmapping::TriangleDerivatives(
              p0, p1, p2, tcoords.Vec2(a), tcoords.Vec2(b), tcoords.Vec2(c), dPdu, dPdv))
        {
          return;
        }
        const double area = 0.5 * glm::length(glm::cross(glm::dvec3(p1 - p0), glm::dvec3(p2 - p0)));
        if (!(area > 0.0) || !std::isfinite(area + glm::dot(dPdu, dPdu) + glm::dot(dPdv, dPdv)))
        {
          return;
        }
        for (const vtkIdType id : { a, b, c })
        {
          if (mine(id))
          {
            du[id] += area * dPdu;
            dv[id] += area * dPdv;
            weights[id] += area;
          }
        }
      };
      vtkIdType size;
      const vtkIdType* ids;
      auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
      for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
      {
        polys->GetCurrentCell(size, ids);
        for (vtkIdType k = 1; k + 1 < size; ++k)
        {
          addTriangle(ids[0], ids[k], ids[k + 1]);
        }
      }
      auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
      for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
      {
        strips->GetCurrentCell(size, ids);
        for (vtkIdType k = 0; k + 2 < size; ++k)
        {
          addTriangle(ids[k], ids[k + 1], ids[k + 2]);
        }
      }
      for (vtkIdType id = lo; id < hi; ++id)
      {
        if (weights[id] > 0.0)
        {
          du[id] /= weights[id];
          dv[id] /= weights[id];
        }
      }
    }
  });
  return true;
}

// Some unit vector perpendicular to the unit vector n ((1, 0, 0) when n is zero).
glm::dvec3 AnyPerpendicular(const glm::dvec3& n)
{
  const glm::dvec3 c =
    glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
  const double cl = glm::length(c);
  return cl > 0.0 && std::isfinite(cl) ? c / cl : glm::dvec3(1, 0, 0);
}

// Everything the per-point work reads and writes.
struct WarpWork
{
  TupleReader Normals;
  TupleReader TCoords; // texture mode
  TupleReader Scalars; // point-scalar mode
  TupleReader DPdu;    // the input's dPdu/dPdv, if any
  TupleReader DPdv;
  const glm::dvec4* DU = nullptr; // or else the triangles' averages (w: h_u, h_v)
  const glm::dvec4* DV = nullptr;
  detailmapping::HeightField Field;
  bool Texture = true;
  double Scale = 1.0;
  double Mid = 0.0;
  bool Recompute = false;
  bool Frames = false;
  float* OutNormals = nullptr;
  float* OutTangents = nullptr;
  float* OutDPdu = nullptr;
  float* OutDPdv = nullptr;
  float* OutHeight = nullptr;
  std::atomic<vtkIdType> NonFiniteCoordinates{ 0 };
  std::atomic<vtkIdType> NonFiniteHeights{ 0 };

  // (h, h_u, h_v) of a point.
  template <bool Texture>
  glm::dvec3 Height(vtkIdType id, vtkIdType& badCoordinates, vtkIdType& badHeights) const
  {
    if constexpr (Texture)
    {
      const double u = this->TCoords.Get(id, 0);
      const double v = this->TCoords.Get(id, 1);
      if (std::isfinite(u) && std::isfinite(v))
      {
        return this->Field.SampleWithDerivatives(u, v);
      }
      ++badCoordinates;
      return glm::dvec3(this->Mid, 0.0, 0.0);
    }
    glm::dvec3 result(this->Scalars.Get(id, 0), 0.0, 0.0);
    if (!std::isfinite(result.x))
    {
      ++badHeights;
      result.x = this->Mid;
    }
    if (this->DU)
    {
      result.y = this->DU[id].w;
      result.z = this->DV[id].w;
    }
    return result;
  }

  // The displaced normal (and frame) of a point with input normal N and heights hd.
  // With n = N / |N|, the displaced tangents are a = P + s h_u n and b = Q + s h_v n, where
  // P and Q are dP/du and dP/dv made tangent to n, and the normal is a x b normalized. That
  // is computed here scaled by |N|^4, with P' = |N|^2 P and Q' = |N|^2 Q:
  //   |N|^4 (a x b) = P' x Q' + |N| s (h_v P' x N - h_u Q' x N),
  // which needs one square root before the final normalization and no division. Where
  // the tangents are (nearly) parallel or zero in the tangent plane,
  // |P' x Q'| <= 1e-12 |P'| |Q'|, the normal is n.
  void Frame(vtkIdType id, const glm::dvec3& N, const glm::dvec3& hd) const
  {
    const double nn = glm::dot(N, N);
    glm::dvec3 normal = N;
    glm::dvec3 a(0.0), b(0.0);
    double handedness = 1.0;
    if (nn > 0.0 && std::isfinite(nn))
    {
      const double length = std::sqrt(nn);
      const glm::dvec3 pu = this->DPdu ? this->DPdu.Vec3(id) : glm::dvec3(this->DU[id]);
      const glm::dvec3 pv = this->DPdv ? this->DPdv.Vec3(id) : glm::dvec3(this->DV[id]);
      const glm::dvec3 p = nn * pu - glm::dot(pu, N) * N;
      const glm::dvec3 q = nn * pv - glm::dot(pv, N) * N;
      const glm::dvec3 pq = glm::cross(p, q); // along N
      const glm::dvec3 c =
        pq + (length * this->Scale) * (hd.z * glm::cross(p, N) - hd.y * glm::cross(q, N));
      const double cc = glm::dot(c, c);
      normal = N * (1.0 / length);
      if (glm::dot(pq, pq) > 1e-24 * glm::dot(p, p) * glm::dot(q, q) && std::isfinite(cc))
      {
        handedness = glm::dot(pq, N) < 0.0 ? -1.0 : 1.0;
        normal = (handedness / std::sqrt(cc)) * c;
      }
      if (this->Frames)
      {
        a = p * (1.0 / nn) + (this->Scale * hd.y / length) * N;
        b = q * (1.0 / nn) + (this->Scale * hd.z / length) * N;
      }
    }
    float* on = this->OutNormals + 3 * id;
    on[0] = static_cast<float>(normal.x);
    on[1] = static_cast<float>(normal.y);
    on[2] = static_cast<float>(normal.z);
    if (!this->Frames)
    {
      return;
    }
    const glm::dvec3 flat = a - glm::dot(a, normal) * normal;
    const double fl = glm::length(flat);
    const glm::dvec3 t = fl > 0.0 && std::isfinite(fl) ? flat / fl : AnyPerpendicular(normal);
    float* ot = this->OutTangents + 4 * id;
    float* ou = this->OutDPdu + 3 * id;
    float* ov = this->OutDPdv + 3 * id;
    for (int k = 0; k < 3; ++k)
    {
      ot[k] = static_cast<float>(t[k]);
      ou[k] = static_cast<float>(a[k]);
      ov[k] = static_cast<float>(b[k]);
    }
    ot[3] = static_cast<float>(handedness);
  }

  // The points begin .. end - 1, with a loop for each height source and normal mode.
  template <typename PointT>
  void Run(const PointT* in, PointT* out, vtkIdType begin, vtkIdType end)
  {
    if (this->Texture)
    {
      this->Recompute ? this->Loop<true, true>(in, out, begin, end)
                      : this->Loop<true, false>(in, out, begin, end);
    }
    else
    {
      this->Recompute ? this->Loop<false, true>(in, out, begin, end)
                      : this->Loop<false, false>(in, out, begin, end);
    }
  }

  template <bool Texture, bool Recompute, typename PointT>
  void Loop(const PointT* in, PointT* out, vtkIdType begin, vtkIdType end)
  {
    vtkIdType badCoordinates = 0;
    vtkIdType badHeights = 0;
    for (vtkIdType id = begin; id < end; ++id)
    {
      const glm::dvec3 N = this->Normals.Vec3(id);
      const glm::dvec3 hd = this->Height<Texture>(id, badCoordinates, badHeights);
      const double d = this->Scale * (hd.x - this->Mid);
      for (int k = 0; k < 3; ++k)
      {
        out[3 * id + k] = static_cast<PointT>(in[3 * id + k] + d * N[k]);
      }
      if (this->OutHeight)
      {
        this->OutHeight[id] = static_cast<float>(hd.x);
      }
      if constexpr (Recompute)
      {
        this->Frame(id, N, hd);
      }
    }
    this->NonFiniteCoordinates += badCoordinates;
    this->NonFiniteHeights += badHeights;
  }
};

// A new float or double array of n tuples whose memory comes from AllocateLarge(), or
// null when there is not enough memory.
template <typename ArrayT>
vtkSmartPointer<ArrayT> NewLargeArray(const char* name, int components, vtkIdType n)
{
  const vtkIdType values = n * components;
  auto* memory = AllocateLarge<typename ArrayT::ValueType>(values);
  if (!memory)
  {
    return nullptr;
  }
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetArray(memory, values, 0, ArrayT::VTK_DATA_ARRAY_FREE);
  return array;
}

}

//------------------------------------------------------------------------------
vtkWarpByHeightMap::vtkWarpByHeightMap()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
void vtkWarpByHeightMap::SetHeightMapConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkWarpByHeightMap::SetHeightMapData(vtkImageData* image)
{
  this->SetInputData(1, image);
}

//------------------------------------------------------------------------------
int vtkWarpByHeightMap::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkWarpByHeightMap::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const vtkIdType numPts = input->GetNumberOfPoints();
  if (numPts == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  vtkPointData* inPD = input->GetPointData();
  const bool texture = this->HeightSource == TEXTURE;

  // Where the heights come from.
  WarpWork work;
  work.Texture = texture;
  work.Scale = this->ScaleFactor;
  work.Mid = this->MidLevel;
  vtkDataArray* tcoords = ValidPointArray(inPD->GetTCoords(), 2, numPts);
  vtkNew<vtkHeightFieldSampler> sampler;
  if (texture)
  {
    if (!image)
    {
      vtkErrorMacro("No height map on input port 1: connect one with SetHeightMapConnection() or "
                    "SetHeightMapData(), or use SetHeightSourceToPointScalars().");
      return 0;
    }
    if (!tcoords)
    {
      vtkErrorMacro("The input has no texture coordinates (2 components, one per point) to "
                    "sample the height map at.");
      return 0;
    }
    sampler->SetComponent(this->HeightComponent);
    sampler->SetInterpolation(this->Interpolation);
    sampler->SetWrap(this->Wrap);
    sampler->SetNaNReplacement(this->MidLevel);
    if (!sampler->SetImage(image, this))
    {
      return 0;
    }
    if (sampler->GetNumberOfNaNTexels() > 0)
    {
      vtkWarningMacro("The height map has " << sampler->GetNumberOfNaNTexels()
                                            << " NaN texel(s): they are treated as MidLevel ("
                                            << this->MidLevel << ").");
    }
    work.Field = sampler->GetField();
  }
  vtkDataArray* scalars = nullptr;
  if (!texture)
  {
    scalars = ValidPointArray(this->GetInputArrayToProcess(0, inputVector), 1, numPts);
    if (!scalars)
    {
      vtkErrorMacro("Point-scalar mode: the input has no point scalars (one per point) to "
                    "take the heights from.");
      return 0;
    }
  }

  // The base normals.
  vtkSmartPointer<vtkDataArray> normals = ValidPointArray(inPD->GetNormals(), 3, numPts);
  if (!normals)
  {
    vtkWarningMacro("The input has no point normals: computing them with vtkPolyDataNormals.");
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(input);
    vtkNew<vtkPolyDataNormals> computer;
    computer->SetInputData(copy);
    computer->SplittingOff();
    computer->ConsistencyOff();
    computer->ComputeCellNormalsOff();
    computer->Update();
    normals = ValidPointArray(computer->GetOutput()->GetPointData()->GetNormals(), 3, numPts);
    if (!normals)
    {
      vtkErrorMacro("The input has no point normals and no polygons to compute them from.");
      return 0;
    }
    normals->SetName("Normals");
  }

  // What normal recomputation needs: dP/du, dP/dv (and h_u, h_v for point scalars).
  bool recompute = this->RecomputeNormals;
  if (recompute && !texture && !tcoords)
  {
    vtkWarningMacro("Point-scalar mode without texture coordinates: the normals of the displaced "
                    "surface cannot be computed; the input normals pass through.");
    recompute = false;
  }
  if (this->OutputTangentFrames && !recompute)
  {
    vtkWarningMacro("OutputTangentFrames needs RecomputeNormals (and, in point-scalar mode, "
                    "texture coordinates): no tangent frames are written.");
  }
  // Points other than plain float or double arrays are worked on, and output, as double.
  vtkSmartPointer<vtkPoints> inPoints = input->GetPoints();
  if (!vtkFloatArray::SafeDownCast(inPoints->GetData()) &&
    !vtkDoubleArray::SafeDownCast(inPoints->GetData()))
  {
    vtkNew<vtkDoubleArray> converted;
    converted->DeepCopy(inPoints->GetData());
    inPoints = vtkSmartPointer<vtkPoints>::New();
    inPoints->SetData(converted);
  }
  Derivatives du, dv;
  if (recompute)
  {
    vtkDataArray* dPdu = ValidPointArray(inPD->GetArray("dPdu"), 3, numPts);
    vtkDataArray* dPdv = ValidPointArray(inPD->GetArray("dPdv"), 3, numPts);
    if (dPdu && dPdv)
    {
      work.DPdu = TupleReader(dPdu);
      work.DPdv = TupleReader(dPdv);
    }
    if (!(dPdu && dPdv) || !texture)
    {
      if (!AverageTriangleDerivatives(input, TupleReader(inPoints->GetData()), TupleReader(tcoords),
            TupleReader(scalars), this->MidLevel, du, dv))
      {
        vtkErrorMacro("Out of memory for the tangents of " << numPts << " points.");
        return 0;
      }
      work.DU = du.get();
      work.DV = dv.get();
    }
  }

  // The output arrays.
  work.Normals = TupleReader(normals);
  work.TCoords = TupleReader(tcoords);
  work.Scalars = TupleReader(scalars);
  work.Recompute = recompute;
  work.Frames = recompute && this->OutputTangentFrames;
  vtkSmartPointer<vtkDataArray> outPointData;
  if (inPoints->GetDataType() == VTK_FLOAT)
  {
    outPointData = NewLargeArray<vtkFloatArray>("Points", 3, numPts);
  }
  else
  {
    outPointData = NewLargeArray<vtkDoubleArray>("Points", 3, numPts);
  }
  vtkSmartPointer<vtkFloatArray> outNormals, tangents, outDPdu, outDPdv, heights;
  if (recompute)
  {
    outNormals =
      NewLargeArray<vtkFloatArray>(normals->GetName() ? normals->GetName() : "Normals", 3, numPts);
  }
  if (work.Frames)
  {
    tangents = NewLargeArray<vtkFloatArray>("Tangents", 4, numPts);
    outDPdu = NewLargeArray<vtkFloatArray>("dPdu", 3, numPts);
    outDPdv = NewLargeArray<vtkFloatArray>("dPdv", 3, numPts);
  }
  if (this->OutputHeight)
  {
    heights = NewLargeArray<vtkFloatArray>("Height", 1, numPts);
  }
  if (!outPointData || (recompute && !outNormals) ||
    (work.Frames && !(tangents && outDPdu && outDPdv)) || (this->OutputHeight && !heights))
  {
    vtkErrorMacro("Out of memory for the output of " << numPts << " points.");
    return 0;
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetData(outPointData);
  work.OutNormals = outNormals ? outNormals->GetPointer(0) : nullptr;
  work.OutTangents = tangents ? tangents->GetPointer(0) : nullptr;
  work.OutDPdu = outDPdu ? outDPdu->GetPointer(0) : nullptr;
  work.OutDPdv = outDPdv ? outDPdv->GetPointer(0) : nullptr;
  work.OutHeight = heights ? heights->GetPointer(0) : nullptr;

  // The work, in blocks between which progress is reported and abort is checked.
  const vtkIdType block = std::max<vtkIdType>(numPts / 10 + 1, 65536);
  for (vtkIdType begin = 0; begin < numPts; begin += block)
  {
    const vtkIdType end = std::min(numPts, begin + block);
    auto run = [&](auto* in, auto* out) {
      vtkSMPTools::For(
        begin, end, [&](vtkIdType first, vtkIdType last) { work.Run(in, out, first, last); });
    };
    if (inPoints->GetDataType() == VTK_FLOAT)
    {
      run(vtkFloatArray::SafeDownCast(inPoints->GetData())->GetPointer(0),
        vtkFloatArray::SafeDownCast(outPoints->GetData())->GetPointer(0));
    }
    else
    {
      run(vtkDoubleArray::SafeDownCast(inPoints->GetData())->GetPointer(0),
        vtkDoubleArray::SafeDownCast(outPoints->GetData())->GetPointer(0));
    }
    this->UpdateProgress(static_cast<double>(end) / numPts);
    if (this->GetAbortExecute())
    {
      return 1;
    }
  }
  if (work.NonFiniteCoordinates > 0)
  {
    vtkWarningMacro(<< work.NonFiniteCoordinates
                    << " point(s) have non-finite texture coordinates: their height is MidLevel ("
                    << this->MidLevel << ").");
  }
  if (work.NonFiniteHeights > 0)
  {
    vtkWarningMacro(<< work.NonFiniteHeights
                    << " point(s) have non-finite heights: they are "
                       "treated as MidLevel ("
                    << this->MidLevel << ").");
  }

  output->CopyStructure(input);
  output->SetPoints(outPoints);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->PassData(inPD);
  outPD->SetNormals(recompute ? outNormals.GetPointer() : normals.GetPointer());
  if (work.Frames)
  {
    for (vtkFloatArray* array :
      { tangents.GetPointer(), outDPdu.GetPointer(), outDPdv.GetPointer() })
    {
      outPD->RemoveArray(array->GetName());
      outPD->AddArray(array);
    }
  }
  if (heights)
  {
    outPD->RemoveArray("Height");
    outPD->AddArray(heights);
  }
  output->GetCellData()->PassData(input->GetCellData());
  return 1;
}

//------------------------------------------------------------------------------
void vtkWarpByHeightMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const interpolations[] = { "Nearest", "Linear", "Cubic" };
  static const char* const wraps[] = { "Repeat", "Clamp", "Mirror" };
  os << indent << "HeightSource: " << (this->HeightSource == TEXTURE ? "Texture" : "PointScalars")
     << "\n";
  os << indent << "HeightComponent: " << this->HeightComponent << "\n";
  os << indent << "ScaleFactor: " << this->ScaleFactor << "\n";
  os << indent << "MidLevel: " << this->MidLevel << "\n";
  os << indent << "Interpolation: " << interpolations[this->Interpolation] << "\n";
  os << indent << "Wrap: " << wraps[this->Wrap] << "\n";
  os << indent << "RecomputeNormals: " << (this->RecomputeNormals ? "On" : "Off") << "\n";
  os << indent << "OutputTangentFrames: " << (this->OutputTangentFrames ? "On" : "Off") << "\n";
  os << indent << "OutputHeight: " << (this->OutputHeight ? "On" : "Off") << "\n";
}
