// SPDX-License-Identifier: BSD-3-Clause
// An independent check of the ray service's shadows and ambient occlusion. The expected values
// come from code that shares nothing with vtkShadingRayService (no Embree, none of its float or
// sampling helpers): shadows from a brute-force segment test against every triangle in double
// precision (Moller-Trumbore), ambient occlusion from the analytic unoccluded fraction under a
// sphere.
#include "vtkShadingCoreTestMeshes.h"
#include "vtkShadingRayService.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace vtkShadingCore;
using glm::dvec3;
using vtkShadingCoreTest::Sphere;

namespace
{

// A square grid of 2 n^2 triangles in the plane z = 0, side `size`, centred on the origin.
ReferenceMesh Ground(int n, double size)
{
  return vtkShadingCoreTest::Grid(
    dvec3(-0.5 * size, -0.5 * size, 0.0), dvec3(size, 0.0, 0.0), dvec3(0.0, size, 0.0), n);
}

// The segment o + t d, t in (tmin, tmax), against triangle (a, b, c): 1 hit, 0 miss, -1 too close
// to an edge or an end of the segment to call (|barycentric| or |t| within `margin`).
int SegmentHits(const dvec3& o, const dvec3& d, double tmin, double tmax, const dvec3& a,
  const dvec3& b, const dvec3& c, double margin)
{
  const dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (std::fabs(det) < 1e-300)
  {
    return 0;
  }
  const dvec3 tv = o - a;
  const double u = glm::dot(tv, pv) / det;
  const dvec3 qv = glm::cross(tv, e1);
  const double v = glm::dot(d, qv) / det;
  const double t = glm::dot(e2, qv) / det;
  const double w = 1.0 - u - v;
  const double lo = std::min(u, std::min(v, w));
  const double tin = std::min(t - tmin, tmax - t);
  if (lo > margin && tin > margin * (tmax - tmin))
  {
    return 1;
  }
  if (lo < -margin || tin < -margin * (tmax - tmin))
  {
    return 0;
  }
  return -1;
}

// 1 when the segment from p towards the light is blocked by a triangle of the scene other than
// `self`, 0 when it is clear, -1 when a triangle is too close to call.
int BruteForceBlocked(const ReferenceScene& scene, const dvec3& p, const BlinnPhongLight& light,
  int32_t selfMesh, uint32_t selfTriangle)
{
  const dvec3 d = light.Positional ? light.Position - p : light.ToLight;
  const double tmax = light.Positional ? 1.0 : 1e6;
  int result = 0;
  for (size_t k = 0; k < scene.Meshes.size(); ++k)
  {
    const ReferenceMesh& m = scene.Meshes[k];
    for (size_t t = 0; t < m.Triangles.size(); ++t)
    {
      if (static_cast<int32_t>(k) == selfMesh && t == selfTriangle)
      {
        continue;
      }
      const glm::u32vec3 tri = m.Triangles[t];
      const int h =
        SegmentHits(p, d, 0.0, tmax, m.Points[tri.x], m.Points[tri.y], m.Points[tri.z], 1e-7);
      if (h == 1)
      {
        return 1;
      }
      result = h == -1 ? -1 : result;
    }
  }
  return result;
}

ReferenceScene BallOverGround()
{
  ReferenceScene scene;
  scene.Meshes.push_back(Ground(48, 8.0));
  scene.Meshes.push_back(Sphere(dvec3(0.3, -0.2, 1.2), 0.7, 48, 24));
  BlinnPhongLight point;
  point.Positional = true;
  point.Position = dvec3(1.0, 0.5, 4.0);
  BlinnPhongLight sun;
  sun.Positional = false;
  sun.ToLight = glm::normalize(dvec3(-0.6, 0.3, 1.0));
  scene.Lights = { point, sun };
  scene.Shadows = true;
  return scene;
}
}

TEST(ShadowsBruteForce, FaceShadowsMatchASegmentTestAgainstEveryTriangle)
{
  const ReferenceScene scene = BallOverGround();
  RayService rays;
  ASSERT_TRUE(rays.SetScene(scene));
  ASSERT_EQ(rays.GetVisibilityStride(), 2);
  const dvec3 eye(0.0, -6.0, 5.0);
  int compared = 0, undecided = 0, disagree = 0, shadowed[2] = { 0, 0 };
  for (int32_t global = 0; global < rays.GetNumberOfTriangles(); ++global)
  {
    const ShadePoint sp = rays.FaceShadePoint(global, eye);
    const int32_t first = rays.GetFirstTriangle(sp.Mesh);
    float vis[2];
    float* out = vis;
    RayCounts counts;
    rays.ComputeVisibility(&sp, &out, 1, counts);
    for (int li = 0; li < 2; ++li)
    {
      const BlinnPhongLight& light = scene.Lights[li];
      const dvec3 l = light.Positional ? glm::normalize(light.Position - sp.P) : light.ToLight;
      if (!(glm::dot(sp.N, l) > 1e-6))
      {
        continue; // faces away: the service casts no ray, the light adds nothing anyway
      }
      const int expected =
        BruteForceBlocked(scene, sp.P, light, sp.Mesh, static_cast<uint32_t>(global - first));
      if (expected < 0)
      {
        ++undecided;
        continue;
      }
      ++compared;
      shadowed[li] += expected;
      const int got = vis[li] < 0.5f ? 1 : 0;
      disagree += got != expected ? 1 : 0;
    }
  }
  std::printf("brute-force shadows: %d decided (%d / %d shadowed), %d undecided, %d disagree\n",
    compared, shadowed[0], shadowed[1], undecided, disagree);
  EXPECT_EQ(disagree, 0) << "of " << compared << " decided cases";
  EXPECT_LT(undecided, compared / 100) << "too many grazing cases for the check to mean much";
  // Both lights do cast shadows on the ground (the check can fail).
  EXPECT_GT(shadowed[0], 100);
  EXPECT_GT(shadowed[1], 100);
}

TEST(ShadowsBruteForce, AmbientOcclusionUnderASphereIsOneMinusRadiusOverHeightSquared)
{
  // The cosine-weighted unoccluded fraction directly under a sphere of radius R centred at
  // height h is 1 - (R / h)^2 (the sphere subtends a cone of half-angle asin(R / h)).
  for (const double h : { 1.5, 2.5, 4.0 })
  {
    const double R = 1.0;
    ReferenceScene scene;
    scene.Meshes.push_back(Ground(8, 400.0));
    scene.Meshes.push_back(Sphere(dvec3(0, 0, h), R, 256, 128));
    scene.Terms.Ambient = true;
    scene.AOSamples = 256;
    scene.AODistance = 1000.0;
    RayService rays;
    ASSERT_TRUE(rays.SetScene(scene));
    ASSERT_EQ(rays.GetVisibilityStride(), 1);
    double sum = 0.0;
    const int points = 64;
    for (int k = 0; k < points; ++k)
    {
      ShadePoint sp;
      sp.Mesh = 0;
      sp.P = dvec3(1e-3 * (k % 8), 1e-3 * (k / 8), 0.0);
      sp.Error = dvec3(1e-6);
      sp.Key = static_cast<uint64_t>(k);
      float ao = -1.0f;
      float* out = &ao;
      RayCounts counts;
      rays.ComputeVisibility(&sp, &out, 1, counts);
      EXPECT_EQ(counts.AO, 256);
      sum += ao;
    }
    // 16384 stratified samples; the inscribed polygon sphere is slightly smaller than R.
    std::printf("AO under a sphere, h = %.1f: %.4f (analytic %.4f)\n", h, sum / points,
      1.0 - (R / h) * (R / h));
    EXPECT_NEAR(sum / points, 1.0 - (R / h) * (R / h), 0.01) << "h = " << h;
  }
}

namespace
{
// `m` moved by `offset`, as an occluder of opacity `opacity`.
ReferenceMesh Placed(ReferenceMesh m, const dvec3& offset, double opacity)
{
  for (dvec3& p : m.Points)
  {
    p += offset;
  }
  m.Opacity = opacity;
  return m;
}

// The shadow value of a point light at (0, 0, 4) at ground points near the origin (under the
// occluders of `scene`, mesh 0 being the ground), averaged; each point's value must be the same.
double ShadowUnder(ReferenceScene scene, double shadowAttenuation = 1.0)
{
  BlinnPhongLight light;
  light.Positional = true;
  light.Position = dvec3(0.0, 0.0, 4.0);
  light.ShadowAttenuation = shadowAttenuation;
  scene.Lights = { light };
  scene.Shadows = true;
  RayService rays;
  EXPECT_TRUE(rays.SetScene(scene));
  EXPECT_EQ(rays.HasTransmission(), scene.Meshes.size() > 1 && scene.Meshes[1].Opacity < 1.0);
  double sum = 0.0, lo = 1.0, hi = 0.0;
  int n = 0;
  for (int32_t t = 0; t < rays.GetFirstTriangle(1); ++t)
  {
    const ShadePoint sp = rays.FaceShadePoint(t, dvec3(0.0, -3.0, 5.0));
    if (std::fabs(sp.P.x) > 0.2 || std::fabs(sp.P.y) > 0.2)
    {
      continue;
    }
    float v = -1.0f;
    float* out = &v;
    RayCounts counts;
    rays.ComputeVisibility(&sp, &out, 1, counts);
    sum += v;
    lo = std::min(lo, double(v));
    hi = std::max(hi, double(v));
    ++n;
  }
  EXPECT_GT(n, 4);
  EXPECT_LT(hi - lo, 1e-6) << "every point under the occluders sees the same";
  return n ? sum / n : -1.0;
}
}

// A shadow ray through translucent surfaces of opacities a1, a2, ... carries prod(1 - ai): one
// square passes 1 - a, a closed sphere (crossed twice) (1 - a)^2, two squares (1 - a1)(1 - a2);
// opacity 1 blocks; ShadowAttenuation s scales what is blocked: 1 - s (1 - T).
TEST(ShadowsBruteForce, TranslucentOccludersTransmit)
{
  const ReferenceMesh ground = Ground(40, 4.0);
  const ReferenceMesh square = Ground(2, 1.0);
  const ReferenceMesh ball = Sphere(dvec3(0.0), 0.5, 32, 16);
  auto scene = [&](std::vector<ReferenceMesh> occluders)
  {
    ReferenceScene s;
    s.Meshes.push_back(ground);
    s.Meshes.insert(s.Meshes.end(), occluders.begin(), occluders.end());
    return s;
  };
  struct Case
  {
    const char* What;
    ReferenceScene Scene;
    double Attenuation;
    double Expected;
  };
  const Case cases[] = {
    { "square a = 0.5", scene({ Placed(square, dvec3(0, 0, 1), 0.5) }), 1.0, 0.5 },
    { "square a = 0.2", scene({ Placed(square, dvec3(0, 0, 1), 0.2) }), 1.0, 0.8 },
    { "closed sphere a = 0.4", scene({ Placed(ball, dvec3(0, 0, 2), 0.4) }), 1.0, 0.36 },
    { "squares 0.3, 0.6",
      scene({ Placed(square, dvec3(0, 0, 1), 0.3), Placed(square, dvec3(0, 0, 2), 0.6) }), 1.0,
      0.28 },
    { "square a = 1", scene({ Placed(square, dvec3(0, 0, 1), 1.0) }), 1.0, 0.0 },
    { "square a = 0.5, s = 0.5", scene({ Placed(square, dvec3(0, 0, 1), 0.5) }), 0.5, 0.75 },
    { "square a = 0", scene({ Placed(square, dvec3(0, 0, 1), 0.0) }), 1.0, 1.0 },
  };
  for (const Case& c : cases)
  {
    const double v = ShadowUnder(c.Scene, c.Attenuation);
    std::printf("transmission, %s: %.4f (expected %.4f)\n", c.What, v, c.Expected);
    EXPECT_NEAR(v, c.Expected, 0.03 * std::max(c.Expected, 0.01)) << c.What;
  }
}

// Ambient occlusion under a translucent sphere: the rays that meet it cross it twice, so the
// unoccluded fraction is 1 - (R / h)^2 (1 - (1 - a)^2).
TEST(ShadowsBruteForce, AmbientOcclusionUnderATranslucentSphere)
{
  const double R = 1.0, h = 2.0, a = 0.5;
  ReferenceScene scene;
  scene.Meshes.push_back(Ground(8, 400.0));
  scene.Meshes.push_back(Placed(Sphere(dvec3(0, 0, h), R, 256, 128), dvec3(0.0), a));
  scene.Terms.Ambient = true;
  scene.AOSamples = 256;
  scene.AODistance = 1000.0;
  RayService rays;
  ASSERT_TRUE(rays.SetScene(scene));
  double sum = 0.0;
  const int points = 32;
  for (int k = 0; k < points; ++k)
  {
    ShadePoint sp;
    sp.P = dvec3(1e-3 * (k % 8), 1e-3 * (k / 8), 0.0);
    sp.Error = dvec3(1e-6);
    sp.Key = static_cast<uint64_t>(k);
    float ao = -1.0f;
    float* out = &ao;
    RayCounts counts;
    rays.ComputeVisibility(&sp, &out, 1, counts);
    sum += ao;
  }
  const double expected = 1.0 - (R / h) * (R / h) * (1.0 - (1.0 - a) * (1.0 - a));
  std::printf(
    "AO under a translucent sphere (a = %.1f): %.4f (analytic %.4f)\n", a, sum / points, expected);
  EXPECT_NEAR(sum / points, expected, 0.03 * expected);
}
