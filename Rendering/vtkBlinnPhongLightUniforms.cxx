// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongLightUniforms.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShadingActorKeys.h"
#include "vtkTransform.h"

#include <cmath>

//------------------------------------------------------------------------------
void vtkBlinnPhongLightUniforms::Update(vtkRenderer* ren, vtkObject* owner)
{
  // View coordinates, from the renderer's lights (their geometry was updated to follow the
  // camera before the render passes run); camera lights also go through the user transform.
  vtkMatrix4x4* view = ren->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkTransform* userLight = nullptr;
  if (vtkOpenGLRenderer* oren = vtkOpenGLRenderer::SafeDownCast(ren))
  {
    userLight = oren->GetUserLightTransform();
  }
  auto toView = [&](const glm::dvec3& w, bool followsCamera, double out[3])
  {
    const double p[4] = { w.x, w.y, w.z, 1.0 };
    double q[4];
    view->MultiplyPoint(p, q);
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    if (followsCamera && userLight)
    {
      userLight->TransformPoint(out, out);
    }
  };

  const double* ia = ren->GetAmbient();
  for (int k = 0; k < 3; ++k)
  {
    this->Ambient[k] = static_cast<float>(ia[k]);
  }
  // Falloff is a uniform: the lights are read once for both laws.
  this->World = vtkShadingScene::Lights(ren, vtkShadingCore::Falloff::InverseSquare);
  if (static_cast<int>(this->World.size()) > MaximumNumberOfLights)
  {
    if (!this->WarnedTooManyLights)
    {
      vtkWarningWithObjectMacro(
        owner, "More than " << MaximumNumberOfLights << " lights are on; the others are ignored.");
      this->WarnedTooManyLights = true;
    }
    this->World.resize(MaximumNumberOfLights);
  }
  this->NumberOfLights = static_cast<int>(this->World.size());
  for (int i = 0; i < this->NumberOfLights; ++i)
  {
    const vtkShadingScene::SceneLight& sl = this->World[i];
    double pos[3], focal[3];
    toView(sl.Light.Position, sl.FollowsCamera, pos);
    toView(sl.FocalPoint, sl.FollowsCamera, focal);
    this->SetLight(i, sl, pos, focal);
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongLightUniforms::SetLight(
  int i, const vtkShadingScene::SceneLight& sl, const double pos[3], const double focal[3])
{
  const vtkShadingCore::BlinnPhongLight& light = sl.Light;
  double toLight[3] = { pos[0] - focal[0], pos[1] - focal[1], pos[2] - focal[2] };
  double len =
    std::sqrt(toLight[0] * toLight[0] + toLight[1] * toLight[1] + toLight[2] * toLight[2]);
  if (!(len > 0.0))
  {
    toLight[0] = toLight[1] = 0.0;
    toLight[2] = len = 1.0;
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Position[i][k] = static_cast<float>(pos[k]);
    this->ToLight[i][k] = static_cast<float>(toLight[k] / len);
    this->SpotDirection[i][k] = -this->ToLight[i][k];
    this->DiffuseI[i][k] = static_cast<float>(light.DiffuseI[k]);
    this->SpecularI[i][k] = static_cast<float>(light.SpecularI[k]);
    this->Attenuation[i][k] = static_cast<float>(light.Attenuation[k]);
  }
  this->CosCone[i] = static_cast<float>(light.CosCone);
  this->SpotExponent[i] = static_cast<float>(light.SpotExponent);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongLightUniforms::Apply(vtkShaderProgram* program, vtkProp* prop, int falloff,
  double minimumDistance, vtkObject* owner) const
{
  program->SetUniform3f("bpAmbientLight", this->Ambient);
  const int n = MaximumNumberOfLights;
  program->SetUniform3fv("bpLightPosition", n, this->Position);
  program->SetUniform3fv("bpLightToLight", n, this->ToLight);
  program->SetUniform3fv("bpLightDiffuseI", n, this->DiffuseI);
  program->SetUniform3fv("bpLightSpecularI", n, this->SpecularI);
  program->SetUniform3fv("bpLightAttenuation", n, this->Attenuation);
  program->SetUniform1fv("bpLightCosCone", n, this->CosCone);
  program->SetUniform1fv("bpLightSpotExponent", n, this->SpotExponent);
  program->SetUniform3fv("bpLightSpotDirection", n, this->SpotDirection);
  program->SetUniformi("bpFalloff", falloff);
  program->SetUniformf("bpMinDistance2", static_cast<float>(minimumDistance * minimumDistance));

  // The actor's specular power key lifts vtkProperty's [0, 128] limit.
  float power = -1.f;
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkInformation* keys = actor ? actor->GetPropertyKeys() : nullptr;
  if (keys && keys->Has(vtkShadingActorKeys::SPECULAR_POWER()))
  {
    const double p = keys->Get(vtkShadingActorKeys::SPECULAR_POWER());
    if (std::isfinite(p) && p >= 0.0)
    {
      power = static_cast<float>(p);
    }
    else
    {
      vtkErrorWithObjectMacro(
        owner, "Ignoring the invalid SPECULAR_POWER " << p << " of an actor.");
    }
  }
  program->SetUniformf("bpSpecularPowerOverride", power);
}
