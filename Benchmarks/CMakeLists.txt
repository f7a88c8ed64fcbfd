# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Benchmark programs: built with the project, never run by the tests.
# `cmake --build build --target bench` runs them all and prints their figures.
add_custom_target(bench)

# detailmapping_add_benchmark(<name> LIBRARIES <targets>...) builds <name>.cxx and adds
# it to `bench`.
function (detailmapping_add_benchmark name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES")
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES})
  vtk_module_autoinit(TARGETS ${name} MODULES ${arg_LIBRARIES})
  add_custom_target(run-${name} COMMAND ${name} USES_TERMINAL)
  add_dependencies(bench run-${name})
endfunction ()

# vtkNormalMapBaker against vtkStaticCellLocator and Blender's Cycles bake (Debian's
# `blender`; the benchmark says so when it is missing).
find_program(DETAILMAPPING_BLENDER blender)
detailmapping_add_benchmark(BenchNormalMapBaker
  LIBRARIES DetailMapping::Filters VTK::FiltersSources VTK::FiltersCore VTK::IOGeometry)
target_compile_definitions(BenchNormalMapBaker PRIVATE
  "DETAILMAPPING_BLENDER=\"${DETAILMAPPING_BLENDER}\""
  "DETAILMAPPING_BLENDER_SCRIPT=\"${PROJECT_SOURCE_DIR}/Testing/Blender/bake_pair.py\""
  "DETAILMAPPING_BENCH_TEMP=\"${CMAKE_BINARY_DIR}\"")

detailmapping_add_benchmark(BenchmarkDetailMapping LIBRARIES
  DetailMapping::Rendering DetailMapping::Filters VTK::FiltersSources VTK::RenderingOpenGL2)
target_include_directories(BenchmarkDetailMapping PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")

# vtkTangentFrames against vtkPolyDataTangents and the MikkTSpace reference on node.
find_program(DETAILMAPPING_NODE node)
detailmapping_add_benchmark(BenchTangentFrames
  LIBRARIES DetailMapping::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersCore)
target_include_directories(BenchTangentFrames PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_compile_definitions(BenchTangentFrames PRIVATE
  "DETAILMAPPING_NODE=\"${DETAILMAPPING_NODE}\""
  "DETAILMAPPING_NODE_SCRIPTS=\"${PROJECT_SOURCE_DIR}/Testing/node\""
  "DETAILMAPPING_BENCH_TEMP=\"${CMAKE_BINARY_DIR}\"")

detailmapping_add_benchmark(BenchWarpByHeightMap
  LIBRARIES DetailMapping::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
    VTK::FiltersGeneral VTK::FiltersSources)
