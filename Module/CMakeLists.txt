# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkDetailMappingBlockCache
  vtkHeightFieldSampler)

vtk_module_find_package(PACKAGE glm)

# Helpers used from C++, not wrapped: header-only GLM math, and the large-block allocator
# (DetailMappingLargeArray.cxx; vtkDetailMappingBlockCache wraps its cache limit).
set(nowrap_headers
  DetailMappingHeightField.h
  DetailMappingLargeArray.h
  DetailMappingMeshFileCheck.h
  DetailMappingOutOfMemory.h
  DetailMappingTangentSpace.h
  DetailMappingValidate.h
  DetailMappingVectorized.h)

# Included from the filters' .cxx files only: not installed.
set(private_headers
  DetailMappingTupleReader.h)

vtk_module_add_module(DetailMapping::Core
  CLASSES ${classes}
  SOURCES DetailMappingLargeArray.cxx
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(DetailMapping::Core
  PUBLIC glm::glm)
