// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongScenePlan
 * @brief   Stage 1 of a vtkBlinnPhongPass frame: what the scene needs this frame.
 *
 * Made from the scene itself (its lights, through the scene reader, and its materials): which
 * terms and effects the shaders compile in (only those), and whether any ray is cast. Its Key()
 * is the pass's GetShaderVariantKey(), its Defines() the #defines in front of the model's GLSL
 * (glsl/vtkBlinnPhongModel.glsl). Private to the pass (not installed).
 */
#ifndef vtkBlinnPhongScenePlan_h
#define vtkBlinnPhongScenePlan_h

#include "vtkShadingEnums.h"
#include "vtkShadingSceneReader.h"

#include <string>
#include <vector>

class vtkBlinnPhongScenePlan
{
public:
  /// The pass settings the plan depends on.
  struct Settings
  {
    vtkShadingCore::ShadingFrequency Frequency = vtkShadingCore::ShadingFrequency::Fragment;
    vtkShadingCore::Falloff Falloff = vtkShadingCore::Falloff::InverseSquare;
    int MaximumNumberOfLights = 16;
    bool UseShadows = false; ///< vtkRenderer::GetUseShadows()
    int AmbientOcclusionSamples = 0;
  };

  /// The plan of a frame whose first `numberOfLights` lights of `lights` are evaluated.
  static vtkBlinnPhongScenePlan Make(const std::vector<vtkShadingScene::SceneLight>& lights,
    int numberOfLights, const vtkShadingScene::SceneMaterials& materials, const Settings& settings);

  int Lights = 0;
  bool Ambient = false;  ///< Ia != 0 and some lit prop has ka > 0
  bool Specular = false; ///< some lit prop has ks > 0 and some light a specular colour
  bool Positional = false;
  bool Spot = false;
  /// Each evaluated light's kind, fixed at compile time: 'd' directional, 'p' positional, 's'
  /// spot (the shader tests no light's kind per fragment).
  std::string LightKinds;
  bool VTKFalloff = false;
  bool Shadows = false;      ///< UseShadows, a light with ShadowAttenuation > 0, and a lit surface
  bool AO = false;           ///< AmbientOcclusionSamples > 0 and an ambient term
  bool Transmission = false; ///< rays are cast and some lit prop is translucent (opacity < 1)
  vtkShadingCore::ShadingFrequency Frequency = vtkShadingCore::ShadingFrequency::Fragment;
  int MaximumNumberOfLights = 16;

  /// E.g. "Fragment lights=2 ambient diffuse specular falloff=1/r^2 shadows".
  std::string Key() const;
  /// The #defines of the model's GLSL (BP_NUMBER_OF_LIGHTS, BP_SPECULAR, ...).
  std::string Defines() const;
  /// Whether the frame casts rays (shadows or ambient occlusion).
  bool Rays() const { return this->Shadows || this->AO; }
};

#endif
