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

# vtkWarpByHeightMap's normal loop has square roots; without errno to set, the compiler
# vectorizes them (the results are the same: the square root is correctly rounded).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkWarpByHeightMap.cxx PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif ()
