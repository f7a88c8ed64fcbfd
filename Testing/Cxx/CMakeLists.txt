# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Two test drivers hold every C++ test; each test runs as its own ctest test.
#   unit tests:  <driver> <Name> -D <data> -T <temp>
#   image tests: <driver> <Name> -D <data> -T <temp> -V <baseline>/<Name>.png
# DetailMappingCoreTests holds the tests that need no OpenGL (Core, Filters and IO only), so
# that a build without DetailMapping::Rendering (the sanitizer and fuzz lane,
# scripts/test-fuzz.sh) runs them too; DetailMappingCxxTests holds those that render.
set(detailmapping_core_tests
  TestOIIOImageRoundTrip
  TestOIIOImageOrientation
  TestOIIOImageBadInput
  TestOIIOImageReaderFactory
  TestHeightFieldSampler
  TestLargeArray
  TestOutOfMemory
  TestNormalMapBaker
  TestNormalMapToHeightMap
  TestSeamPreservingDecimation
  TestTangentFrames
  TestTangentFramesBadInput
  TestTangentFramesFans
  TestTangentFramesGrouping
  TestTangentFramesWeld
  TestWarpByHeightMapPlane
  TestWarpByHeightMapSphere
  TestWarpByHeightMapParity
  TestWarpByHeightMapBadInput
  TestGhostLevelRequests
  TestDetailMappingBadInput
  TestMeshFileCheck)
set(detailmapping_rendering_unit_tests
  TestBakeRoundTrip
  TestDetailMappingFallbacks
  TestDetailMappingConsistency
  TestDetailMappingFidelity
  TestMikkTSpaceFrame
  TestDetailMappingGLTFScene
  TestDetailMappingSubstitutions
  TestDetailMappingSelfShadowing)
set(detailmapping_image_tests
  TestHeightMapToNormalMap
  TestWarpByHeightMapImage
  TestDetailMappingTechniques
  TestDetailMappingScenes
  TestDetailMappingDepthPeeling
  TestDetailMappingTessellation)
# Tests against reference implementations run on node (Testing/node, see scripts/setup.sh):
#   <driver> <Name> -D <data> -T <temp> -NODE <node> -JS <Testing/node>
set(detailmapping_node_tests
  TestTangentFramesReference)

set(detailmapping_vtk_test_libraries
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersModeling VTK::FiltersSources VTK::FiltersTexture VTK::IOImage VTK::ImagingCore)

# Adds `test` of `driver` to ctest with `label`; `ARGN`: extra arguments.
function (detailmapping_add_cxx_test driver test label)
  add_test(NAME Cxx.${test}
    COMMAND ${driver} ${test} -D "${DETAILMAPPING_DATA_DIR}" -T "${DETAILMAPPING_TEMP_DIR}" ${ARGN})
  set_tests_properties(Cxx.${test} PROPERTIES LABELS "${label}")
endfunction ()

# The test driver `driver` holding the tests named in ARGN (Test<Name>.cxx each).
function (detailmapping_add_test_driver driver)
  set(sources)
  foreach (test IN LISTS ARGN)
    list(APPEND sources ${test}.cxx)
  endforeach ()
  create_test_sourcelist(driver_sources ${driver}.cxx ${sources} EXTRA_INCLUDE vtkTestDriver.h)
  add_executable(${driver} ${driver_sources})
  target_link_libraries(${driver} PRIVATE
    DetailMapping::Core DetailMapping::Filters DetailMapping::IO
    ${detailmapping_vtk_test_libraries})
endfunction ()

detailmapping_add_test_driver(DetailMappingCoreTests
  ${detailmapping_core_tests} ${detailmapping_node_tests})
foreach (test IN LISTS detailmapping_core_tests)
  detailmapping_add_cxx_test(DetailMappingCoreTests ${test} "unit")
endforeach ()

find_program(DETAILMAPPING_NODE node REQUIRED)
foreach (test IN LISTS detailmapping_node_tests)
  detailmapping_add_cxx_test(DetailMappingCoreTests ${test} "unit;node"
    -NODE "${DETAILMAPPING_NODE}" -JS "${PROJECT_SOURCE_DIR}/Testing/node")
endforeach ()

if (TARGET DetailMapping::Rendering)
  detailmapping_add_test_driver(DetailMappingCxxTests ${detailmapping_rendering_unit_tests}
    ${detailmapping_image_tests} TestRenderWindowSystem)
  target_link_libraries(DetailMappingCxxTests PRIVATE
    DetailMapping::Rendering DetailMapping::Scene VTK::IOImport VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::TestingRendering)
  vtk_module_autoinit(TARGETS DetailMappingCxxTests
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  foreach (test IN LISTS detailmapping_rendering_unit_tests)
    detailmapping_add_cxx_test(DetailMappingCxxTests ${test} "unit;rendering")
  endforeach ()
  foreach (test IN LISTS detailmapping_image_tests)
    detailmapping_add_cxx_test(DetailMappingCxxTests ${test} "image;rendering"
      -V "${DETAILMAPPING_BASELINE_DIR}/${test}.png")
  endforeach ()

  # The render window class the tests must get (empty: any, and it is only printed); the EGL
  # lane (scripts/test-egl.sh) asks for vtkEGLRenderWindow.
  set(DETAILMAPPING_EXPECTED_RENDER_WINDOW "" CACHE STRING
    "The render window class the tests must render through (empty: any)")
  set(window_check)
  if (DETAILMAPPING_EXPECTED_RENDER_WINDOW)
    set(window_check -WINDOW "${DETAILMAPPING_EXPECTED_RENDER_WINDOW}")
  endif ()
  add_test(NAME Cxx.TestRenderWindowSystem
    COMMAND DetailMappingCxxTests TestRenderWindowSystem ${window_check})
  set_tests_properties(Cxx.TestRenderWindowSystem PROPERTIES LABELS "unit;rendering")
endif ()

# Files written by oiiotool, an independent writer, for the orientation test.
find_program(DETAILMAPPING_OIIOTOOL oiiotool REQUIRED)
set(orient "${DETAILMAPPING_TEMP_DIR}/orient")
add_test(NAME Cxx.MakeOrientationImages
  COMMAND "${CMAKE_COMMAND}"
    -DOIIOTOOL=${DETAILMAPPING_OIIOTOOL} -DOUT=${orient}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/MakeOrientationImages.cmake")
set_tests_properties(Cxx.MakeOrientationImages PROPERTIES
  FIXTURES_SETUP orientation_images LABELS "unit")
set_tests_properties(Cxx.TestOIIOImageOrientation PROPERTIES FIXTURES_REQUIRED orientation_images)
