# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Fuzz targets (LLVMFuzzerTestOneInput) and the replay of their corpus.
#  - Normally (any compiler) each Fuzz<Target> is built with FuzzReplayMain.cxx, and the
#    test Fuzz.<Target> runs it once on every file of Testing/Data/fuzz/<Target>/.
#  - With DETAILMAPPING_LIBFUZZER=ON (clang; scripts/test-fuzz.sh configures it, with the
#    libraries built -fsanitize=address,undefined,fuzzer-no-link) each is a libFuzzer
#    program, and Fuzz.<Target> replays the corpus with -runs=0.
option(DETAILMAPPING_LIBFUZZER "Link the fuzz targets with libFuzzer (clang only)" OFF)

set(detailmapping_fuzz_targets FuzzImageToNormalMap FuzzMeshToWarp FuzzBaker)
set(detailmapping_fuzz_corpus "${DETAILMAPPING_DATA_DIR}/fuzz")

foreach (target IN LISTS detailmapping_fuzz_targets)
  if (DETAILMAPPING_LIBFUZZER)
    add_executable(${target} ${target}.cxx)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(replay_arguments -runs=0)
  else ()
    add_executable(${target} ${target}.cxx FuzzReplayMain.cxx)
    set(replay_arguments)
  endif ()
  target_link_libraries(${target} PRIVATE
    DetailMapping::Core DetailMapping::Filters DetailMapping::IO
    VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::IOPLY VTK::IOXML)
  add_test(NAME Fuzz.${target}
    COMMAND ${target} ${replay_arguments} "${detailmapping_fuzz_corpus}/${target}")
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS "unit;fuzz")
endforeach ()
