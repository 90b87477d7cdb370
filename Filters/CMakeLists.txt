# The vtkShading::Shading module's library (described by the top-level vtk.module).
set(_vtkshading_classes
  vtkVertexNormals
  ../Rendering/vtkShadingReferenceRenderer
  ../Rendering/vtkBlinnPhongPass)
# The VTK-free cores are installed but not wrapped (VTK's wrapping tools cannot parse GLM).
set(_vtkshading_nowrap_headers
  vtkShadingNormalsCore.h
  ../Rendering/vtkBlinnPhongCore.h
  ../Rendering/vtkShadingReference.h
  ../Rendering/vtkShadingSceneLights.h)
# The CPU reference renderer: VTK-free (Embree + GLM), compiled into the module's library.
set(_vtkshading_sources
  ../Rendering/vtkShadingReference.cxx
  ../Rendering/vtkShadingSceneLights.cxx)
vtk_module_add_module(vtkShading::Shading
  CLASSES ${_vtkshading_classes}
  SOURCES ${_vtkshading_sources}
  NOWRAP_HEADERS ${_vtkshading_nowrap_headers})
vtk_module_include(vtkShading::Shading
  PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/Rendering>")
# The shading core's GLM headers are part of the public interface (header-only).
vtk_module_link(vtkShading::Shading PUBLIC glm::glm PRIVATE embree)
# Determinism: no contraction into FMA, so every thread and inlined copy rounds the same way.
vtk_module_compile_options(vtkShading::Shading PRIVATE -ffp-contract=off)
