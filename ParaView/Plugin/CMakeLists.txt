# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# DetailMapping's own modules (the folders the VTK 9.1 lane builds) and the plugin's
# ParaView-side modules (filters, the representation), all wrapped for ParaView's
# client-server layer.
set(detailmapping_module_files
  "${detailmapping_source_dir}/Module/vtk.module"
  "${detailmapping_source_dir}/IO/vtk.module"
  "${detailmapping_source_dir}/Filters/vtk.module"
  "${detailmapping_source_dir}/Rendering/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Representations/vtk.module")

paraview_add_plugin(DetailMappingParaView
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULE_FILES       ${detailmapping_module_files}
  MODULES            DetailMapping::Core DetailMapping::IO DetailMapping::Filters
                     DetailMapping::Rendering DetailMapping::ParaViewFilters
                     DetailMapping::ParaViewRepresentations
  SERVER_MANAGER_XML DetailMappingFilters.xml DetailMappingRepresentation.xml
  # The HTML help needs Qt's help tools; the XML's documentation strings show without it.
  XML_DOCUMENTATION  OFF)
