// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper, fragment stage declarations.
in vec2 dmTCoordVSOutput;
#ifdef DM_TANGENTS
in vec4 dmTangentVCVSOutput;
#endif
#ifdef DM_DERIVATIVES
in vec3 dmDPduVCVSOutput;
in vec3 dmDPdvVCVSOutput;
#endif
#ifdef DM_VERTEX_DISPLACEMENT
// The surface is displaced (in the vertex or tessellation stage): the detail is decoded in
// the frame of the undisplaced surface, whose normal this is, on the side being seen.
in vec3 dmBaseNormalVCVSOutput;
#define DM_FRAME_NORMAL ((gl_FrontFacing ? 1.0 : -1.0) * normalize(dmBaseNormalVCVSOutput))
#else
#define DM_FRAME_NORMAL normalVCVSOutput // VTK's, normalized, on the side being seen
#endif
uniform int dmCameraParallel;
uniform mat3 dmMCVCNormalMatrix; // model to view for normals
uniform float dmNormalScale;      // cbrt(|det(dmMCVCNormalMatrix)|): 1 / the actor's scale
uniform mat3 dmWCVCMatrix;       // world to view

#ifdef DM_HEIGHT_MAP
// A single full-precision channel; d = dmHeightScale * (h - dmMidLevel) along the normal.
uniform sampler2D dmHeightTex;
uniform vec2 dmHeightTexelSize;
uniform float dmHeightScale;
uniform float dmMidLevel;
uniform vec2 dmHeightRange; // the smallest and largest h of the map
uniform vec2 dmHeightDecode; // h = dmHeightDecode.x + dmHeightDecode.y * texel
#endif
#ifdef DM_NORMAL_MAP
uniform sampler2D dmNormalTex; // linear, c = 0.5 n + 0.5
#endif
#ifdef DM_DEPTH_CORRECTION
uniform mat4 dmVCDCMatrix;
#endif
uniform int dmMinSteps;
uniform int dmMaxSteps;
uniform int dmRefinementSteps;

// Screen-space derivatives, taken in uniform control flow: texture lookups inside the
// ray-march loops use them through textureGrad.
vec2 dmUVdx;
vec2 dmUVdy;
vec3 dmPositionDx;
vec3 dmPositionDy;

// The tangent frame at this fragment, in view coordinates. T, B, N are orthonormal and N is
// the normal of the side being seen; Side is -1 on back faces, where the relief is seen
// from below. UVToLateral maps a step in (u, v) to a step along (T, B) in mesh units: its
// columns are dP/du and dP/dv in (T, B) coordinates.
struct dmFrame
{
  vec3 T;
  vec3 B;
  vec3 N;
  float Side;
  mat2 UVToLateral;
  mat2 LateralToUV;
  vec3 View; // unit vector from the fragment to the eye, in (T, B, N) coordinates
  // The MikkTSpace decoding frame of the front side (detailmapping::MikkTSpaceFrame): the
  // interpolated, unnormalized vertex tangent vT, vB = w cross(vN, vT) and normal vN; without
  // tangents, T, B and the front normal.
  vec3 MT;
  vec3 MB;
  vec3 MN;
};

// The interpolated vertex normal in view coordinates, taken before VTK normalizes it.
vec3 dmInterpolatedNormalVC = vec3(0.0);

// The visible point of the relief: its frame, texture coordinates and height (0 without a
// height map), as the technique found them.
dmFrame dmSurface;
vec2 dmSurfaceUV;
float dmSurfaceHeight = 0.0;

#ifdef DM_HEIGHT_MAP
// The displacement of the surface at uv, in mesh units, along the seen side's normal.
float dmDisplacement(vec2 uv, dmFrame f)
{
  float h = dmHeightDecode.x + dmHeightDecode.y * textureGrad(dmHeightTex, uv, dmUVdx, dmUVdy).r;
  return f.Side * dmHeightScale * (h - dmMidLevel);
}
#endif

// Views closer to grazing than this are treated as this grazing: v_z divides the offsets.
// 0.05 is about 87 degrees from the normal, where 1 / v_z (20) already shifts a relief of
// depth d by 20 d.
const float dmMinViewZ = 0.05;

// Below this a determinant or squared length counts as zero: far below any of a real mesh
// (a screen-space UV determinant is about a texel's area squared) and far above float's
// smallest normal number (1.2e-38), so that its reciprocal stays finite.
const float dmDegenerate = 1e-30;
