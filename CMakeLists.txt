# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.18) # find_program(... REQUIRED) needs 3.18
# C is enabled because Debian's VTK exports VTK::mpi, whose link interface names MPI::MPI_C.
project(DetailMapping VERSION 0.1.0 LANGUAGES C CXX)

include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/DetailMappingCompilerSettings.cmake")

include(GNUInstallDirs)
# Keep libraries in plain lib/ so the Python package layout is the same in every prefix.
set(CMAKE_INSTALL_LIBDIR "lib" CACHE PATH "Library install directory" FORCE)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
# Installed libraries and Python modules find the project's libraries relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../lib;$ORIGIN/../../..")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(DETAILMAPPING_WRAP_PYTHON "Build the detailmapping Python package" ON)
option(DETAILMAPPING_BUILD_TESTING "Build the tests" ON)
option(DETAILMAPPING_BUILD_BENCHMARKS "Build the benchmark programs (target: bench)" ON)

set(detailmapping_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersSources FiltersTexture FiltersModeling
  IOCore IOImage IOImport IOXML IOPLY IOGeometry IOLegacy
  ImagingCore ImagingGeneral
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle TestingRendering)
find_package(VTK 9.1 REQUIRED COMPONENTS ${detailmapping_vtk_components}
  OPTIONAL_COMPONENTS mpi Python WrappingPythonCore)
message(STATUS "DetailMapping: VTK ${VTK_VERSION} from ${VTK_DIR}")

set(detailmapping_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/DetailMapping")
set(detailmapping_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

vtk_module_find_modules(detailmapping_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
# ParaView/ holds the ParaView plugin's own modules, built only against ParaView's VTK by
# ParaView/CMakeLists.txt (scripts/test-paraview.sh).
foreach (file IN LISTS detailmapping_module_files)
  file(RELATIVE_PATH relative_file "${CMAKE_CURRENT_SOURCE_DIR}" "${file}")
  if (relative_file MATCHES "^ParaView/")
    list(REMOVE_ITEM detailmapping_module_files "${file}")
  endif ()
endforeach ()
vtk_module_scan(
  MODULE_FILES      ${detailmapping_module_files}
  WANT_BY_DEFAULT   ON
  PROVIDES_MODULES  detailmapping_modules
  ENABLE_TESTS      OFF)

vtk_module_build(
  MODULES             ${detailmapping_modules}
  INSTALL_EXPORT      DetailMapping
  PACKAGE             DetailMapping
  CMAKE_DESTINATION   "${detailmapping_cmake_destination}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/DetailMapping"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  ENABLE_WRAPPING     ${DETAILMAPPING_WRAP_PYTHON})

vtk_module_export_find_packages(
  CMAKE_DESTINATION "${detailmapping_cmake_destination}"
  FILE_NAME         "DetailMapping-vtk-module-find-packages.cmake"
  MODULES           ${detailmapping_modules})

if (DETAILMAPPING_WRAP_PYTHON)
  if (NOT TARGET VTK::WrapPython)
    message(FATAL_ERROR "This VTK has no Python wrapping; configure with -DDETAILMAPPING_WRAP_PYTHON=OFF")
  endif ()
  vtk_module_wrap_python(
    MODULES             ${detailmapping_modules}
    TARGET              DetailMapping::Python
    PYTHON_PACKAGE      detailmapping
    MODULE_DESTINATION  "${detailmapping_python_destination}"
    CMAKE_DESTINATION   "${detailmapping_cmake_destination}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT      DetailMappingPython
    WRAPPED_MODULES     detailmapping_wrapped_modules
    BUILD_STATIC        OFF)
  add_subdirectory(Wrapping/Python)
endif ()

include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/DetailMappingConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${detailmapping_cmake_destination}/DetailMappingConfig.cmake"
  INSTALL_DESTINATION "${detailmapping_cmake_destination}"
  PATH_VARS detailmapping_python_destination)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${detailmapping_cmake_destination}/DetailMappingConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${detailmapping_cmake_destination}/DetailMappingConfig.cmake"
  "${CMAKE_BINARY_DIR}/${detailmapping_cmake_destination}/DetailMappingConfigVersion.cmake"
  DESTINATION "${detailmapping_cmake_destination}")

# detailmap renders too; a build without DetailMapping::Rendering
# (-DVTK_MODULE_ENABLE_DetailMapping_Rendering=NO, as scripts/test-fuzz.sh does) has no tool.
if (TARGET DetailMapping::Rendering)
  add_subdirectory(Utilities)
endif ()

if (DETAILMAPPING_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()

if (DETAILMAPPING_BUILD_TESTING)
  include(CTest)
  add_subdirectory(Testing)
endif ()
