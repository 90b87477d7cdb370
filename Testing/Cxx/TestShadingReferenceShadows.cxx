// SPDX-License-Identifier: BSD-3-Clause
// Shadows, ambient occlusion and falloff in the CPU reference renderer.
#include "vtkBlinnPhongCore.h"
#include "vtkShadingFloat.h"
#include "vtkShadingReference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace vtkShadingCore;
using glm::dvec3;

namespace
{
// A rectangle through `o` spanned by u and v (two triangles), normal u x v.
ReferenceMesh Quad(const dvec3& o, const dvec3& u, const dvec3& v)
{
  ReferenceMesh m;
  m.Points = { o - u - v, o + u - v, o + u + v, o - u + v };
  const dvec3 n = glm::normalize(glm::cross(u, v));
  m.Normals.assign(4, n);
  m.Triangles = { { 0u, 1u, 2u }, { 0u, 2u, 3u } };
  m.Material.Ambient = dvec3(0.2);
  m.Material.Diffuse = dvec3(0.7);
  m.Material.Specular = dvec3(0.0);
  return m;
}

// An axis-aligned box [lo, hi] (12 triangles, outward normals).
ReferenceMesh Box(const dvec3& lo, const dvec3& hi)
{
  ReferenceMesh m;
  for (int k = 0; k < 8; ++k)
  {
    m.Points.push_back({ (k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z });
  }
  const dvec3 c = 0.5 * (lo + hi);
  for (const dvec3& p : m.Points)
  {
    m.Normals.push_back(glm::normalize(p - c));
  }
  const unsigned f[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : f)
  {
    m.Triangles.push_back({ q[0], q[1], q[2] });
    m.Triangles.push_back({ q[0], q[2], q[3] });
  }
  m.Material = Quad(dvec3(0.0), dvec3(1, 0, 0), dvec3(0, 1, 0)).Material;
  return m;
}

BlinnPhongLight PointLight(const dvec3& p, double i)
{
  BlinnPhongLight l;
  l.Positional = true;
  l.Position = p;
  l.DiffuseI = l.SpecularI = dvec3(i);
  return l;
}

ReferenceCamera Camera(const dvec3& pos, const dvec3& focal, const dvec3& up = dvec3(0, 1, 0))
{
  ReferenceCamera c;
  c.Position = pos;
  c.FocalPoint = focal;
  c.ViewUp = up;
  c.ViewAngle = 40.0;
  return c;
}

const ShadingFrequency kAll[] = { ShadingFrequency::Face, ShadingFrequency::Vertex,
  ShadingFrequency::Fragment };
}

TEST(ReferenceShadows, NothingIsTracedUnlessTheSceneAsks)
{
  ReferenceScene scene;
  scene.Meshes = { Quad(dvec3(0.0), dvec3(2, 0, 0), dvec3(0, 2, 0)),
    Box(dvec3(-0.5, -0.5, 0.0), dvec3(0.5, 0.5, 1.0)) };
  scene.Lights = { PointLight({ 1, 1, 3 }, 10.0) };
  scene.Ambient = dvec3(1.0);
  ReferenceRenderer r;
  r.SetScene(scene);
  for (ShadingFrequency f : kAll)
  {
    const ReferenceImage img = r.Render(Camera({ 0, -4, 4 }, dvec3(0.0)), 64, 64, f);
    EXPECT_EQ(img.ShadowRays, 0);
    EXPECT_EQ(img.AORays, 0);
    EXPECT_GT(img.Rays, 0);
  }
  // Shadows on: rays only towards lights that light the point (n.l > 0).
  scene.Shadows = true;
  r.SetScene(scene);
  const ReferenceImage img =
    r.Render(Camera({ 0, -4, 4 }, dvec3(0.0)), 64, 64, ShadingFrequency::Face);
  EXPECT_GT(img.ShadowRays, 0);
  EXPECT_LE(img.ShadowRays, 14); // at most one per triangle and light, once per frame
  EXPECT_EQ(img.AORays, 0);
}

TEST(ReferenceShadows, AnOccluderCastsAShadowAndContactShadowsExist)
{
  ReferenceScene scene;
  scene.Meshes = { Quad(dvec3(0.0), dvec3(4, 0, 0), dvec3(0, 4, 0)),
    Box(dvec3(-0.5, -0.5, 0.0), dvec3(0.5, 0.5, 1.0)) };
  // A low light from +x: the box's shadow falls towards -x, touching its base.
  scene.Lights = { PointLight({ 6, 0, 1.5 }, 40.0) };
  scene.Ambient = dvec3(1.0);
  scene.Shadows = true;
  ReferenceRenderer r;
  r.SetScene(scene);
  ShadePoint sp;
  sp.Mesh = 0;
  sp.N = sp.Ng = dvec3(0, 0, 1);
  const dvec3 eye(0, -6, 6);
  ReferenceImage img;
  // Right behind the box (contact), farther in its shadow, and in the open.
  sp.P = dvec3(-0.51, 0.0, 0.0);
  const double contact = r.Shade(sp, eye, img).x;
  sp.P = dvec3(-1.2, 0.2, 0.0);
  const double shadow = r.Shade(sp, eye, img).x;
  sp.P = dvec3(0.0, 2.0, 0.0);
  const double open = r.Shade(sp, eye, img).x;
  EXPECT_NEAR(contact, 0.2, 1e-12); // ambient only
  EXPECT_NEAR(shadow, 0.2, 1e-12);
  EXPECT_GT(open, 0.3);
  EXPECT_EQ(img.ShadowRays, 3);
}

TEST(ReferenceShadows, NoAcneAndNoLeaksFarFromTheOrigin)
{
  for (double offset : { 0.0, 1e3, 1e5, 1e6 })
  {
    const dvec3 o(offset, -0.5 * offset, 0.25 * offset);
    // A tilted plane (about 30 degrees) and a grazing light 1 degree above it.
    const dvec3 u = glm::normalize(dvec3(1.0, 0.0, 0.577)) * 3.0, v(0.0, 3.0, 0.0);
    const dvec3 n = glm::normalize(glm::cross(u, v));
    const dvec3 along = glm::normalize(u);
    const double a = Radians(1.0);
    BlinnPhongLight sun;
    sun.ToLight = glm::normalize(std::cos(a) * along + std::sin(a) * n);
    ReferenceScene scene;
    scene.Meshes = { Quad(o, u, v) };
    scene.Lights = { sun };
    scene.Shadows = true;
    ReferenceRenderer r;
    r.SetScene(scene);
    const ReferenceCamera cam = Camera(o + 5.0 * n, o, dvec3(0, 1, 0));
    for (ShadingFrequency f : kAll)
    {
      const ReferenceImage lit = r.Render(cam, 48, 48, f);
      scene.Shadows = false;
      ReferenceRenderer plain;
      plain.SetScene(scene);
      scene.Shadows = true;
      const ReferenceImage ref = plain.Render(cam, 48, 48, f);
      ASSERT_GT(lit.ShadowRays, 0);
      EXPECT_EQ(lit.RGB, ref.RGB) << "acne at offset " << offset;
      EXPECT_EQ(lit.SkippedRays, 0);
    }
    // An occluder 32 float ulps above the plane (ulps of the re-centred coordinates): every point
    // of the plane under it is in shadow for a light straight above.
    const double ulp = std::ldexp(1.0, std::ilogb(4.0) - 23); // coordinates up to ~4
    ReferenceScene two;
    two.Meshes = { Quad(o, u, v), Quad(o + 32.0 * ulp * n, 0.5 * u, 0.5 * v) };
    BlinnPhongLight above;
    above.ToLight = n;
    two.Lights = { above };
    two.Shadows = true;
    ReferenceRenderer r2;
    r2.SetScene(two);
    ShadePoint sp;
    sp.Mesh = 0;
    sp.N = sp.Ng = n;
    ReferenceImage img;
    int leaks = 0;
    for (double s = -0.4; s <= 0.4; s += 0.05)
    {
      for (double t = -0.4; t <= 0.4; t += 0.05)
      {
        sp.P = o + s * u + t * v;
        const double eps = std::numeric_limits<float>::epsilon();
        sp.Error = 6.0 * eps * glm::abs(sp.P - o) + dvec3(6.0 * eps * 4.0);
        leaks += r2.Shade(sp, o + 5.0 * n, img).x > 0.2 + 1e-9 ? 1 : 0;
      }
    }
    EXPECT_EQ(leaks, 0) << "offset " << offset;
  }
}

TEST(ReferenceShadows, AmbientOcclusionIsReproducibleAndDarkensCorners)
{
  ReferenceScene scene;
  scene.Meshes = { Quad(dvec3(0.0), dvec3(2, 0, 0), dvec3(0, 2, 0)),
    Quad(dvec3(0, 0.5, 0.5), dvec3(2, 0, 0), dvec3(0, 0, 0.5)) }; // a wall at y = 0.5
  scene.Meshes[1].Normals.assign(4, dvec3(0, -1, 0));
  scene.Ambient = dvec3(1.0);
  scene.AOSamples = 64;
  scene.AODistance = 1.0;
  ReferenceRenderer r;
  r.SetScene(scene);
  const ReferenceCamera cam = Camera({ 0, -3, 3 }, dvec3(0.0));
  const ReferenceImage a = r.Render(cam, 64, 64, ShadingFrequency::Fragment);
  const ReferenceImage b = r.Render(cam, 64, 64, ShadingFrequency::Fragment);
  EXPECT_EQ(a.RGB, b.RGB);
  EXPECT_GT(a.AORays, 0);
  ShadePoint sp;
  sp.Mesh = 0;
  sp.N = sp.Ng = dvec3(0, 0, 1);
  ReferenceImage img;
  sp.P = dvec3(0.0, 0.45, 0.0); // next to the wall: about half the hemisphere is blocked
  const double corner = r.Shade(sp, cam.Position, img).x;
  sp.P = dvec3(0.0, -1.8, 0.0); // far from it: fully open
  const double open = r.Shade(sp, cam.Position, img).x;
  EXPECT_NEAR(open, 0.2, 1e-12);
  EXPECT_LT(corner, 0.8 * open);
  EXPECT_GT(corner, 0.2 * open);
}

TEST(ReferenceShadows, PointLightFallsOffAsInverseSquare)
{
  // A point light at height h over a large plane: diffuse radiance at horizontal distance d is
  // kd I cos(theta) / r^2 = kd I h / r^3.
  const double h = 1.0;
  ReferenceScene scene;
  scene.Meshes = { Quad(dvec3(0.0), dvec3(10, 0, 0), dvec3(0, 10, 0)) };
  scene.Meshes[0].Material.Ambient = dvec3(0.0);
  scene.Lights = { PointLight({ 0, 0, h }, 0.5) };
  ReferenceRenderer r;
  r.SetScene(scene);
  ShadePoint sp;
  sp.Mesh = 0;
  sp.N = sp.Ng = dvec3(0, 0, 1);
  ReferenceImage img;
  sp.P = dvec3(0.0);
  const double l0 = r.Shade(sp, dvec3(0, 0, 5), img).x;
  for (double d : { 0.5, 1.0, 2.0 })
  {
    sp.P = dvec3(d, 0.0, 0.0);
    const double ld = r.Shade(sp, dvec3(0, 0, 5), img).x;
    const double r3 = std::pow(h * h + d * d, 1.5);
    EXPECT_NEAR(ld / l0, h * h * h / r3, 0.02 * h * h * h / r3) << d;
  }
}

// Non-finite geometry never reaches Embree as a ray: a mesh with a NaN and an infinite point
// renders with shadows and AO at every frequency, every value finite, and the rays of a
// non-finite point are counted as skipped (the point is unshadowed).
TEST(ReferenceShadows, NonFinitePointsAreNeverTraced)
{
  ReferenceScene scene;
  ReferenceMesh bad = Quad(dvec3(0.0, 0.0, 0.5), dvec3(0.5, 0, 0), dvec3(0, 0.5, 0));
  bad.Points.push_back(dvec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.5));
  bad.Points.push_back(dvec3(0.0, std::numeric_limits<double>::infinity(), 0.5));
  bad.Normals.push_back(dvec3(std::numeric_limits<double>::quiet_NaN()));
  bad.Normals.push_back(dvec3(0, 0, 1));
  bad.Triangles.push_back({ 0u, 1u, 4u });
  bad.Triangles.push_back({ 1u, 2u, 5u });
  scene.Meshes = { Quad(dvec3(0.0), dvec3(2, 0, 0), dvec3(0, 2, 0)), bad };
  scene.Lights = { PointLight({ 0.5, 0.5, 3 }, 10.0) };
  scene.Ambient = dvec3(1.0);
  scene.Shadows = true;
  scene.AOSamples = 4;
  ReferenceRenderer r;
  r.SetScene(scene);
  for (ShadingFrequency f : kAll)
  {
    const ReferenceImage img = r.Render(Camera({ 0, -3, 4 }, dvec3(0.0)), 48, 48, f);
    for (float v : img.RGB)
    {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
    }
    EXPECT_GT(img.ShadowRays, 0);
  }
  // Embree drops the non-finite triangles, so no primary ray hits them; the GPU pass still
  // shades their vertices (Vertex frequency): the visibility of such a point is finite, in
  // [0, 1], and its rays are counted as skipped.
  RayCounts counts;
  const RayService& rays = r.GetRayService();
  std::vector<float> vis(rays.GetVisibilityStride(), -1.0f);
  const ShadePoint sp = rays.VertexShadePoint(1, 4, false, dvec3(0, 0, 1));
  float* out = vis.data();
  rays.ComputeVisibility(&sp, &out, 1, counts);
  for (float v : vis)
  {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_GT(counts.Skipped, 0);
}
