// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingSceneLights.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

namespace vtkShadingScene
{

namespace
{
glm::dvec3 V3(const double v[3])
{
  return { v[0], v[1], v[2] };
}

glm::dvec3 TransformPoint(vtkMatrix4x4* m, const glm::dvec3& p)
{
  const double in[4] = { p.x, p.y, p.z, 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  return glm::dvec3(out[0], out[1], out[2]) / out[3];
}
}

std::vector<SceneLight> Lights(vtkRenderer* renderer, vtkShadingCore::Falloff falloff)
{
  std::vector<SceneLight> result;
  vtkCamera* cam = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> camToWorld;
  camToWorld->DeepCopy(cam->GetViewTransformMatrix());
  camToWorld->Invert();
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0.0))
    {
      continue;
    }
    SceneLight s;
    glm::dvec3 pos = V3(light->GetPosition()), focal = V3(light->GetFocalPoint());
    if (light->LightTypeIsHeadlight())
    {
      pos = V3(cam->GetPosition());
      focal = V3(cam->GetFocalPoint());
    }
    else if (light->LightTypeIsCameraLight())
    {
      pos = TransformPoint(camToWorld, pos);
      focal = TransformPoint(camToWorld, focal);
    }
    else if (vtkMatrix4x4* lm = light->GetTransformMatrix())
    {
      pos = TransformPoint(lm, pos);
      focal = TransformPoint(lm, focal);
    }
    s.FollowsCamera = !light->LightTypeIsSceneLight();
    s.FocalPoint = focal;
    vtkShadingCore::BlinnPhongLight& l = s.Light;
    l.DiffuseI = light->GetIntensity() * V3(light->GetDiffuseColor());
    l.SpecularI = light->GetIntensity() * V3(light->GetSpecularColor());
    l.Positional = light->GetPositional() != 0;
    l.Position = pos;
    l.Mode = falloff;
    l.Attenuation = V3(light->GetAttenuationValues());
    const glm::dvec3 axis = focal - pos;
    const double al = std::sqrt(glm::dot(axis, axis));
    // Towards the light; a light whose focal point is its position points down -z.
    l.ToLight = al > 0.0 ? -axis / al : glm::dvec3(0.0, 0.0, 1.0);
    l.Spot = l.Positional && light->GetConeAngle() < 90.0;
    l.SpotDirection = -l.ToLight;
    l.CosCone = std::cos(vtkMath::RadiansFromDegrees(light->GetConeAngle()));
    l.SpotExponent = std::max(0.0, light->GetExponent());
    result.push_back(s);
  }
  return result;
}

} // namespace vtkShadingScene
