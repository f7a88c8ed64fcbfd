# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkOIIOImageReader
  vtkOIIOImageWriter)

vtk_module_find_package(PACKAGE OpenImageIO)

vtk_module_add_module(DetailMapping::IO
  CLASSES ${classes})
vtk_module_link(DetailMapping::IO
  PRIVATE OpenImageIO::OpenImageIO)
