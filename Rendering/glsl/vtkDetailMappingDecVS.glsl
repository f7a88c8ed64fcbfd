// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper, vertex stage declarations: the mesh's own texture coordinates,
// its MikkTSpace tangents and, when the mesh has them, the unnormalized dP/du and dP/dv.
in vec2 dmTCoordMC;
out vec2 dmTCoordVSOutput;
// model to view for vectors that transform like positions (no VBO shift and scale)
uniform mat3 dmMCVCVectorMatrix;
#ifdef DM_TANGENTS
in vec4 dmTangentMC;
out vec4 dmTangentVCVSOutput;
#endif
#ifdef DM_VERTEX_DISPLACEMENT
// Displacement in the vertex shader: vertex texture fetch of the height map.
uniform sampler2D dmHeightTex;
uniform vec2 dmHeightTexelSize;
uniform float dmVertexHeightScale; // HeightScale, in the mesh's units
uniform float dmMidLevel;
uniform vec3 dmVBOScale; // VTK's VBO coordinate scale
vec4 dmVertexMC;
uniform vec2 dmHeightDecode; // h = dmHeightDecode.x + dmHeightDecode.y * texel
out vec3 dmBaseNormalVCVSOutput; // the undisplaced normal, view coordinates
// The height h at uv, from the finest level.
float dmHeight(vec2 uv)
{
  return dmHeightDecode.x + dmHeightDecode.y * textureLod(dmHeightTex, uv, 0.0).r;
}
#endif
#ifdef DM_DERIVATIVES
in vec3 dPduMC;
in vec3 dPdvMC;
out vec3 dmDPduVCVSOutput;
out vec3 dmDPdvVCVSOutput;
#endif
