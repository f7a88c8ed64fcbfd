// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Soft self-shadowing (Tatarchuk 2006): march from the visible point of the relief towards
// a light, to the top of the relief. Where the surface rises above that ray the light is
// blocked; the highest rise, weighted down with the distance along the ray, darkens it.
float dmSelfShadow(vec3 toLightVC)
{
  dmFrame f = dmSurface;
  vec3 l = normalize(vec3(dot(toLightVC, f.T), dot(toLightVC, f.B), dot(toLightVC, f.N)));
  vec2 range = f.Side * dmHeightScale * (dmHeightRange - dmMidLevel);
  float dHigh = max(range.x, range.y);
  float climb = dHigh - dmSurfaceHeight;
  if (l.z <= 0.0 || climb <= 0.0)
  {
    return 1.0;
  }
  vec2 S = f.LateralToUV * (l.xy / max(l.z, dmMinViewZ));
  int steps = int(mix(float(dmMaxSteps), float(dmMinSteps), l.z) + 0.5);
  float occlusion = 0.0;
  for (int i = 1; i < steps; ++i)
  {
    float t = float(i) / float(steps);
    float ray = t * climb;
    float rise = dmDisplacement(dmSurfaceUV + ray * S, f) - (dmSurfaceHeight + ray);
    occlusion = max(occlusion, rise * (1.0 - t));
  }
  // a rise of a tenth of the relief's depth blocks the light completely
  return 1.0 - clamp(occlusion / (0.1 * (dHigh - min(range.x, range.y))), 0.0, 1.0);
}
