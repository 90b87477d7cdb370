// SPDX-License-Identifier: BSD-3-Clause
// Fault injection (vtkShadingTestHooks.h) and the issue 16 faults of the ray service, the CPU
// reference renderer and vtkLightVisibility: the Embree device failing to be created, a scene
// failing to commit, an allocation failing, a huge image request, values beyond Embree's range,
// an unclamped background, cells with ids out of range. Each gives an error and a defined
// fallback (no scene: no shadows or AO, a background image; an empty output), never a crash.
#include "vtkShadingReference.h"
#include "vtkShadingTestHooks.h"
#include "vtkShadingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightVisibility.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace vtkShadingCore;
namespace Hooks = vtkShadingCore::TestHooks;

namespace
{
// A unit square at z = 0 (two triangles, normals +z) under a light at +z, and a small blocker
// square at z = 0.5 above its centre: the centre is in shadow.
ReferenceScene SquareScene()
{
  ReferenceScene s;
  auto square = [](double h, double z)
  {
    ReferenceMesh m;
    m.Points = { { -h, -h, z }, { h, -h, z }, { h, h, z }, { -h, h, z } };
    m.Normals.assign(4, glm::dvec3(0.0, 0.0, 1.0));
    m.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
    m.Material.Diffuse = glm::dvec3(0.8);
    return m;
  };
  s.Meshes = { square(1.0, 0.0), square(0.2, 0.5) };
  BlinnPhongLight sun;
  sun.ToLight = glm::dvec3(0.0, 0.0, 1.0);
  s.Lights = { sun };
  s.Shadows = true;
  return s;
}

ShadePoint CentrePoint()
{
  ShadePoint sp;
  sp.P = glm::dvec3(0.0, 0.0, 0.0);
  sp.N = sp.Ng = glm::dvec3(0.0, 0.0, 1.0);
  sp.Error = glm::dvec3(1e-7);
  return sp;
}

float VisibilityOf(const RayService& rays, const ShadePoint& sp, RayCounts& counts)
{
  float v = -1.0f;
  float* out = &v;
  rays.ComputeVisibility(&sp, &out, 1, counts);
  return v;
}

ReferenceCamera TopCamera()
{
  ReferenceCamera c;
  c.Position = glm::dvec3(0.0, 0.0, 5.0);
  return c;
}

struct Errors
{
  std::vector<std::string> Messages;
  bool Contains(const std::string& s) const
  {
    for (const std::string& m : this->Messages)
    {
      if (m.find(s) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};
}

TEST(Faults, WithoutFaultTheCentreIsShadowed)
{
  RayService rays;
  ASSERT_TRUE(rays.SetScene(SquareScene()));
  RayCounts counts;
  EXPECT_EQ(VisibilityOf(rays, CentrePoint(), counts), 0.0f); // blocked: 1 - attenuation 1
  EXPECT_EQ(counts.Shadow, 1);
}

TEST(Faults, DeviceCreationFailureMeansNoSceneAndNoShadows)
{
  const long long devices = Hooks::LiveEmbreeDevices();
  Hooks::ScopedFault fault(Hooks::DeviceCreation);
  Errors errors;
  RayService rays;
  rays.SetErrorHandler([&](const std::string& m) { errors.Messages.push_back(m); });
  EXPECT_FALSE(rays.SetScene(SquareScene()));
  EXPECT_TRUE(errors.Contains("Embree device creation failed (injected fault)"));
  EXPECT_FALSE(rays.HasScene());
  EXPECT_EQ(Hooks::LiveEmbreeDevices(), devices);
  RayCounts counts;
  EXPECT_EQ(VisibilityOf(rays, CentrePoint(), counts), 1.0f); // unshadowed, no ray cast
  EXPECT_EQ(counts.Total(), 0);
  const glm::dvec3 org(0.0, 0.0, 5.0), dir(0.0, 0.0, -1.0);
  PrimaryHit hit;
  rays.TracePrimary(&org, &dir, 1, &hit, counts);
  EXPECT_EQ(hit.Mesh, -1);
}

TEST(Faults, SceneCommitFailureReleasesTheScene)
{
  const long long scenes = Hooks::LiveEmbreeScenes();
  Errors errors;
  RayService rays;
  rays.SetErrorHandler([&](const std::string& m) { errors.Messages.push_back(m); });
  {
    Hooks::ScopedFault fault(Hooks::SceneCommit);
    EXPECT_FALSE(rays.SetScene(SquareScene()));
  }
  EXPECT_TRUE(errors.Contains("scene commit failed"));
  EXPECT_FALSE(rays.HasScene());
  EXPECT_EQ(Hooks::LiveEmbreeScenes(), scenes);
  EXPECT_EQ(rays.GetNumberOfTriangles(), 0);
  RayCounts counts;
  EXPECT_EQ(VisibilityOf(rays, CentrePoint(), counts), 1.0f);
  // The fault gone, the same service builds the scene again.
  EXPECT_TRUE(rays.SetScene(SquareScene()));
  EXPECT_EQ(Hooks::LiveEmbreeScenes(), scenes + 1);
}

TEST(Faults, AllocationFailureGivesAnEmptyImageWithItsReason)
{
  ReferenceRenderer renderer;
  ASSERT_TRUE(renderer.SetScene(SquareScene()));
  {
    Hooks::ScopedFault fault(Hooks::Allocation);
    const ReferenceImage img = renderer.Render(TopCamera(), 8, 8, ShadingFrequency::Fragment);
    EXPECT_NE(img.Error.find("out of memory for an image of 8 x 8 pixels"), std::string::npos);
    EXPECT_EQ(img.Width, 0);
    EXPECT_TRUE(img.RGB.empty());
  }
  const ReferenceImage img = renderer.Render(TopCamera(), 8, 8, ShadingFrequency::Fragment);
  EXPECT_TRUE(img.Error.empty());
  EXPECT_EQ(img.RGB.size(), 3u * 64u);
}

TEST(Faults, HugeImageIsRefusedBeforeAllocating)
{
  ReferenceRenderer renderer;
  ASSERT_TRUE(renderer.SetScene(SquareScene()));
  const int big = std::numeric_limits<int>::max();
  const ReferenceImage img = renderer.Render(TopCamera(), big, big, ShadingFrequency::Face);
  EXPECT_NE(img.Error.find("over the reference renderer's limit"), std::string::npos);
  EXPECT_TRUE(img.RGB.empty());
}

TEST(Faults, BackgroundIsClamped)
{
  ReferenceRenderer renderer;
  ReferenceScene s = SquareScene();
  s.Background = glm::dvec3(1e30, -1.0, std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(renderer.SetScene(s));
  ReferenceCamera away = TopCamera();
  away.FocalPoint = glm::dvec3(0.0, 0.0, 10.0); // looks away from the squares
  const ReferenceImage img = renderer.Render(away, 2, 2, ShadingFrequency::Fragment);
  ASSERT_EQ(img.RGB.size(), 12u);
  EXPECT_EQ(img.Pixel(0, 0)[0], 1.0f);
  EXPECT_EQ(img.Pixel(0, 0)[1], 0.0f);
  EXPECT_EQ(img.Pixel(0, 0)[2], 0.0f);
}

// Issue 16: values >= about 1.8e18 abort Debian's Embree (ray.valid()); they are skipped.
TEST(EmbreeRange, FarCameraAndPointsAreSkippedNotTraced)
{
  ReferenceRenderer renderer;
  ReferenceScene s = SquareScene();
  s.AOSamples = 4;
  ASSERT_TRUE(renderer.SetScene(s));
  ReferenceCamera far = TopCamera();
  far.Position = glm::dvec3(0.0, 0.0, 1.9e18);
  const ReferenceImage img = renderer.Render(far, 4, 4, ShadingFrequency::Fragment);
  EXPECT_TRUE(img.Error.empty());
  EXPECT_EQ(img.Rays, 0);
  EXPECT_EQ(img.SkippedRays, 16);
  RayCounts counts;
  ShadePoint sp = CentrePoint();
  sp.P = glm::dvec3(1e19, 0.0, 0.0);
  float values[2] = { -1.0f, -1.0f };
  float* out = values;
  renderer.GetRayService().ComputeVisibility(&sp, &out, 1, counts);
  EXPECT_EQ(values[0], 1.0f);
  EXPECT_EQ(values[1], 1.0f);
  EXPECT_EQ(counts.Total(), 0);
  EXPECT_EQ(counts.Skipped, 5); // the shadow ray and 4 AO rays
}

TEST(EmbreeRange, VerticesBeyondTheRangeDropTheirTriangles)
{
  // Two blocker vertices at +-1e19 (the scene's centre stays at x = 0): both blocker triangles
  // use them, so Embree never sees them and the centre is lit.
  ReferenceScene s = SquareScene();
  s.Meshes[1].Points[0] = glm::dvec3(1e19, 0.0, 0.5);
  s.Meshes[1].Points[2] = glm::dvec3(-1e19, 0.0, 0.5);
  RayService rays;
  Errors errors;
  rays.SetErrorHandler([&](const std::string& m) { errors.Messages.push_back(m); });
  ASSERT_TRUE(rays.SetScene(s));
  EXPECT_EQ(rays.GetCenter().x, 0.0);
  RayCounts counts;
  EXPECT_EQ(VisibilityOf(rays, CentrePoint(), counts), 1.0f);
  EXPECT_EQ(counts.Shadow, 1); // traced, not skipped
  EXPECT_TRUE(errors.Messages.empty());
}

TEST(Faults, TriangleIdsOutOfRangeAreRefused)
{
  ReferenceScene s = SquareScene();
  s.Meshes[0].Triangles.push_back({ 0, 1, 4 });
  Errors errors;
  RayService rays;
  rays.SetErrorHandler([&](const std::string& m) { errors.Messages.push_back(m); });
  EXPECT_FALSE(rays.SetScene(s));
  EXPECT_TRUE(errors.Contains("mesh 0: triangle 2 has a vertex id out of range [0, 4)"));
  EXPECT_TRUE(rays.GetScene().Meshes.empty());
  s = SquareScene();
  s.Meshes[1].Normals.pop_back();
  EXPECT_FALSE(rays.SetScene(s));
  EXPECT_TRUE(errors.Contains("mesh 1: 3 normals for 4 points"));
}

// The VTK adapter: each failure is a vtkErrorMacro and Render() returns false.
TEST(Faults, ReferenceRendererReportsEachFailure)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 4.0);
  vtkNew<vtkShadingReferenceRenderer> reference;
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(reference);
  vtkNew<vtkImageData> image;
  {
    Hooks::ScopedFault fault(Hooks::DeviceCreation);
    EXPECT_FALSE(reference->Render(ren, 8, 8, image));
    EXPECT_TRUE(catcher->ErrorContains("Embree device creation failed"));
    EXPECT_TRUE(catcher->ErrorContains("could not be built"));
  }
  {
    Hooks::ScopedFault fault(Hooks::Allocation);
    EXPECT_FALSE(reference->Render(ren, 8, 8, image));
    EXPECT_TRUE(catcher->ErrorContains("out of memory"));
  }
  EXPECT_FALSE(reference->Render(ren, 100000, 100000, image));
  EXPECT_TRUE(catcher->ErrorContains("over the reference renderer's limit"));
  // Issue 16: 1e30 gave 0, -1 wrapped, 2.0 gave 254; now clamped to [0, 255].
  ren->SetBackground(1e30, -1.0, 2.0);
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 40.0);
  ren->GetActiveCamera()->SetViewAngle(1.0);
  ren->GetActiveCamera()->SetFocalPoint(10.0, 10.0, 0.0); // off the sphere
  ASSERT_TRUE(reference->Render(ren, 4, 4, image));
  const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer(0, 0, 0));
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
  EXPECT_EQ(px[2], 255);
}

namespace
{
vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  return sphere->GetOutput();
}

vtkNew<vtkLight> SunLight()
{
  vtkNew<vtkLight> sun;
  sun->SetPosition(0.0, 0.0, 10.0);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  return sun;
}
}

TEST(Faults, LightVisibilityFallsBackToNoArrays)
{
  const long long devices = Hooks::LiveEmbreeDevices();
  for (const Hooks::Fault f : { Hooks::DeviceCreation, Hooks::SceneCommit })
  {
    vtkNew<vtkLightVisibility> filter;
    filter->SetInputData(Sphere());
    filter->AddLight(SunLight());
    vtkNew<vtkShadingTest::MessageCatcher> catcher;
    catcher->Watch(filter);
    {
      Hooks::ScopedFault fault(f);
      filter->Update();
    }
    EXPECT_TRUE(catcher->ErrorContains("could not be built"));
    EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("LightVisibility"), nullptr);
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), Sphere()->GetNumberOfPoints());
    // Without the fault the next update computes the arrays.
    filter->Modified();
    filter->Update();
    EXPECT_NE(filter->GetOutput()->GetPointData()->GetArray("LightVisibility"), nullptr);
  }
  EXPECT_EQ(Hooks::LiveEmbreeDevices(), devices); // every filter's device was released
}

TEST(Faults, LightVisibilityRefusesIdsOutOfRange)
{
  for (int kind = 0; kind < 4; ++kind)
  {
    vtkSmartPointer<vtkPolyData> pd = Sphere();
    vtkNew<vtkCellArray> bad;
    const vtkIdType ids[2] = { 0, 100000 };
    bad->InsertNextCell(kind == 0 ? 1 : 2, ids + (kind == 0 ? 1 : 0));
    if (kind == 0)
    {
      pd->SetVerts(bad);
    }
    else if (kind == 1)
    {
      pd->SetLines(bad);
    }
    else
    {
      vtkNew<vtkCellArray> polys;
      polys->DeepCopy(pd->GetPolys());
      const vtkIdType tri[3] = { 0, 1, kind == 2 ? 100000 : -1 };
      polys->InsertNextCell(3, tri);
      pd->SetPolys(polys);
    }
    vtkNew<vtkLightVisibility> filter;
    filter->SetInputData(pd);
    filter->AddLight(SunLight());
    vtkNew<vtkShadingTest::MessageCatcher> catcher;
    catcher->Watch(filter);
    filter->Update();
    EXPECT_TRUE(catcher->ErrorContains("out of range")) << kind;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << kind;
  }
}

// Found by fuzz-replay-lightvisibility: an infinite intensity gave NaN irradiance (inf x 0).
TEST(Faults, LightVisibilityIgnoresNonFiniteIntensities)
{
  vtkNew<vtkLightVisibility> filter;
  filter->SetInputData(Sphere());
  vtkNew<vtkLight> bad = SunLight();
  bad->SetIntensity(std::numeric_limits<double>::infinity());
  filter->AddLight(bad);
  filter->AddLight(SunLight());
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(filter);
  filter->Update();
  EXPECT_TRUE(catcher->ErrorContains("intensity is inf: it is ignored"));
  vtkDataArray* irradiance = filter->GetOutput()->GetPointData()->GetArray("Irradiance");
  vtkDataArray* visibility = filter->GetOutput()->GetPointData()->GetArray("LightVisibility");
  ASSERT_NE(irradiance, nullptr);
  ASSERT_NE(visibility, nullptr);
  double lit = 0.0;
  for (vtkIdType i = 0; i < irradiance->GetNumberOfTuples(); ++i)
  {
    EXPECT_TRUE(std::isfinite(irradiance->GetTuple1(i)));
    EXPECT_EQ(visibility->GetComponent(i, 0), 0.0); // the ignored light
    lit = std::max(lit, irradiance->GetTuple1(i));
  }
  EXPECT_GT(lit, 0.0); // the finite light still lights the top
}
