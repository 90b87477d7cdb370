// SPDX-License-Identifier: BSD-3-Clause
// The GPU pass against the CPU reference renderer, pixel by pixel, at every frequency.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkVertexNormals.h"

#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include "vtkPlaneSource.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace vtkBlinnPhongTest;

namespace
{
struct Stats
{
  double Mean = 0.0;
  double P99 = 0.0;
  long Pixels = 0;
};

// Differences over covered pixels whose 3x3 neighbourhood is covered too (no silhouette); in Face
// mode also away from triangle edges, where a one-pixel raster shift changes the colour.
Stats Compare(const Image& gpu, vtkImageData* cpu, vtkImageData* ids, bool awayFromEdges)
{
  std::vector<double> d;
  const int w = gpu.W, h = gpu.H;
  auto id = [&](int i, int j) { return static_cast<int*>(ids->GetScalarPointer(i, j, 0))[0]; };
  for (int j = 1; j + 1 < h; ++j)
  {
    for (int i = 1; i + 1 < w; ++i)
    {
      const int t = id(i, j);
      bool keep = t >= 0;
      for (int dj = -1; dj <= 1 && keep; ++dj)
      {
        for (int di = -1; di <= 1 && keep; ++di)
        {
          const int u = id(i + di, j + dj);
          // Face mode: the 4-neighbours must be on the same triangle.
          keep = u >= 0 && (!awayFromEdges || u == t || (di != 0 && dj != 0));
        }
      }
      if (!keep)
      {
        continue;
      }
      const unsigned char* c = static_cast<unsigned char*>(cpu->GetScalarPointer(i, j, 0));
      for (int k = 0; k < 3; ++k)
      {
        d.push_back(std::abs(int(gpu.At(i, j)[k]) - int(c[k])) / 255.0);
      }
    }
  }
  Stats s;
  if (d.empty())
  {
    return s;
  }
  double sum = 0.0;
  for (double v : d)
  {
    sum += v;
  }
  s.Mean = sum / d.size();
  std::sort(d.begin(), d.end());
  s.P99 = d[static_cast<size_t>(0.99 * (d.size() - 1))];
  s.Pixels = static_cast<long>(d.size() / 3);
  return s;
}

vtkSmartPointer<vtkPolyData> WithNormals(vtkAlgorithmOutput* port)
{
  vtkNew<vtkVertexNormals> n;
  n->SetInputConnection(port);
  n->SetWeightingToMax();
  n->Update();
  vtkSmartPointer<vtkPolyData> out = n->GetOutput();
  return out;
}

// The scene of a test: its actors, lights and camera (added to a Scene's renderer).
using SceneSetup = std::function<void(Scene&)>;

// Renders `setup` at every frequency on the GPU and with the CPU reference (with the same
// shadows and ambient occlusion) and compares covered, non-silhouette pixels.
void Check(const SceneSetup& setup, const char* what, int aoSamples = 0)
{
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    Scene scene(240, 240);
    setup(scene);
    scene.Pass->SetFrequency(f);
    scene.Pass->SetAmbientOcclusionSamples(aoSamples);
    const Image gpu = scene.Render();
    vtkNew<vtkShadingReferenceRenderer> ref;
    ref->SetFrequency(f);
    ref->SetAmbientOcclusionSamples(aoSamples);
    vtkNew<vtkImageData> cpu, ids;
    ASSERT_TRUE(ref->Render(scene.Renderer, gpu.W, gpu.H, cpu, ids));
    const Stats s = Compare(gpu, cpu, ids, f == vtkBlinnPhongPass::FACE);
    std::printf("%s %s: %ld px, mean %.3f/255, p99 %.1f/255 (GPU rays %lld, CPU shadow+AO rays "
                "%lld)\n",
      what, vtkBlinnPhongPass::GetFrequencyAsString(f), s.Pixels, 255 * s.Mean, 255 * s.P99,
      static_cast<long long>(scene.Pass->GetNumberOfRaysLastFrame()),
      static_cast<long long>(
        ref->GetNumberOfShadowRays() + ref->GetNumberOfAmbientOcclusionRays()));
    EXPECT_GT(s.Pixels, f == vtkBlinnPhongPass::FACE ? 500 : 4000) << what;
    EXPECT_LE(s.Mean, 1.0 / 255.0) << what << " " << vtkBlinnPhongPass::GetFrequencyAsString(f);
    EXPECT_LE(s.P99, 3.0 / 255.0) << what << " " << vtkBlinnPhongPass::GetFrequencyAsString(f);
  }
}

vtkSmartPointer<vtkActor> AddMesh(Scene& scene, vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetAmbient(0.15);
  p->SetDiffuse(0.7);
  p->SetDiffuseColor(0.9, 0.7, 0.5);
  p->SetSpecular(0.5);
  p->SetSpecularPower(40.0);
  scene.Renderer->AddActor(actor);
  return actor;
}

void Check(vtkPolyData* mesh, const glm::dvec3& eye, const glm::dvec3& focal, const char* what)
{
  Check(
    [&](Scene& scene)
    {
      AddMesh(scene, mesh);
      scene.Renderer->SetAmbient(0.4, 0.4, 0.4);
      scene.LookAt(eye, focal);
      scene.AddLight(focal + glm::dvec3(1.5, 2.0, 2.5), true, 12.0);
      scene.AddLight(glm::dvec3(-1.0, 0.5, 1.0), false, 0.4, glm::dvec3(0.6, 0.7, 1.0));
    },
    what);
}

vtkSmartPointer<vtkPolyData> Bunny()
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  return WithNormals(reader->GetOutputPort());
}
}

TEST(MatchesReference, Sphere)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  Check(WithNormals(sphere->GetOutputPort()), { 0.0, 0.0, 4.5 }, glm::dvec3(0.0), "sphere");
}

TEST(MatchesReference, Bunny)
{
  vtkSmartPointer<vtkPolyData> b = Bunny();
  ASSERT_GT(b->GetNumberOfPolys(), 0);
  double c[3];
  b->GetCenter(c);
  const double r = b->GetLength();
  Check(b, { c[0], c[1], c[2] + 2.2 * r }, glm::dvec3(c[0], c[1], c[2]), "bunny");
}

// The bunny on a ground plane, two point lights, shadows (vtkRenderer::UseShadows) and ambient
// occlusion: the GPU's visibility at each frequency is the CPU reference's.
TEST(MatchesReference, BunnyOnPlaneWithShadowsAndAO)
{
  vtkSmartPointer<vtkPolyData> b = Bunny();
  double bounds[6];
  b->GetBounds(bounds);
  const glm::dvec3 c(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  const double r = b->GetLength();
  // The ground (y = the bunny's lowest point), 16 x 16 quads so Face and Vertex resolve shadows.
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(c.x - r, bounds[2], c.z - r);
  ground->SetPoint1(c.x + r, bounds[2], c.z - r);
  ground->SetPoint2(c.x - r, bounds[2], c.z + r);
  ground->SetResolution(16, 16);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(ground->GetOutputPort());
  tri->Update();
  auto setup = [&](Scene& scene)
  {
    AddMesh(scene, b);
    AddMesh(scene, tri->GetOutput())->GetProperty()->SetDiffuseColor(0.8, 0.8, 0.8);
    scene.Renderer->SetAmbient(0.5, 0.5, 0.5);
    scene.Renderer->UseShadowsOn();
    scene.LookAt(c + glm::dvec3(0.4 * r, 0.9 * r, 1.6 * r), c);
    // Intensities in units of r^2, so the lit ground is bright but not saturated.
    scene.AddLight(c + glm::dvec3(0.6 * r, 0.8 * r, 0.5 * r), true, 0.9 * r * r);
    scene.AddLight(c + glm::dvec3(-0.7 * r, 0.6 * r, 0.2 * r), true, 0.4 * r * r);
  };
  // Shadows must be there: the shadowed image differs from the unshadowed one.
  {
    Scene scene(240, 240);
    setup(scene);
    const Image shadowed = scene.Render();
    EXPECT_GT(scene.Pass->GetNumberOfShadowRaysLastFrame(), 1000);
    EXPECT_EQ(scene.Pass->GetNumberOfBVHBuilds(), 1);
    scene.Renderer->UseShadowsOff();
    const Image plain = scene.Render();
    long darker = 0;
    for (int j = 0; j < plain.H; ++j)
    {
      for (int i = 0; i < plain.W; ++i)
      {
        darker += plain.At(i, j)[0] > shadowed.At(i, j)[0] + 10 ? 1 : 0;
      }
    }
    std::printf("bunny on plane: %ld pixels darker with shadows\n", darker);
    EXPECT_GT(darker, 500);
    EXPECT_EQ(scene.Pass->GetNumberOfRaysLastFrame(), 0);
  }
  Check(setup, "bunny on plane, shadows + AO 8", 8);
}

// Quads (as vtkPlaneSource makes them) are split into triangles the way VTK's mapper splits
// them, so Face shading and per-triangle shadows match the CPU reference on quad meshes too.
TEST(MatchesReference, QuadMeshWithShadows)
{
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-2.0, -2.0, 0.0);
  ground->SetPoint1(2.0, -2.0, 0.0);
  ground->SetPoint2(-2.0, 2.0, 0.0);
  ground->SetResolution(12, 12);
  ground->Update();
  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(0.0, 0.0, 0.6);
  ball->SetRadius(0.5);
  ball->SetThetaResolution(16);
  ball->SetPhiResolution(12);
  Check(
    [&](Scene& scene)
    {
      AddMesh(scene, ground->GetOutput());
      AddMesh(scene, WithNormals(ball->GetOutputPort()));
      scene.Renderer->SetAmbient(0.3, 0.3, 0.3);
      scene.Renderer->UseShadowsOn();
      scene.LookAt(glm::dvec3(0.5, -5.0, 4.0), glm::dvec3(0.0));
      scene.AddLight(glm::dvec3(2.0, 1.0, 2.5), true, 8.0);
    },
    "quad ground + ball, shadows", 0);
}

// Translucent occluders (a box of opacity 0.4 and a square of 0.7, out of the picture) transmit
// the same light in the pass and in the CPU reference, at every frequency and with AO.
TEST(MatchesReference, TranslucentOccluders)
{
  auto setup = [](Scene& scene)
  {
    vtkSmartPointer<vtkActor> ground = AddMesh(scene, MakeSquare(glm::dvec3(0.0), 3.0, 1.0, 48));
    ground->GetProperty()->SetAmbient(0.3);
    vtkNew<vtkCubeSource> cube;
    cube->SetCenter(-0.5, 0.0, 2.0);
    cube->SetZLength(0.5);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(cube->GetOutputPort());
    tri->Update();
    AddMesh(scene, tri->GetOutput())->GetProperty()->SetOpacity(0.4);
    AddMesh(scene, MakeSquare(glm::dvec3(0.7, 0.2, 1.6), 0.4))->GetProperty()->SetOpacity(0.7);
    scene.Renderer->SetAmbient(0.4, 0.4, 0.4);
    scene.Renderer->UseShadowsOn();
    scene.AddLight(glm::dvec3(0.3, -0.5, 4.0), true, 18.0);
    scene.LookAt(glm::dvec3(0.0, -4.0, 1.0), glm::dvec3(0.0));
  };
  Check(setup, "translucent occluders", 4);
}
