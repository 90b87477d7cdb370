// SPDX-License-Identifier: BSD-3-Clause
// Thread safety (labels unit;threads; run under ThreadSanitizer by the `tsan` preset): several
// CPU reference renders (the core renderer and vtkShadingReferenceRenderer) and several
// vtkLightVisibility filters run at the same time on different inputs, each on its own objects,
// and give exactly the images and arrays they give one at a time; vtkLightVisibility gives the
// same arrays with vtkSMPTools on 4, 3, 2 and 1 threads.
#include "vtkShadingReference.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightVisibility.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

using namespace vtkShadingCore;

namespace
{
constexpr int kThreads = 4;

// Scene k: a fan "dome" of triangles of k-dependent tessellation, lit from a k-dependent side,
// with shadows and AO.
ReferenceScene Dome(int k)
{
  ReferenceScene s;
  ReferenceMesh m;
  const int n = 6 + 2 * k;
  m.Points.push_back(glm::dvec3(0.0, 0.0, 1.0));
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * 3.14159265358979 * i / n;
    m.Points.push_back(glm::dvec3(std::cos(a), std::sin(a), 0.2 * (i % 3)));
  }
  for (int i = 0; i < n; ++i)
  {
    m.Triangles.emplace_back(0u, 1u + i, 1u + (i + 1) % n);
  }
  for (const glm::dvec3& p : m.Points)
  {
    m.Normals.push_back(glm::normalize(p + glm::dvec3(0.0, 0.0, 0.5)));
  }
  m.Material.Ambient = glm::dvec3(0.2);
  m.Material.Diffuse = glm::dvec3(0.7, 0.5, 0.3);
  m.Material.Specular = glm::dvec3(0.3);
  m.Material.Power = 20.0;
  s.Meshes.push_back(m);
  BlinnPhongLight light;
  light.Positional = true;
  light.Position = glm::dvec3(2.0 * std::cos(k), 2.0 * std::sin(k), 3.0);
  s.Lights.push_back(light);
  s.Ambient = glm::dvec3(0.3);
  s.Shadows = true;
  s.AOSamples = 4;
  return s;
}

ReferenceImage CoreRender(int k)
{
  ReferenceRenderer renderer;
  EXPECT_TRUE(renderer.SetScene(Dome(k)));
  ReferenceCamera cam;
  cam.Position = glm::dvec3(0.5, -3.0, 3.0);
  return renderer.Render(cam, 32, 24, static_cast<ShadingFrequency>(k % 3));
}

// A vtkRenderer with sphere k (made on the calling thread, rendered on another).
struct VTKScene
{
  vtkNew<vtkSphereSource> Sphere;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkLight> Light;
  vtkNew<vtkShadingReferenceRenderer> Reference;
  explicit VTKScene(int k)
  {
    this->Sphere->SetThetaResolution(8 + 4 * k);
    this->Sphere->SetPhiResolution(6 + 2 * k);
    this->Sphere->Update();
    this->Mapper->SetInputConnection(this->Sphere->GetOutputPort());
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Light->SetPosition(1.0 + k, 2.0, 3.0);
    this->Light->SetPositional(true);
    this->Renderer->AddLight(this->Light);
    this->Renderer->GetActiveCamera()->SetPosition(0.0, -1.0, 3.0);
    this->Reference->SetFrequency(k % 3);
    this->Reference->SetShadows(true);
    this->Reference->SetAmbientOcclusionSamples(2);
  }
  std::vector<unsigned char> Render()
  {
    vtkNew<vtkImageData> image;
    EXPECT_TRUE(this->Reference->Render(this->Renderer, 24, 16, image));
    auto* px = static_cast<unsigned char*>(image->GetScalarPointer());
    return std::vector<unsigned char>(px, px + 3 * 24 * 16);
  }
};

vtkSmartPointer<vtkPolyData> SphereData(int k)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(10 + 3 * k);
  sphere->SetPhiResolution(8 + k);
  sphere->Update();
  return sphere->GetOutput();
}

// vtkLightVisibility on `receivers` (and a small occluder above it), its arrays as one list.
std::vector<double> VisibilityArrays(vtkPolyData* receivers, vtkPolyData* occluder, int k)
{
  vtkNew<vtkLightVisibility> filter;
  filter->SetInputData(receivers);
  filter->SetOccluderData(occluder);
  vtkNew<vtkLight> light;
  light->SetPosition(0.5 * k, 0.0, 5.0);
  light->SetPositional(true);
  filter->AddLight(light);
  filter->SetAmbientOcclusionSamples(4);
  filter->Update();
  std::vector<double> values;
  for (const char* name : { "LightVisibility", "Irradiance", "AmbientOcclusion" })
  {
    vtkDataArray* a = filter->GetOutput()->GetPointData()->GetArray(name);
    EXPECT_NE(a, nullptr) << name;
    for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
    {
      values.push_back(a->GetTuple1(i));
    }
  }
  return values;
}

vtkSmartPointer<vtkPolyData> Occluder()
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(0.2);
  s->SetCenter(0.0, 0.0, 1.5);
  s->Update();
  return s->GetOutput();
}
}

TEST(Threads, ConcurrentCoreReferenceRendersMatchSerialOnes)
{
  std::vector<ReferenceImage> serial, parallel(kThreads);
  for (int k = 0; k < kThreads; ++k)
  {
    serial.push_back(CoreRender(k));
    ASSERT_GT(serial.back().Rays, 0);
  }
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
  {
    threads.emplace_back([&parallel, k] { parallel[k] = CoreRender(k); });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  for (int k = 0; k < kThreads; ++k)
  {
    EXPECT_EQ(parallel[k].RGB, serial[k].RGB) << k;
    EXPECT_EQ(parallel[k].ShadowRays, serial[k].ShadowRays) << k;
  }
}

TEST(Threads, ConcurrentVTKReferenceRendersMatchSerialOnes)
{
  std::vector<std::unique_ptr<VTKScene>> scenes;
  std::vector<std::vector<unsigned char>> serial, parallel(kThreads);
  for (int k = 0; k < kThreads; ++k)
  {
    scenes.emplace_back(new VTKScene(k));
    serial.push_back(scenes.back()->Render());
  }
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
  {
    threads.emplace_back([&, k] { parallel[k] = scenes[k]->Render(); });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  for (int k = 0; k < kThreads; ++k)
  {
    EXPECT_EQ(parallel[k], serial[k]) << k;
  }
}

TEST(Threads, ConcurrentLightVisibilityFiltersMatchSerialOnes)
{
  std::vector<vtkSmartPointer<vtkPolyData>> inputs, occluders;
  std::vector<std::vector<double>> serial, parallel(kThreads);
  for (int k = 0; k < kThreads; ++k)
  {
    inputs.push_back(SphereData(k));
    occluders.push_back(Occluder());
    serial.push_back(VisibilityArrays(inputs[k], occluders[k], k));
  }
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
  {
    threads.emplace_back([&, k] { parallel[k] = VisibilityArrays(inputs[k], occluders[k], k); });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  for (int k = 0; k < kThreads; ++k)
  {
    EXPECT_EQ(parallel[k], serial[k]) << k;
  }
}

TEST(Threads, LightVisibilityIsTheSameOnOneToFourSMPThreads)
{
  // From 4 threads down to 1 (TBB ignores a request for more workers once it was limited).
  vtkSmartPointer<vtkPolyData> input = SphereData(3);
  vtkSmartPointer<vtkPolyData> occluder = Occluder();
  vtkSMPTools::Initialize(4);
  const std::vector<double> four = VisibilityArrays(input, occluder, 1);
  ASSERT_FALSE(four.empty());
  for (int n = 3; n >= 1; --n)
  {
    vtkSMPTools::Initialize(n);
    // TBB takes n; the STDThread backend (the tsan preset's) at most the hardware's threads.
    EXPECT_LE(vtkSMPTools::GetEstimatedNumberOfThreads(), n);
    EXPECT_GE(vtkSMPTools::GetEstimatedNumberOfThreads(),
      std::min(n, static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))));
    EXPECT_EQ(VisibilityArrays(input, occluder, 1), four) << n << " threads";
  }
}
