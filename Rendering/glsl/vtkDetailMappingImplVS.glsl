// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
  // vtkDetailMappingMapper: pass the texture coordinates and the tangent frame on.
  dmTCoordVSOutput = dmTCoordMC;
#ifdef DM_TANGENTS
  dmTangentVCVSOutput = vec4(dmMCVCVectorMatrix * dmTangentMC.xyz, dmTangentMC.w);
#endif
#ifdef DM_DERIVATIVES
  dmDPduVCVSOutput = dmMCVCVectorMatrix * dPduMC;
  dmDPdvVCVSOutput = dmMCVCVectorMatrix * dPdvMC;
#endif
