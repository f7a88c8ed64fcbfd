# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# detailmap: the command-line map-making tool (height2normal, bake, tangents, displace,
# render).
# detailmap.cxx dispatches to one file per subcommand; the Arguments, Progress and IO files
# are what the subcommands share.
add_executable(detailmap
  detailmap.cxx
  DetailMapArguments.cxx
  DetailMapBake.cxx
  DetailMapDisplace.cxx
  DetailMapHeightToNormal.cxx
  DetailMapIO.cxx
  DetailMapProgress.cxx
  DetailMapRender.cxx
  DetailMapTangents.cxx)
target_link_libraries(detailmap PRIVATE
  DetailMapping::Core DetailMapping::Filters DetailMapping::IO
  VTK::CommonCore VTK::CommonSystem VTK::FiltersCore VTK::FiltersModeling VTK::ImagingCore
  VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
# render: a glTF asset through vtkDetailMappingGLTFScene, offscreen.
target_link_libraries(detailmap PRIVATE
  DetailMapping::Rendering DetailMapping::Scene VTK::IOImport VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS detailmap MODULES VTK::RenderingOpenGL2)
install(TARGETS detailmap RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
