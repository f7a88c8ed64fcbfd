# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The pure-Python part of the `detailmapping` package, beside the wrapped modules in the
# build tree and in the install tree. __init__.py imports every wrapped module.
set(DETAILMAPPING_PYTHON_IMPORTS "")
foreach (module IN LISTS detailmapping_wrapped_modules)
  get_property(library_name TARGET "${module}" PROPERTY "INTERFACE_vtk_module_library_name")
  string(APPEND DETAILMAPPING_PYTHON_IMPORTS "from .${library_name} import *  # noqa: F401,F403\n")
endforeach ()
set(init "${CMAKE_BINARY_DIR}/${detailmapping_python_destination}/detailmapping/__init__.py")
configure_file(detailmapping/__init__.py.in "${init}" @ONLY)
install(FILES "${init}"
  DESTINATION "${detailmapping_python_destination}/detailmapping"
  COMPONENT python)
