# The vtkShading::Shading module's library (described by the top-level vtk.module).
set(_vtkshading_classes
  vtkVertexNormals)
set(_vtkshading_headers
  vtkShadingNormalsCore.h)
vtk_module_add_module(vtkShading::Shading
  CLASSES ${_vtkshading_classes}
  HEADERS ${_vtkshading_headers})
vtk_module_include(vtkShading::Shading
  PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/Rendering>")
# Determinism: no contraction into FMA, so every thread and inlined copy rounds the same way.
vtk_module_compile_options(vtkShading::Shading PRIVATE -ffp-contract=off)
