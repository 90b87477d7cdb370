find_package(GTest REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingCore RenderingOpenGL2 FiltersCore FiltersGeneral FiltersSources FiltersModeling IOPLY
  CommonTransforms)

# vtkshading_testcommon: the tests' own helpers (Common/vtkShadingTestUtilities.h) and, through
# vtkshading_examples_common, the helpers they share with the examples (timing, analytic meshes).
add_library(vtkshading_testcommon INTERFACE)
target_include_directories(vtkshading_testcommon INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(vtkshading_testcommon INTERFACE vtkshading_examples_common)
target_compile_definitions(vtkshading_testcommon INTERFACE
  VTKSHADING_DATA_DIR="${VTKSHADING_DATA_DIR}")

# Tests of the VTK-free cores: they link the core libraries alone (no VTK on their include path
# or link line), so a VTK include in a core header breaks their build.
set(_vtkshading_core_tests
  TestNormalsCore:vtkShadingNormalsCore
  TestBlinnPhongCore:vtkShadingRenderingCore
  TestShadingFloat:vtkShadingRenderingCore
  TestShadingSampling:vtkShadingRenderingCore
  TestShadowsBruteForce:vtkShadingRenderingCore
  TestShadowCulling:vtkShadingRenderingCore
  TestHiddenFaces:vtkShadingRenderingCore
  TestShadingReference:vtkShadingRenderingCore
  TestShadingReferenceShadows:vtkShadingRenderingCore)
foreach (_entry IN LISTS _vtkshading_core_tests)
  string(REPLACE ":" ";" _parts "${_entry}")
  list(GET _parts 0 _test)
  list(GET _parts 1 _core)
  add_executable(${_test} Cxx/${_test}.cxx)
  target_link_libraries(${_test} PRIVATE ${_core} GTest::gtest_main)
  target_include_directories(${_test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
  target_compile_options(${_test} PRIVATE -ffp-contract=off)
  add_test(NAME ${_test} COMMAND ${_test})
  set_tests_properties(${_test} PROPERTIES LABELS "unit")
endforeach ()

# Tests of the VTK classes.
set(_vtkshading_unit_tests
  TestVertexNormals
  TestVertexNormalsHardCases
  TestVertexNormalsReliability
  TestVertexNormalsThreads
  TestVertexNormalsPieces
  TestShadingReferenceRenderer
  TestLightVisibility
  TestLightVisibilityHardCases)
foreach (_test IN LISTS _vtkshading_unit_tests)
  add_executable(${_test} Cxx/${_test}.cxx)
  target_link_libraries(${_test} PRIVATE vtkShading::Shading vtkshading_testcommon
    GTest::gtest_main VTK::FiltersCore VTK::FiltersSources VTK::IOPLY VTK::CommonTransforms VTK::FiltersGeneral
    VTK::RenderingCore)
  target_compile_options(${_test} PRIVATE -ffp-contract=off)
  vtk_module_autoinit(TARGETS ${_test} MODULES VTK::RenderingOpenGL2)
  add_test(NAME ${_test} COMMAND ${_test})
  set_tests_properties(${_test} PROPERTIES LABELS "unit")
endforeach ()
# The filter's tests again on the SSE2 kernels (the x86-64 baseline); the runs above take AVX
# where the CPU has it. TestVertexNormals also compares the two bit for bit.
foreach (_test IN ITEMS TestVertexNormals TestVertexNormalsHardCases TestVertexNormalsThreads
    TestVertexNormalsPieces)
  add_test(NAME ${_test}SSE2 COMMAND ${_test})
  set_tests_properties(${_test}SSE2 PROPERTIES LABELS "unit"
    ENVIRONMENT "VTKSHADING_NORMALS_SIMD=sse2")
endforeach ()
# Concurrent filters and 1..N SMP threads: also run under ThreadSanitizer (label threads).
set_tests_properties(TestVertexNormalsThreads PROPERTIES LABELS "unit;threads")

# Tests of the VTK classes that also call the core directly (fault injection, threads).
foreach (_entry IN ITEMS "TestShadingFaults:unit" "TestShadingThreads:unit;threads")
  string(REPLACE ":" ";" _parts "${_entry}")
  list(GET _parts 0 _test)
  list(SUBLIST _parts 1 -1 _labels)
  add_executable(${_test} Cxx/${_test}.cxx)
  target_link_libraries(${_test} PRIVATE vtkShading::Shading vtkShadingRenderingCore
    vtkshading_testcommon GTest::gtest_main VTK::FiltersSources VTK::RenderingCore)
  target_compile_options(${_test} PRIVATE -ffp-contract=off)
  vtk_module_autoinit(TARGETS ${_test} MODULES VTK::RenderingOpenGL2)
  add_test(NAME ${_test} COMMAND ${_test})
  set_tests_properties(${_test} PROPERTIES LABELS "${_labels}")
endforeach ()

if (VTKSHADING_WRAP_PYTHON)
  # Plain /usr/bin/python3 with the build tree's package on PYTHONPATH (see the README).
  add_test(NAME TestPythonWrapping
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonWrapping.py")
  set_tests_properties(TestPythonWrapping PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${VTKSHADING_PYTHONPATH}")
  # The ParaView-style example scripts: each writes a PNG and compares it with its baseline.
  set(_ex "${PROJECT_SOURCE_DIR}/Examples/Python")
  set(_bl "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
  set(_out "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
  file(MAKE_DIRECTORY "${_out}")
  add_test(NAME PythonExampleFrequenciesBunny
    COMMAND "${Python3_EXECUTABLE}" "${_ex}/frequencies_bunny.py" "${VTKSHADING_DATA_DIR}/bunny.ply"
      "${_out}/py-frequencies-bunny.png" "${_bl}/py-frequencies-bunny.png")
  add_test(NAME PythonExampleWeightingSphere
    COMMAND "${Python3_EXECUTABLE}" "${_ex}/weighting_sphere.py"
      "${_out}/py-weighting-sphere.png" "${_bl}/py-weighting-sphere.png")
  add_test(NAME PythonExampleFalloffShadows
    COMMAND "${Python3_EXECUTABLE}" "${_ex}/falloff_shadows.py"
      "${_out}/py-falloff-shadows.png" "${_bl}/py-falloff-shadows.png")
  add_test(NAME PythonExampleIrradianceMap
    COMMAND "${Python3_EXECUTABLE}" "${_ex}/irradiance_map.py" "${VTKSHADING_DATA_DIR}/bunny.ply"
      "${_out}/py-irradiance-map.png" "${_bl}/py-irradiance-map.png")
  set_tests_properties(PythonExampleFrequenciesBunny PythonExampleWeightingSphere
    PythonExampleFalloffShadows PythonExampleIrradianceMap PROPERTIES LABELS "python;rendering"
    ENVIRONMENT "PYTHONPATH=${VTKSHADING_PYTHONPATH}:${_ex}")
endif ()

# The installed package as a user sees it: Testing/Consumer, the Python package and the C++
# examples of Examples/Cxx, each built or imported from outside the tree against an install.
if (NOT VTKSHADING_SANITIZE AND VTKSHADING_WRAP_PYTHON)
  add_test(NAME InstalledPackage
    COMMAND bash "${PROJECT_SOURCE_DIR}/.ci/consumer-check" "${CMAKE_BINARY_DIR}")
  set_tests_properties(InstalledPackage PROPERTIES LABELS "install" TIMEOUT 900)
endif ()

# Fuzz harnesses (Fuzz/CMakeLists.txt): corpus replay tests always, libFuzzer with VTKSHADING_LIBFUZZER.
add_subdirectory(Fuzz)

if (VTKSHADING_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
# Rendering tests need an X display (run ctest under xvfb-run -a).
option(VTKSHADING_BUILD_RENDERING_TESTS "Build the rendering tests" ON)
if (VTKSHADING_BUILD_RENDERING_TESTS)
  add_subdirectory(Rendering)
  add_subdirectory(Soak)
  add_subdirectory(Study)
endif ()
