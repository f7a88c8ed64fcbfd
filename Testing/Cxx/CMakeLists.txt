# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# One test driver holds every C++ test; each runs as its own ctest test.
#   unit tests:  <driver> <Name> -D <data> -T <temp>
#   image tests: <driver> <Name> -D <data> -T <temp> -V <baseline>/<Name>.png
set(detailmapping_unit_tests
  TestOIIOImageRoundTrip
  TestOIIOImageOrientation
  TestOIIOImageBadInput
  TestOIIOImageReaderFactory
  TestBakeRoundTrip
  TestHeightFieldSampler
  TestLargeArray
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
  TestDetailMappingBadInput
  TestDetailMappingFallbacks
  TestDetailMappingConsistency
  TestDetailMappingFidelity
  TestMikkTSpaceFrame
  TestDetailMappingGLTFScene)
set(detailmapping_image_tests
  TestHeightMapToNormalMap
  TestWarpByHeightMapImage
  TestDetailMappingTechniques
  TestDetailMappingScenes
  TestDetailMappingDepthPeeling)
list(APPEND detailmapping_unit_tests TestDetailMappingSubstitutions TestDetailMappingSelfShadowing)
# Tests against reference implementations run on node (Testing/node, see scripts/setup.sh):
#   <driver> <Name> -D <data> -T <temp> -NODE <node> -JS <Testing/node>
set(detailmapping_node_tests
  TestTangentFramesReference)

set(test_sources)
foreach (test IN LISTS detailmapping_unit_tests detailmapping_image_tests detailmapping_node_tests
    ITEMS TestRenderWindowSystem)
  list(APPEND test_sources ${test}.cxx)
endforeach ()
create_test_sourcelist(driver_sources DetailMappingCxxTests.cxx ${test_sources}
  EXTRA_INCLUDE vtkTestDriver.h)
add_executable(DetailMappingCxxTests ${driver_sources})
target_link_libraries(DetailMappingCxxTests PRIVATE
  DetailMapping::Core DetailMapping::Filters DetailMapping::Rendering DetailMapping::Scene
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling
  VTK::FiltersSources VTK::FiltersTexture
  VTK::IOImage VTK::IOImport VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::TestingRendering)
target_link_libraries(DetailMappingCxxTests PRIVATE DetailMapping::IO)
vtk_module_autoinit(TARGETS DetailMappingCxxTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

foreach (test IN LISTS detailmapping_unit_tests)
  add_test(NAME Cxx.${test}
    COMMAND DetailMappingCxxTests ${test}
      -D "${DETAILMAPPING_DATA_DIR}" -T "${DETAILMAPPING_TEMP_DIR}")
  set_tests_properties(Cxx.${test} PROPERTIES LABELS "unit")
endforeach ()
foreach (test IN LISTS detailmapping_image_tests)
  add_test(NAME Cxx.${test}
    COMMAND DetailMappingCxxTests ${test}
      -D "${DETAILMAPPING_DATA_DIR}" -T "${DETAILMAPPING_TEMP_DIR}"
      -V "${DETAILMAPPING_BASELINE_DIR}/${test}.png")
  set_tests_properties(Cxx.${test} PROPERTIES LABELS "image")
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
set_tests_properties(Cxx.TestRenderWindowSystem PROPERTIES LABELS "unit")

find_program(DETAILMAPPING_NODE node REQUIRED)
foreach (test IN LISTS detailmapping_node_tests)
  add_test(NAME Cxx.${test}
    COMMAND DetailMappingCxxTests ${test}
      -D "${DETAILMAPPING_DATA_DIR}" -T "${DETAILMAPPING_TEMP_DIR}"
      -NODE "${DETAILMAPPING_NODE}" -JS "${PROJECT_SOURCE_DIR}/Testing/node")
  set_tests_properties(Cxx.${test} PROPERTIES LABELS "unit;node")
endforeach ()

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
