// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Normal mapping: the shading normal read from a linear normal map, n = 2 c - 1.
vec3 dmShadingNormal(vec2 uv, dmFrame f)
{
#if DM_NORMAL_CHANNELS == 2
  vec3 n;
  n.xy = 2.0 * textureGrad(dmNormalTex, uv, dmUVdx, dmUVdy).rg - 1.0;
  n.z = sqrt(max(0.0, 1.0 - dot(n.xy, n.xy)));
#else
  vec3 n = 2.0 * textureGrad(dmNormalTex, uv, dmUVdx, dmUVdy).rgb - 1.0;
#endif
#if defined(DM_NORMAL_OBJECT_SPACE)
  return f.Side * normalize(dmMCVCNormalMatrix * n);
#elif defined(DM_NORMAL_WORLD_SPACE)
  return f.Side * normalize(dmWCVCMatrix * n);
#else
#ifdef DM_NORMAL_DIRECTX
  n.y = -n.y; // DirectX maps store Y down
#endif
  // MikkTSpace decoding (Mikkelsen 2008): B = w cross(N, T), so mirrored charts decode like
  // the others.
  return dmDecodeTangentSpace(n, f);
#endif
}
