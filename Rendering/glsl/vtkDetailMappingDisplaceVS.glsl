// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
  // vtkDetailMappingMapper: move the vertex by d = HeightScale (h - MidLevel) along its
  // normal (vertex positions below are projected from dmVertexMC). The displaced normal is
  // the normalized cross product of the base tangents dP/du and dP/dv, each plus the
  // finite-difference derivative of d times the normal, as in vtkWarpByHeightMap. The
  // undisplaced normal goes on too: a normal map (or Bump) holds the whole relief's normal
  // relative to the undisplaced surface, and is decoded in its frame.
  {
    vec3 n = normalize(normalMC);
    vec2 du = vec2(dmHeightTexelSize.x, 0.0);
    vec2 dv = vec2(0.0, dmHeightTexelSize.y);
    float d = dmVertexHeightScale * (dmHeight(dmTCoordMC) - dmMidLevel);
    vec2 gradient = dmVertexHeightScale *
      vec2(dmHeight(dmTCoordMC + du) - dmHeight(dmTCoordMC - du),
        dmHeight(dmTCoordMC + dv) - dmHeight(dmTCoordMC - dv)) /
      (2.0 * dmHeightTexelSize);
    vec3 displaced = cross(dPduMC + gradient.x * n, dPdvMC + gradient.y * n);
    displaced *= dot(displaced, n) < 0.0 ? -1.0 : 1.0;
    dmVertexMC = vertexMC + vec4(dmVBOScale * (d * n), 0.0);
    dmBaseNormalVCVSOutput = normalMatrix * normalMC;
    normalVCVSOutput = normalMatrix * normalize(displaced);
  }
