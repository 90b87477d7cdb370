add_executable(vtkshading-bench-normals BenchVertexNormals.cxx)
target_link_libraries(vtkshading-bench-normals PRIVATE vtkShading::Shading vtkshading_testcommon
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOPLY)
# A quick run of the benchmark executable keeps it working (a smoke test, no timing asserted).
add_test(NAME BenchVertexNormalsSmoke COMMAND vtkshading-bench-normals --quick)
set_tests_properties(BenchVertexNormalsSmoke PROPERTIES LABELS "bench")

# Rays per second of the shadow stage (RayService::ComputeVisibility, as
# vtkBlinnPhongPass runs it) against raw Embree rtcOccluded1M / rtcOccluded1 on the same rays.
# It links Embree itself for the raw traces (the module links it privately).
add_executable(vtkshading-bench-rays BenchShadowRays.cxx)
target_link_libraries(vtkshading-bench-rays PRIVATE vtkShading::Shading vtkShadingRenderingCore
  vtkshading_testcommon
  embree VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOPLY)
add_test(NAME BenchShadowRaysSmoke COMMAND vtkshading-bench-rays --quick)
set_tests_properties(BenchShadowRaysSmoke PROPERTIES LABELS "bench")

# Rays per second of vtkLightVisibility (1 light, 4 lights, AO 16 on ~1 M receiver points)
# against raw Embree rtcOccluded1M on the same rays (reconstructed through the ray service, which
# the benchmark includes from the rendering core), linked like vtkshading-bench-rays.
add_executable(vtkshading-bench-visibility BenchLightVisibility.cxx)
target_link_libraries(vtkshading-bench-visibility PRIVATE vtkShading::Shading
  vtkShadingRenderingCore vtkshading_testcommon
  embree VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOPLY)
add_test(NAME BenchLightVisibilitySmoke COMMAND vtkshading-bench-visibility --quick)
set_tests_properties(BenchLightVisibilitySmoke PROPERTIES LABELS "bench")

# Frame time of vtkBlinnPhongPass against stock VTK shading (renders: run under `xvfb-run -a`).
# Built with the rendering tests, linked like them (not InteractionStyle, see
# Testing/Rendering/CMakeLists.txt). option() here as Testing/ adds this directory first.
option(VTKSHADING_BUILD_RENDERING_TESTS "Build the rendering tests" ON)
if (VTKSHADING_BUILD_RENDERING_TESTS)
  find_package(VTK 9.1 REQUIRED COMPONENTS RenderingOpenGL2 FiltersSources)
  find_package(X11 REQUIRED)
  add_executable(vtkshading-bench-pass BenchBlinnPhongPass.cxx)
  target_link_libraries(vtkshading-bench-pass PRIVATE vtkShading::Shading vtkshading_testcommon
    vtkshading_examples_common
    VTK::RenderingOpenGL2 VTK::FiltersSources X11::X11)
  vtk_module_autoinit(TARGETS vtkshading-bench-pass MODULES VTK::RenderingOpenGL2)
  add_test(NAME BenchBlinnPhongPassSmoke COMMAND vtkshading-bench-pass --quick)
  set_tests_properties(BenchBlinnPhongPassSmoke PROPERTIES LABELS "bench" TIMEOUT 300)
endif ()

# Shadows during a camera orbit with the visibility cache: frame time with shadows over the
# shadow-free frame at each frequency, interleaved with an A/A control (issue 12).
if (VTKSHADING_BUILD_RENDERING_TESTS)
  add_executable(vtkshading-bench-cache BenchVisibilityCache.cxx)
  target_link_libraries(vtkshading-bench-cache PRIVATE vtkShading::Shading
    vtkshading_examples_common VTK::RenderingOpenGL2 VTK::FiltersSources X11::X11)
  vtk_module_autoinit(TARGETS vtkshading-bench-cache MODULES VTK::RenderingOpenGL2)
  add_test(NAME BenchVisibilityCacheSmoke COMMAND vtkshading-bench-cache --quick)
  set_tests_properties(BenchVisibilityCacheSmoke PROPERTIES LABELS "bench" TIMEOUT 300)
endif ()
