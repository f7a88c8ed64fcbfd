// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper: the tangent frame of a fragment (see dmFrame), from the MikkTSpace
// tangent when the mesh has one, else from screen-space derivatives (per triangle).
dmFrame dmBuildFrame(vec3 seenNormal, vec3 positionVC)
{
  dmFrame f;
  f.Side = gl_FrontFacing ? 1.0 : -1.0;
  f.N = seenNormal;
  vec3 front = f.Side * seenNormal;

  // dP/du and dP/dv: interpolated from the mesh, or solved from
  // dP/dx = dP/du du/dx + dP/dv dv/dx (and the same for y), exact on each flat triangle.
#ifdef DM_DERIVATIVES
  vec3 dPdu = dmDPduVCVSOutput;
  vec3 dPdv = dmDPdvVCVSOutput;
#else
  float det = dmUVdx.x * dmUVdy.y - dmUVdy.x * dmUVdx.y;
  float inv = abs(det) > 1e-30 ? 1.0 / det : 0.0;
  vec3 dPdu = (dmPositionDx * dmUVdy.y - dmPositionDy * dmUVdx.y) * inv;
  vec3 dPdv = (dmPositionDy * dmUVdx.x - dmPositionDx * dmUVdy.x) * inv;
#endif

#ifdef DM_TANGENTS
  vec3 t = dmTangentVCVSOutput.xyz;
  float w = dmTangentVCVSOutput.w < 0.0 ? -1.0 : 1.0;
#else
  vec3 t = dPdu;
  float w = dot(cross(front, dPdu), dPdv) < 0.0 ? -1.0 : 1.0;
#endif
  t -= front * dot(front, t);
  if (dot(t, t) < 1e-30)
  {
    t = cross(front, abs(front.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0));
  }
  f.T = normalize(t);
  f.B = w * cross(front, f.T); // MikkTSpace: bitangent = w cross(N, T)

  f.UVToLateral = mat2(vec2(dot(dPdu, f.T), dot(dPdu, f.B)), vec2(dot(dPdv, f.T), dot(dPdv, f.B)));
  f.LateralToUV =
    abs(determinant(f.UVToLateral)) > 1e-30 ? inverse(f.UVToLateral) : mat2(0.0);

  vec3 view = dmCameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-positionVC);
  f.View = vec3(dot(view, f.T), dot(view, f.B), dot(view, f.N));
  return f;
}
