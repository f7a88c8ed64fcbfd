# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkDetailMappingMapper)

# The GLSL snippets, one concern per file, become C strings at build time (as in VTK).
# vtkDetailMappingMapper.cxx decides which of them go where.
set(shader_files
  glsl/vtkDetailMappingDecVS.glsl
  glsl/vtkDetailMappingImplVS.glsl
  glsl/vtkDetailMappingDisplaceVS.glsl
  glsl/vtkDetailMappingDecGS.glsl
  glsl/vtkDetailMappingImplGS.glsl
  glsl/vtkDetailMappingTessellationVS.glsl
  glsl/vtkDetailMappingTessellationTCS.glsl
  glsl/vtkDetailMappingTessellationTES.glsl
  glsl/vtkDetailMappingDecFS.glsl
  glsl/vtkDetailMappingUniformFlowFS.glsl
  glsl/vtkDetailMappingFrameFS.glsl
  glsl/vtkDetailMappingHeightNormalFS.glsl
  glsl/vtkDetailMappingMapNormalFS.glsl
  glsl/vtkDetailMappingNoOffsetFS.glsl
  glsl/vtkDetailMappingParallaxFS.glsl
  glsl/vtkDetailMappingRayMarchFS.glsl
  glsl/vtkDetailMappingSelfShadowFS.glsl
  glsl/vtkDetailMappingImplFS.glsl)

include("${VTK_DIR}/vtkEncodeString.cmake")
set(shader_sources)
set(shader_headers)
foreach (file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(DetailMapping::Rendering
  CLASSES         ${classes}
  SOURCES         ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})
