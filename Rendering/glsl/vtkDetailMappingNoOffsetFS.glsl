// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// No parallax: the detail is read where the polygon is.
vec2 dmDetailTCoord(vec2 uv, dmFrame f)
{
#ifdef DM_HEIGHT_MAP
  dmSurfaceHeight = dmDisplacement(uv, f);
#endif
  return uv;
}
