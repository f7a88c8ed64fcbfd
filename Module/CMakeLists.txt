set(classes
  vtkHeightFieldSampler
  vtkOIIOImageReader
  vtkOIIOImageWriter)

vtk_module_find_package(PACKAGE OpenImageIO)
vtk_module_find_package(PACKAGE glm)

# Header-only GLM helpers: used from C++, not wrapped.
set(nowrap_headers
  DetailMappingHeightField.h
  DetailMappingLargeArray.h
  DetailMappingTangentSpace.h
  DetailMappingVectorized.h)

vtk_module_add_module(DetailMapping::Core
  CLASSES ${classes}
  NOWRAP_HEADERS ${nowrap_headers})
vtk_module_link(DetailMapping::Core
  PRIVATE OpenImageIO::OpenImageIO
  PUBLIC  glm::glm)
