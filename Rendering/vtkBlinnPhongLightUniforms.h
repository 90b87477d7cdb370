// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongLightUniforms
 * @brief   Stage 2 of a vtkBlinnPhongPass frame: the renderer's lights as the shaders' uniforms.
 *
 * Update() reads the renderer's lights through the scene reader (world coordinates, shared with
 * the CPU reference) and its ambient, and moves them to view coordinates; Apply() sets them, the
 * falloff and the actor's SPECULAR_POWER (vtkShadingActorKeys) on a program this pass rewrote.
 * Private to the pass (not installed).
 */
#ifndef vtkBlinnPhongLightUniforms_h
#define vtkBlinnPhongLightUniforms_h

#include "vtkShadingSceneReader.h"

#include <vector>

class vtkObject;
class vtkProp;
class vtkRenderer;
class vtkShaderProgram;

class vtkBlinnPhongLightUniforms
{
public:
  static constexpr int MaximumNumberOfLights = 16;

  /// Reads `renderer`'s lights and ambient; lights past MaximumNumberOfLights are ignored, with
  /// one warning from `owner` for its lifetime.
  void Update(vtkRenderer* renderer, vtkObject* owner);

  /// Sets the uniforms on `program` (falloff: vtkShadingCore::Falloff; minimumDistance > 0).
  void Apply(vtkShaderProgram* program, vtkProp* prop, int falloff, double minimumDistance,
    vtkObject* owner) const;

  /// The evaluated lights, world coordinates (the first NumberOfLights of all that are on).
  const std::vector<vtkShadingScene::SceneLight>& GetSceneLights() const { return this->World; }
  int GetNumberOfLights() const { return this->NumberOfLights; }
  const float* GetAmbient() const { return this->Ambient; }

private:
  void SetLight(int i, const vtkShadingScene::SceneLight& sl, const double position[3],
    const double focalPoint[3]);

  std::vector<vtkShadingScene::SceneLight> World;
  int NumberOfLights = 0;
  float Position[MaximumNumberOfLights][3] = {};
  float ToLight[MaximumNumberOfLights][3] = {};
  float DiffuseI[MaximumNumberOfLights][3] = {};
  float SpecularI[MaximumNumberOfLights][3] = {};
  float Attenuation[MaximumNumberOfLights][3] = {};
  float CosCone[MaximumNumberOfLights] = {};
  float SpotExponent[MaximumNumberOfLights] = {};
  float SpotDirection[MaximumNumberOfLights][3] = {};
  float Ambient[3] = { 1.f, 1.f, 1.f };
  bool WarnedTooManyLights = false;
};

#endif
