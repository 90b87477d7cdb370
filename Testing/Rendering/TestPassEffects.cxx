// SPDX-License-Identifier: BSD-3-Clause
// vtkBlinnPhongPass simulates only what the scene calls for (its plan, counters and shader
// variants), shadows far from the origin, contact shadows, and the seed's 1/r^2 falloff figure.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingFloat.h"
#include "vtkShadingTestUtilities.h"

#include "vtkCubeSource.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPoints.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

using namespace vtkBlinnPhongTest;

namespace
{
// The fragment shader source of a mapper's triangles (the program in use after a render).
class ProgramAccess : public vtkOpenGLPolyDataMapper
{
public:
  static std::string FragmentSource(vtkOpenGLPolyDataMapper* m)
  {
    vtkShaderProgram* p = (m->*(&ProgramAccess::Primitives))[PrimitiveTris].Program;
    return p && p->GetFragmentShader() ? p->GetFragmentShader()->GetSource() : std::string();
  }
};

bool Has(const std::string& s, const char* what)
{
  return s.find(what) != std::string::npos;
}

// A 4 x 4 ground square at z = 0 (resolution n) and a unit cube resting on it.
struct GroundAndBox
{
  vtkSmartPointer<vtkActor> Ground;
  vtkSmartPointer<vtkActor> Box;
  vtkNew<vtkCubeSource> Cube;
};

void AddGroundAndBox(Scene& scene, GroundAndBox& g, int resolution = 1)
{
  g.Ground = MakeActor(MakeSquare(glm::dvec3(0.0), 2.0, 1.0, resolution));
  g.Cube->SetCenter(0.0, 0.0, 0.5);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(g.Cube->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tri->GetOutputPort());
  g.Box = vtkSmartPointer<vtkActor>::New();
  g.Box->SetMapper(mapper);
  for (vtkActor* a : { g.Ground.GetPointer(), g.Box.GetPointer() })
  {
    a->GetProperty()->SetAmbient(0.0);
    a->GetProperty()->SetDiffuse(0.8);
    a->GetProperty()->SetSpecular(0.0);
    scene.Renderer->AddActor(a);
  }
}
}

// The per-frame plan: no shadows and no AO -> no BVH, no rays; no positional light -> no falloff
// code; ks = 0 everywhere -> no specular code; no ambient -> no ambient term. Adding a shadowed
// light builds once; moving the camera does not rebuild; moving or changing an actor does.
TEST(Effects, OnlyWhatTheSceneCallsForIsSimulated)
{
  Scene scene(120, 120);
  GroundAndBox g;
  AddGroundAndBox(scene, g);
  scene.Renderer->SetAmbient(0.0, 0.0, 0.0);
  scene.LookAt(glm::dvec3(0.0, -6.0, 5.0), glm::dvec3(0.0));
  vtkLight* sun = scene.AddLight(glm::dvec3(1.0, 0.5, 2.0), false, 1.0);
  vtkBlinnPhongPass* pass = scene.Pass;
  auto fs = [&]()
  {
    return ProgramAccess::FragmentSource(
      vtkOpenGLPolyDataMapper::SafeDownCast(g.Ground->GetMapper()));
  };

  scene.Render();
  std::string key = pass->GetShaderVariantKey();
  std::printf("directional, ks = 0, Ia = 0: \"%s\"\n", key.c_str());
  EXPECT_EQ(key, "Fragment lights=1 diffuse");
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 0);
  EXPECT_EQ(pass->GetNumberOfRaysLastFrame(), 0);
  ASSERT_FALSE(fs().empty());
  EXPECT_FALSE(Has(fs(), "#define BP_SPECULAR"));
  EXPECT_FALSE(Has(fs(), "#define BP_POSITIONAL"));
  EXPECT_FALSE(Has(fs(), "specularColor * bpS"));
  EXPECT_FALSE(Has(fs(), "ambientColor * bpAmbientLight"));
  EXPECT_FALSE(Has(fs(), "#define BP_SHADOWS"));

  // A highlight, the renderer's ambient and a point light each bring their code in.
  g.Box->GetProperty()->SetSpecular(0.4);
  g.Ground->GetProperty()->SetAmbient(0.2);
  scene.Renderer->SetAmbient(0.3, 0.3, 0.3);
  vtkLight* lamp = scene.AddLight(glm::dvec3(0.0, 0.0, 3.0), true, 4.0);
  scene.Render();
  key = pass->GetShaderVariantKey();
  std::printf("+ specular, ambient, point light: \"%s\"\n", key.c_str());
  EXPECT_EQ(key, "Fragment lights=2 ambient diffuse specular falloff=1/r^2 kinds=dp");
  EXPECT_TRUE(Has(fs(), "#define BP_SPECULAR"));
  EXPECT_TRUE(Has(fs(), "#define BP_POSITIONAL"));
  // Each light's kind is a compile-time constant: no light's kind is a uniform.
  EXPECT_TRUE(Has(fs(), "#define BP_LIGHT_KINDS int[](0,1)"));
  EXPECT_FALSE(Has(fs(), "bpLightPositional"));
  EXPECT_FALSE(Has(fs(), "#define BP_SPOT"));
  // The point light turned into a spot and back: a variant of its own, then the first again.
  const vtkIdType builds = pass->GetNumberOfShaderBuilds();
  lamp->SetFocalPoint(0.0, 0.0, 0.0);
  lamp->SetConeAngle(40.0);
  scene.Render();
  EXPECT_EQ(std::string(pass->GetShaderVariantKey()),
    "Fragment lights=2 ambient diffuse specular falloff=1/r^2 spot kinds=ds");
  EXPECT_TRUE(Has(fs(), "#define BP_LIGHT_KINDS int[](0,2)"));
  EXPECT_TRUE(Has(fs(), "#define BP_SPOT"));
  EXPECT_GT(pass->GetNumberOfShaderBuilds(), builds);
  lamp->SetConeAngle(180.0);
  scene.Render();
  EXPECT_EQ(std::string(pass->GetShaderVariantKey()), key);
  EXPECT_TRUE(Has(fs(), "ambientColor * bpAmbientLight"));
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 0);
  EXPECT_EQ(pass->GetNumberOfRaysLastFrame(), 0);

  // Shadows asked for: built exactly once; an unchanged frame reuses the cached visibility.
  scene.Renderer->UseShadowsOn();
  scene.Render();
  EXPECT_TRUE(Has(pass->GetShaderVariantKey(), " shadows"));
  EXPECT_TRUE(Has(fs(), "#define BP_SHADOWS"));
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 1);
  const vtkIdType rays = pass->GetNumberOfRaysLastFrame();
  EXPECT_GT(pass->GetNumberOfShadowRaysLastFrame(), 0);
  EXPECT_EQ(pass->GetNumberOfAmbientOcclusionRaysLastFrame(), 0);
  EXPECT_EQ(rays, pass->GetNumberOfPrimaryRaysLastFrame() + pass->GetNumberOfShadowRaysLastFrame());
  EXPECT_GT(pass->GetLastBVHBuildTime(), 0.0);
  scene.Render();
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 1);
  EXPECT_EQ(pass->GetLastBVHBuildTime(), 0.0);
  EXPECT_EQ(pass->GetNumberOfRaysLastFrame(), 0);
  EXPECT_GT(pass->GetNumberOfCachedShadingPointsLastFrame(), 0);

  // Moving the camera (a headlight would move too) does not rebuild.
  scene.Renderer->GetActiveCamera()->Azimuth(25.0);
  scene.Render();
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 1);
  // Moving an actor, changing its geometry, or hiding it does.
  g.Box->SetPosition(0.3, 0.0, 0.0);
  scene.Render();
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 2);
  g.Cube->SetXLength(0.5);
  scene.Render();
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 3);
  g.Box->VisibilityOff();
  scene.Render();
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 4);
  g.Box->VisibilityOn();

  // Ambient occlusion adds its rays and its term.
  pass->SetAmbientOcclusionSamples(4);
  scene.Render();
  EXPECT_TRUE(Has(pass->GetShaderVariantKey(), " ao"));
  EXPECT_GT(pass->GetNumberOfAmbientOcclusionRaysLastFrame(), 0);
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 5);

  // A light that casts no shadow (vtkLight::ShadowAttenuation 0) is not traced.
  pass->SetAmbientOcclusionSamples(0);
  scene.Renderer->GetLights()->InitTraversal();
  for (vtkLight* l = scene.Renderer->GetLights()->GetNextItem(); l;
       l = scene.Renderer->GetLights()->GetNextItem())
  {
    l->SetShadowAttenuation(0.0);
  }
  scene.Render();
  EXPECT_FALSE(Has(pass->GetShaderVariantKey(), "shadows"));
  EXPECT_EQ(pass->GetNumberOfRaysLastFrame(), 0);

  // Everything off again: nothing traced, nothing rebuilt.
  sun->SetShadowAttenuation(1.0);
  scene.Renderer->UseShadowsOff();
  scene.Render();
  EXPECT_EQ(pass->GetNumberOfRaysLastFrame(), 0);
  EXPECT_EQ(pass->GetNumberOfBVHBuilds(), 5);
  EXPECT_FALSE(Has(fs(), "#define BP_SHADOWS"));

  // Nonsense settings are rejected.
  vtkNew<vtkShadingTest::MessageCatcher> errors;
  errors->Watch(pass);
  pass->SetAmbientOcclusionSamples(-1);
  pass->SetAmbientOcclusionDistance(std::nan(""));
  EXPECT_EQ(pass->GetAmbientOcclusionSamples(), 0);
  EXPECT_EQ(pass->GetAmbientOcclusionDistance(), 0.0);
  EXPECT_EQ(errors->Errors.size(), 2u);
}

// A box resting on the ground with a low light: the ground right behind the box's base is in
// shadow at every frequency (per pixel in Fragment; per triangle / vertex on a fine ground).
TEST(Effects, ContactShadowsAtEveryFrequency)
{
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    Scene scene(160, 160);
    GroundAndBox g;
    AddGroundAndBox(scene, g, 64);
    scene.Renderer->UseShadowsOn();
    scene.LookAt(glm::dvec3(0.0, 0.0, 9.0), glm::dvec3(0.0));
    scene.AddLight(glm::dvec3(5.0, 0.0, 1.2), true, 30.0);
    scene.Pass->SetFrequency(f);
    const Image img = scene.Render();
    // Pixels of the ground at x in [-1.0, -0.6] (behind the box), |y| < 0.3, and in the open
    // at x in [0.6, 1.0] (between the box and the light).
    int shadowed = 0, lit = 0, behind = 0, open = 0;
    for (int j = 0; j < img.H; ++j)
    {
      for (int i = 0; i < img.W; ++i)
      {
        const glm::dvec3 p = scene.Unproject(i, j, 0.0);
        if (std::abs(p.y) > 0.3)
        {
          continue;
        }
        if (p.x > -1.0 && p.x < -0.6)
        {
          ++behind;
          shadowed += img.At(i, j)[0] <= 1 ? 1 : 0;
        }
        else if (p.x > 0.6 && p.x < 1.0)
        {
          ++open;
          lit += img.At(i, j)[0] > 20 ? 1 : 0;
        }
      }
    }
    std::printf("%s: %d/%d behind the box in shadow, %d/%d in front lit\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), shadowed, behind, lit, open);
    ASSERT_GT(behind, 100);
    EXPECT_GE(shadowed, behind * 95 / 100);
    EXPECT_EQ(lit, open);
  }
}

// A tilted plane far from the origin under a light 1 degree above it: shadows on and off give
// the same image (no acne), at offsets 0, 1e3, 1e5 and 1e6; no ray is skipped. Without shadow
// culling every ray is cast (the ray offsets are what is tested); with it, none is (nothing can
// shadow a lone plane), and the image is the same.
TEST(Effects, NoAcneFarFromTheOrigin)
{
  for (double offset : { 0.0, 1e3, 1e5, 1e6 })
  {
    for (int f :
      { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
    {
      for (bool culling : { false, true })
      {
        Scene scene(96, 96);
        scene.Pass->SetShadowCulling(culling);
        const glm::dvec3 o(offset, -0.5 * offset, 0.25 * offset);
        vtkSmartPointer<vtkActor> plane = MakeActor(MakeSquare(glm::dvec3(0.0), 2.0, 1.0, 8));
        plane->SetOrientation(0.0, -30.0, 0.0);
        plane->SetPosition(o.x, o.y, o.z);
        plane->GetProperty()->SetAmbient(0.0);
        plane->GetProperty()->SetSpecular(0.0);
        scene.Renderer->AddActor(plane);
        // The plane's normal after the rotation, and a direction 1 degree above it.
        vtkNew<vtkMatrix4x4> m;
        plane->GetMatrix(m);
        const glm::dvec3 n =
          glm::normalize(glm::dvec3(m->GetElement(0, 2), m->GetElement(1, 2), m->GetElement(2, 2)));
        const glm::dvec3 along =
          glm::normalize(glm::dvec3(m->GetElement(0, 0), m->GetElement(1, 0), m->GetElement(2, 0)));
        const double a = vtkShadingCore::Radians(1.0);
        const glm::dvec3 toLight = std::cos(a) * along + std::sin(a) * n;
        scene.AddLight(o + toLight, false, 20.0, glm::dvec3(1.0), glm::dvec3(1.0), o);
        scene.LookAt(o + 5.0 * n, o);
        vtkCamera* cam = scene.Renderer->GetActiveCamera();
        cam->SetViewUp(0.0, 1.0, 0.0);
        scene.Pass->SetFrequency(f);
        const Image plain = scene.Render();
        scene.Renderer->UseShadowsOn();
        const Image shadowed = scene.Render();
        if (culling && f != vtkBlinnPhongPass::VERTEX)
        {
          EXPECT_EQ(scene.Pass->GetNumberOfShadowRaysLastFrame(), 0);
          EXPECT_EQ(scene.Pass->GetNumberOfShadowCullings(), 1);
        }
        else
        {
          EXPECT_GT(scene.Pass->GetNumberOfShadowRaysLastFrame(), 0);
        }
        EXPECT_EQ(scene.Pass->GetNumberOfSkippedRaysLastFrame(), 0);
        if (f == vtkBlinnPhongPass::FRAGMENT)
        {
          // The pixels' points came from the rasterizer (RasterShadingPoints, the default).
          EXPECT_EQ(scene.Pass->GetNumberOfPrimaryRaysLastFrame(), 0);
          EXPECT_GT(scene.Pass->GetNumberOfRasterizedShadingPointsLastFrame(), 1000);
        }
        long lit = 0;
        for (size_t k = 0; k < plain.RGBA.size(); k += 4)
        {
          lit += plain.RGBA[k] > 0 ? 1 : 0;
        }
        EXPECT_GT(lit, 1000) << "offset " << offset;
        EXPECT_EQ(plain.RGBA, shadowed.RGBA)
          << "acne at offset " << offset << " " << vtkBlinnPhongPass::GetFrequencyAsString(f)
          << (culling ? " with" : " without") << " shadow culling";
      }
    }
  }
}

// The seed's falloff figure: a point light at height h over a large plane; the brightness at
// distance d from the foot of the light falls as cos(theta) / r^2 = h / r^3, r^2 = h^2 + d^2.
TEST(Effects, FalloffFigureFollowsInverseSquare)
{
  Scene scene(200, 200);
  const double h = 1.0;
  vtkSmartPointer<vtkActor> plane = MakeActor(MakeSquare(glm::dvec3(0.0), 6.0, 1.0, 4));
  plane->GetProperty()->SetAmbient(0.0);
  plane->GetProperty()->SetDiffuse(1.0);
  plane->GetProperty()->SetDiffuseColor(1.0, 1.0, 1.0);
  plane->GetProperty()->SetSpecular(0.0);
  scene.Renderer->AddActor(plane);
  scene.LookAt(glm::dvec3(0.0, 0.0, 8.0), glm::dvec3(0.0));
  const double intensity = 0.9; // the brightest pixel, right under the light, is 0.9
  scene.AddLight(glm::dvec3(0.0, 0.0, h), true, intensity);
  const Image img = scene.Render();
  int checked = 0, bad = 0;
  double worst = 0.0;
  for (int j = 0; j < img.H; j += 3)
  {
    for (int i = 0; i < img.W; i += 3)
    {
      const glm::dvec3 p = scene.Unproject(i, j, 0.0);
      const double d2 = p.x * p.x + p.y * p.y, r = std::sqrt(h * h + d2);
      const double expected = intensity * h / (r * r * r);
      if (expected < 0.15)
      {
        continue; // too dark for 2% in 8 bits
      }
      const double got = img.At(i, j)[0] / 255.0;
      const double rel = std::abs(got - expected) / expected;
      worst = std::max(worst, rel);
      ++checked;
      bad += rel > 0.02 ? 1 : 0;
    }
  }
  std::printf("falloff: %d pixels from d = 0 to %.2f, worst relative error %.4f\n", checked,
    std::sqrt(std::pow(h * intensity / 0.15, 2.0 / 3.0) - h * h), worst);
  EXPECT_GT(checked, 200);
  EXPECT_EQ(bad, 0);
}

// A mesh with a NaN point among lit, shadowed geometry: nothing aborts (Debian's Embree would on
// a NaN ray), the rays of the non-finite points are counted as skipped, and the rest of the image
// still has its shadows.
TEST(Effects, NonFinitePointsAreSkippedNotTraced)
{
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    Scene scene(96, 96);
    GroundAndBox g;
    AddGroundAndBox(scene, g, 16);
    vtkSmartPointer<vtkPolyData> bad = MakeSquare(glm::dvec3(0.0, 0.0, 1.5), 0.3, 1.0, 2);
    bad->GetPoints()->SetPoint(4, std::nan(""), 0.0, 1.5);
    scene.Renderer->AddActor(MakeActor(bad));
    scene.Renderer->SetAmbient(0.5, 0.5, 0.5);
    g.Ground->GetProperty()->SetAmbient(0.2);
    scene.Renderer->UseShadowsOn();
    scene.Pass->SetAmbientOcclusionSamples(4);
    scene.LookAt(glm::dvec3(0.0, -6.0, 6.0), glm::dvec3(0.0));
    scene.AddLight(glm::dvec3(5.0, 0.0, 1.2), true, 30.0);
    scene.Pass->SetFrequency(f);
    const Image img = scene.Render();
    EXPECT_GT(scene.Pass->GetNumberOfShadowRaysLastFrame(), 0);
    if (f == vtkBlinnPhongPass::VERTEX)
    {
      EXPECT_GT(scene.Pass->GetNumberOfSkippedRaysLastFrame(), 0);
    }
    long lit = 0;
    for (size_t k = 0; k < img.RGBA.size(); k += 4)
    {
      lit += img.RGBA[k] > 40 ? 1 : 0;
    }
    EXPECT_GT(lit, 500) << vtkBlinnPhongPass::GetFrequencyAsString(f);
  }
}

// Per-pixel visibility in a viewport that does not start at the window's corner: the right half
// of a 2w x h window shows exactly what a w x h window shows (shadows land on the right pixels).
TEST(Effects, FragmentShadowsInAnOffsetViewport)
{
  auto setup = [](Scene& scene)
  {
    GroundAndBox g;
    AddGroundAndBox(scene, g, 4);
    scene.Renderer->UseShadowsOn();
    scene.LookAt(glm::dvec3(0.0, -6.0, 6.0), glm::dvec3(0.0));
    scene.AddLight(glm::dvec3(4.0, 1.0, 1.5), true, 20.0);
    scene.Pass->SetFrequencyToFragment();
  };
  Scene alone(120, 100);
  setup(alone);
  alone.Renderer->UseShadowsOff();
  const Image unshadowed = alone.Render();
  alone.Renderer->UseShadowsOn();
  const Image a = alone.Render();
  Scene half(240, 100);
  half.Renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  setup(half);
  const Image b = half.Render();
  long differ = 0, dark = 0;
  for (int j = 0; j < a.H; ++j)
  {
    for (int i = 0; i < a.W; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        differ += std::abs(int(a.At(i, j)[k]) - int(b.At(i + a.W, j)[k])) > 2 ? 1 : 0;
      }
      dark += unshadowed.At(i, j)[0] > a.At(i, j)[0] + 10 ? 1 : 0;
    }
  }
  std::printf("offset viewport: %ld channel values differ, %ld shadowed pixels\n", differ, dark);
  EXPECT_GT(half.Pass->GetNumberOfShadowRaysLastFrame(), 0);
  EXPECT_GT(dark, 200); // the box's shadow is in the picture
  EXPECT_EQ(differ, 0);
}
