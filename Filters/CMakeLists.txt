set(classes
  vtkHeightMapToNormalMap
  vtkNormalMapToHeightMap
  vtkWarpByHeightMap)

vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes})
