# vtkShading::Rendering (described by Rendering/vtk.module). The file map is in ARCHITECTURE.md.

# The VTK-free core (TTK's base-library habit): the Blinn-Phong model, the enums, the float and
# sampling helpers, the ray service over Embree and the CPU reference's image loop. A static
# library that links no VTK and has no VTK headers on its include path, so the build enforces
# the separation (its tests link it alone); position-independent, for the module's library.
add_library(vtkShadingRenderingCore STATIC
  vtkBlinnPhongCore.h
  vtkShadingEnums.h
  vtkShadingFloat.h
  vtkShadingTestHooks.h
  vtkShadingSampling.h
  vtkShadingRayService.h
  vtkShadingRayService.cxx
  vtkShadingRayServiceInternals.h
  vtkShadingRayServicePoints.cxx
  vtkShadingRayServiceCulling.cxx
  vtkShadingShadowCulling.h
  vtkShadingShadowCulling.cxx
  vtkShadingHiddenFaces.h
  vtkShadingHiddenFaces.cxx
  vtkShadingShadowUmbra.cxx
  vtkShadingPrimaryLayer.h
  vtkShadingPrimaryLayer.cxx
  vtkShadingTransmission.h
  vtkShadingTransmission.cxx
  vtkShadingReference.h
  vtkShadingReference.cxx)
set_target_properties(vtkShadingRenderingCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vtkShadingRenderingCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(vtkShadingRenderingCore PUBLIC glm::glm PRIVATE embree)
# Determinism: no contraction into FMA, so every thread and inlined copy rounds the same way.
target_compile_options(vtkShadingRenderingCore PRIVATE -ffp-contract=off)

# The GLSL of the pass, as C strings (VTK's Rendering/OpenGL2 habit); vtkBlinnPhongModel.glsl is
# the one twin of vtkBlinnPhongCore.h.
set(_vtkshading_glsl_sources)
set(_vtkshading_glsl_headers)
foreach (_glsl IN ITEMS
    vtkBlinnPhongModel
    vtkBlinnPhongFragmentDec
    vtkBlinnPhongFaceNormalFS
    vtkBlinnPhongFace
    vtkBlinnPhongTriangleGS)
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
    vtkLightVisibility
    vtkShadingActorKeys
    vtkShadingReferenceRenderer
  NOWRAP_HEADERS
    vtkShadingEnums.h
    vtkShadingSurfaces.h
  SOURCES
    vtkShadingSurfaces.cxx
    vtkShadingSceneReader.cxx
    vtkBlinnPhongCompositeLayout.cxx
    vtkBlinnPhongFaceBuffers.cxx
    vtkBlinnPhongHiddenFaces.cxx
    vtkShadingSceneExtras.cxx
    vtkBlinnPhongScenePlan.cxx
    vtkBlinnPhongLightUniforms.cxx
    vtkBlinnPhongProgramBudget.cxx
    vtkBlinnPhongShaderBuilder.cxx
    vtkBlinnPhongVisibilityCache.cxx
    vtkBlinnPhongVisibilityStage.cxx
    vtkBlinnPhongVisibilityPixels.cxx
    vtkBlinnPhongVisibilityTexture.cxx
    vtkBlinnPhongPixelTriangles.cxx
    ${_vtkshading_glsl_sources}
  PRIVATE_HEADERS
    vtkShadingSceneReader.h
    vtkShadingSceneExtras.h
    vtkShadingSettingChecks.h
    vtkBlinnPhongCompositeLayout.h
    vtkBlinnPhongFaceBuffers.h
    vtkBlinnPhongHiddenFaces.h
    vtkBlinnPhongScenePlan.h
    vtkBlinnPhongLightUniforms.h
    vtkBlinnPhongProgramBudget.h
    vtkBlinnPhongMapperAccess.h
    vtkBlinnPhongShaderBuilder.h
    vtkBlinnPhongVisibilityCache.h
    vtkBlinnPhongPixelTriangles.h
    vtkBlinnPhongVisibilityBatch.h
    vtkBlinnPhongVisibilityStage.h
    vtkBlinnPhongVisibilityTexture.h
    ${_vtkshading_glsl_headers})
vtk_module_link(vtkShading::Rendering PRIVATE vtkShadingRenderingCore)
vtk_module_compile_options(vtkShading::Rendering PRIVATE -ffp-contract=off)
