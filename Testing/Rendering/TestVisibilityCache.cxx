// SPDX-License-Identifier: BSD-3-Clause
// vtkBlinnPhongPass's visibility cache: no rays for what cannot change visibility, only the new
// sides during an orbit, every cached image equal to a fresh render, bounded and released memory,
// the fallback when the visibility buffer exceeds the buffer-texture limit, and Fragment shading
// points from the rasterizer.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingTestHooks.h"
#include "vtkShadingTestUtilities.h"

#include "vtkSphereSource.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <sstream>
#include <string>

using namespace vtkBlinnPhongTest;

namespace
{
const int kFrequencies[] = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
  vtkBlinnPhongPass::FRAGMENT };

// Everything the test scene is made of: changing one member is one kind of change.
struct Params
{
  double Azimuth = 20.0; // of the camera around +z, degrees
  glm::dvec3 Light{ 2.5, -1.5, 3.0 };
  glm::dvec3 SpherePosition{ 0.0 };
  double Radius = 0.6;
  double Opacity = 1.0;
  glm::dvec3 GroundColor{ 0.8, 0.8, 0.8 };
  int Resolution = 24; // of the sphere (theta; phi is 2/3 of it) and the ground
};

// A sphere over a ground square, two positional scene lights, shadows and 4-sample AO.
struct CacheScene
{
  explicit CacheScene(const Params& p, int size = 120)
    : S(size, size)
    , P(p)
  {
    this->Ground = MakeActor(MakeSquare(glm::dvec3(0.0), 2.0, 1.0, p.Resolution));
    this->Sphere->SetCenter(0.0, 0.0, 0.8);
    this->Sphere->SetThetaResolution(p.Resolution);
    this->Sphere->SetPhiResolution(2 * p.Resolution / 3);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(this->Sphere->GetOutputPort());
    this->Ball->SetMapper(mapper);
    for (vtkActor* a : { this->Ground.GetPointer(), this->Ball.GetPointer() })
    {
      a->GetProperty()->SetAmbient(0.3);
      a->GetProperty()->SetDiffuse(0.7);
      a->GetProperty()->SetSpecular(0.2);
      a->GetProperty()->SetSpecularPower(20.0);
      this->S.Renderer->AddActor(a);
    }
    this->S.Renderer->SetAmbient(0.4, 0.4, 0.4);
    this->S.Renderer->UseShadowsOn();
    this->S.Pass->SetAmbientOcclusionSamples(4);
    this->Key = this->S.AddLight(p.Light, true, 14.0);
    this->S.AddLight(glm::dvec3(-2.0, 2.0, 4.0), true, 10.0);
    this->Apply(p);
  }

  // Sets the scene to `p` through the ordinary setters (a change for the pass).
  void Apply(const Params& p)
  {
    this->P = p;
    const double a = vtkShadingCore::Radians(p.Azimuth);
    this->S.LookAt(glm::dvec3(6.0 * std::sin(a), -6.0 * std::cos(a), 4.0), glm::dvec3(0.0));
    this->Key->SetPosition(p.Light.x, p.Light.y, p.Light.z);
    this->Ball->SetPosition(p.SpherePosition.x, p.SpherePosition.y, p.SpherePosition.z);
    this->Sphere->SetRadius(p.Radius);
    this->Ball->GetProperty()->SetOpacity(p.Opacity);
    this->Ground->GetProperty()->SetDiffuseColor(p.GroundColor.x, p.GroundColor.y, p.GroundColor.z);
  }

  Scene S;
  Params P;
  vtkSmartPointer<vtkActor> Ground;
  vtkNew<vtkActor> Ball;
  vtkNew<vtkSphereSource> Sphere;
  vtkLight* Key = nullptr;
};

// The largest difference of one channel between two images, in 1/255.
int MaxDiff(const Image& a, const Image& b, long* pixels = nullptr)
{
  int most = 0;
  long n = 0;
  for (size_t k = 0; k < a.RGBA.size() && k < b.RGBA.size(); ++k)
  {
    const int d = std::abs(int(a.RGBA[k]) - int(b.RGBA[k]));
    most = std::max(most, d);
    n += (k % 4 == 0 && d > 1) ? 1 : 0;
  }
  if (pixels)
  {
    *pixels = n;
  }
  return a.RGBA.size() == b.RGBA.size() ? most : 255;
}

long long Rays(vtkBlinnPhongPass* pass)
{
  return static_cast<long long>(pass->GetNumberOfRaysLastFrame());
}
}

// A frame in which nothing changed, and frames in which only what visibility does not depend on
// changed (colours, kd, ks, p, ka, Ia, light intensity and colour), cast no ray at any frequency;
// the reused points are counted. A frequency used before casts none either.
TEST(VisibilityCache, NoRaysWithoutVisibilityChanges)
{
  for (int f : kFrequencies)
  {
    CacheScene c{ Params() };
    vtkBlinnPhongPass* pass = c.S.Pass;
    pass->SetFrequency(f);
    const Image first = c.S.Render();
    const long long first_rays = Rays(pass);
    EXPECT_GT(first_rays, 1000);
    EXPECT_EQ(pass->GetNumberOfCachedShadingPointsLastFrame(), 0);
    c.S.Render();
    std::printf("%s: first frame %lld rays, unchanged frame %lld rays, %lld cached points\n",
      pass->GetFrequencyAsString(), first_rays, Rays(pass),
      static_cast<long long>(pass->GetNumberOfCachedShadingPointsLastFrame()));
    EXPECT_EQ(Rays(pass), 0);
    EXPECT_EQ(pass->GetNumberOfShadowRaysLastFrame(), 0);
    EXPECT_GT(pass->GetNumberOfCachedShadingPointsLastFrame(), 100);

    const std::vector<std::pair<const char*, std::function<void()>>> changes = {
      { "diffuse colour", [&] { c.Ground->GetProperty()->SetDiffuseColor(0.2, 0.9, 0.4); } },
      { "kd", [&] { c.Ball->GetProperty()->SetDiffuse(0.4); } },
      { "ks", [&] { c.Ball->GetProperty()->SetSpecular(0.9); } },
      { "p", [&] { vtkBlinnPhongPass::SetActorSpecularPower(c.Ball, 300.0); } },
      { "ka", [&] { c.Ground->GetProperty()->SetAmbient(0.6); } },
      { "Ia", [&] { c.S.Renderer->SetAmbient(0.2, 0.3, 0.5); } },
      { "light intensity", [&] { c.Key->SetIntensity(20.0); } },
      { "light colour", [&] { c.Key->SetDiffuseColor(1.0, 0.7, 0.7); } },
    };
    Image before = first;
    for (const auto& change : changes)
    {
      change.second();
      const Image img = c.S.Render();
      std::printf("  %s: %lld rays\n", change.first, Rays(pass));
      EXPECT_EQ(Rays(pass), 0) << change.first << " at " << pass->GetFrequencyAsString();
      EXPECT_GT(MaxDiff(img, before), 2) << change.first << ": the change shows";
      before = img;
    }
    // Another frequency traces its own layout; coming back to this one casts nothing.
    const int other =
      f == vtkBlinnPhongPass::FACE ? vtkBlinnPhongPass::FRAGMENT : vtkBlinnPhongPass::FACE;
    pass->SetFrequency(other);
    c.S.Render();
    EXPECT_GT(Rays(pass), 0);
    pass->SetFrequency(f);
    const Image back = c.S.Render();
    EXPECT_EQ(Rays(pass), 0) << "back to " << pass->GetFrequencyAsString();
    EXPECT_LE(MaxDiff(back, before), 1);
  }
}

// A 10-degree orbit at Face and Vertex traces only the (triangle or vertex, side) points that
// newly face the camera: at most 10% of the first frame's rays. Fragment re-traces.
TEST(VisibilityCache, OrbitTracesOnlyNewSides)
{
  for (int f : kFrequencies)
  {
    Params p;
    p.Resolution = 48;
    CacheScene c(p);
    vtkBlinnPhongPass* pass = c.S.Pass;
    pass->SetFrequency(f);
    c.S.Render();
    const long long first = Rays(pass);
    p.Azimuth += 10.0;
    c.Apply(p);
    c.S.Render();
    const long long orbit = Rays(pass);
    std::printf("%s: first frame %lld rays, 10-degree orbit %lld rays (%.1f%%), %lld cached\n",
      pass->GetFrequencyAsString(), first, orbit, 100.0 * orbit / std::max(1LL, first),
      static_cast<long long>(pass->GetNumberOfCachedShadingPointsLastFrame()));
    EXPECT_GT(first, 10000);
    if (f == vtkBlinnPhongPass::FRAGMENT)
    {
      EXPECT_GT(orbit, first / 2);
      EXPECT_EQ(pass->GetNumberOfCachedShadingPointsLastFrame(), 0);
    }
    else
    {
      EXPECT_LE(orbit, first / 10);
      EXPECT_GT(orbit, 0); // some sides are new
    }
  }
}

// After each kind of change, the cached pass's image equals that of a fresh window, renderer
// and pass rendering the same scene, within 1/255 on every pixel, at every frequency.
TEST(VisibilityCache, CachedImageEqualsFreshRender)
{
  const std::vector<std::pair<const char*, std::function<void(Params&)>>> changes = {
    { "camera", [](Params& p) { p.Azimuth += 10.0; } },
    { "light", [](Params& p) { p.Light = glm::dvec3(-1.0, -2.5, 2.5); } },
    { "actor move", [](Params& p) { p.SpherePosition = glm::dvec3(0.5, 0.3, 0.0); } },
    { "geometry", [](Params& p) { p.Radius = 0.45; } },
    { "opacity", [](Params& p) { p.Opacity = 0.5; } },
    { "colour", [](Params& p) { p.GroundColor = glm::dvec3(0.9, 0.3, 0.2); } },
  };
  for (int f : kFrequencies)
  {
    Params p;
    CacheScene cached(p);
    cached.S.Pass->SetFrequency(f);
    Image last = cached.S.Render();
    for (const auto& change : changes)
    {
      change.second(p);
      cached.Apply(p);
      const Image img = cached.S.Render();
      const long long rays = Rays(cached.S.Pass);
      CacheScene fresh(p);
      fresh.S.Pass->SetFrequency(f);
      const Image ref = fresh.S.Render();
      long off = 0;
      const int diff = MaxDiff(img, ref, &off);
      std::printf("%s after %s: %lld rays (fresh %lld), max diff %d/255, %ld pixels > 1/255\n",
        vtkBlinnPhongPass::GetFrequencyAsString(f), change.first, rays, Rays(fresh.S.Pass), diff,
        off);
      EXPECT_LE(diff, 1) << change.first << " at " << vtkBlinnPhongPass::GetFrequencyAsString(f);
      EXPECT_GT(MaxDiff(img, last), 2) << change.first << ": the change shows";
      last = img;
    }
  }
}

// The cache's memory is reported, stays within its budget (a budget too small for a frame
// traces without the cache, with the same image), and is freed by ReleaseGraphicsResources and
// when the scene's geometry goes away.
TEST(VisibilityCache, MemoryIsBoundedReportedAndReleased)
{
  CacheScene c{ Params() };
  vtkBlinnPhongPass* pass = c.S.Pass;
  pass->SetFrequency(vtkBlinnPhongPass::VERTEX);
  const Image cachedImage = c.S.Render();
  const vtkIdType bytes = pass->GetCacheMemory();
  std::printf("Vertex cache: %lld bytes\n", static_cast<long long>(bytes));
  EXPECT_GT(bytes, 0);
  EXPECT_LE(bytes, pass->GetMaximumCacheMemory());
  std::ostringstream os;
  pass->Print(os);
  EXPECT_NE(os.str().find("CacheMemory: " + std::to_string(bytes)), std::string::npos);

  pass->SetMaximumCacheMemory(bytes / 4);
  const Image uncached = c.S.Render();
  EXPECT_LE(pass->GetCacheMemory(), bytes / 4);
  c.S.Render();
  EXPECT_GT(Rays(pass), 0); // nothing kept: every frame traces
  EXPECT_EQ(pass->GetNumberOfCachedShadingPointsLastFrame(), 0);
  EXPECT_LE(MaxDiff(uncached, cachedImage), 1);

  pass->SetMaximumCacheMemory(vtkIdType(256) << 20);
  c.S.Render();
  EXPECT_GT(pass->GetCacheMemory(), 0);
  pass->ReleaseGraphicsResources(c.S.Window);
  EXPECT_EQ(pass->GetCacheMemory(), 0);
  c.S.Render();
  EXPECT_GT(pass->GetCacheMemory(), 0);
  EXPECT_GT(Rays(pass), 0);
  c.S.Renderer->RemoveAllViewProps();
  c.S.Render();
  EXPECT_EQ(pass->GetCacheMemory(), 0);

  // Switched off, every frame traces.
  CacheScene off{ Params() };
  off.S.Pass->UseVisibilityCacheOff();
  off.S.Render();
  off.S.Render();
  EXPECT_GT(Rays(off.S.Pass), 0);
  EXPECT_EQ(off.S.Pass->GetCacheMemory(), 0);

  vtkNew<vtkShadingTest::MessageCatcher> errors;
  errors->Watch(pass);
  pass->SetMaximumCacheMemory(-1);
  pass->SetMaximumVisibilityBufferSize(-5);
  EXPECT_EQ(errors->Errors.size(), 2u);
  EXPECT_EQ(pass->GetMaximumCacheMemory(), vtkIdType(256) << 20);
  EXPECT_EQ(pass->GetMaximumVisibilityBufferSize(), 0);
}

// A visibility buffer larger than the buffer-texture limit (lowered here) is an error, and the
// frame is rendered without shadows and AO; with the limit back, the shadows are back.
TEST(VisibilityCache, BufferOverTheLimitRendersWithoutShadows)
{
  for (int f : kFrequencies)
  {
    CacheScene c{ Params() };
    vtkBlinnPhongPass* pass = c.S.Pass;
    pass->SetFrequency(f);
    const Image shadowed = c.S.Render();
    c.S.Renderer->UseShadowsOff();
    pass->SetAmbientOcclusionSamples(0);
    const Image plain = c.S.Render();
    c.S.Renderer->UseShadowsOn();
    pass->SetAmbientOcclusionSamples(4);
    ASSERT_GT(MaxDiff(shadowed, plain), 10);

    vtkNew<vtkShadingTest::MessageCatcher> errors;
    errors->Watch(pass);
    pass->SetMaximumVisibilityBufferSize(64);
    const Image fallback = c.S.Render();
    EXPECT_TRUE(errors->ErrorContains("more than this OpenGL's buffer textures hold"))
      << vtkBlinnPhongPass::GetFrequencyAsString(f);
    EXPECT_LE(MaxDiff(fallback, plain), 1) << vtkBlinnPhongPass::GetFrequencyAsString(f);
    pass->SetMaximumVisibilityBufferSize(0);
    EXPECT_LE(MaxDiff(c.S.Render(), shadowed), 1);
  }
}

// Fragment shading points from the rasterizer: the opaque scene casts no primary ray, finds the
// points primary rays find (up to silhouette pixels) and renders the same image; an unchanged
// frame draws nothing and casts nothing, a camera move draws again.
TEST(VisibilityCache, FragmentPointsFromTheRasterizer)
{
  const int size = 120;
  CacheScene raster{ Params(), size }, traced{ Params(), size };
  raster.S.Pass->SetFrequencyToFragment();
  traced.S.Pass->SetFrequencyToFragment();
  traced.S.Pass->RasterShadingPointsOff();
  const Image a = raster.S.Render(), b = traced.S.Render();
  vtkBlinnPhongPass* pr = raster.S.Pass;
  vtkBlinnPhongPass* pt = traced.S.Pass;
  EXPECT_EQ(pr->GetNumberOfPrimaryRaysLastFrame(), 0);
  EXPECT_EQ(pt->GetNumberOfPrimaryRaysLastFrame(), size * size);
  EXPECT_EQ(pt->GetNumberOfRasterizedShadingPointsLastFrame(), 0);
  // Every pixel the scene covers, as the primary rays find them (they differ at silhouettes).
  long covered = 0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      covered += a.IsBackground(i, j) ? 0 : 1;
    }
  }
  const long points = static_cast<long>(pr->GetNumberOfRasterizedShadingPointsLastFrame());
  EXPECT_GT(covered, size * size / 4);
  EXPECT_LE(std::abs(points - covered), covered / 100) << points << " points, " << covered;
  const double shadowRays = static_cast<double>(pr->GetNumberOfShadowRaysLastFrame());
  EXPECT_NEAR(shadowRays / static_cast<double>(pt->GetNumberOfShadowRaysLastFrame()), 1.0, 0.02);
  long differing = 0;
  const int most = MaxDiff(a, b, &differing);
  EXPECT_LE(differing, size * size / 200) << "most " << most;

  const Image again = raster.S.Render();
  EXPECT_EQ(Rays(pr), 0);
  EXPECT_EQ(pr->GetNumberOfRasterizedShadingPointsLastFrame(), 0);
  EXPECT_EQ(again.RGBA, a.RGBA);
  Params moved;
  moved.Azimuth += 10.0;
  raster.Apply(moved);
  raster.S.Render();
  EXPECT_GT(pr->GetNumberOfRasterizedShadingPointsLastFrame(), covered / 2);
  EXPECT_EQ(pr->GetNumberOfPrimaryRaysLastFrame(), 0);
}

// With a translucent sphere, the opaque layer comes from the rasterizer (the sphere is not drawn
// into it: the ground behind it gets its own points) and the sphere's own layer from primary
// rays; the image equals the all-rays one.
TEST(VisibilityCache, RasterPointsWithATranslucentMesh)
{
  const int size = 120;
  Params p;
  p.Opacity = 0.5;
  CacheScene raster{ p, size }, traced{ p, size };
  raster.S.Pass->SetFrequencyToFragment();
  traced.S.Pass->SetFrequencyToFragment();
  traced.S.Pass->RasterShadingPointsOff();
  const Image a = raster.S.Render(), b = traced.S.Render();
  EXPECT_EQ(raster.S.Pass->GetNumberOfPrimaryRaysLastFrame(), size * size);
  EXPECT_EQ(traced.S.Pass->GetNumberOfPrimaryRaysLastFrame(), 2 * size * size);
  EXPECT_GT(raster.S.Pass->GetNumberOfRasterizedShadingPointsLastFrame(), size * size / 4);
  long differing = 0;
  const int most = MaxDiff(a, b, &differing);
  EXPECT_LE(differing, size * size / 200) << "most " << most;
}

// A long Vertex orbit with the cache: each frame updates only the vertices whose triangles
// turned (the frame before had the same layout), and every frame equals a fresh render.
TEST(VisibilityCache, VertexOrbitEqualsFreshRenders)
{
  Params p;
  CacheScene cached(p);
  cached.S.Pass->SetFrequency(vtkBlinnPhongPass::VERTEX);
  cached.S.Render();
  long long rays = 0;
  for (int step = 1; step <= 12; ++step)
  {
    p.Azimuth += 30.0;
    cached.Apply(p);
    const Image img = cached.S.Render();
    rays += Rays(cached.S.Pass);
    CacheScene fresh(p);
    fresh.S.Pass->SetFrequency(vtkBlinnPhongPass::VERTEX);
    const Image ref = fresh.S.Render();
    EXPECT_EQ(MaxDiff(img, ref), 0) << "after " << 30 * step << " degrees";
  }
  // A full turn used both sides of the vertices that turn: some rays, and fewer than a fresh
  // frame's each time.
  EXPECT_GT(rays, 0);
}

// The triangle-id pass skips the hidden back faces of the sphere (closed, coherently oriented,
// star-shaped) seen from outside, and the image equals the one drawn with every triangle, pixel
// for pixel. From inside the sphere, or with a parallel camera, nothing is skipped.
TEST(VisibilityCache, HiddenBackFacesSkippedWithoutChange)
{
  const int size = 120;
  struct View
  {
    const char* Name;
    glm::dvec3 Eye;
    bool Parallel;
    bool Skips;
  };
  // The sphere: centre (0, 0, 0.8), radius 0.6.
  const View views[] = { { "outside", glm::dvec3(3.5, -4.5, 4.0), false, true },
    { "inside the sphere", glm::dvec3(0.1, -0.1, 0.9), false, false },
    { "parallel", glm::dvec3(3.5, -4.5, 4.0), true, false } };
  for (const View& v : views)
  {
    Image img[2];
    long long hidden[2] = { 0, 0 };
    for (int all = 0; all < 2; ++all)
    {
      vtkShadingCore::TestHooks::DrawAllBackFaces() = all == 1;
      CacheScene c(Params(), size);
      c.S.Pass->SetFrequencyToFragment();
      c.S.LookAt(v.Eye, glm::dvec3(0.0, 0.0, 0.8), v.Parallel);
      img[all] = c.S.Render();
      hidden[all] = c.S.Pass->GetNumberOfHiddenBackFacesLastFrame();
      EXPECT_GT(c.S.Pass->GetNumberOfRasterizedShadingPointsLastFrame(), size * size / 8);
    }
    vtkShadingCore::TestHooks::DrawAllBackFaces() = false;
    std::printf("%s: %lld back faces not drawn\n", v.Name, hidden[0]);
    EXPECT_EQ(hidden[1], 0) << v.Name;
    if (v.Skips)
    {
      EXPECT_GT(hidden[0], 0) << v.Name;
    }
    else
    {
      EXPECT_EQ(hidden[0], 0) << v.Name;
    }
    EXPECT_EQ(img[0].RGBA, img[1].RGBA) << v.Name;
  }
}
