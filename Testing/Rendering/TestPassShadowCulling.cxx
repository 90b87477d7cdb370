// SPDX-License-Identifier: BSD-3-Clause
// vtkBlinnPhongPass's shadow culling: the same images with it on and off at every frequency,
// through camera, light and geometry changes (it only removes rays); fewer rays where it can
// prove them unblocked; classified once across an orbit and again only when the geometry or a
// light moves; nothing classified for Vertex points, which lie on no one triangle.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingTestUtilities.h"

#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

using namespace vtkBlinnPhongTest;

namespace
{
// A sphere over a coarse ground (large triangles: their cells are classified), two positional
// lights, shadows on, no AO (the pixels on shadow-free triangles need no point at all).
struct CullingScene
{
  explicit CullingScene(bool culling, int frequency)
    : S(128, 128)
  {
    this->Ground = MakeActor(MakeSquare(glm::dvec3(0.0), 2.0, 1.0, 6));
    this->Sphere->SetCenter(0.0, 0.0, 0.8);
    this->Sphere->SetRadius(0.5);
    this->Sphere->SetThetaResolution(24);
    this->Sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(this->Sphere->GetOutputPort());
    this->Ball->SetMapper(mapper);
    for (vtkActor* a : { this->Ground.GetPointer(), this->Ball.GetPointer() })
    {
      a->GetProperty()->SetAmbient(0.2);
      a->GetProperty()->SetDiffuse(0.8);
      a->GetProperty()->SetSpecular(0.3);
      a->GetProperty()->SetSpecularPower(30.0);
      this->S.Renderer->AddActor(a);
    }
    this->S.Renderer->SetAmbient(0.3, 0.3, 0.3);
    this->S.Renderer->UseShadowsOn();
    this->S.Pass->SetShadowCulling(culling);
    this->S.Pass->SetFrequency(frequency);
    this->Key = this->S.AddLight(glm::dvec3(2.0, -1.0, 3.0), true, 12.0);
    this->S.AddLight(glm::dvec3(-2.5, 1.5, 3.5), true, 10.0);
    this->Orbit(15.0);
  }
  void Orbit(double degrees)
  {
    const double a = vtkShadingCore::Radians(degrees);
    this->S.LookAt(glm::dvec3(5.0 * std::sin(a), -5.0 * std::cos(a), 4.0), glm::dvec3(0.0));
  }

  Scene S;
  vtkSmartPointer<vtkActor> Ground;
  vtkNew<vtkActor> Ball;
  vtkNew<vtkSphereSource> Sphere;
  vtkLight* Key = nullptr;
};

const int kFrequencies[] = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
  vtkBlinnPhongPass::FRAGMENT };

// Pixels whose channels differ by more than `by` (1/255).
long CountDifferingPixels(const Image& a, const Image& b, int by)
{
  long n = 0;
  for (size_t k = 0; k + 3 < a.RGBA.size() && k + 3 < b.RGBA.size(); k += 4)
  {
    bool differs = false;
    for (int c = 0; c < 3; ++c)
    {
      differs = differs || std::abs(int(a.RGBA[k + c]) - int(b.RGBA[k + c])) > by;
    }
    n += differs ? 1 : 0;
  }
  return n;
}
}

TEST(PassShadowCulling, SameImagesWithFewerRays)
{
  for (int f : kFrequencies)
  {
    CullingScene on(true, f), off(false, f);
    long long cast[2] = { 0, 0 }, culled = 0, umbra = 0;
    long shadowed = 0;
    // The first frame, an orbit step, a light move, a sphere move, a colour change, and the
    // sphere turning translucent (its umbra must go).
    for (int step = 0; step < 6; ++step)
    {
      for (CullingScene* c : { &on, &off })
      {
        if (step == 1)
        {
          c->Orbit(35.0);
        }
        else if (step == 2)
        {
          c->Key->SetPosition(1.5, -1.8, 2.6);
        }
        else if (step == 3)
        {
          c->Ball->SetPosition(0.3, 0.2, 0.0);
        }
        else if (step == 4)
        {
          c->Ground->GetProperty()->SetDiffuseColor(0.9, 0.7, 0.5);
        }
        else if (step == 5)
        {
          c->Ball->GetProperty()->SetOpacity(0.5);
        }
      }
      const Image a = on.S.Render(), b = off.S.Render();
      EXPECT_EQ(a.RGBA, b.RGBA) << vtkBlinnPhongPass::GetFrequencyAsString(f) << ", step " << step;
      cast[0] += static_cast<long long>(on.S.Pass->GetNumberOfShadowRaysLastFrame());
      cast[1] += static_cast<long long>(off.S.Pass->GetNumberOfShadowRaysLastFrame());
      culled += static_cast<long long>(on.S.Pass->GetNumberOfCulledShadowRaysLastFrame());
      const long long inUmbra = on.S.Pass->GetNumberOfUmbraShadowRaysLastFrame();
      EXPECT_LE(inUmbra, on.S.Pass->GetNumberOfCulledShadowRaysLastFrame());
      umbra += step < 5 ? inUmbra : 0;
      if (step == 5)
      {
        EXPECT_EQ(inUmbra, 0) << "a translucent sphere proves no umbra";
      }
      EXPECT_EQ(off.S.Pass->GetNumberOfCulledShadowRaysLastFrame(), 0);
      if (step == 0)
      {
        const Image plain = [&]
        {
          off.S.Renderer->UseShadowsOff();
          const Image i = off.S.Render();
          off.S.Renderer->UseShadowsOn();
          return i;
        }();
        shadowed = CountDifferingPixels(plain, b, 8);
      }
    }
    std::printf("%-8s shadow rays: %lld without culling, %lld with (%lld culled, %lld in "
                "umbrae); %ld pixels shadowed\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), cast[1], cast[0], culled, umbra, shadowed);
    EXPECT_GT(shadowed, 100) << "the scene must have shadows to lose";
    if (f == vtkBlinnPhongPass::VERTEX)
    {
      EXPECT_EQ(cast[0], cast[1]); // points on no one triangle: nothing to cull
      EXPECT_EQ(on.S.Pass->GetNumberOfShadowCullings(), 0);
    }
    else
    {
      EXPECT_GT(cast[1], 0);
      // Face: the sphere's centroids facing a light are culled; Fragment: most ground pixels too.
      EXPECT_LT(cast[0], cast[1] * (f == vtkBlinnPhongPass::FACE ? 3 : 1) / 4)
        << vtkBlinnPhongPass::GetFrequencyAsString(f);
      EXPECT_GT(culled, 0);
      EXPECT_GT(umbra, 0) << "the opaque sphere's umbra on the ground";
    }
  }
}

TEST(PassShadowCulling, ClassifiedAgainOnlyWhenGeometryOrLightsMove)
{
  CullingScene c(true, vtkBlinnPhongPass::FRAGMENT);
  vtkBlinnPhongPass* pass = c.S.Pass;
  c.S.Render();
  EXPECT_EQ(pass->GetNumberOfShadowCullings(), 1);
  EXPECT_GT(pass->GetLastShadowCullingTime(), 0.0);
  // An orbit, a colour, a light's intensity: kept.
  for (int k = 1; k <= 3; ++k)
  {
    c.Orbit(15.0 + 10.0 * k);
    c.S.Render();
  }
  c.Ball->GetProperty()->SetDiffuseColor(0.2, 0.4, 0.9);
  c.Key->SetIntensity(6.0);
  c.S.Render();
  EXPECT_EQ(pass->GetNumberOfShadowCullings(), 1);
  EXPECT_EQ(pass->GetLastShadowCullingTime(), 0.0);
  // A frequency whose points lie on no one triangle neither uses nor loses it.
  pass->SetFrequency(vtkBlinnPhongPass::VERTEX);
  c.S.Render();
  pass->SetFrequency(vtkBlinnPhongPass::FRAGMENT);
  c.S.Render();
  EXPECT_EQ(pass->GetNumberOfShadowCullings(), 1);
  // A light that moves, then geometry that moves: classified again, once each.
  c.Key->SetPosition(2.2, -0.5, 3.2);
  c.S.Render();
  c.S.Render();
  EXPECT_EQ(pass->GetNumberOfShadowCullings(), 2);
  c.Ball->SetPosition(0.0, 0.3, 0.1);
  c.S.Render();
  EXPECT_EQ(pass->GetNumberOfShadowCullings(), 3);
  // Off: every ray is cast again, and nothing is culled.
  pass->ShadowCullingOff();
  c.Orbit(80.0);
  c.S.Render();
  EXPECT_EQ(pass->GetNumberOfCulledShadowRaysLastFrame(), 0);
  EXPECT_GT(pass->GetNumberOfShadowRaysLastFrame(), 0);
}
