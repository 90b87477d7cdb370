# Helpers shared by the example programs (vtkshade, the study) and, since Testing may use
# Examples, by the tests and benchmarks: real headers with their sources, one static library.
# Added by the top level before Examples/ and Testing/, whichever of them is built.

find_package(X11 REQUIRED)

# vtkshading_examples_common: the helpers' sources, built once. Helpers add their files with
# target_sources(vtkshading_examples_common PRIVATE ...); users link it and include the headers
# of this folder (e.g. "vtkShadingDisplay.h").
add_library(vtkshading_examples_common STATIC vtkShadingDisplay.cxx vtkShadingDisplay.h)
target_include_directories(vtkshading_examples_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# vtkShadingDisplay.cxx: the X connection (only that file includes Xlib).
target_link_libraries(vtkshading_examples_common PRIVATE X11::X11)

# vtkShadingTiming.h (NowMs, MedianMs, CPUModel) and vtkShadingAnalyticMeshes.h (analytic
# surfaces with exact normals), for the study, the benchmarks and the tests (the tests' INTERFACE
# target vtkshading_testcommon links this library).
target_sources(vtkshading_examples_common PRIVATE vtkShadingTiming.cxx vtkShadingTiming.h
  vtkShadingAnalyticMeshes.cxx vtkShadingAnalyticMeshes.h)
target_link_libraries(vtkshading_examples_common PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE vtkShadingRenderingCore) # vtkShadingFloat.h: Pi
