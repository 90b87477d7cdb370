# Fuzz harness 5: vtkLightVisibility (FuzzLightVisibility.cxx).
vtkshading_add_fuzzer(NAME lightvisibility
  SOURCES FuzzLightVisibility.cxx
  LIBRARIES vtkShading::Shading vtkshading_fuzz_input VTK::RenderingCore VTK::CommonDataModel)
