# The soak run of vtkBlinnPhongPass (vtkshading-soak.cxx): memory growth and released GL and
# Embree objects over many frames. CTest runs a short version (label "soak;rendering"); the
# 10,000-frame figures come from running the executable with its defaults (see the README).
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
add_executable(vtkshading-soak vtkshading-soak.cxx)
target_link_libraries(vtkshading-soak PRIVATE vtkShading::Shading vtkShadingRenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::FiltersSources OpenGL::OpenGL)
vtk_module_autoinit(TARGETS vtkshading-soak MODULES VTK::RenderingOpenGL2)
add_test(NAME SoakShort COMMAND vtkshading-soak --frames 600 --warmup 200 --max-growth 5
  --report-every 200)
set_tests_properties(SoakShort PROPERTIES LABELS "soak;rendering" TIMEOUT 600)
