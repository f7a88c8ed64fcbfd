// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Parallax mapping (Kaneko et al. 2001): one height lookup shifts the texture coordinates
// towards the eye, T_p = T + h v_xy / v_z; with offset limiting (Welsh 2004),
// p_adj = p + h v_xy.
vec2 dmDetailTCoord(vec2 uv, dmFrame f)
{
  float d = dmDisplacement(uv, f);
  dmSurfaceHeight = d;
#ifdef DM_OFFSET_LIMITED
  vec2 lateral = d * f.View.xy;
#else
  vec2 lateral = d * f.View.xy / max(f.View.z, dmMinViewZ);
#endif
  return uv + f.LateralToUV * lateral;
}
