# GPU tests of vtkBlinnPhongPass: offscreen render windows (run them under `xvfb-run -a`).
# (not InteractionStyle: in this VTK build it drags in VTK::mpi, whose MPI::MPI_C is not found)
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingOpenGL2 RenderingFreeType FiltersSources
  FiltersCore IOPLY IOImage TestingRendering)

find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)

add_executable(TestBlinnPhongPass TestBlinnPhongPass.cxx TestPassMatchesReference.cxx
  TestShadingFigures.cxx TestPassEffects.cxx TestPassGeometryShaders.cxx TestVisibilityCache.cxx
  TestPassTransmission.cxx TestPassDepthPeeling.cxx TestPassComposite.cxx
  TestPassProgramBudget.cxx TestPassShadowCulling.cxx TestPassHiddenFaces.cxx)
target_link_libraries(TestBlinnPhongPass PRIVATE vtkShading::Shading vtkShadingRenderingCore vtkshading_testcommon
  vtkshading_examples_common
  GTest::gtest_main VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::FiltersSources VTK::FiltersCore VTK::IOPLY VTK::IOImage VTK::TestingRendering X11::X11
  OpenGL::OpenGL)
target_include_directories(TestBlinnPhongPass PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
target_compile_definitions(TestBlinnPhongPass PRIVATE
  VTKSHADING_BASELINE_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/Baseline"
  VTKSHADING_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Temporary")
vtk_module_autoinit(TARGETS TestBlinnPhongPass
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)

# One CTest entry per group of GoogleTest cases.
set(_vtkshading_rendering_tests
  "BlinnPhongPassFace:FaceMode.*"
  "BlinnPhongPassFrequencies:Frequencies.*"
  "BlinnPhongPassModel:Model.*"
  "BlinnPhongPassHardCases:*HardCases.*"
  "BlinnPhongPassShaderCache:ShaderCache.*"
  "BlinnPhongPassUnlit:Unlit.*"
  "BlinnPhongPassSettings:Settings.*"
  "BlinnPhongPassMapperFeatures:AllFrequencies/Robust.*"
  "BlinnPhongPassMatchesReference:MatchesReference.*"
  "BlinnPhongPassEffects:Effects.*"
  "BlinnPhongPassVisibilityCache:VisibilityCache.*"
  "BlinnPhongPassShadowCulling:PassShadowCulling.*"
  "BlinnPhongPassTransmission:Transmission.*"
  "BlinnPhongPassDepthPeeling:DepthPeeling.*"
  "BlinnPhongPassGeometryShaders:GeometryShaders.*"
  "BlinnPhongPassComposite:Composite.*"
  "BlinnPhongPassProgramBudget:ProgramBudget.*"
  "BlinnPhongPassHiddenFaces:HiddenFaces.*"
  "ShadingFigures:Figures.*")
foreach (_entry IN LISTS _vtkshading_rendering_tests)
  string(REPLACE ":" ";" _parts "${_entry}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _filter)
  add_test(NAME ${_name} COMMAND TestBlinnPhongPass --gtest_filter=${_filter})
  set_tests_properties(${_name} PROPERTIES LABELS "rendering" TIMEOUT 300)
  if (VTKSHADING_SANITIZE)
    # The sanitized build runs the GPU tests too (label "sanitized", in the asan preset), with
    # leak detection off: Mesa and Xlib keep allocations until exit that are not ours.
    set_tests_properties(${_name} PROPERTIES LABELS "rendering;sanitized" TIMEOUT 900
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif ()
endforeach ()

# Fault injection in the pass (vtkShadingTestHooks.h): Embree failures fall back to no shadows.
add_executable(TestPassFaults TestPassFaults.cxx)
target_link_libraries(TestPassFaults PRIVATE vtkShading::Shading vtkShadingRenderingCore
  vtkshading_testcommon GTest::gtest_main VTK::RenderingOpenGL2 VTK::FiltersSources
  VTK::FiltersCore)
target_include_directories(TestPassFaults PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS TestPassFaults MODULES VTK::RenderingOpenGL2)
add_test(NAME TestPassFaults COMMAND TestPassFaults)
set_tests_properties(TestPassFaults PROPERTIES LABELS "rendering" TIMEOUT 300)
if (VTKSHADING_SANITIZE)
  set_tests_properties(TestPassFaults PROPERTIES LABELS "rendering;sanitized"
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif ()
