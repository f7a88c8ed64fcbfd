#extension GL_ARB_tessellation_shader : enable
#extension GL_ARB_gpu_shader5 : enable
// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper, TESSELLATION's evaluation stage: VTK's vertex shader, run for each
// generated vertex on its attributes interpolated across the patch (dmTC_<attribute>); the
// displacement (vtkDetailMappingDisplaceVS) is part of it. "precise" keeps each
// interpolation's sum in its written order, so that a vertex on a shared edge comes out the
// same from both triangles. dmPatchID is the patch's index in the mapper's triangles (draws
// may hold some of them only: dmPatchOffset is the first's), which VTK's picking and cell
// colours read for gl_PrimitiveID.
layout(triangles, fractional_odd_spacing, ccw) in;
#if __VERSION__ >= 400 || defined(GL_ARB_gpu_shader5)
#define DM_PRECISE precise
#else
#define DM_PRECISE
#endif
uniform int dmPatchOffset;
flat out int dmPatchID;
