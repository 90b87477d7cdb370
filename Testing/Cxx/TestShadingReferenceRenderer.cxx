// SPDX-License-Identifier: BSD-3-Clause
// vtkShadingReferenceRenderer: the VTK adapter reads a renderer's scene like the render pass.
#include "vtkBlinnPhongCore.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkShadingTestUtilities.h"
#include "vtkVertexNormals.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using glm::dvec3;

namespace
{
struct Scene
{
  vtkNew<vtkSphereSource> Sphere;
  vtkNew<vtkVertexNormals> Normals;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  Scene()
  {
    this->Sphere->SetRadius(1.0);
    this->Sphere->SetThetaResolution(48);
    this->Sphere->SetPhiResolution(24);
    this->Normals->SetInputConnection(this->Sphere->GetOutputPort());
    this->Normals->SetWeightingToMax();
    this->Normals->Update();
    this->Mapper->SetInputConnection(this->Normals->GetOutputPort());
    this->Actor->SetMapper(this->Mapper);
    vtkProperty* p = this->Actor->GetProperty();
    p->SetAmbient(0.2);
    p->SetAmbientColor(1.0, 0.5, 0.25);
    p->SetDiffuse(0.7);
    p->SetDiffuseColor(0.8, 0.6, 0.4);
    p->SetSpecular(0.4);
    p->SetSpecularColor(1.0, 1.0, 1.0);
    p->SetSpecularPower(60.0);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->SetAmbient(0.5, 0.5, 0.5);
    this->Renderer->SetBackground(0.1, 0.2, 0.3);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(0, 0, 4);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(30.0);
  }
};

int Channel(vtkImageData* img, int i, int j, int k)
{
  return static_cast<unsigned char*>(img->GetScalarPointer(i, j, 0))[k];
}
}

TEST(ShadingReferenceRenderer, CentrePixelEqualsTheModel)
{
  Scene s;
  vtkNew<vtkLight> light; // a positional scene light
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetPosition(0.5, 0.5, 3.0);
  light->SetFocalPoint(0, 0, 0);
  light->SetConeAngle(90.0);
  light->SetIntensity(6.0);
  light->SetColor(1.0, 0.9, 0.8);
  s.Renderer->AddLight(light);
  vtkNew<vtkShadingReferenceRenderer> ref;
  vtkNew<vtkImageData> img, ids;
  ASSERT_TRUE(ref->Render(s.Renderer, 101, 101, img, ids));
  EXPECT_EQ(ref->GetNumberOfBVHBuilds(), 1);
  // The ray through the centre pixel hits the sphere close to (0, 0, 1) (pixel 50 is centred).
  vtkShadingCore::BlinnPhongMaterial m;
  m.Ambient = 0.2 * dvec3(1.0, 0.5, 0.25);
  m.Diffuse = 0.7 * dvec3(0.8, 0.6, 0.4);
  m.Specular = 0.4 * dvec3(1.0);
  m.Power = 60.0;
  vtkShadingCore::BlinnPhongLight l;
  l.Positional = true;
  l.Position = dvec3(0.5, 0.5, 3.0);
  l.DiffuseI = l.SpecularI = 6.0 * dvec3(1.0, 0.9, 0.8);
  const dvec3 c = vtkShadingCore::Clamp01(vtkShadingCore::BlinnPhong(
    dvec3(0, 0, 1), dvec3(0, 0, 1), dvec3(0, 0, 4), m, { l }, dvec3(0.5)));
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(Channel(img, 50, 50, k), c[k] * 255.0, 2.0) << k;
  }
  EXPECT_GE(static_cast<int*>(ids->GetScalarPointer(50, 50, 0))[0], 0);
  // Corners show the background.
  EXPECT_EQ(Channel(img, 0, 0, 0), 26);
  EXPECT_EQ(static_cast<int*>(ids->GetScalarPointer(0, 0, 0))[0], -1);
}

TEST(ShadingReferenceRenderer, HeadlightAndCameraLightFollowTheCamera)
{
  // A headlight and a camera light at the camera give the same image, from any camera position.
  vtkNew<vtkImageData> a, b;
  for (int which = 0; which < 2; ++which)
  {
    Scene s;
    vtkCamera* cam = s.Renderer->GetActiveCamera();
    cam->SetPosition(2.0, 1.0, 3.0);
    vtkNew<vtkLight> light;
    if (which == 0)
    {
      light->SetLightTypeToHeadlight();
    }
    else
    {
      light->SetLightTypeToCameraLight();
      light->SetPosition(0, 0, 1);
      light->SetFocalPoint(0, 0, 0);
    }
    s.Renderer->AddLight(light);
    vtkNew<vtkShadingReferenceRenderer> ref;
    ASSERT_TRUE(ref->Render(s.Renderer, 64, 64, which == 0 ? a.Get() : b.Get()));
  }
  int worst = 0, lit = 0;
  for (int j = 0; j < 64; ++j)
  {
    for (int i = 0; i < 64; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(Channel(a, i, j, k) - Channel(b, i, j, k)));
      }
      lit += Channel(a, i, j, 0) > 100 ? 1 : 0;
    }
  }
  EXPECT_LE(worst, 1);
  EXPECT_GT(lit, 100);
}

TEST(ShadingReferenceRenderer, FrequenciesDifferAndTranslationDoesNot)
{
  Scene s;
  s.Sphere->SetThetaResolution(10);
  s.Sphere->SetPhiResolution(6);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetConeAngle(90.0);
  light->SetPosition(1.0, 1.5, 3.0);
  light->SetIntensity(8.0);
  s.Renderer->AddLight(light);
  vtkNew<vtkShadingReferenceRenderer> ref;
  vtkNew<vtkImageData> face, vert, frag, far;
  ref->SetFrequencyToFace();
  ASSERT_TRUE(ref->Render(s.Renderer, 80, 80, face));
  ref->SetFrequencyToVertex();
  ASSERT_TRUE(ref->Render(s.Renderer, 80, 80, vert));
  ref->SetFrequencyToFragment();
  ASSERT_TRUE(ref->Render(s.Renderer, 80, 80, frag));
  auto diff = [](vtkImageData* x, vtkImageData* y)
  {
    long long d = 0;
    for (int j = 0; j < 80; ++j)
    {
      for (int i = 0; i < 80; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          d += std::abs(Channel(x, i, j, k) - Channel(y, i, j, k));
        }
      }
    }
    return d / (80.0 * 80.0 * 3.0);
  };
  EXPECT_GT(diff(face, vert), 1.0);
  EXPECT_GT(diff(vert, frag), 0.3);
  // Move actor, light and camera by 1e5: the same image.
  s.Actor->SetPosition(1e5, -1e5, 1e5);
  light->SetPosition(1e5 + 1.0, -1e5 + 1.5, 1e5 + 3.0);
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->SetPosition(1e5, -1e5, 1e5 + 4);
  cam->SetFocalPoint(1e5, -1e5, 1e5);
  ASSERT_TRUE(ref->Render(s.Renderer, 80, 80, far));
  EXPECT_LT(diff(frag, far), 0.05);
}

TEST(ShadingReferenceRenderer, RejectsWhatItCannotRender)
{
  Scene s;
  vtkNew<vtkShadingReferenceRenderer> ref;
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(ref);
  vtkNew<vtkImageData> img;
  EXPECT_FALSE(ref->Render(s.Renderer, 0, 10, img));
  s.Renderer->GetActiveCamera()->ParallelProjectionOn();
  EXPECT_FALSE(ref->Render(s.Renderer, 10, 10, img));
  EXPECT_EQ(catcher->Errors.size(), 2u);
  EXPECT_TRUE(catcher->ErrorContains("Parallel projection"));
}

TEST(ShadingReferenceRenderer, ShadowsAndAOOnlyWhenAsked)
{
  Scene s;
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetConeAngle(90.0);
  light->SetPosition(1.0, 1.5, 3.0);
  light->SetIntensity(8.0);
  s.Renderer->AddLight(light);
  vtkNew<vtkShadingReferenceRenderer> ref;
  vtkNew<vtkImageData> plain, lit;
  ASSERT_TRUE(ref->Render(s.Renderer, 48, 48, plain));
  EXPECT_GT(ref->GetNumberOfPrimaryRays(), 0);
  EXPECT_EQ(ref->GetNumberOfShadowRays(), 0);
  EXPECT_EQ(ref->GetNumberOfAmbientOcclusionRays(), 0);
  ref->ShadowsOn();
  ref->SetAmbientOcclusionSamples(8);
  ASSERT_TRUE(ref->Render(s.Renderer, 48, 48, lit));
  EXPECT_GT(ref->GetNumberOfShadowRays(), 0);
  EXPECT_GT(ref->GetNumberOfAmbientOcclusionRays(), 0);
  // Shadows and AO only remove light. On a tessellated sphere they change only a thin band: the
  // facets near the terminator (where the interpolated normal still sees the light but the facet
  // does not) and near-horizon AO rays hit the neighbouring facets, as in any ray tracer.
  int brighter = 0, changed = 0, covered = 0;
  for (int j = 0; j < 48; ++j)
  {
    for (int i = 0; i < 48; ++i)
    {
      bool diff = false;
      for (int k = 0; k < 3; ++k)
      {
        brighter += Channel(lit, i, j, k) > Channel(plain, i, j, k) + 1 ? 1 : 0;
        diff |= Channel(lit, i, j, k) != Channel(plain, i, j, k);
      }
      changed += diff ? 1 : 0;
      covered += Channel(plain, i, j, 0) != 26 ? 1 : 0;
    }
  }
  EXPECT_EQ(brighter, 0);
  EXPECT_LT(changed, covered / 4);
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(ref);
  ref->SetAmbientOcclusionSamples(-3);
  ref->SetAmbientOcclusionDistance(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(catcher->Errors.size(), 2u);
  EXPECT_EQ(ref->GetAmbientOcclusionSamples(), 8);
}
