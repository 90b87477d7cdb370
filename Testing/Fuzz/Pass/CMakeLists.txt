# Fuzz harness 3: vtkBlinnPhongPass in an offscreen window (FuzzPass.cxx); needs an X display
# (run under xvfb-run -a), so its tests carry the "rendering" label too. Each input renders up to
# three frames: the replay runs 300 random inputs, not the default count. Leak detection is off
# as for the GPU tests (Mesa and Xlib keep allocations until exit that are not ours).
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
vtkshading_add_fuzzer(NAME pass
  SOURCES FuzzPass.cxx
  LIBRARIES vtkShading::Shading vtkshading_fuzz_input VTK::RenderingOpenGL2 VTK::RenderingCore
    OpenGL::OpenGL
  REPLAY_ARGS --random 300
  LABELS rendering)
set(_pass_targets vtkshading-fuzz-replay-pass)
set(_pass_tests fuzz-replay-pass)
if (TARGET vtkshading-fuzz-pass)
  list(APPEND _pass_targets vtkshading-fuzz-pass)
  list(APPEND _pass_tests fuzz-pass)
endif ()
vtk_module_autoinit(TARGETS ${_pass_targets} MODULES VTK::RenderingOpenGL2)
set_tests_properties(${_pass_tests} PROPERTIES TIMEOUT 900
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
