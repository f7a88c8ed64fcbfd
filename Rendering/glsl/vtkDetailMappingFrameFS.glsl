// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper: the tangent frame of a fragment (see dmFrame), from the MikkTSpace
// tangent (Mikkelsen 2008) when the mesh has one, else from screen-space derivatives (per
// triangle).

// The GLSL twin of detailmapping::AnyPerpendicular (Module/DetailMappingTangentSpace.h),
// line for line: some unit vector perpendicular to the unit vector n, the normalized cross
// product of n with the x axis, or with the y axis where n is close to x; (1, 0, 0) when n is
// zero or not finite.
const float dmAnyPerpendicularAxisLimit = 0.9; // detailmapping::AnyPerpendicularAxisLimit
vec3 dmAnyPerpendicular(vec3 n)
{
  vec3 c = cross(n,
    abs(n.x) < dmAnyPerpendicularAxisLimit ? vec3(1.0, 0.0, 0.0)
                                           : vec3(0.0, 1.0, 0.0));
  float cl = length(c);
  return cl > 0.0 && !isinf(cl) && !isnan(cl) ? c / cl : vec3(1.0, 0.0, 0.0);
}

const float dmMikkTSpaceParallelSine2 = 1e-18; // detailmapping::MikkTSpaceParallelSine2

dmFrame dmBuildFrame(vec3 seenNormal, vec3 positionVC)
{
  dmFrame f;
  f.Side = gl_FrontFacing ? 1.0 : -1.0;
  f.N = seenNormal;
  vec3 front = f.Side * seenNormal;

  // dP/du and dP/dv: interpolated from the mesh, or solved from
  // dP/dx = dP/du du/dx + dP/dv dv/dx (and the same for y), exact on each flat triangle.
#ifdef DM_DERIVATIVES
  vec3 dPdu = dmDPduVCVSOutput;
  vec3 dPdv = dmDPdvVCVSOutput;
#else
  float det = dmUVdx.x * dmUVdy.y - dmUVdy.x * dmUVdx.y;
  float inv = abs(det) > dmDegenerate ? 1.0 / det : 0.0;
  vec3 dPdu = (dmPositionDx * dmUVdy.y - dmPositionDy * dmUVdx.y) * inv;
  vec3 dPdv = (dmPositionDy * dmUVdx.x - dmPositionDx * dmUVdy.x) * inv;
#endif

#ifdef DM_TANGENTS
  vec3 t = dmTangentVCVSOutput.xyz;
  float w = dmTangentVCVSOutput.w < 0.0 ? -1.0 : 1.0;
#else
  vec3 t = dPdu;
  float w = dot(cross(front, dPdu), dPdv) < 0.0 ? -1.0 : 1.0;
#endif
  t -= front * dot(front, t);
  if (dot(t, t) < dmDegenerate)
  {
    t = dmAnyPerpendicular(front);
  }
  f.T = normalize(t);
  f.B = w * cross(front, f.T); // MikkTSpace: bitangent = w cross(N, T)

  // The decoding frame, detailmapping::MikkTSpaceFrame line for line: the interpolated,
  // unnormalized vN (through the normal matrix) and vT (through the model-view matrix),
  // vB = w cross(vN, vT); vT = |vN| AnyPerpendicular(vN / |vN|) where vT is parallel to vN.
  // The marches keep using T, B and dP/du, dP/dv above.
#ifdef DM_TANGENTS
  // An actor's scale s lengthens vT (model-view matrix) by s and shortens vN (normal matrix)
  // by 1 / s. Both are divided out, so that the decoding is the model-space one, rotated, as
  // the baker encoded it (exactly when the scale is uniform; |det| of the normal matrix is
  // 1 / s^3).
  vec3 vN = dmInterpolatedNormalVC / dmNormalScale;
  if (!(dot(vN, vN) > 0.0))
  {
    vN = front; // no interpolated normal (VTK computes one per fragment)
  }
  vec3 vT = dmTangentVCVSOutput.xyz * dmNormalScale;
  vec3 c = cross(vN, vT);
  if (!(dot(c, c) > dmMikkTSpaceParallelSine2 * dot(vN, vN) * dot(vT, vT)))
  {
    float nl = length(vN);
    vT = nl * dmAnyPerpendicular(vN / nl);
    c = cross(vN, vT);
  }
  f.MT = vT;
  f.MB = w * c;
  f.MN = vN;
#else
  // Without tangents: the screen-space-derivative frame (exact only for this project's maps
  // on flat triangles; maps from other tools decode exactly only with MikkTSpace tangents).
  f.MT = f.T;
  f.MB = f.B;
  f.MN = front;
#endif

  f.UVToLateral = mat2(vec2(dot(dPdu, f.T), dot(dPdu, f.B)), vec2(dot(dPdv, f.T), dot(dPdv, f.B)));
  f.LateralToUV =
    abs(determinant(f.UVToLateral)) > dmDegenerate ? inverse(f.UVToLateral) : mat2(0.0);

  vec3 view = dmCameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-positionVC);
  f.View = vec3(dot(view, f.T), dot(view, f.B), dot(view, f.N));
  return f;
}

// The shading normal, on the side being seen, of the tangent-space normal t in the decoding
// frame: detailmapping::MikkTSpaceFrame::Decode, normalize(t.x vT + t.y vB + t.z vN), nothing
// normalized before the sum. Normal maps and Bump both decode with it, so that they agree with
// each other and with the bakers of other tools.
vec3 dmDecodeTangentSpace(vec3 t, dmFrame f)
{
  return f.Side * normalize(t.x * f.MT + t.y * f.MB + t.z * f.MN);
}
