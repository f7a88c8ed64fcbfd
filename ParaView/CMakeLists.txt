# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The DetailMapping plugin for ParaView 5.11: DetailMapping's modules built against
# ParaView's own VTK (9.2 in Debian 12's ParaView), wrapped for ParaView's client-server
# layer, with server-manager proxies for the filters. A project of its own, in a build
# folder of its own (scripts/test-paraview.sh):
#   cmake -S ParaView -B build-paraview -DParaView_DIR=<root>/usr/lib/<arch>/cmake/paraview-5.11
# where <root> is the private root scripts/setup.sh makes (scripts/paraview-env.sh).
cmake_minimum_required(VERSION 3.18)
# C is enabled because ParaView's VTK exports VTK::mpi, whose link interface names MPI::MPI_C.
project(DetailMappingParaView VERSION 0.1.0 LANGUAGES C CXX)

get_filename_component(detailmapping_source_dir "${CMAKE_CURRENT_SOURCE_DIR}" DIRECTORY)
include("${detailmapping_source_dir}/CMake/DetailMappingCompilerSettings.cmake")
# A plugin is a shared library; with BUILD_SHARED_LIBS off, paraview_add_plugin makes an archive.
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# ParaView's package asks for Python's before its own; naming components keeps Qt out.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingServerManager RemotingViews)
message(STATUS "DetailMapping ParaView plugin: ParaView ${ParaView_VERSION}, VTK ${VTK_VERSION}, "
  "from ${ParaView_DIR}")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  detailmapping_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS             ${detailmapping_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME   "DetailMapping.plugins.xml")

option(DETAILMAPPING_BUILD_TESTING "Build the tests" ON)
if (DETAILMAPPING_BUILD_TESTING)
  include(CTest)
  add_subdirectory(Testing)
endif ()
