# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the DetailMapping modules. Labels: `unit` (numeric checks) and `image`
# (regression images against Testing/Data/Baseline). Rendering tests need a display:
# run ctest under scripts/test.sh, which provides Xvfb.
set(DETAILMAPPING_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(DETAILMAPPING_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(DETAILMAPPING_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${DETAILMAPPING_TEMP_DIR}")

find_program(DETAILMAPPING_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(DETAILMAPPING_PYTHON_EXECUTABLE NAMES python3)
set(DETAILMAPPING_PYTHONPATH "${CMAKE_BINARY_DIR}/${detailmapping_python_destination}")
# VTK's own Python modules, for a VTK that Python does not find by itself (the VTK 9.7 lane).
if (VTK_PYTHONPATH AND VTK_PREFIX_PATH)
  string(APPEND DETAILMAPPING_PYTHONPATH ":${VTK_PREFIX_PATH}/${VTK_PYTHONPATH}")
endif ()

add_subdirectory(Cxx)
add_subdirectory(Fuzz)
if (DETAILMAPPING_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
