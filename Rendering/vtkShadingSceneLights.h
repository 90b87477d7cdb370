// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingSceneLights.h
 * @brief  A vtkRenderer's lights as lights of the shading model (vtkBlinnPhongCore.h).
 *
 * The one place that reads VTK's lights for vtkShading: vtkBlinnPhongPass (which moves them to
 * view coordinates for its uniforms) and vtkShadingReferenceRenderer (which shades in world
 * coordinates) both call it, so the GPU and the CPU reference see the same lights.
 */
#ifndef vtkShadingSceneLights_h
#define vtkShadingSceneLights_h

#include "vtkBlinnPhongCore.h"
#include "vtkShadingModule.h" // for export macro

#include <vector>

class vtkRenderer;

namespace vtkShadingScene
{

struct SceneLight
{
  /// The model light, in world coordinates (Position is set for every light).
  vtkShadingCore::BlinnPhongLight Light;
  /// The light's focal point in world coordinates.
  glm::dvec3 FocalPoint{ 0.0 };
  /// Headlights and camera lights follow the camera (scene lights do not).
  bool FollowsCamera = false;
};

/**
 * The switched-on lights of `renderer` with a positive intensity, in world coordinates:
 * headlights at the camera looking at its focal point, camera lights through the camera's
 * inverse view transform, scene lights through their transform matrix. I = Intensity x
 * DiffuseColor (diffuse) and x SpecularColor (specular); positional lights fall off by
 * `falloff`; positional lights with a cone angle below 90 degrees are spots, as in VTK.
 */
VTKSHADING_EXPORT std::vector<SceneLight> Lights(
  vtkRenderer* renderer, vtkShadingCore::Falloff falloff);

} // namespace vtkShadingScene

#endif
