// SPDX-License-Identifier: BSD-3-Clause
// Shadow culling (vtkShadingShadowCulling.h) changes no value: a ray service that culls and one
// that casts every ray give bitwise the same visibility at Face centroids and at random points
// of every triangle (corners and edges included), over scenes chosen to be hard for it:
// coplanar grids, a closed room lit from inside, a concave fold, slivers, a triangle soup,
// huge coordinates, a light on a surface and a directional light. It must also cull (the
// check can fail both ways), keep its work across lighting changes that cannot matter, and
// refuse what it cannot decide.
#include "vtkShadingCoreTestMeshes.h"
#include "vtkShadingRayService.h"
#include "vtkShadingShadowCulling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace vtkShadingCore;
using glm::dvec3;
using vtkShadingCoreTest::Grid;
using vtkShadingCoreTest::Sphere;

namespace
{

BlinnPhongLight Point(const dvec3& p)
{
  BlinnPhongLight l;
  l.Positional = true;
  l.Position = p;
  return l;
}

BlinnPhongLight Sun(const dvec3& toLight)
{
  BlinnPhongLight l;
  l.Positional = false;
  l.ToLight = glm::normalize(toLight);
  return l;
}

struct Case
{
  std::string Name;
  ReferenceScene Scene;
  double MinCulledFraction; // of the shadow rays the uncut service casts
  bool Umbra = false;       // whether an opaque closed mesh proves some rays blocked
};

ReferenceScene Shadowed(std::vector<ReferenceMesh> meshes, std::vector<BlinnPhongLight> lights)
{
  ReferenceScene s;
  s.Meshes = std::move(meshes);
  s.Lights = std::move(lights);
  s.Shadows = true;
  return s;
}

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  const dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  cases.push_back({ "ball over ground",
    Shadowed(
      { Grid(dvec3(-4, -4, 0), 8.0 * x, 8.0 * y, 24), Sphere(dvec3(0.3, -0.2, 1.2), 0.7, 32, 16) },
      { Point(dvec3(1.0, 0.5, 4.0)), Sun(dvec3(-0.6, 0.3, 1.0)) }),
    0.5, true });
  // A closed box seen from inside, lit from inside: every wall sees the others.
  std::vector<ReferenceMesh> room;
  room.push_back(Grid(dvec3(-1, -1, -1), 2.0 * x, 2.0 * y, 6));
  room.push_back(Grid(dvec3(-1, -1, 1), 2.0 * y, 2.0 * x, 6));
  room.push_back(Grid(dvec3(-1, -1, -1), 2.0 * z, 2.0 * x, 6));
  room.push_back(Grid(dvec3(-1, 1, -1), 2.0 * x, 2.0 * z, 6));
  room.push_back(Grid(dvec3(-1, -1, -1), 2.0 * y, 2.0 * z, 6));
  room.push_back(Grid(dvec3(1, -1, -1), 2.0 * z, 2.0 * y, 6));
  room.push_back(Sphere(dvec3(0.2, 0.1, -0.5), 0.3, 16, 8));
  cases.push_back({ "room", Shadowed(room, { Point(dvec3(0.3, -0.4, 0.6)) }), 0.2, true });
  // A concave fold (a V-shaped valley) under a low light: one slope shadows the other.
  cases.push_back({ "fold",
    Shadowed({ Grid(dvec3(0, 0, 0), dvec3(-2, 0, 1), 3.0 * y, 8),
               Grid(dvec3(0, 0, 0), dvec3(2, 0, 1), 3.0 * y, 8) },
      { Point(dvec3(-4.0, 1.5, 1.2)) }),
    0.3 });
  // Slivers: a fan of needle triangles over a ground, and a ground with coplanar neighbours.
  ReferenceMesh fan;
  for (int i = 0; i <= 40; ++i)
  {
    const double a = 1e-2 * i; // 100:1 needles
    fan.Points.push_back(dvec3(std::cos(a), std::sin(a), 0.5));
    fan.Normals.push_back(z);
  }
  fan.Points.push_back(dvec3(0, 0, 0.5));
  fan.Normals.push_back(z);
  for (unsigned i = 0; i < 40; ++i)
  {
    fan.Triangles.push_back({ 41, i, i + 1 });
  }
  cases.push_back({ "slivers",
    Shadowed(
      { fan, Grid(dvec3(-2, -2, 0), 4.0 * x, 4.0 * y, 16) }, { Point(dvec3(0.4, 0.1, 3.0)) }),
    0.3 });
  // A soup of random triangles in a cube.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ReferenceMesh soup;
  for (unsigned t = 0; t < 300; ++t)
  {
    const dvec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k)
    {
      soup.Points.push_back(c + 0.15 * dvec3(u(rng), u(rng), u(rng)));
      soup.Normals.push_back(dvec3(0.0));
    }
    soup.Triangles.push_back({ 3 * t, 3 * t + 1, 3 * t + 2 });
  }
  cases.push_back(
    { "soup", Shadowed({ soup }, { Point(dvec3(0.2, 0.3, 2.5)), Sun(dvec3(1, -1, 0.5)) }), 0.05 });
  // Far from the origin: the ball over ground moved by 1e5.
  ReferenceScene far = cases[0].Scene;
  const dvec3 offset(1e5, -5e4, 2.5e4);
  for (ReferenceMesh& m : far.Meshes)
  {
    for (dvec3& p : m.Points)
    {
      p += offset;
    }
  }
  far.Lights[0].Position += offset;
  cases.push_back({ "far from the origin", far, 0.5, true });
  // A light on the ground's plane, and one just above it.
  cases.push_back({ "light on the surface",
    Shadowed({ Grid(dvec3(-2, -2, 0), 4.0 * x, 4.0 * y, 8), Sphere(dvec3(0, 0, 0.5), 0.3, 12, 6) },
      { Point(dvec3(1.0, 0.5, 0.0)), Point(dvec3(-1.0, 0.5, 1e-4)) }),
    0.0, true });
  // Umbrae (vtkShadingShadowUmbra.cxx): what proves a ray blocked, and what must not.
  ReferenceScene translucent = cases[0].Scene;
  translucent.Meshes[1].Opacity = 0.5; // transmits: no umbra
  cases.push_back({ "translucent ball", translucent, 0.5 });
  const ReferenceMesh ground = Grid(dvec3(-3, -3, 0), 6.0 * x, 6.0 * y, 12);
  cases.push_back({ "torus (its centre outside)",
    Shadowed({ ground, vtkShadingCoreTest::Torus(dvec3(0, 0, 1), 0.8, 0.3, 32, 12) },
      { Point(dvec3(0.5, 0.3, 4.0)) }),
    0.3 });
  cases.push_back({ "box over ground",
    Shadowed({ ground, vtkShadingCoreTest::Box(dvec3(-0.5, -0.4, 0.6), dvec3(0.6, 0.5, 1.4)) },
      { Point(dvec3(0.5, 0.3, 4.0)), Sun(dvec3(0.4, -0.2, 1.0)) }),
    0.3, true });
  ReferenceMesh inverted = Sphere(dvec3(0.1, 0.2, 0.0), 0.8, 24, 12); // through the ground
  for (glm::u32vec3& t : inverted.Triangles)
  {
    std::swap(t.y, t.z);
  }
  cases.push_back({ "inverted ball through the ground",
    Shadowed({ ground, inverted }, { Point(dvec3(0.5, 0.3, 4.0)) }), 0.3, true });
  cases.push_back({ "light inside a ball",
    Shadowed({ ground, Sphere(dvec3(0, 0, 1.5), 0.6, 24, 12) },
      { Point(dvec3(0.1, 0.0, 1.6)), Point(dvec3(1.5, 0.5, 3.0)) }),
    0.0, true });
  return cases;
}

// Every shadow value of the scene at Face centroids and at random points of every triangle (its
// corners, edge midpoints and points 1e-7 inside an edge included), from `rays`.
std::vector<float> Values(const RayService& rays, RayCounts& counts)
{
  std::vector<ShadePoint> points;
  const ReferenceScene& sc = rays.GetScene();
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const ReferenceMesh& m : sc.Meshes)
  {
    for (const dvec3& p : m.Points)
    {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  const dvec3 eyes[2] = { 0.5 * (lo + hi) + dvec3(0.3, -3.0, 2.0) * glm::length(hi - lo),
    0.5 * (lo + hi) + dvec3(-0.2, 0.4, -2.0) * glm::length(hi - lo) };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int32_t g = 0; g < rays.GetNumberOfTriangles(); ++g)
  {
    int32_t mesh = 0;
    while (rays.GetEndTriangle(mesh) <= g)
    {
      ++mesh;
    }
    for (const dvec3& eye : eyes)
    {
      points.push_back(rays.FaceShadePoint(g, eye));
      std::vector<std::array<double, 3>> bs = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
        { 0.5, 0.5, 0 }, { 0, 0.5, 0.5 }, { 1e-7, 0.5, 0.5 - 1e-7 } };
      for (int k = 0; k < 4; ++k)
      {
        double a = u(rng), b = u(rng);
        if (a + b > 1.0)
        {
          a = 1.0 - a;
          b = 1.0 - b;
        }
        bs.push_back({ 1.0 - a - b, a, b });
      }
      for (const auto& b : bs)
      {
        PrimaryHit hit;
        hit.Mesh = mesh;
        hit.Triangle = static_cast<uint32_t>(g - rays.GetFirstTriangle(mesh));
        hit.B[0] = b[0];
        hit.B[1] = b[1];
        hit.B[2] = b[2];
        points.push_back(rays.FragmentShadePoint(hit, eye, points.size()));
      }
    }
  }
  const int stride = rays.GetVisibilityStride();
  std::vector<float> values(points.size() * stride);
  std::vector<float*> out(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    out[i] = values.data() + i * stride;
  }
  rays.ComputeVisibility(points.data(), out.data(), points.size(), counts);
  return values;
}
}

TEST(ShadowCulling, CulledValuesEqualTracedValues)
{
  for (const Case& c : Cases())
  {
    RayService traced, culled;
    ASSERT_TRUE(traced.SetScene(c.Scene));
    ASSERT_TRUE(culled.SetScene(c.Scene));
    culled.CullAllShadows();
    RayCounts tc, cc;
    const std::vector<float> a = Values(traced, tc), b = Values(culled, cc);
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0, shadowed = 0;
    for (size_t i = 0; i < a.size(); ++i)
    {
      differ += a[i] != b[i] ? 1 : 0;
      shadowed += a[i] < 1.0f ? 1 : 0;
    }
    const double fraction = tc.Shadow > 0 ? double(cc.Culled) / tc.Shadow : 0.0;
    std::printf("%-32s %zu values, %zu shadowed, %lld rays traced, %lld with culling, %lld "
                "culled (%.1f %%; %lld proved blocked), %zu differ\n",
      c.Name.c_str(), a.size(), shadowed, tc.Shadow, cc.Shadow, cc.Culled, 100.0 * fraction,
      cc.Umbra, differ);
    EXPECT_EQ(differ, 0u) << c.Name;
    EXPECT_EQ(cc.Umbra > 0, c.Umbra) << c.Name << ": rays proved blocked";
    EXPECT_LE(cc.Umbra, cc.Culled) << c.Name;
    EXPECT_EQ(tc.Culled, 0) << c.Name;
    EXPECT_EQ(cc.Shadow + cc.Culled, tc.Shadow) << c.Name << ": every ray is cast or culled";
    EXPECT_GE(fraction, c.MinCulledFraction) << c.Name;
    EXPECT_GT(shadowed, 0u) << c.Name << ": the scene must have shadows to lose";
  }
}

// DecidedShadows (the Fragment shortcut where culling decides every light) writes and counts
// bitwise what ComputeVisibility does on the same point, and declines where a ray is needed.
TEST(ShadowCulling, DecidedShadowsEqualComputedOnes)
{
  long long decided = 0, declined = 0;
  for (const Case& c : Cases())
  {
    RayService rays;
    ASSERT_TRUE(rays.SetScene(c.Scene));
    rays.CullAllShadows();
    const int stride = rays.GetVisibilityStride();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const dvec3 eye(0.4, -9.0, 6.0);
    for (int32_t g = 0; g < rays.GetNumberOfTriangles(); ++g)
    {
      int32_t mesh = 0;
      while (rays.GetEndTriangle(mesh) <= g)
      {
        ++mesh;
      }
      for (int k = 0; k < 8; ++k)
      {
        double a = u(rng), b = u(rng);
        if (a + b > 1.0)
        {
          a = 1.0 - a;
          b = 1.0 - b;
        }
        PrimaryHit hit;
        hit.Mesh = mesh;
        hit.Triangle = static_cast<uint32_t>(g - rays.GetFirstTriangle(mesh));
        hit.B[0] = 1.0 - a - b;
        hit.B[1] = a;
        hit.B[2] = b;
        std::vector<float> quick(stride, -1.0f), full(stride, -1.0f);
        RayCounts qc, fc;
        if (!rays.DecidedShadows(hit, eye, quick.data(), qc))
        {
          ++declined;
          EXPECT_EQ(quick, std::vector<float>(stride, -1.0f)) << c.Name << ": nothing written";
          continue;
        }
        ++decided;
        const ShadePoint sp = rays.FragmentShadePoint(hit, eye, 0);
        float* out = full.data();
        rays.ComputeVisibility(&sp, &out, 1, fc);
        EXPECT_EQ(quick, full) << c.Name << ", triangle " << g;
        EXPECT_EQ(fc.Shadow, 0) << c.Name << ": decided, yet ComputeVisibility casts";
        EXPECT_EQ(qc.Culled, fc.Culled) << c.Name;
        EXPECT_EQ(qc.Umbra, fc.Umbra) << c.Name;
        EXPECT_EQ(qc.Skipped, fc.Skipped) << c.Name;
      }
    }
  }
  std::printf("DecidedShadows: %lld points decided, %lld declined\n", decided, declined);
  EXPECT_GT(decided, 1000);
  EXPECT_GT(declined, 1000);
}

TEST(ShadowCulling, KeptUntilTheGeometryOrTheLightsMove)
{
  ReferenceScene scene = Cases()[0].Scene;
  RayService rays;
  ASSERT_TRUE(rays.SetScene(scene));
  EXPECT_TRUE(rays.IsShadowCullingStale());
  EXPECT_EQ(rays.GetShadowFreeCells(), nullptr);
  rays.CullAllShadows();
  EXPECT_EQ(rays.GetNumberOfShadowCullings(), 1);
  EXPECT_FALSE(rays.IsShadowCullingStale());
  // The sphere's top faces both lights with nothing above it: some triangles are shadow-free,
  // and the ground under the sphere is not.
  const uint32_t* cells = rays.GetShadowFreeCells();
  ASSERT_NE(cells, nullptr);
  int32_t shadowFree = 0;
  for (int32_t t = 0; t < rays.GetNumberOfTriangles(); ++t)
  {
    EXPECT_EQ(rays.IsShadowFree(t), cells[t] == ShadowCulling::AllCells);
    shadowFree += rays.IsShadowFree(t) ? 1 : 0;
  }
  EXPECT_GT(shadowFree, rays.GetNumberOfTriangles() / 4);
  EXPECT_LT(shadowFree, rays.GetNumberOfTriangles());
  EXPECT_GT(rays.GetShadowCullingMemory(), 0u);
  // Intensities, colours, ambient and AO cannot change what blocks a shadow ray.
  scene.Lights[0].DiffuseI = dvec3(3.0);
  scene.Ambient = dvec3(0.2);
  scene.AOSamples = 4;
  rays.SetLighting(scene);
  EXPECT_FALSE(rays.IsShadowCullingStale());
  rays.CullAllShadows();
  EXPECT_EQ(rays.GetNumberOfShadowCullings(), 1);
  // A light that moves, or stops casting shadows: classified again.
  scene.Lights[0].Position.x += 0.5;
  rays.SetLighting(scene);
  EXPECT_TRUE(rays.IsShadowCullingStale());
  rays.CullAllShadows();
  EXPECT_EQ(rays.GetNumberOfShadowCullings(), 2);
  scene.Lights[1].ShadowAttenuation = 0.0;
  rays.SetLighting(scene);
  EXPECT_TRUE(rays.IsShadowCullingStale());
  rays.CullAllShadows();
  EXPECT_EQ(rays.GetNumberOfShadowCullings(), 3);
  // New geometry, and release.
  ASSERT_TRUE(rays.SetScene(scene));
  EXPECT_TRUE(rays.IsShadowCullingStale());
  EXPECT_FALSE(rays.IsShadowFree(0));
  rays.CullAllShadows();
  EXPECT_EQ(rays.GetNumberOfShadowCullings(), 4);
  rays.ReleaseShadowCulling();
  EXPECT_TRUE(rays.IsShadowCullingStale());
  EXPECT_EQ(rays.GetShadowCullingMemory(), 0u);
  // Without shadows there is nothing to classify.
  scene.Shadows = false;
  rays.SetLighting(scene);
  EXPECT_FALSE(rays.IsShadowCullingStale());
  rays.CullAllShadows();
  EXPECT_EQ(rays.GetNumberOfShadowCullings(), 4);
}

TEST(ShadowCulling, RefusesWhatItCannotDecide)
{
  const double nan = std::nan("");
  // 0: a unit triangle at z = 0; 1: degenerate (collinear); 2: a NaN corner; 3: far off, small.
  const std::vector<dvec3> corners = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 3, 0, 1 },
    { 4, 1, 1 }, { 5, 2, 1 }, { nan, 0, 0 }, { 1, 0, 3 }, { 0, 1, 3 }, { 5, 5, 5 }, { 5.1, 5, 5 },
    { 5, 5.1, 5 } };
  ShadowCulling c;
  c.Build(corners);
  ASSERT_EQ(c.GetNumberOfTriangles(), 4);
  // Above the unit triangle: the NaN triangle (which Embree never hits) blocks nothing.
  EXPECT_TRUE(c.Unblocked(0, dvec3(0.2, 0.2, 4.0), true, 0.0));
  EXPECT_TRUE(c.Unblocked(0, dvec3(0.0, 0.0, 1.0), false, 20.0));
  EXPECT_TRUE(c.Unblocked(0, dvec3(0.2, 0.2, -4.0), true, 0.0)); // from below: nothing there
  // The light in the triangle's plane, or grazing it; a light through the far triangle.
  EXPECT_FALSE(c.Unblocked(0, dvec3(3.0, 0.5, 0.0), true, 0.0));
  EXPECT_FALSE(c.Unblocked(0, dvec3(1.0, 0.0, 0.0), false, 20.0));
  EXPECT_FALSE(c.Unblocked(0, dvec3(10.0, 10.0, 10.0), true, 0.0));
  EXPECT_FALSE(c.Unblocked(0, glm::normalize(dvec3(1.0, 1.0, 1.0)), false, 20.0));
  // A degenerate or non-finite triangle, an id out of range, a non-finite light.
  EXPECT_FALSE(c.Unblocked(1, dvec3(0.0, 0.0, 5.0), true, 0.0));
  EXPECT_FALSE(c.Unblocked(2, dvec3(0.0, 0.0, 5.0), true, 0.0));
  EXPECT_FALSE(c.Unblocked(-1, dvec3(0.0, 0.0, 5.0), true, 0.0));
  EXPECT_FALSE(c.Unblocked(4, dvec3(0.0, 0.0, 5.0), true, 0.0));
  EXPECT_FALSE(c.Unblocked(0, dvec3(nan, 0.0, 5.0), true, 0.0));
  // An empty scene culls nothing.
  ShadowCulling empty;
  empty.Build({});
  EXPECT_FALSE(empty.Unblocked(0, dvec3(0.0, 0.0, 5.0), true, 0.0));
}

TEST(ShadowCulling, CellsTileTheTriangle)
{
  // Every point lies in the sub-triangle of its cell; 16 cells are used.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  uint32_t used = 0;
  for (int n = 0; n < 20000; ++n)
  {
    double a = u(rng), b = u(rng);
    if (n < 9)
    {
      a = 0.25 * (n % 3 + 1); // on cell boundaries
      b = 0.25 * (n / 3);
    }
    if (a + b > 1.0)
    {
      a = 1.0 - a;
      b = 1.0 - b;
    }
    const double bary[3] = { 1.0 - a - b, a, b };
    const int cell = ShadowCulling::Cell(bary);
    ASSERT_GE(cell, 0);
    ASSERT_LT(cell, 32);
    used |= 1u << cell;
    const int upper = cell / 16, i = (cell % 16) / 4, j = cell % 4;
    // The cell's corners in (a, b), and the point's barycentrics in it.
    const double x = 4.0 * a - i, y = 4.0 * b - j;
    const double eps = 1e-12;
    if (upper)
    {
      EXPECT_LE(x, 1.0 + eps);
      EXPECT_LE(y, 1.0 + eps);
      EXPECT_GE(x + y, 1.0 - eps);
    }
    else
    {
      EXPECT_GE(x, -eps);
      EXPECT_GE(y, -eps);
      EXPECT_LE(x + y, 1.0 + eps);
    }
  }
  EXPECT_EQ(__builtin_popcount(used), 16);
  // Just outside the triangle (rounding): the nearest cell.
  const double outside[3] = { 1.0 + 1e-12, -1e-12, 0.0 };
  EXPECT_EQ(ShadowCulling::Cell(outside), 0);
}

TEST(ShadowCulling, CellsOfALargeTrianglePartlyInShadow)
{
  // A large ground triangle, and a small square hovering over one corner of it: the cells far
  // from the square's shadow are free, those under it are not, and no shadowed point is in a
  // free cell.
  std::vector<dvec3> corners = { { 0, 0, 0 }, { 8, 0, 0 }, { 0, 8, 0 } };
  for (const dvec3& p : { dvec3(0.5, 0.5, 1.0), dvec3(1.5, 0.5, 1.0), dvec3(1.5, 1.5, 1.0),
         dvec3(0.5, 0.5, 1.0), dvec3(1.5, 1.5, 1.0), dvec3(0.5, 1.5, 1.0) })
  {
    corners.push_back(p);
  }
  ShadowCulling c;
  c.Build(corners);
  const dvec3 light(1.0, 1.0, 6.0);
  const uint32_t mask = c.Classify(0, light, true, 0.0);
  EXPECT_NE(mask, ShadowCulling::AllCells);
  EXPECT_NE(mask, 0u);
  EXPECT_TRUE(ShadowCulling::Covers(
    mask, ShadowCulling::Cell(std::array<double, 3>{ 0.1, 0.45, 0.45 }.data())));
  EXPECT_FALSE(ShadowCulling::Covers(
    mask, ShadowCulling::Cell(std::array<double, 3>{ 0.85, 0.075, 0.075 }.data())));
  EXPECT_FALSE(c.Unblocked(0, light, true, 0.0));
  // The square itself sees the light unblocked.
  EXPECT_EQ(c.Classify(1, light, true, 0.0), ShadowCulling::AllCells);
}

namespace
{
// A U (unit squares: a bar of three, an arm of one on each end) extruded over z in [0, 1],
// closed, its triangles outward.
ReferenceMesh UPrism()
{
  const double xy[12][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }, { 3, 1 }, { 3, 2 }, { 2, 2 },
    { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 }, { 0, 1 } }; // counter-clockwise
  const unsigned quads[5][4] = { { 0, 1, 8, 11 }, { 1, 2, 7, 8 }, { 2, 3, 4, 7 }, { 11, 8, 9, 10 },
    { 7, 4, 5, 6 } };
  ReferenceMesh m;
  for (int z = 0; z < 2; ++z)
  {
    for (const auto& p : xy)
    {
      m.Points.push_back(dvec3(p[0], p[1], z));
      m.Normals.push_back(dvec3(0.0));
    }
  }
  for (const auto& q : quads)
  {
    m.Triangles.push_back({ q[0], q[2], q[1] }); // bottom (z = 0), facing -z
    m.Triangles.push_back({ q[0], q[3], q[2] });
    m.Triangles.push_back({ 12 + q[0], 12 + q[1], 12 + q[2] }); // top, facing +z
    m.Triangles.push_back({ 12 + q[0], 12 + q[2], 12 + q[3] });
  }
  for (unsigned i = 0; i < 12; ++i)
  {
    const unsigned j = (i + 1) % 12; // the wall under edge i -> j, facing outwards
    m.Triangles.push_back({ i, j, 12 + j });
    m.Triangles.push_back({ i, 12 + j, 12 + i });
  }
  return m;
}
}

// The ball an umbra is proved with: only inside a closed mesh (coincident corners merged),
// never for an open, non-manifold or non-finite one, or one whose centre lies outside it.
TEST(ShadowCulling, InnerBallOnlyInsideClosedMeshes)
{
  auto ball = [](const ReferenceMesh& m, ShadowCulling::Ball& b)
  { return ShadowCulling::InnerBall(m.Points, m.Triangles, b); };
  ShadowCulling::Ball b;
  const ReferenceMesh sphere = Sphere(dvec3(0.0, 0.0, 1.5), 0.6, 24, 12);
  ASSERT_TRUE(ball(sphere, b));
  EXPECT_LT(glm::length(b.C - dvec3(0.0, 0.0, 1.5)), 1e-9);
  // Inside every triangle's plane (the sphere is convex): the ball touches none.
  EXPECT_GT(b.R, 0.9 * 0.6);
  for (const glm::u32vec3& t : sphere.Triangles)
  {
    const dvec3 a = sphere.Points[t.x];
    const dvec3 n = glm::normalize(glm::cross(sphere.Points[t.y] - a, sphere.Points[t.z] - a));
    EXPECT_GE(std::fabs(glm::dot(n, b.C - a)), b.R * (1.0 - 1e-12));
  }
  EXPECT_EQ(b.Outward, 1); // star-shaped, outward triangles
  const ReferenceMesh box = vtkShadingCoreTest::Box(dvec3(-0.5, -0.4, 0.6), dvec3(0.6, 0.5, 1.4));
  ASSERT_TRUE(ball(box, b));
  EXPECT_LE(b.R, 0.4 + 1e-12); // half the smallest side
  EXPECT_GT(b.R, 0.3);
  EXPECT_EQ(b.Outward, 1);
  // Orientation: all inward is -1; one triangle turned, or a dent past the centre, is 0 (the
  // ball is still found: it needs neither).
  ReferenceMesh inverted = sphere;
  for (glm::u32vec3& t : inverted.Triangles)
  {
    std::swap(t.y, t.z);
  }
  ASSERT_TRUE(ball(inverted, b));
  EXPECT_EQ(b.Outward, -1);
  ReferenceMesh turned = sphere;
  std::swap(turned.Triangles[40].y, turned.Triangles[40].z);
  ASSERT_TRUE(ball(turned, b));
  EXPECT_EQ(b.Outward, 0);
  // A U-shaped prism (closed, outward, its centre inside the bar): the arms' inner walls face
  // the centre, so it is not star-shaped around it.
  ASSERT_TRUE(ball(UPrism(), b));
  EXPECT_EQ(b.Outward, 0);
  // A seam split as a normals filter splits it (the same corner twice) is still closed.
  ReferenceMesh split = sphere;
  const unsigned first = static_cast<unsigned>(split.Points.size());
  for (int j = 0; j <= 12; ++j)
  {
    split.Points.push_back(split.Points[24 * j]);
    split.Normals.push_back(split.Normals[24 * j]);
  }
  for (glm::u32vec3& t : split.Triangles)
  {
    for (unsigned* v : { &t.x, &t.y, &t.z })
    {
      // The triangles of the last slice use the copies of meridian 0.
      const bool lastSlice = (t.x % 24 == 23 || t.y % 24 == 23 || t.z % 24 == 23);
      if (lastSlice && *v % 24 == 0 && *v < first)
      {
        *v = first + *v / 24;
      }
    }
  }
  int copies = 0;
  for (const glm::u32vec3& t : split.Triangles)
  {
    copies += (t.x >= first) + (t.y >= first) + (t.z >= first);
  }
  ASSERT_GT(copies, 0);
  EXPECT_TRUE(ball(split, b));
  // Not closed: a triangle missing, or one edge on three triangles.
  ReferenceMesh open = sphere;
  open.Triangles.pop_back();
  EXPECT_FALSE(ball(open, b));
  ReferenceMesh fin = sphere;
  fin.Points.push_back(dvec3(0.0, 0.0, 3.0));
  fin.Triangles.push_back(
    { fin.Triangles[0].x, fin.Triangles[0].y, static_cast<unsigned>(fin.Points.size() - 1) });
  fin.Triangles.push_back(
    { fin.Triangles[0].y, fin.Triangles[0].x, static_cast<unsigned>(fin.Points.size() - 1) });
  EXPECT_FALSE(ball(fin, b));
  // Closed, but the centre is in the hole.
  EXPECT_FALSE(ball(vtkShadingCoreTest::Torus(dvec3(0, 0, 1), 0.8, 0.3, 32, 12), b));
  // A corner Embree does not hold (non-finite), an out-of-range index, a collapsed edge.
  ReferenceMesh nan = sphere;
  nan.Points[5].x = std::nan("");
  EXPECT_FALSE(ball(nan, b));
  ReferenceMesh range = sphere;
  range.Triangles[3].y = 100000u;
  EXPECT_FALSE(ball(range, b));
  ReferenceMesh collapsed = sphere;
  collapsed.Triangles[7].y = collapsed.Triangles[7].x;
  EXPECT_FALSE(ball(collapsed, b));
  EXPECT_FALSE(ball(ReferenceMesh(), b));
}
