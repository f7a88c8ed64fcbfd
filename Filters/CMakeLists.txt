set(classes
  vtkTangentFrames)

vtk_module_add_module(DetailMapping::Filters
  CLASSES ${classes})
