set(classes
  vtkHeightMapToNormalMap
  vtkNormalMapBaker
  vtkNormalMapToHeightMap
  vtkTangentFrames
  vtkWarpByHeightMap)

# Embree casts the baker's rays.
vtk_module_find_package(PACKAGE embree VERSION 3)

vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes})
vtk_module_link(DetailMapping::Filters
  PRIVATE embree)
