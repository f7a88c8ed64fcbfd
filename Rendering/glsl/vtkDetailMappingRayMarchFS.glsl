// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Ray marching through the height field: steep parallax, relief and parallax-occlusion
// mapping. The view ray enters the slab that holds the relief at its top, d = dHigh, and is
// followed down to d = dLow; at height d above the polygon it is at uv + d S, with
// S = LateralToUV v_xy / v_z. A linear search finds the first sample below the surface
// (steep parallax mapping, McGuire & McGuire 2005).
vec2 dmDetailTCoord(vec2 uv, dmFrame f)
{
  vec2 range = f.Side * dmHeightScale * (dmHeightRange - dmMidLevel);
  float dHigh = max(range.x, range.y);
  float dLow = min(range.x, range.y);
  vec2 S = f.LateralToUV * (f.View.xy / max(f.View.z, dmMinViewZ));
#ifdef DM_VIEW_DEPENDENT_STEPS
  // Tatarchuk 2006: from MinSteps when seen head-on to MaxSteps at grazing angles.
  int steps = int(mix(float(dmMaxSteps), float(dmMinSteps), clamp(f.View.z, 0.0, 1.0)) + 0.5);
#else
  int steps = dmMaxSteps; // fixed layers
#endif
  float stepSize = (dHigh - dLow) / float(steps);

  float ray = dHigh;
  float surface = dmDisplacement(uv + ray * S, f);
  float rayAbove = ray;
  float surfaceAbove = surface;
  for (int i = 0; i < steps && ray > surface; ++i)
  {
    rayAbove = ray;
    surfaceAbove = surface;
    ray -= stepSize;
    surface = dmDisplacement(uv + ray * S, f);
  }

#if defined(DM_REFINE_BINARY)
  // Relief mapping (Policarpo et al. 2005): a binary search between the bracketing samples.
  float above = rayAbove;
  float below = ray;
  for (int i = 0; i < dmRefinementSteps; ++i)
  {
    float middle = 0.5 * (above + below);
    if (middle > dmDisplacement(uv + middle * S, f))
    {
      above = middle;
    }
    else
    {
      below = middle;
    }
  }
  float hit = 0.5 * (above + below);
#elif defined(DM_REFINE_LINEAR)
  // Parallax-occlusion mapping (Tatarchuk 2006): intersect the ray with the line between
  // the two bracketing surface samples.
  float gapAbove = rayAbove - surfaceAbove;
  float gapBelow = surface - ray;
  float hit = mix(rayAbove, ray, gapAbove + gapBelow > 0.0 ? gapAbove / (gapAbove + gapBelow) : 0.0);
#else
  float hit = ray; // steep parallax: the first layer below the surface
#endif
  dmSurfaceHeight = hit;
  return uv + hit * S;
}
