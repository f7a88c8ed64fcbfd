//VTK::System::Dec
#extension GL_ARB_tessellation_shader : enable
// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper, TESSELLATION's control stage: each triangle is a patch of its
// three vertices, whose attributes pass through (dmVS_<attribute> to dmTC_<attribute>). Each
// edge is divided into segments of about dmTessellationEdgeLength pixels on screen; the
// inner level is the largest edge's. A triangle whose displaced extent lies wholly outside
// one clip plane is not drawn.
layout(vertices = 3) out;
//VTK::DetailMapping::PassThrough::Dec
uniform mat4 MCDCMatrix;
uniform vec3 dmVBOScale;               // VTK's VBO coordinate scale
uniform vec2 dmViewportSize;           // pixels
uniform float dmTessellationEdgeLength; // pixels a segment
uniform float dmMaxTessellationLevel;  // the context's GL_MAX_TESS_GEN_LEVEL
uniform float dmDisplacementBound;     // the largest |HeightScale (h - MidLevel)|, mesh units

// The level of the edge between the clip-space points a and b: its length on screen over the
// segment length. It depends on the two end points alone (and not on their order), so both
// triangles of a shared edge divide it alike: no cracks.
float dmEdgeLevel(vec4 a, vec4 b)
{
  if (a.w <= 0.0 || b.w <= 0.0)
  {
    return dmMaxTessellationLevel; // the edge reaches behind the eye
  }
  vec2 pixels = (a.xy / a.w - b.xy / b.w) * (0.5 * dmViewportSize);
  return clamp(length(pixels) / dmTessellationEdgeLength, 1.0, dmMaxTessellationLevel);
}

void main()
{
  //VTK::DetailMapping::PassThrough::Impl
  if (gl_InvocationID == 0)
  {
    vec4 p[3];
    // The extent of the displaced triangle: each corner moved by twice the largest
    // displacement either way along its normal (twice, for the normals in between).
    vec4 reach[6];
    for (int i = 0; i < 3; ++i)
    {
      p[i] = MCDCMatrix * dmVS_vertexMC[i];
      vec4 offset = vec4(dmVBOScale * (2.0 * dmDisplacementBound * normalize(dmVS_normalMC[i])), 0.0);
      reach[2 * i] = MCDCMatrix * (dmVS_vertexMC[i] + offset);
      reach[2 * i + 1] = MCDCMatrix * (dmVS_vertexMC[i] - offset);
    }
    bool culled = false;
    for (int axis = 0; axis < 3; ++axis)
    {
      bool below = true;
      bool above = true;
      for (int i = 0; i < 6; ++i)
      {
        below = below && reach[i][axis] < -reach[i].w;
        above = above && reach[i][axis] > reach[i].w;
      }
      culled = culled || below || above;
    }
    if (culled)
    {
      gl_TessLevelOuter[0] = 0.0;
      gl_TessLevelOuter[1] = 0.0;
      gl_TessLevelOuter[2] = 0.0;
      gl_TessLevelInner[0] = 0.0;
    }
    else
    {
      // Outer level i is the edge opposite corner i (where gl_TessCoord[i] = 0).
      gl_TessLevelOuter[0] = dmEdgeLevel(p[1], p[2]);
      gl_TessLevelOuter[1] = dmEdgeLevel(p[2], p[0]);
      gl_TessLevelOuter[2] = dmEdgeLevel(p[0], p[1]);
      gl_TessLevelInner[0] =
        max(gl_TessLevelOuter[0], max(gl_TessLevelOuter[1], gl_TessLevelOuter[2]));
    }
  }
}
