// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper, geometry stage (VTK's surface-with-edges shader): the detail
// varyings pass through. DM_GS_VERTEX is the index of the vertex being emitted.
in vec2 dmTCoordVSOutput[];
out vec2 dmTCoordGSOutput;
#ifdef DM_TANGENTS
in vec4 dmTangentVCVSOutput[];
out vec4 dmTangentVCGSOutput;
#endif
#ifdef DM_VERTEX_DISPLACEMENT
in vec3 dmBaseNormalVCVSOutput[];
out vec3 dmBaseNormalVCGSOutput;
#endif
#ifdef DM_DERIVATIVES
in vec3 dmDPduVCVSOutput[];
out vec3 dmDPduVCGSOutput;
in vec3 dmDPdvVCVSOutput[];
out vec3 dmDPdvVCGSOutput;
#endif
