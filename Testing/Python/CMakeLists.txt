# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Python tests run /usr/bin/python3 with the build tree's detailmapping package on PYTHONPATH.
#   unit tests:  python3 <test>.py
#   image tests: python3 <test>.py -D <data> -B <baselines> -T <temp>   (vtkmodules.test.Testing)
# DETAILMAP names the detailmap tool for the tests that run it.
set(detailmapping_python_unit_tests
  TestDetailmapTool
  TestPythonImport
  TestOIIOImageReaderFactory
  TestDetailMappingMapper
  TestTangentFramesPython
  TestWarpByHeightMap)
set(detailmapping_python_image_tests)

foreach (test IN LISTS detailmapping_python_unit_tests detailmapping_python_image_tests)
  add_test(NAME Python.${test}
    COMMAND "${DETAILMAPPING_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py"
      -D "${DETAILMAPPING_DATA_DIR}" -B "${DETAILMAPPING_BASELINE_DIR}" -T "${DETAILMAPPING_TEMP_DIR}")
  set_tests_properties(Python.${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${DETAILMAPPING_PYTHONPATH};DETAILMAP=$<TARGET_FILE:detailmap>")
endforeach ()
foreach (test IN LISTS detailmapping_python_unit_tests)
  set_tests_properties(Python.${test} PROPERTIES LABELS "unit;python")
endforeach ()
foreach (test IN LISTS detailmapping_python_image_tests)
  set_tests_properties(Python.${test} PROPERTIES LABELS "image;python")
endforeach ()

# Blender (Debian's `blender`, 3.4) as an independent baker; skipped where it is not installed.
add_test(NAME Python.TestBlenderBake
  COMMAND "${DETAILMAPPING_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBlenderBake.py"
    -T "${DETAILMAPPING_TEMP_DIR}")
set_tests_properties(Python.TestBlenderBake PROPERTIES
  ENVIRONMENT "PYTHONPATH=${DETAILMAPPING_PYTHONPATH}"
  LABELS "unit;python;blender"
  SKIP_RETURN_CODE 125
  TIMEOUT 900)
