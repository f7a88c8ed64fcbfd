// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
  // vtkDetailMappingMapper: derivatives in uniform control flow.
  dmUVdx = dFdx(dmTCoordVSOutput);
  dmUVdy = dFdy(dmTCoordVSOutput);
  dmPositionDx = dFdx(vertexVC.xyz);
  dmPositionDy = dFdy(vertexVC.xyz);
#ifdef DM_OVERRIDE_TCOORD
  tcoordVCVSOutput = dmTCoordVSOutput;
#endif
#if defined(DM_VERTEX_DISPLACEMENT)
  dmInterpolatedNormalVC = dmBaseNormalVCVSOutput; // the undisplaced surface's
#elif defined(DM_INTERPOLATED_NORMAL)
  dmInterpolatedNormalVC = normalVCVSOutput; // before VTK's normalize (//VTK::Normal::Impl)
#endif
