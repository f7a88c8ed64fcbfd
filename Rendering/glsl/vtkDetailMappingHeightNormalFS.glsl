// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Bump mapping (Blinn 1978): the shading normal of the displaced surface from four height
// lookups. (b_u, b_v) is minus the displacement's gradient along T and B, in mesh units, so
// (b_u, b_v, 1) is the surface's tangent-space normal, the one vtkHeightMapToNormalMap
// writes for the same heights; it is decoded like a normal map's, in the MikkTSpace frame
// (dmDecodeTangentSpace), so Bump and that normal map shade alike on any mesh. Without
// tangents the decoding frame is (T, B, N), where this is N' = N + b_u T + b_v B.
vec3 dmShadingNormal(vec2 uv, dmFrame f)
{
  vec2 du = vec2(dmHeightTexelSize.x, 0.0);
  vec2 dv = vec2(0.0, dmHeightTexelSize.y);
  vec2 gradientUV = vec2(dmDisplacement(uv + du, f) - dmDisplacement(uv - du, f),
                      dmDisplacement(uv + dv, f) - dmDisplacement(uv - dv, f)) /
    (2.0 * dmHeightTexelSize);
  // A lateral step s moves uv by LateralToUV s, so the lateral gradient is its transpose
  // applied to the texture-space gradient.
  vec2 b = -(transpose(f.LateralToUV) * gradientUV);
  // b is the slope of the side being seen (dmDisplacement is); the frame is the front's.
  return dmDecodeTangentSpace(vec3(f.Side * b, 1.0), f);
}
