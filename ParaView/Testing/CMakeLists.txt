# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# The plugin's tests, run by pvpython (from the private root scripts/paraview-env.sh names,
# where it finds ParaView's Python modules by itself), in one virtual X server
# (scripts/test-paraview.sh).
find_program(DETAILMAPPING_PVPYTHON NAMES pvpython pvpython3.11 REQUIRED)

set(data "${detailmapping_source_dir}/Testing/Data")
set(baselines "${data}/Baseline")
set(examples "${detailmapping_source_dir}/Examples/ParaView")
set(temp "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temp}")
set(plugin "$<TARGET_FILE:DetailMappingParaView>")

add_test(NAME ParaView.PluginProxies
  COMMAND "${DETAILMAPPING_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginProxies.py"
    "${plugin}" "${data}" "${temp}")
set_tests_properties(ParaView.PluginProxies PROPERTIES LABELS "paraview;unit")

# The check the plugin makes when loaded, that ParaView and VTK are those it was built against.
add_executable(TestBuildCheck TestBuildCheck.cxx)
target_link_libraries(TestBuildCheck PRIVATE DetailMapping::ParaViewRepresentations
  ParaView::RemotingServerManager)
add_test(NAME ParaView.BuildCheck COMMAND TestBuildCheck)
set_tests_properties(ParaView.BuildCheck PROPERTIES LABELS "paraview;unit")

# The "Detail Mapping Surface" representation: offered, its defaults, closer to the displaced
# truth than Surface, block by block, and its fallbacks on bad input.
add_test(NAME ParaView.Representation
  COMMAND "${DETAILMAPPING_PVPYTHON}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestDetailMappingRepresentation.py" "${plugin}" "${data}"
    "${temp}")
set_tests_properties(ParaView.Representation PROPERTIES LABELS "paraview;image")

# Tangent Frames and Warp By Height Map on 2 MPI ranks against the serial run, point for point,
# and with a rank that holds nothing (pvbatch under mpiexec; Open MPI's root variables come
# from scripts/paraview-env.sh).
find_program(DETAILMAPPING_PVBATCH NAMES pvbatch REQUIRED)
find_program(DETAILMAPPING_MPIEXEC NAMES mpiexec REQUIRED)
add_test(NAME ParaView.Distributed
  COMMAND "${DETAILMAPPING_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributed.py"
    "${plugin}" "${data}" "${temp}" "${DETAILMAPPING_PVBATCH}" "${DETAILMAPPING_MPIEXEC}")
set_tests_properties(ParaView.Distributed PROPERTIES
  LABELS "paraview;mpi"
  TIMEOUT 900
  # Two ranks: with ctest -j2 next to another test the machine's 2 cores are oversubscribed.
  PROCESSORS 2)

# Examples/ParaView/<name>.py as a regression image test, against the baseline
# ParaView<name>.png.
foreach (example IN ITEMS DetailMappingSurface WarpSphere TangentFramesGlyphs BakeNormalMap)
  add_test(NAME ParaView.Example.${example}
    COMMAND "${DETAILMAPPING_PVPYTHON}" "${examples}/Testing/TestParaViewExample.py" ${example}
      -D "${data}" -B "${baselines}" -T "${temp}")
  set_tests_properties(ParaView.Example.${example} PROPERTIES
    LABELS "paraview;image;example"
    ENVIRONMENT "DETAILMAPPING_PARAVIEW_PLUGIN=${plugin}")
endforeach ()
