// SPDX-License-Identifier: BSD-3-Clause
// Depth peeling under vtkBlinnPhongPass: with vtkRenderer::SetUseDepthPeeling(1), two overlapping
// translucent quads give the same picture whatever order they are drawn in (without it, the order
// shows), at every frequency.
#include "vtkBlinnPhongPassTestScene.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace vtkBlinnPhongTest;

namespace
{
// Two translucent quads, red in front of green, overlapping in the middle, red or
// green added first, over an opaque grey ground that receives their (transmitted) shadows.
Image Render(int frequency, bool peeling, bool redFirst)
{
  Scene scene(160, 160);
  vtkSmartPointer<vtkActor> red = MakeActor(MakeSquare(glm::dvec3(-0.25, 0.0, 1.0), 0.6));
  red->GetProperty()->SetColor(1.0, 0.1, 0.1);
  red->GetProperty()->SetOpacity(0.5);
  vtkSmartPointer<vtkActor> green = MakeActor(MakeSquare(glm::dvec3(0.25, 0.1, 0.5), 0.6));
  green->GetProperty()->SetColor(0.1, 1.0, 0.1);
  green->GetProperty()->SetOpacity(0.6);
  vtkSmartPointer<vtkActor> ground = MakeActor(MakeSquare(glm::dvec3(0.0), 2.0, 1.0, 8));
  scene.Renderer->AddActor(ground);
  scene.Renderer->AddActor(redFirst ? red : green);
  scene.Renderer->AddActor(redFirst ? green : red);
  scene.Renderer->SetUseDepthPeeling(peeling);
  scene.Renderer->SetMaximumNumberOfPeels(8);
  scene.Renderer->SetOcclusionRatio(0.0);
  scene.Renderer->UseShadowsOn();
  scene.AddLight(glm::dvec3(0.5, 0.5, 4.0), true, 12.0);
  scene.LookAt(glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
  scene.Pass->SetFrequency(frequency);
  return scene.Render();
}

int MaxDiff(const Image& a, const Image& b, long& pixels)
{
  int most = 0;
  pixels = 0;
  for (size_t k = 0; k < a.RGBA.size(); k += 4)
  {
    int d = 0;
    for (size_t c = 0; c < 3; ++c)
    {
      d = std::max(d, std::abs(int(a.RGBA[k + c]) - int(b.RGBA[k + c])));
    }
    most = std::max(most, d);
    pixels += d > 1 ? 1 : 0;
  }
  return most;
}
}

TEST(DepthPeeling, TranslucentQuadsAreOrderIndependent)
{
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    long pixels = 0;
    // Green (behind) drawn first is back to front: the blend that is right without peeling.
    const Image backToFront = Render(f, false, false);
    const int unsorted = MaxDiff(Render(f, false, true), backToFront, pixels);
    std::printf("%s without depth peeling: swapping the order changes %ld pixels, up to %d/255\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), pixels, unsorted);
    EXPECT_GT(unsorted, 10) << "the test scene shows the draw order without peeling";
    const Image a = Render(f, true, true), b = Render(f, true, false);
    const int peeled = MaxDiff(a, b, pixels);
    std::printf("%s with depth peeling: %ld pixels differ by more than 1/255, at most %d/255\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), pixels, peeled);
    EXPECT_LE(peeled, 1) << vtkBlinnPhongPass::GetFrequencyAsString(f);
    // And the peeled picture is the back-to-front blend.
    const int blend = MaxDiff(a, backToFront, pixels);
    std::printf("%s: peeled vs back-to-front blend: at most %d/255 (%ld pixels > 1/255)\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), blend, pixels);
    EXPECT_LE(blend, 3);
  }
}
