// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to vtkTangentFrames: the grouping. The corners of each vertex fan are paired
 * across shared edges and grouped where the handedness agrees, as MikkTSpace does.
 */
#ifndef vtkTangentFramesGrouping_h
#define vtkTangentFramesGrouping_h

#include "vtkTangentFramesClassify.h"
#include "vtkTangentFramesCommon.h"

#include "vtkAlgorithm.h"

#include <algorithm>
#include <vector>

namespace detailmapping
{
namespace tangentframes
{
// Corner data of one vertex fan (the corners of all triangles at one welded vertex).
struct Slot
{
  Index Triangle;
  Index Point; // the corner's point id
  Index Prev;  // welded vertex before the corner
  Index Next;  // welded vertex after the corner
  int Corner;  // 0, 1 or 2
  std::uint8_t Flags;
  Index Left;  // fan slot across the edge (corner, next), -1 if none
  Index Right; // fan slot across the edge (prev, corner)
  Index Group; // -1 while unassigned
  // Set by the frame stage (vtkTangentFramesFans.h).
  glm::vec3 Os; // triangle tangent and bitangent projected onto the vertex's tangent plane
  glm::vec3 Ot;
  Index PreviousEdge; // where ProjectFan puts edge (prev, corner) when Right is -1
  float Angle;        // corner angle in the tangent plane
  glm::vec4 Frame;
};

struct EdgeEntry
{
  Index Other;
  Index Slot;
  bool Out; // the fan's vertex comes first along the triangle's winding
};

// One thread's work space for the fan it groups.
struct FanScratch
{
  std::vector<Slot> Slots;
  std::vector<EdgeEntry> Edges;
  std::vector<Index> GroupIds;
};

// The grouping of the corners of each fan of a TriangleTable: Group() for the whole mesh
// (the work that must follow the reference's order), then GroupFan() for one fan.
template <typename IdT>
class FanGrouping : public TriangleTable<IdT>
{
public:
  vtkAlgorithm* Filter = nullptr; // asked whether to abort, when set

  // Groups the fans that hold GroupWithAny triangles (whose handedness depends on the
  // order), if any. False when the filter was aborted.
  bool Group() { return !this->AnyGroupWithAny || this->GroupInReferenceOrder(); }

  // Loads the fan of welded vertex v into s.Slots and groups its corners: slot k's Group
  // is its group, numbered 0, 1, ... in the order MikkTSpace makes them, or -1 for a
  // corner in no group (degenerate or GroupWithAny triangles no group reached). Returns
  // the number of groups.
  Index GroupFan(Index v, FanScratch& s) const
  {
    const bool given = this->AnyGroupWithAny && this->HasAny[v];
    this->LoadFan(v, s, given ? this->Assigned.data() + this->FanOffsets[v] : nullptr);
    const Index count = static_cast<Index>(s.Slots.size());
    Index groups = 0;
    if (given)
    {
      // Renumber the groups found in reference order 0, 1, ... within the fan.
      s.GroupIds.clear();
      for (Slot& slot : s.Slots)
      {
        slot.Flags = this->Flags[slot.Triangle]; // handedness decided while grouping
        if (slot.Group >= 0)
        {
          const Index global = slot.Group;
          const auto found = std::find(s.GroupIds.begin(), s.GroupIds.end(), global);
          slot.Group = static_cast<Index>(found - s.GroupIds.begin());
          if (found == s.GroupIds.end())
          {
            s.GroupIds.push_back(global);
          }
        }
      }
      groups = static_cast<Index>(s.GroupIds.size());
    }
    else
    {
      BuildAdjacency(s);
      for (Index k = 0; k < count; ++k)
      {
        if (!(s.Slots[k].Flags & (Degenerate | GroupWithAny)) && s.Slots[k].Group < 0)
        {
          Flood(s, k, groups++, nullptr, nullptr);
        }
      }
    }
    return groups;
  }

protected:
  // Fans of up to 32 corners are paired by comparing every two; larger ones sort their
  // edges first, which is faster from about there on.
  static constexpr Index PairwiseAdjacencyLimit = 32;
  // GroupInReferenceOrder asks whether to abort every 65536 triangles.
  static constexpr vtkIdType AbortCheckMask = 0xffff;

  std::vector<std::uint8_t> HasAny; // per vertex: its fan has a GroupWithAny triangle
  std::vector<Index> Assigned;      // per fan slot: group, for the HasAny fans

  // Loads the fan of welded vertex v; `groups` (optional) gives the slots' groups.
  void LoadFan(Index v, FanScratch& s, const Index* groups) const
  {
    const Index begin = this->FanOffsets[v];
    const Index end = this->FanOffsets[v + 1];
    s.Slots.resize(end - begin);
    for (Index k = begin; k < end; ++k)
    {
      const Index c = this->FanCorners[k];
      Slot& slot = s.Slots[k - begin];
      this->TriangleCorner(c, slot.Triangle, slot.Corner);
      const vtkIdType base = 3 * static_cast<vtkIdType>(slot.Triangle);
      slot.Point = this->PointOf(c);
      slot.Next = this->VertexOf(base + (slot.Corner + 1) % 3);
      slot.Prev = this->VertexOf(base + (slot.Corner + 2) % 3);
      slot.Flags = this->Flags[slot.Triangle];
      slot.Left = -1;
      slot.Right = -1;
      slot.Group = groups ? groups[k - begin] : -1;
    }
  }

  // Pairs the fan's triangles across the edges at its vertex as the reference does: for
  // each edge, in triangle order, with the first later unpaired triangle that runs along
  // it the other way.
  static void BuildAdjacency(FanScratch& s)
  {
    const Index count = static_cast<Index>(s.Slots.size());
    if (count <= PairwiseAdjacencyLimit)
    {
      // Edges around different vertices pair independently, so visiting the triangles in
      // order and pairing each free edge with the first later free opposite one is the same.
      for (Index a = 0; a < count; ++a)
      {
        Slot& sa = s.Slots[a];
        if (sa.Flags & Degenerate)
        {
          continue;
        }
        for (Index b = a + 1; b < count && (sa.Left < 0 || sa.Right < 0); ++b)
        {
          Slot& sb = s.Slots[b];
          if (sb.Flags & Degenerate)
          {
            continue;
          }
          if (sa.Left < 0 && sb.Right < 0 && sb.Prev == sa.Next)
          {
            sa.Left = b;
            sb.Right = a;
          }
          if (sa.Right < 0 && sb.Left < 0 && sb.Next == sa.Prev)
          {
            sa.Right = b;
            sb.Left = a;
          }
        }
      }
      return;
    }
    s.Edges.clear();
    for (Index k = 0; k < static_cast<Index>(s.Slots.size()); ++k)
    {
      if (!(s.Slots[k].Flags & Degenerate))
      {
        s.Edges.push_back({ s.Slots[k].Next, k, true });
        s.Edges.push_back({ s.Slots[k].Prev, k, false });
      }
    }
    std::sort(s.Edges.begin(), s.Edges.end(),
      [](const EdgeEntry& a, const EdgeEntry& b)
      { return a.Other < b.Other || (a.Other == b.Other && a.Slot < b.Slot); });
    auto free = [&s](const EdgeEntry& e)
    { return (e.Out ? s.Slots[e.Slot].Left : s.Slots[e.Slot].Right) < 0; };
    const size_t n = s.Edges.size();
    for (size_t a = 0; a < n; ++a)
    {
      const EdgeEntry& ea = s.Edges[a];
      if (!free(ea))
      {
        continue;
      }
      for (size_t b = a + 1; b < n && s.Edges[b].Other == ea.Other; ++b)
      {
        const EdgeEntry& eb = s.Edges[b];
        if (eb.Out != ea.Out && free(eb))
        {
          (ea.Out ? s.Slots[ea.Slot].Left : s.Slots[ea.Slot].Right) = eb.Slot;
          (eb.Out ? s.Slots[eb.Slot].Left : s.Slots[eb.Slot].Right) = ea.Slot;
          break;
        }
      }
    }
  }

  // Grows group `group` from slot `start` through neighbours of the same handedness, as
  // the reference's depth-first search does. Each slot has at most one neighbour on either
  // side, so the group is the run of them on either side of `start`. `flags` and `touched`
  // are the global triangle state when the fan may hold GroupWithAny triangles (whose
  // handedness the first group to reach them decides), null otherwise.
  static void Flood(
    FanScratch& s, Index start, Index group, std::uint8_t* flags, std::uint8_t* touched)
  {
    auto claim = [&](Slot& slot)
    {
      slot.Group = group;
      if (touched)
      {
        touched[slot.Triangle] |= static_cast<std::uint8_t>(1 << slot.Corner);
      }
    };
    Slot& first = s.Slots[start];
    const bool orient = (flags ? flags[first.Triangle] : first.Flags) & OrientPreserving;
    auto joins = [&](Index k)
    {
      if (k < 0 || s.Slots[k].Group >= 0)
      {
        return false;
      }
      const Slot& slot = s.Slots[k];
      std::uint8_t f = slot.Flags;
      if (flags)
      {
        std::uint8_t& global = flags[slot.Triangle];
        if ((global & GroupWithAny) && touched[slot.Triangle] == 0)
        {
          global = static_cast<std::uint8_t>(
            (global & ~OrientPreserving) | (orient ? OrientPreserving : 0));
        }
        f = global;
      }
      return static_cast<bool>(f & OrientPreserving) == orient;
    };
    claim(first);
    for (Index k = first.Left; joins(k); k = s.Slots[k].Left)
    {
      claim(s.Slots[k]);
    }
    for (Index k = first.Right; joins(k); k = s.Slots[k].Right)
    {
      claim(s.Slots[k]);
    }
  }

  // Grouping when GroupWithAny triangles exist: their handedness depends on which group
  // reaches them first, so the fans that hold them are grouped one after the other in the
  // reference's order (triangle by triangle, corner by corner).
  bool GroupInReferenceOrder()
  {
    const vtkIdType triangles = this->Mesh.NumberOfTriangles;
    this->HasAny.assign(this->Mesh.NumberOfPoints, 0);
    for (vtkIdType t = 0; t < triangles; ++t)
    {
      if ((this->Flags[t] & GroupWithAny) && !(this->Flags[t] & Degenerate))
      {
        for (int i = 0; i < 3; ++i)
        {
          this->HasAny[this->VertexOf(3 * t + i)] = 1;
        }
      }
    }
    this->Assigned.assign(3 * triangles, -1);
    std::vector<std::uint8_t> touched(triangles, 0);
    FanScratch s;
    Index groups = 0;
    for (vtkIdType t = 0; t < triangles; ++t)
    {
      if ((t & AbortCheckMask) == 0 && this->Filter && this->Filter->GetAbortExecute())
      {
        return false;
      }
      if (this->Flags[t] & (Degenerate | GroupWithAny))
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        const Index v = this->VertexOf(3 * t + i);
        if (!this->HasAny[v])
        {
          continue;
        }
        const Index* begin = this->FanCorners.get() + this->FanOffsets[v];
        const Index* end = this->FanCorners.get() + this->FanOffsets[v + 1];
        const Index local = static_cast<Index>(std::lower_bound(begin, end, 3 * t + i) - begin);
        Index* groupsOfFan = this->Assigned.data() + this->FanOffsets[v];
        if (groupsOfFan[local] >= 0)
        {
          continue;
        }
        this->LoadFan(v, s, groupsOfFan);
        BuildAdjacency(s);
        Flood(s, local, groups++, this->Flags.get(), touched.data());
        for (size_t k = 0; k < s.Slots.size(); ++k)
        {
          groupsOfFan[k] = s.Slots[k].Group;
        }
      }
    }
    return true;
  }
};
}
}

#endif
