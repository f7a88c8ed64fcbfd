# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkHeightMapToNormalMap
  vtkNormalMapBaker
  vtkNormalMapToHeightMap
  vtkSeamPreservingDecimation
  vtkTangentFrames
  vtkWarpByHeightMap)

# Embree casts the baker's rays; meshoptimizer simplifies meshes without tearing UV seams.
vtk_module_find_package(PACKAGE embree VERSION 3)
vtk_module_find_package(PACKAGE meshoptimizer)

# vtkTangentFrames' stages, the surface filters' ghost-level request, the image filters'
# output and the default memory limit: private (not wrapped, not installed), for the filters
# and their unit tests.
set(private_headers
  DetailMappingGhostLevels.h
  DetailMappingImageOutput.h
  DetailMappingMemoryLimit.h
  vtkTangentFramesClassify.h
  vtkTangentFramesCommon.h
  vtkTangentFramesFans.h
  vtkTangentFramesGrouping.h
  vtkTangentFramesWeld.h)

# The request of a whole input in a distributed run: public, for the ParaView plugin's
# filters and representation too.
vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes}
  HEADERS DetailMappingWholeRequest.h
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DetailMapping::Filters
  PRIVATE embree meshoptimizer::meshoptimizer)

# Loops that the compiler vectorizes only when sqrt need not set errno and comparisons may
# run speculatively (without trapping); neither option changes a result: vtkTangentFrames
# projects each vertex's vectors, vtkWarpByHeightMap normalizes normals and tests texture
# coordinates for non-finite values in batches.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkTangentFrames.cxx
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
  set_source_files_properties(vtkWarpByHeightMap.cxx
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif ()
