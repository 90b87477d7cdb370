// SPDX-License-Identifier: BSD-3-Clause
// Fault injection in vtkBlinnPhongPass (vtkShadingTestHooks.h): when the Embree device cannot be
// created or the scene does not commit, the pass reports an error and renders without shadows
// and AO (the image the same scene gives with shadows off), and ReleaseGraphicsResources
// releases its Embree device and scene.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingTestHooks.h"
#include "vtkShadingTestUtilities.h"

#include <gtest/gtest.h>

using namespace vtkBlinnPhongTest;
namespace Hooks = vtkShadingCore::TestHooks;

namespace
{
// A ground square and a smaller blocker above it, lit from above: the blocker shadows the
// ground's centre when shadows are on.
Image RenderScene(bool shadows, unsigned fault, vtkShadingTest::MessageCatcher* catcher)
{
  Scene scene(96, 96);
  vtkSmartPointer<vtkActor> ground = MakeActor(MakeSquare(glm::dvec3(0.0), 2.0));
  vtkSmartPointer<vtkActor> blocker = MakeActor(MakeSquare(glm::dvec3(0.0, 0.0, 1.0), 0.5));
  scene.Renderer->AddActor(ground);
  scene.Renderer->AddActor(blocker);
  scene.AddLight(glm::dvec3(0.0, 0.0, 10.0), false, 1.0);
  scene.LookAt(glm::dvec3(0.0, -3.0, 8.0), glm::dvec3(0.0));
  scene.Renderer->SetUseShadows(shadows);
  if (catcher)
  {
    catcher->Watch(scene.Pass);
  }
  const long long devices = Hooks::LiveEmbreeDevices();
  Image img;
  if (fault)
  {
    Hooks::ScopedFault injected(static_cast<Hooks::Fault>(fault));
    img = scene.Render();
  }
  else
  {
    img = scene.Render();
  }
  if (shadows && !fault)
  {
    EXPECT_EQ(Hooks::LiveEmbreeDevices(), devices + 1); // the pass holds one while rendering
  }
  scene.Renderer->ReleaseGraphicsResources(scene.Window);
  EXPECT_EQ(Hooks::LiveEmbreeDevices(), devices) << "released by ReleaseGraphicsResources";
  EXPECT_EQ(Hooks::LiveEmbreeScenes(), 0);
  return img;
}
}

TEST(PassFaults, EmbreeFailuresFallBackToNoShadows)
{
  const Image lit = RenderScene(false, 0, nullptr);
  const Image shadowed = RenderScene(true, 0, nullptr);
  ASSERT_GT(MeanAbsDiff(lit, shadowed), 0.01); // the shadow is visible
  for (const Hooks::Fault f : { Hooks::DeviceCreation, Hooks::SceneCommit })
  {
    vtkNew<vtkShadingTest::MessageCatcher> catcher;
    const Image fallback = RenderScene(true, f, catcher);
    EXPECT_TRUE(catcher->ErrorContains("shadows and ambient occlusion are off")) << f;
    EXPECT_TRUE(catcher->ErrorContains(
      f == Hooks::DeviceCreation ? "device creation failed" : "scene commit failed"))
      << f;
    EXPECT_EQ(MeanAbsDiff(fallback, lit), 0.0) << f;
  }
}
