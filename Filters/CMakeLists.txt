set(classes
  vtkHeightMapToNormalMap
  vtkNormalMapToHeightMap
  vtkTangentFrames
  vtkWarpByHeightMap)

vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes})
