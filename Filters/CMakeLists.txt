set(classes
  vtkHeightMapToNormalMap
  vtkWarpByHeightMap)

vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes})
