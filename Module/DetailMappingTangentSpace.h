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
 * The bitangent of a MikkTSpace frame: w * cross(N, T).
 */
template <typename T>
glm::tvec3<T> Bitangent(const glm::tvec3<T>& normal, const glm::tvec4<T>& tangent)
{
  return tangent.w * glm::cross(normal, glm::tvec3<T>(tangent));
}

/**
 * The squared sine below which an interpolated tangent counts as parallel to the
 * interpolated normal in MikkTSpaceFrame: |cross(vN, vT)|^2 <= this * |vN|^2 |vT|^2, about
 * 1e-7 degrees. The GLSL mirror uses the same value.
 */
constexpr double MikkTSpaceParallelSine2 = 1e-18;

/**
 * The per-pixel tangent frame of the MikkTSpace standard (the header comment of
 * mikktspace.h), the ONE definition the baker encodes with and the renderer decodes with:
 *  - vN and vT are the interpolated, unnormalized vertex normal and tangent xyz, w the sign
 *    of the interpolated tangent's fourth component, vB = w * cross(vN, vT);
 *  - Decode(t) = normalize(t.x vT + t.y vB + t.z vN), where t is the tangent-space normal
 *    read from the map (n = 2 c - 1); nothing is normalized before the sum;
 *  - Encode(n) is its exact inverse: the rows cross(vB, vN), cross(vN, vT), cross(vT, vB)
 *    of the adjugate applied to n, times the sign of det[vT vB vN], then normalized; so
 *    Decode(Encode(n)) == n up to rounding, for every unit n.
 * The vectors are deliberately NOT orthonormal: a normalized, Gram-Schmidt frame agrees only
 * with itself, while this one agrees with Blender, Substance, xNormal, Marmoset and glTF.
 * Where vT is zero or parallel to vN (see MikkTSpaceParallelSine2) the frame takes
 * vT = |vN| AnyPerpendicular(vN / |vN|), so that encoding and decoding stay each other's
 * inverse; where vN is zero, Decode gives (0, 0, 0) and Encode gives (0, 0, 1).
 * The GLSL of vtkDetailMappingMapper (Rendering/glsl/) mirrors this line for line.
 */
template <typename T>
struct MikkTSpaceFrame
{
  glm::tvec3<T> Tangent;   // vT, unnormalized
  glm::tvec3<T> Bitangent; // vB = w cross(vN, vT), unnormalized
  glm::tvec3<T> Normal;    // vN, unnormalized

  MikkTSpaceFrame(const glm::tvec3<T>& normal, const glm::tvec4<T>& tangent)
    : Tangent(tangent)
    , Normal(normal)
  {
    const T w = tangent.w < T(0) ? T(-1) : T(1);
    const T nn = glm::dot(this->Normal, this->Normal);
    glm::tvec3<T> c = glm::cross(this->Normal, this->Tangent);
    if (!(glm::dot(c, c) >
          T(MikkTSpaceParallelSine2) * nn * glm::dot(this->Tangent, this->Tangent)) &&
      nn > T(0))
    {
      const T nl = std::sqrt(nn);
      this->Tangent = nl * AnyPerpendicular(this->Normal / nl);
      c = glm::cross(this->Normal, this->Tangent);
    }
    this->Bitangent = w * c;
  }

  /**
   * The shading normal of the tangent-space normal t (unit length unless vN is zero).
   */
  glm::tvec3<T> Decode(const glm::tvec3<T>& t) const
  {
    const glm::tvec3<T> n = t.x * this->Tangent + t.y * this->Bitangent + t.z * this->Normal;
    const T l = glm::length(n);
    return l > T(0) ? n / l : glm::tvec3<T>(0);
  }

  /**
   * The unit tangent-space normal t with Decode(t) == normalize(n).
   */
  glm::tvec3<T> Encode(const glm::tvec3<T>& n) const
  {
    const glm::tvec3<T> r0 = glm::cross(this->Bitangent, this->Normal);
    const glm::tvec3<T> r1 = glm::cross(this->Normal, this->Tangent);
    const glm::tvec3<T> r2 = glm::cross(this->Tangent, this->Bitangent);
    const T det = glm::dot(this->Tangent, r0); // det[vT vB vN]
    const glm::tvec3<T> t = (det < T(0) ? T(-1) : T(1)) *
      glm::tvec3<T>(glm::dot(r0, n), glm::dot(r1, n), glm::dot(r2, n));
    const T l = glm::length(t);
    return l > T(0) && std::isfinite(l) ? t / l : glm::tvec3<T>(0, 0, 1);
  }
};
}

#endif
