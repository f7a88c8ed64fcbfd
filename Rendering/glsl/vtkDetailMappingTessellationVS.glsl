//VTK::System::Dec
// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper, TESSELLATION's vertex stage: VTK's vertex attributes pass through
// untouched (dmVS_<attribute>); VTK's own vertex shader runs in the evaluation stage, once
// for each vertex the tessellator generates.
//VTK::DetailMapping::PassThrough::Dec
void main()
{
  //VTK::DetailMapping::PassThrough::Impl
}
