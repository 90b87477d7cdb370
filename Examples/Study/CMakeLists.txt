# vtkshading-study: the accuracy-cost study (see vtkshading-study.cxx and the README).
# The charts (vtkChartXY in a vtkContextView) pull in VTK::ViewsContext2D and, for the view's
# interactor, VTK::InteractionStyle: hence the top level's vtkshading_find_vtk_components.
vtkshading_find_vtk_components(FiltersCore FiltersSources FiltersModeling IOPLY IOImage
  RenderingOpenGL2 RenderingFreeType RenderingContextOpenGL2 ViewsContext2D ChartsCore
  InteractionStyle)

include("${CMAKE_CURRENT_SOURCE_DIR}/vtkShadingStudyModel.cmake")

# The float read-back (vtkFramebufferPass, RGBA32F): the study and its read-back test link it.
add_library(vtkshading_study_readback STATIC vtkShadingStudyReadback.cxx)
target_include_directories(vtkshading_study_readback PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkshading_study_readback PUBLIC VTK::RenderingOpenGL2 PRIVATE VTK::opengl)

add_executable(vtkshading-study
  vtkshading-study.cxx
  vtkShadingStudyArguments.cxx
  vtkShadingStudyMeasure.cxx
  vtkShadingStudyNormals.cxx
  vtkShadingStudyReport.cxx
  vtkShadingStudyRuns.cxx
  vtkShadingStudyScenes.cxx
  vtkShadingStudyVerdict.cxx)
target_compile_definitions(vtkshading-study PRIVATE
  VTKSHADING_DATA_DIR="${VTKSHADING_DATA_DIR}"
  VTKSHADING_INSTALLED_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATAROOTDIR}/vtkShading")
target_link_libraries(vtkshading-study PRIVATE vtkshading_study_model vtkshading_study_readback
  vtkshading_examples_common
  vtkShading::Shading VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOPLY
  VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingContextOpenGL2
  VTK::ViewsContext2D VTK::ChartsCore VTK::InteractionStyle)
vtk_module_autoinit(TARGETS vtkshading-study
  MODULES VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
install(TARGETS vtkshading-study RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
