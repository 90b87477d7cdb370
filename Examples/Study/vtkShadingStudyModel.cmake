# vtkshading_study_model: the study's VTK-free model, header-only: the analytic truth
# (vtkShadingStudyTruth.h) and the image error (vtkShadingStudyMetrics.h). vtkshading-study and
# its tests (Testing/Study) link it. Included by this folder's CMakeLists.txt and, where the
# examples are not built (the asan preset builds the tests alone), by Testing/Study's.
include_guard(GLOBAL)
add_library(vtkshading_study_model INTERFACE)
target_include_directories(vtkshading_study_model INTERFACE "${CMAKE_CURRENT_LIST_DIR}")
# The truth uses the rendering core (vtkBlinnPhongCore.h, vtkShadingFloat.h).
target_link_libraries(vtkshading_study_model INTERFACE vtkShadingRenderingCore)
