# Fuzz harnesses: one folder per entry point (Normals/, Scene/, Pass/, Readers/, LightVisibility/),
# each with a CMakeLists.txt that calls vtkshading_add_fuzzer() and a corpus/ of seed inputs.
#
# Every harness defines LLVMFuzzerTestOneInput(data, size) and is built two ways:
# - always: linked with vtkShadingFuzzReplay.cxx, a driver that runs every seed of the corpus and a
#   deterministic stream of seeded random inputs; CTest runs it as fuzz-replay-<name> (labels unit,
#   sanitized, fuzz), so the release and the ASan+UBSan builds both replay the corpus and every crash
#   that became a seed;
# - with VTKSHADING_LIBFUZZER=ON (the `fuzz` preset, clang): linked with libFuzzer
#   (-fsanitize=fuzzer) as vtkshading-fuzz-<name>; CTest runs it as fuzz-<name> for
#   VTKSHADING_FUZZ_SECONDS seconds on a copy of its corpus (label fuzz).
option(VTKSHADING_LIBFUZZER "Link the fuzz harnesses with libFuzzer (clang only)" OFF)
set(VTKSHADING_FUZZ_SECONDS 20 CACHE STRING "Seconds each libFuzzer harness runs under CTest")
set(VTKSHADING_FUZZ_REPLAY_RANDOM 2000 CACHE STRING
  "Seeded random inputs each replay test runs after its corpus")

# vtkshading_add_fuzzer(NAME <name> SOURCES <files...> [LIBRARIES <targets...>] [CORPUS <dir>]
#                       [REPLAY_ARGS <args...>] [LABELS <labels...>])
function (vtkshading_add_fuzzer)
  cmake_parse_arguments(_fz "" "NAME;CORPUS" "SOURCES;LIBRARIES;REPLAY_ARGS;LABELS" ${ARGN})
  if (NOT _fz_CORPUS)
    set(_fz_CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
  endif ()
  set(_replay vtkshading-fuzz-replay-${_fz_NAME})
  add_executable(${_replay} ${_fz_SOURCES} "${_vtkshading_fuzz_dir}/vtkShadingFuzzReplay.cxx")
  target_link_libraries(${_replay} PRIVATE ${_fz_LIBRARIES})
  add_test(NAME fuzz-replay-${_fz_NAME}
    COMMAND ${_replay} --random ${VTKSHADING_FUZZ_REPLAY_RANDOM} --seed 1 ${_fz_REPLAY_ARGS}
      "${_fz_CORPUS}")
  set_tests_properties(fuzz-replay-${_fz_NAME} PROPERTIES LABELS "unit;sanitized;fuzz;${_fz_LABELS}")
  if (VTKSHADING_LIBFUZZER)
    set(_fuzzer vtkshading-fuzz-${_fz_NAME})
    add_executable(${_fuzzer} ${_fz_SOURCES})
    target_link_libraries(${_fuzzer} PRIVATE ${_fz_LIBRARIES})
    target_link_options(${_fuzzer} PRIVATE -fsanitize=fuzzer)
    set(_work "${CMAKE_CURRENT_BINARY_DIR}/corpus-${_fz_NAME}")
    file(MAKE_DIRECTORY "${_work}")
    add_test(NAME fuzz-${_fz_NAME}
      COMMAND ${_fuzzer} -max_total_time=${VTKSHADING_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=4096
        -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ "${_work}" "${_fz_CORPUS}")
    set_tests_properties(fuzz-${_fz_NAME} PROPERTIES LABELS "fuzz;${_fz_LABELS}")
  endif ()
endfunction ()

# The harnesses' shared helpers: vtkShadingFuzzInput.h (bytes -> values, the promise checks) and
# vtkShadingFuzzPolyData.h (bytes -> poly data).
add_library(vtkshading_fuzz_input INTERFACE)
target_include_directories(vtkshading_fuzz_input INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")

set(_vtkshading_fuzz_dir "${CMAKE_CURRENT_SOURCE_DIR}")
file(GLOB _vtkshading_fuzz_folders LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _vtkshading_fuzz_folders)
foreach (_folder IN LISTS _vtkshading_fuzz_folders)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_folder}/CMakeLists.txt")
    add_subdirectory(${_folder})
  endif ()
endforeach ()
