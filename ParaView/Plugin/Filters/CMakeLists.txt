# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(DetailMapping::ParaViewFilters
  CLASSES vtkPVWarpByHeightMap)
