// No parallax: the detail is read where the polygon is.
vec2 dmDetailTCoord(vec2 uv, dmFrame f)
{
#ifdef DM_HEIGHT_MAP
  dmSurfaceHeight = dmDisplacement(uv, f);
#endif
  return uv;
}
