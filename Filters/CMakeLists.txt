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

vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes})
vtk_module_link(DetailMapping::Filters
  PRIVATE embree meshoptimizer::meshoptimizer)

# vtkTangentFrames projects each vertex's vectors in loops that the compiler vectorizes
# only when sqrt need not set errno and comparisons may run speculatively; neither option
# changes a result.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkTangentFrames.cxx
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
endif ()
