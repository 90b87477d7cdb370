# vtkShading::Rendering (described by Rendering/vtk.module).

# The VTK-free core (TTK's base-library habit): the Blinn-Phong model (vtkBlinnPhongCore.h, GLM),
# the small float and sampling helpers, and the ray service over Embree. A static library that
# links no VTK and has no VTK headers on its include path, so the build enforces the separation;
# position-independent, for the module's shared library.
add_library(vtkShadingRenderingCore STATIC
  vtkShadingReference.cxx)
set_target_properties(vtkShadingRenderingCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vtkShadingRenderingCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(vtkShadingRenderingCore PUBLIC glm::glm PRIVATE embree)
target_compile_options(vtkShadingRenderingCore PRIVATE -ffp-contract=off)

# The model's GLSL twin, as strings (VTK's Rendering/OpenGL2 habit).
set(_vtkshading_glsl_sources)
set(_vtkshading_glsl_headers)
foreach (_glsl IN ITEMS )
  vtk_encode_string(
    INPUT "glsl/${_glsl}.glsl"
    HEADER_OUTPUT _vtkshading_glsl_header
    SOURCE_OUTPUT _vtkshading_glsl_source)
  list(APPEND _vtkshading_glsl_sources "${_vtkshading_glsl_source}")
  list(APPEND _vtkshading_glsl_headers "${_vtkshading_glsl_header}")
endforeach ()

vtk_module_add_module(vtkShading::Rendering
  CLASSES
    vtkBlinnPhongPass
    vtkShadingReferenceRenderer
  SOURCES
    vtkShadingSceneLights.cxx
    ${_vtkshading_glsl_sources}
  PRIVATE_HEADERS
    vtkBlinnPhongGLSL.h
    vtkShadingSceneLights.h
    ${_vtkshading_glsl_headers})
vtk_module_link(vtkShading::Rendering PRIVATE vtkShadingRenderingCore)
vtk_module_compile_options(vtkShading::Rendering PRIVATE -ffp-contract=off)
