set(classes
  vtkOIIOImageReader
  vtkOIIOImageWriter)

vtk_module_find_package(PACKAGE OpenImageIO)
vtk_module_find_package(PACKAGE glm)

vtk_module_add_module(DetailMapping::Core
  CLASSES ${classes})
vtk_module_link(DetailMapping::Core
  PRIVATE OpenImageIO::OpenImageIO
  PUBLIC  glm::glm)
