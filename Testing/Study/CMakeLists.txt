# The accuracy-cost study's tests (label "study"): the analytic truth and the error metrics
# (GoogleTest, no display needed), and a smoke run of vtkshading-study on its smallest levels
# with a check of everything it writes (needs an X display: run ctest under xvfb-run -a).
find_package(VTK 9.1 REQUIRED COMPONENTS IOImage CommonCore CommonDataModel)

# The study's model (Examples/Study: truth and metrics, VTK-free); defined here where the examples
# are not built. TestStudyTruth also compares with vtkBlinnPhongCore.h (the VTK-free core).
include("${PROJECT_SOURCE_DIR}/Examples/Study/vtkShadingStudyModel.cmake")
foreach (_test IN ITEMS TestStudyTruth TestStudyMetrics)
  add_executable(${_test} ${_test}.cxx)
  target_link_libraries(${_test} PRIVATE vtkshading_study_model vtkShadingRenderingCore
    GTest::gtest_main)
  add_test(NAME ${_test} COMMAND ${_test})
  set_tests_properties(${_test} PROPERTIES LABELS "study;unit")
endforeach ()

add_executable(vtkshading-study-check vtkshading-study-check.cxx)
target_link_libraries(vtkshading-study-check PRIVATE VTK::IOImage VTK::CommonDataModel
  VTK::CommonCore)

if (NOT TARGET vtkshading-study)
  return ()
endif ()
# The float read-back of the study's GPU images (needs a display).
add_executable(TestStudyFloatReadback TestStudyFloatReadback.cxx)
target_link_libraries(TestStudyFloatReadback PRIVATE vtkshading_study_readback
  VTK::FiltersSources VTK::RenderingOpenGL2 GTest::gtest_main)
vtk_module_autoinit(TARGETS TestStudyFloatReadback MODULES VTK::RenderingOpenGL2)
add_test(NAME TestStudyFloatReadback COMMAND TestStudyFloatReadback)
set_tests_properties(TestStudyFloatReadback PROPERTIES LABELS "study;rendering")

set(_dir "${CMAKE_CURRENT_BINARY_DIR}/smoke")
add_test(NAME StudySmoke.Run COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:vtkshading-study>"
  "-DDIR=${_dir}" -P "${CMAKE_CURRENT_SOURCE_DIR}/RunStudy.cmake")
set_tests_properties(StudySmoke.Run PROPERTIES LABELS "study;rendering" TIMEOUT 600
  FIXTURES_SETUP study_smoke)
add_test(NAME StudySmoke.Check COMMAND vtkshading-study-check "${_dir}")
set_tests_properties(StudySmoke.Check PROPERTIES LABELS "study;rendering"
  FIXTURES_REQUIRED study_smoke)
# The checker must reject a folder whose error rises with tessellation or whose files are broken.
add_test(NAME StudySmoke.CheckRejectsBroken COMMAND "${CMAKE_COMMAND}"
  "-DCHECKER=$<TARGET_FILE:vtkshading-study-check>" "-DDIR=${_dir}"
  "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/broken" -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckRejects.cmake")
set_tests_properties(StudySmoke.CheckRejectsBroken PROPERTIES LABELS "study;rendering"
  FIXTURES_REQUIRED study_smoke)
