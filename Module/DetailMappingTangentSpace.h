// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Tangent-space math shared by Filters and Rendering's CPU side (GLM, header only).
//
// The conventions of the whole project: a tangent frame is MikkTSpace's (Mikkelsen 2008,
// "Simulation of Wrinkled Surfaces Revisited"), a 4-component tangent (xyz unit, w = +-1)
// with bitangent = w * cross(N, T); the unnormalized surface derivatives dP/du and dP/dv are
// what displacement and bump mapping (Blinn 1978, "Simulation of Wrinkled Surfaces")
// differentiate with.
#ifndef DetailMappingTangentSpace_h
#define DetailMappingTangentSpace_h

#include <glm/glm.hpp>

#include <cmath>

namespace detailmapping
{
/**
 * The unnormalized derivatives dP/du and dP/dv of the affine map from texture space to a
 * triangle (p0, p1, p2) with texture coordinates (t0, t1, t2). Returns false, leaving the
 * outputs untouched, when the triangle's UVs are collinear (zero UV area).
 * P is usually a glm::tvec3<T>; any glm vector of T works, e.g. a tvec4 holding the
 * position and a scalar differentiates both at once.
 */
template <typename V, typename T>
bool TriangleDerivatives(const V& p0, const V& p1, const V& p2, const glm::tvec2<T>& t0,
  const glm::tvec2<T>& t1, const glm::tvec2<T>& t2, V& dPdu, V& dPdv)
{
  const V d1 = p1 - p0;
  const V d2 = p2 - p0;
  const glm::tvec2<T> e1 = t1 - t0;
  const glm::tvec2<T> e2 = t2 - t0;
  const T det = e1.x * e2.y - e2.x * e1.y;
  if (!(std::abs(det) > T(0)) || !std::isfinite(det))
  {
    return false;
  }
  const T inv = T(1) / det;
  dPdu = (d1 * e2.y - d2 * e1.y) * inv;
  dPdv = (d2 * e1.x - d1 * e2.x) * inv;
  return true;
}

/**
 * The largest |n.x| of a unit vector n that AnyPerpendicular() still crosses with the x axis;
 * above it n is within about 26 degrees of that axis, where the cross product loses
 * precision, so it crosses with the y axis instead. The GLSL frame code uses the same value.
 */
constexpr double AnyPerpendicularAxisLimit = 0.9;

/**
 * Some unit vector perpendicular to the unit vector n: the normalized cross product of n with
 * the x axis, or with the y axis where n is close to x (see AnyPerpendicularAxisLimit).
 * (1, 0, 0) when n is zero or not finite. The one rule for "any tangent" where a frame has
 * no direction of its own (degenerate UVs, a tangent parallel to the normal).
 */
template <typename T>
glm::tvec3<T> AnyPerpendicular(const glm::tvec3<T>& n)
{
  const glm::tvec3<T> c = glm::cross(n,
    std::abs(n.x) < T(AnyPerpendicularAxisLimit) ? glm::tvec3<T>(1, 0, 0) : glm::tvec3<T>(0, 1, 0));
  const T cl = glm::length(c);
  return cl > T(0) && std::isfinite(cl) ? c / cl : glm::tvec3<T>(1, 0, 0);
}

/**
 * The squared length below which the part of a tangent orthogonal to the normal counts as
 * zero in OrthonormalFrame(): (1e-15)^2, a few ulps of a unit double vector, so that only a
 * tangent parallel to the normal (up to rounding) falls back to AnyPerpendicular().
 */
constexpr double OrthonormalFrameMinTangentLength2 = 1e-30;

/**
 * The bitangent of a MikkTSpace frame: w * cross(N, T).
 */
template <typename T>
glm::tvec3<T> Bitangent(const glm::tvec3<T>& normal, const glm::tvec4<T>& tangent)
{
  return tangent.w * glm::cross(normal, glm::tvec3<T>(tangent));
}

/**
 * An orthonormal tangent frame: Tangent along +u, Bitangent along +v (or -v on mirrored
 * charts), Normal.
 */
template <typename T>
struct Frame
{
  glm::tvec3<T> Tangent, Bitangent, Normal;

  glm::tvec3<T> ToWorld(const glm::tvec3<T>& n) const
  {
    return n.x * this->Tangent + n.y * this->Bitangent + n.z * this->Normal;
  }
  glm::tvec3<T> ToTangent(const glm::tvec3<T>& n) const
  {
    return glm::tvec3<T>(
      glm::dot(n, this->Tangent), glm::dot(n, this->Bitangent), glm::dot(n, this->Normal));
  }
};

/**
 * The frame vtkDetailMappingMapper decodes tangent-space normals with, from an
 * interpolated normal and an interpolated MikkTSpace tangent (xyz, w): N normalized, T the
 * tangent made orthogonal to N and normalized (AnyPerpendicular(N) where the tangent is
 * parallel to N), B = sign(w) cross(N, T). A bake that encodes with this frame decodes
 * exactly in the renderer.
 */
template <typename T>
Frame<T> OrthonormalFrame(const glm::tvec3<T>& normal, const glm::tvec4<T>& tangent)
{
  Frame<T> f;
  f.Normal = glm::normalize(normal);
  const glm::tvec3<T> t =
    glm::tvec3<T>(tangent) - f.Normal * glm::dot(f.Normal, glm::tvec3<T>(tangent));
  f.Tangent = glm::dot(t, t) > T(OrthonormalFrameMinTangentLength2) ? glm::normalize(t)
                                                                    : AnyPerpendicular(f.Normal);
  f.Bitangent = (tangent.w < T(0) ? T(-1) : T(1)) * glm::cross(f.Normal, f.Tangent);
  return f;
}
}

#endif
