// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Bump mapping (Blinn 1978): the shading normal of the displaced surface from four height
// lookups. N' = N + b_u T + b_v B, where (b_u, b_v) is minus the displacement's gradient
// along T and B, in mesh units.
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
  return normalize(f.N + b.x * f.T + b.y * f.B);
}
