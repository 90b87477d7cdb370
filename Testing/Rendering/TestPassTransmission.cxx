// SPDX-License-Identifier: BSD-3-Clause
// Translucent occluders transmit under vtkBlinnPhongPass: the ground under a square of opacity a
// keeps 1 - a of its light, under a closed box (1 - a)^2, at every frequency; the shader variant
// key names the transmission path only when a translucent prop is traced.
#include "vtkBlinnPhongPassTestScene.h"

#include "vtkCubeSource.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

using namespace vtkBlinnPhongTest;

namespace
{
// A fine ground lit by a point light above it, seen from low down so that the occluder between
// them (at z = 2) is out of the picture; `occluder` is added when given.
struct TransmissionScene
{
  explicit TransmissionScene(int frequency, vtkActor* occluder)
    : S(160, 160)
  {
    this->Ground = MakeActor(MakeSquare(glm::dvec3(0.0), 3.0, 1.0, 96));
    this->Ground->GetProperty()->SetAmbient(0.0);
    this->Ground->GetProperty()->SetDiffuse(0.7);
    this->Ground->GetProperty()->SetSpecular(0.0);
    this->S.Renderer->AddActor(this->Ground);
    if (occluder)
    {
      this->S.Renderer->AddActor(occluder);
    }
    this->S.Renderer->UseShadowsOn();
    this->S.Renderer->SetAmbient(0.0, 0.0, 0.0);
    this->S.AddLight(glm::dvec3(0.0, 0.0, 4.0), true, 20.0);
    this->S.LookAt(glm::dvec3(0.0, -4.0, 1.0), glm::dvec3(0.0));
    this->S.Pass->SetFrequency(frequency);
  }
  Scene S;
  vtkSmartPointer<vtkActor> Ground;
};

// The median ratio of the red channel, `img` over `open`, over ground pixels with |x|, |y| < r.
double MedianRatio(Scene& s, const Image& img, const Image& open, double r)
{
  std::vector<double> ratios;
  for (int j = 0; j < img.H; ++j)
  {
    for (int i = 0; i < img.W; ++i)
    {
      const glm::dvec3 p = s.Unproject(i, j, 0.0);
      const int o = open.At(i, j)[0];
      if (std::abs(p.x) < r && std::abs(p.y) < r && o > 60)
      {
        ratios.push_back(double(img.At(i, j)[0]) / o);
      }
    }
  }
  EXPECT_GT(ratios.size(), 200u);
  if (ratios.empty())
  {
    return -1.0;
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  return ratios[ratios.size() / 2];
}

vtkSmartPointer<vtkActor> Square(double opacity)
{
  vtkSmartPointer<vtkActor> a = MakeActor(MakeSquare(glm::dvec3(0.0, 0.0, 2.0), 0.6));
  a->GetProperty()->SetOpacity(opacity);
  return a;
}

vtkSmartPointer<vtkActor> Box(double opacity)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.0, 0.0, 2.0);
  cube->SetXLength(1.2);
  cube->SetYLength(1.2);
  cube->SetZLength(0.6);
  cube->Update();
  vtkSmartPointer<vtkActor> a = MakeActor(cube->GetOutput());
  a->GetProperty()->SetOpacity(opacity);
  return a;
}
}

TEST(Transmission, TranslucentOccludersPassOneMinusAlphaPerCrossing)
{
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    TransmissionScene open(f, nullptr);
    const Image lit = open.S.Render();
    EXPECT_EQ(
      std::string(open.S.Pass->GetShaderVariantKey()).find("transmission"), std::string::npos)
      << "an opaque scene keeps the plain occlusion path";
    struct Case
    {
      const char* What;
      vtkSmartPointer<vtkActor> Occluder;
      double Expected;
    };
    const Case cases[] = {
      { "square a = 0.5", Square(0.5), 0.5 },
      { "square a = 0.3", Square(0.3), 0.7 },
      { "closed box a = 0.5", Box(0.5), 0.25 },
      { "closed box a = 0.3", Box(0.3), 0.49 },
      { "square a = 1", Square(1.0), 0.0 },
    };
    for (const Case& c : cases)
    {
      TransmissionScene t(f, c.Occluder);
      const Image img = t.S.Render();
      // The shadow of the occluder (half-size 0.6 at half the light's height) is 1.2 wide.
      const double ratio = MedianRatio(t.S, img, lit, 0.9);
      std::printf("%s, %s: ground keeps %.3f of its light (expected %.3f), key \"%s\"\n",
        vtkBlinnPhongPass::GetFrequencyAsString(f), c.What, ratio, c.Expected,
        t.S.Pass->GetShaderVariantKey());
      EXPECT_NEAR(ratio, c.Expected, 0.03 * std::max(c.Expected, 0.1)) << c.What;
      EXPECT_EQ(
        std::string(t.S.Pass->GetShaderVariantKey()).find(" transmission") != std::string::npos,
        c.Expected > 0.0)
        << c.What;
    }
  }
}

// Fragment: an opaque surface seen through a translucent one gets the visibility of its own
// points, and the translucent surface its own. A directional light from above; an opaque square
// at z = 2 shadows the left part of a translucent square (a = 0.5, at z = 1); seen obliquely,
// that part lies in front of lit ground. There the pixel is a 0 + (1 - a) ground: (1 - a) of
// the lit ground seen beside the translucent square (with one visibility per pixel it was 0).
TEST(Transmission, FragmentSeesThroughTranslucentSurfaces)
{
  Scene s(200, 200);
  vtkSmartPointer<vtkActor> ground = MakeActor(MakeSquare(glm::dvec3(-2.0, 0.0, 0.0), 3.0));
  vtkSmartPointer<vtkActor> glass = MakeActor(MakeSquare(glm::dvec3(0.0, 0.0, 1.0), 1.0));
  glass->SetScale(1.0, 0.5, 1.0);
  glass->GetProperty()->SetOpacity(0.5);
  vtkSmartPointer<vtkActor> roof = MakeActor(MakeSquare(glm::dvec3(-1.0, 0.0, 2.0), 0.5));
  for (vtkActor* a : { ground.GetPointer(), glass.GetPointer(), roof.GetPointer() })
  {
    a->GetProperty()->SetAmbient(0.0);
    a->GetProperty()->SetDiffuse(0.7);
    a->GetProperty()->SetSpecular(0.0);
    s.Renderer->AddActor(a);
  }
  s.Renderer->UseShadowsOn();
  s.AddLight(glm::dvec3(0.0, 0.0, 1.0), false, 1.0);
  s.LookAt(glm::dvec3(4.0, 0.0, 3.0), glm::dvec3(-0.75, 0.0, 1.0));
  s.Pass->SetFrequency(vtkBlinnPhongPass::FRAGMENT);
  const Image img = s.Render();
  double behind = 0.0, beside = 0.0;
  int nBehind = 0, nBeside = 0;
  for (int j = 0; j < img.H; ++j)
  {
    for (int i = 0; i < img.W; ++i)
    {
      const glm::dvec3 p = s.Unproject(i, j, 1.0); // where the pixel crosses the glass plane
      if (p.x < -0.6 && p.x > -0.9 && std::abs(p.y) < 0.4)
      {
        behind += img.At(i, j)[0];
        ++nBehind;
      }
      else if (p.x < -0.6 && p.x > -0.9 && std::abs(p.y) > 0.6 && std::abs(p.y) < 0.9)
      {
        beside += img.At(i, j)[0];
        ++nBeside;
      }
    }
  }
  ASSERT_GT(nBehind, 50);
  ASSERT_GT(nBeside, 50);
  behind /= nBehind;
  beside /= nBeside;
  std::printf("lit ground %.1f/255 beside the glass, %.1f/255 through its shadowed part "
              "(ratio %.3f, expected 0.5)\n",
    beside, behind, behind / beside);
  EXPECT_GT(beside, 60.0);
  EXPECT_NEAR(behind / beside, 0.5, 0.03);
}
