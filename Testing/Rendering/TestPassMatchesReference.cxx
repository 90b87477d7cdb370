// SPDX-License-Identifier: BSD-3-Clause
// The GPU pass against the CPU reference renderer, pixel by pixel, at every frequency.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkVertexNormals.h"

#include "vtkImageData.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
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

void Check(vtkPolyData* mesh, const glm::dvec3& eye, const glm::dvec3& focal, const char* what)
{
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    Scene scene(240, 240);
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
    scene.Renderer->SetAmbient(0.4, 0.4, 0.4);
    scene.LookAt(eye, focal);
    scene.AddLight(focal + glm::dvec3(1.5, 2.0, 2.5), true, 12.0);
    scene.AddLight(glm::dvec3(-1.0, 0.5, 1.0), false, 0.4, glm::dvec3(0.6, 0.7, 1.0));
    scene.Pass->SetFrequency(f);
    const Image gpu = scene.Render();
    vtkNew<vtkShadingReferenceRenderer> ref;
    ref->SetFrequency(f);
    vtkNew<vtkImageData> cpu, ids;
    ASSERT_TRUE(ref->Render(scene.Renderer, gpu.W, gpu.H, cpu, ids));
    const Stats s = Compare(gpu, cpu, ids, f == vtkBlinnPhongPass::FACE);
    std::printf("%s %s: %ld px, mean %.3f/255, p99 %.1f/255\n", what,
      vtkBlinnPhongPass::GetFrequencyAsString(f), s.Pixels, 255 * s.Mean, 255 * s.P99);
    EXPECT_GT(s.Pixels, f == vtkBlinnPhongPass::FACE ? 500 : 4000) << what;
    EXPECT_LE(s.Mean, 1.0 / 255.0) << what << " " << vtkBlinnPhongPass::GetFrequencyAsString(f);
    EXPECT_LE(s.P99, 3.0 / 255.0) << what << " " << vtkBlinnPhongPass::GetFrequencyAsString(f);
  }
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
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  reader->Update();
  vtkPolyData* b = reader->GetOutput();
  ASSERT_GT(b->GetNumberOfPolys(), 0);
  double c[3];
  b->GetCenter(c);
  const double r = b->GetLength();
  Check(WithNormals(reader->GetOutputPort()), { c[0], c[1], c[2] + 2.2 * r },
    glm::dvec3(c[0], c[1], c[2]), "bunny");
}
