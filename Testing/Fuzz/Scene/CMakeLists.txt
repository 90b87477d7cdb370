# Fuzz harness 2: scenes -> the CPU reference renderer and the ray service (FuzzScene.cxx).
vtkshading_add_fuzzer(NAME scene
  SOURCES FuzzScene.cxx
  LIBRARIES vtkShading::Shading vtkShadingRenderingCore vtkshading_fuzz_input VTK::RenderingCore
    VTK::CommonDataModel)
