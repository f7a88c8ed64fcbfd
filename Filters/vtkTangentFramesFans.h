// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to vtkTangentFrames: the frame per fan, and MikkTSpace<IdT>, which runs all the
 * stages. Each group's frame is the angle-weighted average of its triangles' tangents
 * projected onto the vertex's tangent plane; the corners whose frames differ at a point
 * become separate output points. Most fans take the fast path (AddSimpleFan and
 * FinishBatch: one group, batched over many vertices in vectorized loops), which must give
 * the same bits as the general path (FanFrames and WriteFan) that takes the rest.
 */
#ifndef vtkTangentFramesFans_h
#define vtkTangentFramesFans_h

#include "vtkTangentFramesClassify.h"
#include "vtkTangentFramesCommon.h"
#include "vtkTangentFramesGrouping.h"

#include "DetailMappingOutOfMemory.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingVectorized.h"

#include "vtkAlgorithm.h"
#include "vtkSMPThreadLocal.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace detailmapping
{
namespace tangentframes
{
// Where all tangents of a group lie within 84 degrees of the first one's (cos > 0.1), no
// two can be exactly opposite, so every corner's subgroup is the whole group.
constexpr float CompatibleCos = 0.1f;
// Its square, for the bitangents, which are compared without normalizing them. The literal
// 0.01f, not 0.1f * 0.1f (which rounds to another float).
constexpr float CompatibleCosSquared = 0.01f;

// Frames that differ at a point become separate output points ("classes").
struct PointClass
{
  glm::vec4 Frame;
  glm::vec3 Du;
  glm::vec3 Dv;
  float Weight;
};

struct ExtraPoint
{
  Index Point;
  Index Class;
  glm::vec4 Frame;
  glm::vec3 Du;
  glm::vec3 Dv;
};

struct SplitCorner
{
  vtkIdType Corner;
  Index Point;
  Index Class;
};

// Simple fans (see MikkTSpace::AddSimpleFan) of several vertices, finished together so
// that their arithmetic runs in vectorized loops over all their corners and the vertices'
// independent work overlaps.
// The largest fan that may be simple: nearly every vertex of a mesh has fewer corners (6
// on a regular one), and the fixed-size arrays stay small.
constexpr Index SimpleFanSize = 16;
struct FanBatch
{
  // Fans per batch: enough corners for long vector loops, few enough for the L1 cache.
  static constexpr Index Vertices = 16;
  static constexpr Index Corners = Vertices * SimpleFanSize;
  static constexpr Index Edges = Corners + Vertices; // each corner's next edge, then borders'
  Index Size = 0;                                    // vertices in the batch
  Index CornerCount = 0;
  // Per vertex.
  Index Vertex[Vertices];
  Index First[Vertices]; // its first corner in the batch
  Index Count[Vertices];
  bool OnePoint[Vertices]; // every corner is at the vertex's own point (no weld)
  float W[Vertices];       // the frame's w, before FlipHandedness
  glm::vec3 Normal[Vertices];
  float SX[Vertices]; // the angle-weighted sum of tangents, then the frame
  float SY[Vertices];
  float SZ[Vertices];
  // Per corner: its triangle and point, the edge before it, its tangent and bitangent, with
  // its vertex's normal; per edge: the edge, with the normal.
  Index Triangle[Corners];
  Index Point[Corners];
  Index Previous[Corners];
  float TX[Corners], TY[Corners], TZ[Corners];
  float BX[Corners], BY[Corners], BZ[Corners];
  float EX[Edges], EY[Edges], EZ[Edges];
  float NX[Edges], NY[Edges], NZ[Edges];
  float PX[Corners], PY[Corners], PZ[Corners]; // the edge before each corner
  float Angle[Corners];
  float WX[Corners], WY[Corners], WZ[Corners]; // the tangent times the angle, or zero
  // AddSimpleFan's table of a fan's previous vertices, by a hash of their ids: the vertex
  // (-1 where there is none, as between fans) and its slot.
  // 128 places: 8 times the largest simple fan, so that collisions are rare.
  static constexpr int MatchBits = 7;
  // 2^32 / golden ratio, Fibonacci hashing's multiplier: it spreads consecutive ids.
  static constexpr std::uint32_t FibonacciMultiplier = 2654435769u;
  static constexpr Index MatchSize = Index(1) << MatchBits;
  Index MatchVertex[MatchSize];
  Index MatchSlot[MatchSize];

  FanBatch() { std::fill(this->MatchVertex, this->MatchVertex + MatchSize, -1); }

  // Where vertex goes in the match table (Fibonacci hashing).
  static Index MatchPlace(Index vertex)
  {
    return static_cast<Index>(
      (static_cast<std::uint32_t>(vertex) * FibonacciMultiplier) >> (32 - MatchBits));
  }

  // Sets vector i of the set (x, y, z).
  static void Put(float* x, float* y, float* z, Index i, const glm::vec3& value)
  {
    x[i] = value.x;
    y[i] = value.y;
    z[i] = value.z;
  }
};

// One thread's work space for the fans it evaluates.
struct Scratch : FanScratch
{
  std::vector<float> X; // vectors projected onto the tangent plane (ProjectFan)
  std::vector<float> Y;
  std::vector<float> Z;
  std::vector<float> NX; // the normal, for each of them
  std::vector<float> NY;
  std::vector<float> NZ;
  FanBatch Batch;
  std::vector<Index> SubMembers;
  std::vector<std::vector<Index>> SubGroups;
  std::vector<glm::vec3> SubFrames;
  std::vector<PointClass> Classes;
  std::vector<Index> GroupStart;
  std::vector<Index> ByGroup;
  std::vector<Index> ByPoint;
  std::vector<ExtraPoint> Extras;
  std::vector<SplitCorner> Splits;
  vtkIdType SimpleFans = 0; // fans the fast path finished
};

//------------------------------------------------------------------------------
// MikkTSpace on the triangles of connectivity type IdT: weld, classify, build the fans,
// group their corners, then the frame per fan.
template <typename IdT>
class MikkTSpace : public FanGrouping<IdT>
{
public:
  // Inputs (Mesh, Connectivity and Filter too).
  bool Split = true;
  bool Derivatives = false;
  float Handedness = 1.0f;
  // Off: every fan takes the general path, which the fast one must equal (for the tests).
  bool SimpleFans = true;
  // Output: how many fans the fast path finished (for the tests).
  vtkIdType SimpleFanCount = 0;

  // Outputs: one frame (its xyz part too, and derivatives) per input point, and the points
  // to add.
  float* Tangents = nullptr;
  float* VTKTangents = nullptr;
  float* Du = nullptr;
  float* Dv = nullptr;
  std::vector<ExtraPoint> Extras;
  std::vector<SplitCorner> Splits;

  // False when the filter was aborted or memory ran out (reported). Each stage is an event
  // of vtkTimerLog ("vtkTangentFrames: weld", "... classify", "... fans", "... group",
  // "... evaluate"), recorded while an application has its logging on (ParaView's Timer Log
  // shows them; BenchTangentFrames reads them).
  bool Execute()
  {
    if (!Stage("vtkTangentFrames: weld", [this] { return this->Weld(); }) ||
      !Stage("vtkTangentFrames: classify", [this] { return this->ClassifyTriangles(); }))
    {
      return this->OutOfMemory();
    }
    if (this->Filter->GetAbortExecute())
    {
      return false;
    }
    this->Filter->UpdateProgress(0.3);
    if (!Stage("vtkTangentFrames: fans", [this] { return this->BuildFans(); }))
    {
      return this->OutOfMemory();
    }
    if (!Stage("vtkTangentFrames: group", [this] { return this->Group(); }))
    {
      return false;
    }
    this->Filter->UpdateProgress(0.5);
    if (this->Filter->GetAbortExecute())
    {
      return false;
    }
    Stage("vtkTangentFrames: evaluate",
      [this]
      {
        this->EvaluateFans();
        return true;
      });
    this->Filter->UpdateProgress(0.8);
    return !this->Filter->GetAbortExecute();
  }

private:
  vtkSMPThreadLocal<Scratch> Scratches;

  // Runs `stage` as the vtkTimerLog event `name` and returns its result (an exception from
  // the stage leaves the event without its end).
  template <typename StageT>
  static bool Stage(const char* name, StageT&& stage)
  {
    vtkTimerLog::MarkStartEvent(name);
    const bool done = stage();
    vtkTimerLog::MarkEndEvent(name);
    return done;
  }

  bool OutOfMemory() const
  {
    vtkErrorWithObjectMacro(this->Filter,
      "Out of memory for the tangent frames of " << this->Mesh.NumberOfTriangles
                                                 << " triangles. The output is empty.");
    return false;
  }

  // The frame of each corner of the fan of welded vertex v.
  void FanFrames(Index v, Scratch& s) const
  {
    const Index groups = this->GroupFan(v, s);
    const Index count = static_cast<Index>(s.Slots.size());

    const glm::vec3 n = this->Mesh.Normals->Vec3(v);
    this->ProjectFan(v, n, s);
    for (Slot& slot : s.Slots)
    {
      slot.Frame = glm::vec4(1, 0, 0, -1); // the reference's frame for corners no group reaches
      if (slot.Flags & (Degenerate | GroupWithAny))
      {
        continue;
      }
      // The previous edge is the next edge of the triangle across it, when there is one.
      const Index previous = slot.Right >= 0 ? 2 * count + slot.Right : slot.PreviousEdge;
      const glm::vec3 e1(s.X[previous], s.Y[previous], s.Z[previous]);
      const Index next = 2 * count + static_cast<Index>(&slot - s.Slots.data());
      const glm::vec3 e2(s.X[next], s.Y[next], s.Z[next]);
      slot.Angle = Acos(std::clamp(Dot(e1, e2), -1.0f, 1.0f));
    }

    // The members of each group, in fan order (a counting sort by group).
    s.GroupStart.assign(groups + 1, 0);
    for (const Slot& slot : s.Slots)
    {
      if (slot.Group >= 0)
      {
        ++s.GroupStart[slot.Group + 1];
      }
    }
    for (Index g = 0; g < groups; ++g)
    {
      s.GroupStart[g + 1] += s.GroupStart[g];
    }
    s.ByGroup.resize(s.GroupStart[groups]);
    for (Index k = 0; k < count; ++k)
    {
      if (s.Slots[k].Group >= 0)
      {
        s.ByGroup[s.GroupStart[s.Slots[k].Group]++] = k;
      }
    }
    for (Index g = groups; g > 0; --g)
    {
      s.GroupStart[g] = s.GroupStart[g - 1];
    }
    s.GroupStart[0] = 0;
    for (Index g = 0; g < groups; ++g)
    {
      const Index* first = s.ByGroup.data() + s.GroupStart[g];
      const Index* last = s.ByGroup.data() + s.GroupStart[g + 1];
      if (first == last)
      {
        continue;
      }
      const float w = (s.Slots[*first].Flags & OrientPreserving) ? 1.0f : -1.0f;
      if (AllCompatible(s, first, last))
      {
        const glm::vec3 os = Average(s, first, last);
        for (const Index* k = first; k != last; ++k)
        {
          s.Slots[*k].Frame = glm::vec4(os, w);
        }
        continue;
      }
      // Some tangents in the group point exactly opposite ways: each corner averages over
      // the members compatible with it (its "subgroup"), as the reference does.
      s.SubGroups.clear();
      s.SubFrames.clear();
      for (const Index* a = first; a != last; ++a)
      {
        const Slot& sa = s.Slots[*a];
        s.SubMembers.clear();
        for (const Index* b = first; b != last; ++b)
        {
          const Slot& sb = s.Slots[*b];
          if (((sa.Flags | sb.Flags) & GroupWithAny) || *a == *b ||
            (Dot(sa.Os, sb.Os) > ThresholdCos && Dot(sa.Ot, sb.Ot) > ThresholdCos))
          {
            s.SubMembers.push_back(*b);
          }
        }
        auto found = std::find(s.SubGroups.begin(), s.SubGroups.end(), s.SubMembers);
        if (found == s.SubGroups.end())
        {
          s.SubGroups.push_back(s.SubMembers);
          s.SubFrames.push_back(
            Average(s, s.SubMembers.data(), s.SubMembers.data() + s.SubMembers.size()));
          found = s.SubGroups.end() - 1;
        }
        s.Slots[*a].Frame = glm::vec4(s.SubFrames[found - s.SubGroups.begin()], w);
      }
    }

    // Degenerate triangles take the frame of the vertex's first corner in a good triangle.
    const Slot* firstGood = nullptr;
    for (const Slot& slot : s.Slots)
    {
      if (!(slot.Flags & Degenerate))
      {
        firstGood = &slot;
        break;
      }
    }
    for (Slot& slot : s.Slots)
    {
      if ((slot.Flags & Degenerate) && firstGood)
      {
        slot.Frame = firstGood->Frame;
      }
      if (!Finite(glm::vec3(slot.Frame)))
      {
        slot.Frame = glm::vec4(AnyTangent(n), slot.Frame.w);
      }
    }
  }

  // Projects the fan's vectors onto the tangent plane of normal n and normalizes them, all
  // in one loop that the compiler vectorizes: for slot k, its triangle's tangent (at k in
  // X, Y, Z), bitangent (count + k) and edge after the corner (2 count + k), then the edges
  // before the corners where no triangle shares them (slot.PreviousEdge). The slots'
  // tangents and bitangents are set from them.
  void ProjectFan(Index v, const glm::vec3& n, Scratch& s) const
  {
    const Index count = static_cast<Index>(s.Slots.size());
    Index size = 3 * count;
    for (const Slot& slot : s.Slots)
    {
      size += slot.Right < 0 && !(slot.Flags & (Degenerate | GroupWithAny));
    }
    s.X.resize(size);
    s.Y.resize(size);
    s.Z.resize(size);
    const glm::vec3 center = this->Mesh.Points->Vec3(v);
    auto put = [&s](Index i, const glm::vec3& value)
    {
      s.X[i] = value.x;
      s.Y[i] = value.y;
      s.Z[i] = value.z;
    };
    Index extra = 3 * count;
    for (Index k = 0; k < count; ++k)
    {
      Slot& slot = s.Slots[k];
      const bool good = !(slot.Flags & (Degenerate | GroupWithAny));
      put(k, good ? this->Frames[slot.Triangle].Os : glm::vec3(0.0f));
      put(count + k, good ? this->Frames[slot.Triangle].Ot : glm::vec3(0.0f));
      const vtkIdType base = 3 * static_cast<vtkIdType>(slot.Triangle);
      put(2 * count + k,
        (slot.Flags & Degenerate)
          ? glm::vec3(0.0f)
          : this->Mesh.Points->Vec3(this->PointOf(base + (slot.Corner + 1) % 3)) - center);
      if (good && slot.Right < 0)
      {
        slot.PreviousEdge = extra;
        put(extra++, this->Mesh.Points->Vec3(this->PointOf(base + (slot.Corner + 2) % 3)) - center);
      }
    }
    s.NX.assign(size, n.x);
    s.NY.assign(size, n.y);
    s.NZ.assign(size, n.z);
    float* x = s.X.data();
    float* y = s.Y.data();
    float* z = s.Z.data();
    ProjectOntoPlane(s.NX.data(), s.NY.data(), s.NZ.data(), x, y, z, size);
    for (Index k = 0; k < count; ++k)
    {
      s.Slots[k].Os = glm::vec3(x[k], y[k], z[k]);
      s.Slots[k].Ot = glm::vec3(x[count + k], y[count + k], z[count + k]);
    }
  }

  // Projects the vectors (x[i], y[i], z[i]) onto the planes of normals (nx[i], ny[i], nz[i])
  // and normalizes them (MikkTSpace's ProjectNormalized, without branches, in a loop the
  // compiler vectorizes).
  DETAILMAPPING_VECTORIZED_INLINE static void ProjectOntoPlane(
    const float* nx, const float* ny, const float* nz, float* x, float* y, float* z, Index size)
  {
    for (Index i = 0; i < size; ++i)
    {
      const float d = nx[i] * x[i] + ny[i] * y[i] + nz[i] * z[i];
      const float px = x[i] - d * nx[i];
      const float py = y[i] - d * ny[i];
      const float pz = z[i] - d * nz[i];
      const bool notZero = NotZero(px) | NotZero(py) | NotZero(pz);
      const float scale = 1.0f / std::sqrt(px * px + py * py + pz * pz);
      x[i] = notZero ? px * scale : px;
      y[i] = notZero ? py * scale : py;
      z[i] = notZero ? pz * scale : pz;
    }
  }

  // True when no two tangents (nor bitangents) of the group's textured members can be
  // exactly opposite: all lie within 85 degrees of the first one's. Then every corner's
  // subgroup is the whole group.
  static bool AllCompatible(const Scratch& s, const Index* first, const Index* last)
  {
    const Slot* reference = nullptr;
    for (const Index* k = first; k != last; ++k)
    {
      const Slot& slot = s.Slots[*k];
      if (slot.Flags & GroupWithAny)
      {
        continue;
      }
      if (!reference)
      {
        reference = &slot;
      }
      if (!(Dot(slot.Os, reference->Os) > CompatibleCos &&
            Dot(slot.Ot, reference->Ot) > CompatibleCos))
      {
        return false;
      }
    }
    return true;
  }

  // The angle-weighted average tangent of the members [first, last). A non-finite
  // contribution (from NaN or Inf in the input, where the reference would give NaN) is
  // left out.
  static glm::vec3 Average(const Scratch& s, const Index* first, const Index* last)
  {
    glm::vec3 os(0.0f);
    for (const Index* k = first; k != last; ++k)
    {
      const Slot& slot = s.Slots[*k];
      if (!(slot.Flags & GroupWithAny) && std::isfinite(slot.Angle) && Finite(slot.Os))
      {
        os = os + slot.Angle * slot.Os;
      }
    }
    return SafeNormalize(os);
  }

  // Splits the fan's corners by point and by frame, and writes the points' outputs.
  void WriteFan(Scratch& s) const
  {
    // The fan's slots by point (welded points share a fan), in fan order within a point.
    const Index count = static_cast<Index>(s.Slots.size());
    s.ByPoint.resize(count);
    bool onePoint = true;
    for (Index k = 0; k < count; ++k)
    {
      s.ByPoint[k] = k;
      onePoint = onePoint && s.Slots[k].Point == s.Slots[0].Point;
    }
    if (!onePoint)
    {
      std::sort(s.ByPoint.begin(), s.ByPoint.end(),
        [&s](Index a, Index b) {
          return s.Slots[a].Point < s.Slots[b].Point ||
            (s.Slots[a].Point == s.Slots[b].Point && a < b);
        });
    }
    for (Index first = 0, last = 0; first < count; first = last)
    {
      const Index p = s.Slots[s.ByPoint[first]].Point;
      while (last < count && s.Slots[s.ByPoint[last]].Point == p)
      {
        ++last;
      }
      s.Classes.clear();
      for (Index r = first; r < last; ++r)
      {
        const Slot& slot = s.Slots[s.ByPoint[r]];
        Index c = 0;
        while (
          c < static_cast<Index>(s.Classes.size()) && !SameFrame(s.Classes[c].Frame, slot.Frame))
        {
          ++c;
        }
        if (c == static_cast<Index>(s.Classes.size()))
        {
          s.Classes.push_back({ slot.Frame, glm::vec3(0.0f), glm::vec3(0.0f), 0.0f });
        }
        if (c > 0 && this->Split)
        {
          s.Splits.push_back({ 3 * static_cast<vtkIdType>(slot.Triangle) + slot.Corner, p, c });
        }
        if (this->Derivatives && !(slot.Flags & (Degenerate | GroupWithAny)))
        {
          this->AddDerivatives(slot.Triangle, slot.Angle, s.Classes[c]);
        }
      }
      for (Index c = 0; c < static_cast<Index>(s.Classes.size()) && (c == 0 || this->Split); ++c)
      {
        PointClass& pc = s.Classes[c];
        this->Finish(pc);
        if (c == 0)
        {
          this->WritePoint(p, pc);
        }
        else
        {
          s.Extras.push_back({ p, c, pc.Frame, pc.Du, pc.Dv });
        }
      }
    }
  }

  void AddDerivatives(Index triangle, float angle, PointClass& pc) const
  {
    const IdT* c = this->Connectivity + 3 * static_cast<vtkIdType>(triangle);
    glm::vec3 du, dv;
    if (detailmapping::TriangleDerivatives(this->Mesh.Points->Vec3(c[0]),
          this->Mesh.Points->Vec3(c[1]), this->Mesh.Points->Vec3(c[2]),
          this->Mesh.TCoords->Vec2(c[0]), this->Mesh.TCoords->Vec2(c[1]),
          this->Mesh.TCoords->Vec2(c[2]), du, dv) &&
      Finite(du) && Finite(dv) && std::isfinite(angle))
    {
      pc.Du += angle * du;
      pc.Dv += angle * dv;
      pc.Weight += angle;
    }
  }

  // A point class's final values: handedness applied, derivatives averaged. Derivatives
  // that overflow float on the way (finite coordinates near float's range) are zero, as an
  // unused point's are. The frame is stored whole, w included: WritePoint reads it whole
  // next, and a read the processor cannot forward from one store waits for the stores.
  void Finish(PointClass& pc) const
  {
    pc.Frame = glm::vec4(glm::vec3(pc.Frame), pc.Frame.w * this->Handedness);
    if (!this->Derivatives)
    {
      return; // none summed, none written
    }
    if (pc.Weight > 0)
    {
      pc.Du /= pc.Weight;
      pc.Dv /= pc.Weight;
    }
    if (!Finite(pc.Du) || !Finite(pc.Dv))
    {
      pc.Du = glm::vec3(0.0f);
      pc.Dv = glm::vec3(0.0f);
    }
  }

  // The output of a point no triangle uses.
  void WriteUnused(Index p) const
  {
    PointClass pc = { glm::vec4(0, 0, 0, 1), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f };
    this->Finish(pc);
    this->WritePoint(p, pc);
  }

  void WritePoint(Index p, const PointClass& pc) const
  {
    std::memcpy(this->Tangents + 4 * static_cast<vtkIdType>(p), &pc.Frame[0], 4 * sizeof(float));
    if (this->VTKTangents)
    {
      std::memcpy(
        this->VTKTangents + 3 * static_cast<vtkIdType>(p), &pc.Frame[0], 3 * sizeof(float));
    }
    if (this->Derivatives)
    {
      std::memcpy(this->Du + 3 * static_cast<vtkIdType>(p), &pc.Du[0], 3 * sizeof(float));
      std::memcpy(this->Dv + 3 * static_cast<vtkIdType>(p), &pc.Dv[0], 3 * sizeof(float));
    }
  }

  // The common case: the fan of welded vertex v is simple when all its corners belong to
  // triangles of one handedness that have an area and a texture mapping, joined across
  // their edges into one manifold fan (a cycle or a single chain), and no two tangents are
  // nearly opposite. Then the fan is one group and each of its points (v itself, or the
  // points welded into v, as in unindexed triangles) one point class, and the frame is the
  // angle-weighted average of its corners' tangents, as FanFrames would find.
  // Adds the fan to the batch if it may be simple (FinishBatch checks the tangents); returns
  // false, having added nothing, otherwise.
  bool AddSimpleFan(Index v, FanBatch& batch) const
  {
    const Index begin = this->FanOffsets[v];
    const Index count = this->FanOffsets[v + 1] - begin;
    if (count > SimpleFanSize)
    {
      return false;
    }
    Index triangles[SimpleFanSize];
    Index points[SimpleFanSize];
    Index nextPoint[SimpleFanSize];
    Index prevPoint[SimpleFanSize];
    Index nextVertex[SimpleFanSize];
    Index prevVertex[SimpleFanSize];
    std::uint8_t orientation = 0;
    bool onePoint = true;
    for (Index k = 0; k < count; ++k)
    {
      Index t;
      int corner;
      this->TriangleCorner(this->FanCorners[begin + k], t, corner);
      const IdT* ids = this->Connectivity + 3 * static_cast<vtkIdType>(t);
      const std::uint8_t flags = this->Flags[t];
      if ((flags & (Degenerate | GroupWithAny)) ||
        (k > 0 && (flags & OrientPreserving) != orientation))
      {
        return false;
      }
      orientation = flags & OrientPreserving;
      triangles[k] = t;
      points[k] = static_cast<Index>(ids[corner]);
      onePoint = onePoint && points[k] == v;
      nextPoint[k] = static_cast<Index>(ids[corner == 2 ? 0 : corner + 1]);
      prevPoint[k] = static_cast<Index>(ids[corner == 0 ? 2 : corner - 1]);
      nextVertex[k] = this->Representative(nextPoint[k]);
      prevVertex[k] = this->Representative(prevPoint[k]);
    }

    // The slots across each corner's edges: left[k] across (v, next), right[k] across
    // (prev, v), -1 where none is. The fan is not simple where several are. Each corner's
    // next vertex is looked up in a table of the previous vertices; where two of these share
    // a place (the same vertex twice, or a collision of their hashes), every pair is compared
    // instead, over whole vectors of 4 with the ends padded with ids that match nothing.
    Index left[SimpleFanSize];
    Index several = 0;
    bool collided = false;
    for (Index b = 0; b < count; ++b)
    {
      const Index place = FanBatch::MatchPlace(prevVertex[b]);
      collided |= batch.MatchVertex[place] >= 0;
      batch.MatchVertex[place] = prevVertex[b];
      batch.MatchSlot[place] = b;
    }
    for (Index k = 0; k < count; ++k)
    {
      const Index place = FanBatch::MatchPlace(nextVertex[k]);
      left[k] = batch.MatchVertex[place] == nextVertex[k] ? batch.MatchSlot[place] : -1;
    }
    for (Index b = 0; b < count; ++b)
    {
      batch.MatchVertex[FanBatch::MatchPlace(prevVertex[b])] = -1;
    }
    if (collided)
    {
      const Index padded = (count + 3) & ~3;
      std::fill(prevVertex + count, prevVertex + padded, -1);
      for (Index k = 0; k < count; ++k)
      {
        Index matches = 0;
        Index at = 0;
        for (Index b = 0; b < padded; ++b)
        {
          const Index hit = prevVertex[b] == nextVertex[k];
          matches += hit;
          at += hit * b;
        }
        left[k] = matches == 1 ? at : -1;
        several += matches > 1;
      }
    }
    // right[b] at b + 1; borders (left -1) at 0. Filled whole: a fixed-length fill is cheaper.
    Index rightOf[SimpleFanSize + 1];
    std::fill(rightOf, rightOf + SimpleFanSize + 1, -1);
    for (Index k = 0; k < count; ++k)
    {
      Index& r = rightOf[left[k] + 1];
      several += left[k] >= 0 && r >= 0;
      r = k;
    }
    const Index* right = rightOf + 1;
    if (several)
    {
      return false;
    }
    // With one slot at most across each edge, left and right are one-to-one, so their walks
    // from slot 0 end back there (a cycle) or at a border. The fan is one group when they
    // reach all of it; each corner's edges are then nowhere else in the fan, so the reference
    // pairs its triangles the same way.
    Index reached = 1;
    Index walk = left[0];
    for (; walk > 0; walk = left[walk])
    {
      ++reached;
    }
    Index start = 0; // the chain's first slot (whose edge (prev, v) is a border), if any
    for (; walk < 0 && right[start] >= 0; start = right[start])
    {
      ++reached;
    }
    if (reached != count)
    {
      return false;
    }

    // The corners' tangents, bitangents and edges after them, the edge before the chain's
    // start (zero for a cycle), and the normal for each.
    const Index first = batch.CornerCount;
    const Index border = FanBatch::Corners + batch.Size;
    const glm::vec3 center = this->Mesh.Points->Vec3(v);
    const glm::vec3 n = this->Mesh.Normals->Vec3(v);
    for (Index k = 0; k < count; ++k)
    {
      const Index i = first + k;
      const Directions& frame = this->Frames[triangles[k]];
      const glm::vec3 edge = this->Mesh.Points->Vec3(nextPoint[k]) - center;
      batch.Triangle[i] = triangles[k];
      batch.Point[i] = points[k];
      batch.Previous[i] = right[k] >= 0 ? first + right[k] : border;
      FanBatch::Put(batch.TX, batch.TY, batch.TZ, i, frame.Os);
      FanBatch::Put(batch.BX, batch.BY, batch.BZ, i, frame.Ot);
      FanBatch::Put(batch.EX, batch.EY, batch.EZ, i, edge);
      FanBatch::Put(batch.NX, batch.NY, batch.NZ, i, n);
    }
    FanBatch::Put(batch.EX, batch.EY, batch.EZ, border,
      right[start] < 0 ? this->Mesh.Points->Vec3(prevPoint[start]) - center : glm::vec3(0.0f));
    FanBatch::Put(batch.NX, batch.NY, batch.NZ, border, n);
    batch.Vertex[batch.Size] = v;
    batch.First[batch.Size] = first;
    batch.Count[batch.Size] = count;
    batch.OnePoint[batch.Size] = onePoint;
    batch.W[batch.Size] = orientation ? 1.0f : -1.0f;
    batch.Normal[batch.Size] = n;
    ++batch.Size;
    batch.CornerCount += count;
    return true;
  }

  // Computes and writes the frames of the batch's fans, and empties it. Fans whose
  // tangents turn out nearly opposite go to FanFrames.
  DETAILMAPPING_VECTORIZED void FinishBatch(FanBatch& b, Scratch& s) const
  {
    const Index corners = b.CornerCount;
    // Tangents and edges projected onto the tangent planes, bitangents too but not
    // normalized.
    ProjectOntoPlane(b.NX, b.NY, b.NZ, b.TX, b.TY, b.TZ, corners);
    ProjectOntoPlane(b.NX, b.NY, b.NZ, b.EX, b.EY, b.EZ, corners);
    ProjectOntoPlane(b.NX + FanBatch::Corners, b.NY + FanBatch::Corners, b.NZ + FanBatch::Corners,
      b.EX + FanBatch::Corners, b.EY + FanBatch::Corners, b.EZ + FanBatch::Corners, b.Size);
    for (Index i = 0; i < corners; ++i)
    {
      const float d = b.NX[i] * b.BX[i] + b.NY[i] * b.BY[i] + b.NZ[i] * b.BZ[i];
      b.BX[i] -= d * b.NX[i];
      b.BY[i] -= d * b.NY[i];
      b.BZ[i] -= d * b.NZ[i];
    }
    // The corners' angles, between the edges before and after them.
    for (Index i = 0; i < corners; ++i)
    {
      b.PX[i] = b.EX[b.Previous[i]];
      b.PY[i] = b.EY[b.Previous[i]];
      b.PZ[i] = b.EZ[b.Previous[i]];
    }
    for (Index i = 0; i < corners; ++i)
    {
      const float d = b.PX[i] * b.EX[i] + b.PY[i] * b.EY[i] + b.PZ[i] * b.EZ[i];
      b.Angle[i] = Acos(std::min(std::max(d, -1.0f), 1.0f));
    }
    // The corners' angle-weighted tangents, zero for those the sums leave out (where the
    // angle or the tangent is not finite). A sum starts at +0 and so is never -0: adding +0
    // to it leaves it as it is.
    for (Index i = 0; i < corners; ++i)
    {
      const float a = b.Angle[i];
      const bool finite =
        std::isfinite(a) & std::isfinite(b.TX[i]) & std::isfinite(b.TY[i]) & std::isfinite(b.TZ[i]);
      b.WX[i] = finite ? a * b.TX[i] : 0.0f;
      b.WY[i] = finite ? a * b.TY[i] : 0.0f;
      b.WZ[i] = finite ? a * b.TZ[i] : 0.0f;
    }

    // Per fan: no two tangents (nor bitangents) nearly opposite, all within 84 degrees of
    // the first (cos > 0.1, for the bitangents without normalizing them); then the
    // angle-weighted sum of the tangents (derivatives too).
    std::uint32_t simple = 0;
    PointClass classes[FanBatch::Vertices];
    for (Index f = 0; f < b.Size; ++f)
    {
      const Index first = b.First[f];
      const Index last = first + b.Count[f];
      const float bb0 =
        b.BX[first] * b.BX[first] + b.BY[first] * b.BY[first] + b.BZ[first] * b.BZ[first];
      Index incompatible = 0;
      for (Index i = first; i < last; ++i)
      {
        const float dots = b.TX[i] * b.TX[first] + b.TY[i] * b.TY[first] + b.TZ[i] * b.TZ[first];
        const float dotb = b.BX[i] * b.BX[first] + b.BY[i] * b.BY[first] + b.BZ[i] * b.BZ[first];
        const float bb = b.BX[i] * b.BX[i] + b.BY[i] * b.BY[i] + b.BZ[i] * b.BZ[i];
        incompatible +=
          !(dots > CompatibleCos && dotb > 0 && dotb * dotb > CompatibleCosSquared * bb * bb0);
      }
      simple |= std::uint32_t(incompatible == 0) << f;
      float x = 0.0f;
      float y = 0.0f;
      float z = 0.0f;
      for (Index i = first; i < last; ++i)
      {
        x += b.WX[i];
        y += b.WY[i];
        z += b.WZ[i];
      }
      b.SX[f] = x;
      b.SY[f] = y;
      b.SZ[f] = z;
      PointClass& pc = classes[f];
      pc = { glm::vec4(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f };
      if (this->Derivatives && b.OnePoint[f])
      {
        for (Index i = first; i < last; ++i)
        {
          this->AddDerivatives(b.Triangle[i], b.Angle[i], pc);
        }
      }
    }
    // The frames: the sums normalized (SafeNormalize, without branches).
    for (Index f = 0; f < b.Size; ++f)
    {
      const float x = b.SX[f];
      const float y = b.SY[f];
      const float z = b.SZ[f];
      const bool notZero = NotZero(x) | NotZero(y) | NotZero(z);
      const float scale = 1.0f / std::sqrt(x * x + y * y + z * z);
      b.SX[f] = notZero ? x * scale : x;
      b.SY[f] = notZero ? y * scale : y;
      b.SZ[f] = notZero ? z * scale : z;
    }
    for (Index f = 0; f < b.Size; ++f)
    {
      if (!(simple & (std::uint32_t(1) << f)))
      {
        this->FanFrames(b.Vertex[f], s);
        this->WriteFan(s);
        continue;
      }
      ++s.SimpleFans;
      PointClass& pc = classes[f];
      const glm::vec3 frame(b.SX[f], b.SY[f], b.SZ[f]);
      pc.Frame = glm::vec4(Finite(frame) ? frame : AnyTangent(b.Normal[f]), b.W[f]);
      if (b.OnePoint[f])
      {
        this->Finish(pc);
        this->WritePoint(b.Vertex[f], pc);
      }
      else
      {
        this->WriteWeldedFan(b, f, pc);
      }
    }
    b.Size = 0;
    b.CornerCount = 0;
  }

  // Writes the frame `pc` (derivatives not yet added) of the batch's fan f to each of the
  // fan's points, with each point's derivatives from its own corners in fan order, as
  // WriteFan does.
  void WriteWeldedFan(const FanBatch& b, Index f, const PointClass& pc) const
  {
    const Index first = b.First[f];
    const Index last = first + b.Count[f];
    if (!this->Derivatives)
    {
      // Every point gets the same values: written once per corner, as it is cheaper than
      // finding each point's first corner.
      PointClass same = pc;
      this->Finish(same);
      for (Index i = first; i < last; ++i)
      {
        this->WritePoint(b.Point[i], same);
      }
      return;
    }
    for (Index i = first; i < last; ++i)
    {
      const Index p = b.Point[i];
      if (std::find(b.Point + first, b.Point + i, p) != b.Point + i)
      {
        continue; // written with its first corner
      }
      PointClass mine = pc;
      for (Index j = i; j < last && this->Derivatives; ++j)
      {
        if (b.Point[j] == p)
        {
          this->AddDerivatives(b.Triangle[j], b.Angle[j], mine);
        }
      }
      this->Finish(mine);
      this->WritePoint(p, mine);
    }
  }

  void EvaluateFans()
  {
    detailmapping::For(0, this->Mesh.NumberOfPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        Scratch& s = this->Scratches.Local();
        for (vtkIdType v = begin; v < end; ++v)
        {
          // The fans write the points their corners are at. A point welded to another has
          // no fan of its own, even when a triangle uses it (its class's fan writes it); and
          // a point no triangle uses may still represent a class that has a fan (a copy of a
          // used point that the weld took first).
          if (!this->IsUsed(static_cast<Index>(v)))
          {
            this->WriteUnused(static_cast<Index>(v));
          }
          if (this->FanOffsets[v] == this->FanOffsets[v + 1])
          {
            continue;
          }
          if (!this->SimpleFans || !this->AddSimpleFan(static_cast<Index>(v), s.Batch))
          {
            this->FanFrames(static_cast<Index>(v), s);
            this->WriteFan(s);
          }
          else if (s.Batch.Size == FanBatch::Vertices)
          {
            this->FinishBatch(s.Batch, s);
          }
        }
        this->FinishBatch(s.Batch, s);
      });
    for (Scratch& s : this->Scratches)
    {
      this->SimpleFanCount += s.SimpleFans;
      this->Extras.insert(this->Extras.end(), s.Extras.begin(), s.Extras.end());
      this->Splits.insert(this->Splits.end(), s.Splits.begin(), s.Splits.end());
    }
    std::sort(this->Extras.begin(), this->Extras.end(),
      [](const ExtraPoint& a, const ExtraPoint& b)
      { return a.Point < b.Point || (a.Point == b.Point && a.Class < b.Class); });
  }
};
}
}

#endif
