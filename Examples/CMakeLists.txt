# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# DetailMapping examples, built as a downstream project would build them:
#   cmake -S Examples -B build-examples -DDetailMapping_DIR=<prefix>/lib/cmake/DetailMapping
# Each example is also a regression image test when the project's Testing/ folder is
# given with -DDETAILMAPPING_TESTING_DIR=<source>/Testing.
cmake_minimum_required(VERSION 3.18) # find_program(... REQUIRED) needs 3.18
# C is enabled because Debian's VTK exports VTK::mpi, whose link interface names MPI::MPI_C.
project(DetailMappingExamples LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(DetailMapping REQUIRED)
find_package(VTK REQUIRED COMPONENTS
  CommonCore FiltersSources IOImport InteractionStyle RenderingCore RenderingFreeType
  RenderingOpenGL2 TestingRendering
  OPTIONAL_COMPONENTS mpi)

set(DETAILMAPPING_TESTING_DIR "" CACHE PATH "The project's Testing/ folder (data and baselines)")

# C++ examples.
set(cxx_examples TexturedPlane TechniqueGallery DetailViewer)
foreach (example IN LISTS cxx_examples)
  add_executable(${example} Cxx/${example}.cxx)
  target_link_libraries(${example} PRIVATE
    DetailMapping::Core DetailMapping::Filters DetailMapping::IO DetailMapping::Rendering
    VTK::FiltersSources VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType
    VTK::RenderingOpenGL2 VTK::TestingRendering)
  vtk_module_autoinit(TARGETS ${example}
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
endforeach ()

# The glTF viewer: vtkGLTFImporter, then vtkDetailMappingGLTFScene.
add_executable(GLTFViewer Cxx/GLTFViewer.cxx)
target_link_libraries(GLTFViewer PRIVATE
  DetailMapping::IO DetailMapping::Scene VTK::IOImport VTK::InteractionStyle VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::TestingRendering)
vtk_module_autoinit(TARGETS GLTFViewer MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

find_program(DETAILMAPPING_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

if (DETAILMAPPING_TESTING_DIR)
  enable_testing()
  set(data "${DETAILMAPPING_TESTING_DIR}/Data")
  set(baselines "${DETAILMAPPING_TESTING_DIR}/Data/Baseline")
  set(temp "${CMAKE_BINARY_DIR}/Testing/Temporary")
  file(MAKE_DIRECTORY "${temp}")

  # Python/Testing/Test<name>.py, a vtkmodules.test.Testing image test of the <name> example,
  # with the installed detailmapping package; extra arguments are extra labels.
  function (detailmapping_add_python_example_test name)
    add_test(NAME Example.Python.${name}
      COMMAND "${DETAILMAPPING_PYTHON_EXECUTABLE}"
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/Testing/Test${name}.py"
        -D "${data}" -B "${baselines}" -T "${temp}")
    set(labels image example python ${ARGN})
    set_tests_properties(Example.Python.${name} PROPERTIES
      LABELS "${labels}"
      ENVIRONMENT "PYTHONPATH=${DetailMapping_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}/Python")
  endfunction ()

  # <example> <texture> -V <baseline> -T <temp>: the C++ example compares its picture.
  add_test(NAME Example.Cxx.TexturedPlane
    COMMAND TexturedPlane "${data}/bricks-albedo.png"
      -V "${baselines}/TexturedPlane.png" -T "${temp}")
  set_tests_properties(Example.Cxx.TexturedPlane PROPERTIES LABELS "image;example")

  add_test(NAME Example.Cxx.TechniqueGallery
    COMMAND TechniqueGallery "${data}" --tile 100
      -V "${baselines}/TechniqueGallery.png" -T "${temp}")
  set_tests_properties(Example.Cxx.TechniqueGallery PROPERTIES LABELS "image;example")

  # The viewer after typed keys: POM -> next (wraps to None) -> 7 (Relief) -> HeightScale
  # up twice -> self-shadowing on.
  add_test(NAME Example.Cxx.DetailViewer
    COMMAND DetailViewer "${data}" --keys "n7++s"
      -V "${baselines}/DetailViewer.png" -T "${temp}")
  set_tests_properties(Example.Cxx.DetailViewer PROPERTIES LABELS "image;example")

  # A glTF asset with a mirrored half (Testing/Data/MakeGLTFAsset.py).
  add_test(NAME Example.Cxx.GLTFViewer
    COMMAND GLTFViewer "${data}/gltf/MirroredBricks.gltf"
      -V "${baselines}/GLTFViewer.png" -T "${temp}")
  set_tests_properties(Example.Cxx.GLTFViewer PROPERTIES LABELS "image;example")

  # The Python examples, where DetailMapping has its Python package. The first renders the
  # same scene as TexturedPlane, against the same baseline.
  if (DetailMapping_WRAP_PYTHON)
    foreach (example IN ITEMS TexturedPlane TechniqueGallery BakePipeline DisplacedSphere
        GLTFViewer)
      detailmapping_add_python_example_test(${example})
    endforeach ()
    detailmapping_add_python_example_test(TangentFramesGlyphs node)
  endif ()
endif ()
