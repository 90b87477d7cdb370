// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongScenePlan.h"

#include <sstream>

//------------------------------------------------------------------------------
vtkBlinnPhongScenePlan vtkBlinnPhongScenePlan::Make(
  const std::vector<vtkShadingScene::SceneLight>& lights, int numberOfLights,
  const vtkShadingScene::SceneMaterials& materials, const Settings& settings)
{
  vtkBlinnPhongScenePlan plan;
  plan.Frequency = settings.Frequency;
  plan.MaximumNumberOfLights = settings.MaximumNumberOfLights;
  plan.Lights = numberOfLights;
  bool specularLight = false, shadowLight = false;
  for (int i = 0; i < numberOfLights; ++i)
  {
    const vtkShadingCore::BlinnPhongLight& l = lights[i].Light;
    plan.Positional = plan.Positional || l.Positional;
    plan.Spot = plan.Spot || l.Spot;
    plan.LightKinds += l.Positional ? (l.Spot ? 's' : 'p') : 'd';
    specularLight = specularLight || l.SpecularI != glm::dvec3(0.0);
    shadowLight = shadowLight || l.ShadowAttenuation > 0.0;
  }
  plan.VTKFalloff = plan.Positional && settings.Falloff == vtkShadingCore::Falloff::VTKAttenuation;
  plan.Ambient = materials.Ambient;
  plan.Specular = specularLight && materials.Specular;
  plan.Shadows = settings.UseShadows && shadowLight && materials.AnySurface;
  plan.AO = settings.AmbientOcclusionSamples > 0 && plan.Ambient;
  plan.Transmission = plan.Rays() && materials.Translucent;
  return plan;
}

//------------------------------------------------------------------------------
std::string vtkBlinnPhongScenePlan::Key() const
{
  std::ostringstream k;
  k << vtkShadingCore::FrequencyName(static_cast<int>(this->Frequency))
    << " lights=" << this->Lights;
  if (this->Ambient)
  {
    k << " ambient";
  }
  if (this->Lights > 0)
  {
    k << " diffuse";
  }
  if (this->Specular)
  {
    k << " specular";
  }
  if (this->Positional)
  {
    k << (this->VTKFalloff ? " falloff=vtk" : " falloff=1/r^2") << (this->Spot ? " spot" : "")
      << " kinds=" << this->LightKinds;
  }
  if (this->Shadows)
  {
    k << " shadows";
  }
  if (this->AO)
  {
    k << " ao";
  }
  if (this->Transmission)
  {
    k << " transmission";
  }
  return k.str();
}

//------------------------------------------------------------------------------
std::string vtkBlinnPhongScenePlan::Defines() const
{
  std::ostringstream d;
  d << "#define BP_MAX_LIGHTS " << this->MaximumNumberOfLights << "\n"
    << "#define BP_NUMBER_OF_LIGHTS " << this->Lights << "\n";
  if (this->Specular)
  {
    d << "#define BP_SPECULAR\n";
  }
  if (this->Positional)
  {
    d << "#define BP_POSITIONAL\n";
    // 0 directional, 1 positional, 2 spot: a constant array, indexed by the unrolled loop.
    d << "#define BP_LIGHT_KINDS int[](";
    for (size_t i = 0; i < this->LightKinds.size(); ++i)
    {
      const char c = this->LightKinds[i];
      d << (i ? "," : "") << (c == 's' ? 2 : (c == 'p' ? 1 : 0));
    }
    d << ")\n";
    if (this->VTKFalloff)
    {
      d << "#define BP_FALLOFF_VTK\n";
    }
    if (this->Spot)
    {
      d << "#define BP_SPOT\n";
    }
  }
  if (this->Shadows)
  {
    d << "#define BP_SHADOWS\n";
  }
  if (this->AO)
  {
    d << "#define BP_AO\n";
  }
  return d.str();
}
