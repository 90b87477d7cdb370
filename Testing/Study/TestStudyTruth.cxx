// SPDX-License-Identifier: BSD-3-Clause
// The study's analytic truth (Examples/Study/vtkShadingStudyTruth.h): intersections against
// closed forms, the camera's pixel rays, exact shadows, and the independent Blinn-Phong model
// against vtkShadingCore::BlinnPhong (Rendering/vtkBlinnPhongCore.h) on random inputs.
#include "vtkShadingStudyTruth.h"

#include "vtkBlinnPhongCore.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace vtkShadingStudy;

namespace
{
const double kInf = std::numeric_limits<double>::infinity();

V3 RandomUnit(std::mt19937_64& rng)
{
  std::normal_distribution<double> g;
  return Normalize(V3(g(rng), g(rng), g(rng)));
}

Shape MakeTorus()
{
  Shape s;
  s.Kind = ShapeKind::Torus;
  s.MajorRadius = 1.0;
  s.MinorRadius = 0.4;
  return s;
}
}

TEST(StudyTruth, SphereClosedForm)
{
  Shape s;
  s.Kind = ShapeKind::Sphere;
  s.Center = V3(0.5, -0.25, 1.0);
  s.Radii = V3(2.0, 2.0, 2.0);
  // Straight at the centre from distance 7: t = 5.
  EXPECT_NEAR(Intersect(s, V3(0.5, -0.25, 8.0), V3(0, 0, -1), 0.0, kInf), 5.0, 1e-14);
  // Offset by b: t = 7 - sqrt(R^2 - b^2).
  EXPECT_NEAR(
    Intersect(s, V3(1.7, -0.25, 8.0), V3(0, 0, -1), 0.0, kInf), 7.0 - std::sqrt(4.0 - 1.44), 1e-14);
  // Misses and tmax.
  EXPECT_EQ(Intersect(s, V3(2.6, -0.25, 8.0), V3(0, 0, -1), 0.0, kInf), kInf);
  EXPECT_EQ(Intersect(s, V3(0.5, -0.25, 8.0), V3(0, 0, -1), 0.0, 4.9), kInf);
  // From inside: the far root.
  EXPECT_NEAR(Intersect(s, s.Center, V3(1, 0, 0), 1e-9, kInf), 2.0, 1e-14);
  std::mt19937_64 rng(1);
  for (int k = 0; k < 1000; ++k)
  {
    const V3 o = s.Center + 6.0 * RandomUnit(rng);
    const V3 d = Normalize(s.Center + 1.9 * RandomUnit(rng) - o);
    const double t = Intersect(s, o, d, 0.0, kInf);
    ASSERT_LT(t, kInf);
    const V3 p = o + t * d;
    EXPECT_NEAR(Length(p - s.Center), 2.0, 1e-12);
    const V3 n = ShapeNormal(s, p);
    EXPECT_NEAR(Length(n - 0.5 * (p - s.Center)), 0.0, 1e-12);
    EXPECT_LT(Dot(n, d), 0.0); // the first hit faces the ray
  }
}

TEST(StudyTruth, EllipsoidClosedForm)
{
  Shape s;
  s.Kind = ShapeKind::Ellipsoid;
  s.Radii = V3(1.5, 1.0, 0.6);
  EXPECT_NEAR(Intersect(s, V3(5, 0, 0), V3(-1, 0, 0), 0.0, kInf), 3.5, 1e-14);
  EXPECT_NEAR(Intersect(s, V3(0, 5, 0), V3(0, -1, 0), 0.0, kInf), 4.0, 1e-14);
  EXPECT_NEAR(Intersect(s, V3(0, 0, 5), V3(0, 0, -1), 0.0, kInf), 4.4, 1e-14);
  // x = 0.9 in the plane y = 0: z = 0.6 sqrt(1 - 0.36).
  EXPECT_NEAR(
    Intersect(s, V3(0.9, 0, 5), V3(0, 0, -1), 0.0, kInf), 5.0 - 0.6 * std::sqrt(0.64), 1e-14);
  std::mt19937_64 rng(2);
  for (int k = 0; k < 1000; ++k)
  {
    const V3 o = 6.0 * RandomUnit(rng);
    const V3 d = Normalize(0.5 * RandomUnit(rng) - o);
    const double t = Intersect(s, o, d, 0.0, kInf);
    ASSERT_LT(t, kInf);
    const V3 p = o + t * d;
    const double f = p.X * p.X / 2.25 + p.Y * p.Y + p.Z * p.Z / 0.36;
    EXPECT_NEAR(f, 1.0, 1e-12);
    // The normal is the normalised gradient of the implicit function.
    const V3 g = Normalize(V3(p.X / 2.25, p.Y, p.Z / 0.36));
    EXPECT_NEAR(Length(ShapeNormal(s, p) - g), 0.0, 1e-12);
  }
}

TEST(StudyTruth, TorusClosedForm)
{
  const Shape s = MakeTorus();
  // Along the x axis from outside: the outer equator at x = R + r.
  EXPECT_NEAR(Intersect(s, V3(5, 0, 0), V3(-1, 0, 0), 0.0, kInf), 3.6, 1e-12);
  // Down the tube's centre circle: z = r.
  EXPECT_NEAR(Intersect(s, V3(1, 0, 5), V3(0, 0, -1), 0.0, kInf), 4.6, 1e-12);
  // At distance 0.2 from the centre circle: z = sqrt(r^2 - 0.04).
  EXPECT_NEAR(Intersect(s, V3(0, 1.2, 5), V3(0, 0, -1), 0.0, kInf), 5.0 - std::sqrt(0.12), 1e-12);
  // Through the hole and past the outside.
  EXPECT_EQ(Intersect(s, V3(0, 0, 5), V3(0, 0, -1), 0.0, kInf), kInf);
  EXPECT_EQ(Intersect(s, V3(1.45, 0, 5), V3(0, 0, -1), 0.0, kInf), kInf);
  // A horizontal ray at height z crosses the near tube at x = R + sqrt(r^2 - z^2).
  EXPECT_NEAR(Intersect(s, V3(4, 0, 0.3), V3(-1, 0, 0), 0.0, kInf),
    4.0 - (1.0 + std::sqrt(0.16 - 0.09)), 1e-12);
  // Normal at the top of the tube.
  const V3 n = ShapeNormal(s, V3(0, 1, 0.4));
  EXPECT_NEAR(Length(n - V3(0, 0, 1)), 0.0, 1e-12);

  // Random rays: the hit is on the surface, nothing is crossed before it (dense check of the
  // quartic's sign), and the normal is the implicit function's gradient.
  std::mt19937_64 rng(3);
  int hits = 0;
  for (int k = 0; k < 400; ++k)
  {
    const V3 o = 5.0 * RandomUnit(rng);
    const V3 d = Normalize(1.2 * RandomUnit(rng) - o);
    const double t = Intersect(s, o, d, 0.0, kInf);
    auto quartic = [&](const V3& p)
    {
      const double a = Dot(p, p) + 1.0 - 0.16;
      return a * a - 4.0 * (p.X * p.X + p.Y * p.Y);
    };
    const double tEnd = t < kInf ? t : 10.0;
    for (int i = 0; i < 4000; ++i)
    {
      const double u = tEnd * (i + 0.5) / 4000.0;
      ASSERT_GT(quartic(o + u * d), 0.0) << "a root before the reported hit";
    }
    if (t == kInf)
    {
      continue;
    }
    ++hits;
    const V3 p = o + t * d;
    EXPECT_NEAR(quartic(p), 0.0, 1e-10);
    const double a = Dot(p, p) + 1.0 - 0.16;
    const V3 grad =
      Normalize(V3(4.0 * a * p.X - 8.0 * p.X, 4.0 * a * p.Y - 8.0 * p.Y, 4.0 * a * p.Z));
    EXPECT_NEAR(Length(ShapeNormal(s, p) - grad), 0.0, 1e-9);
  }
  EXPECT_GT(hits, 100);
}

TEST(StudyTruth, SquareAndShadows)
{
  Shape plane;
  plane.Kind = ShapeKind::Square;
  plane.HalfSize = 3.0;
  EXPECT_NEAR(Intersect(plane, V3(1, 2, 4), V3(0, 0, -1), 0.0, kInf), 4.0, 1e-15);
  EXPECT_EQ(Intersect(plane, V3(3.5, 0, 4), V3(0, 0, -1), 0.0, kInf), kInf);
  // A sphere on the plane under a point light: the plane point on the line from the light
  // through the sphere's centre is in shadow, a far one is not.
  Scene sc;
  Shape ball;
  ball.Center = V3(0, 0, 1);
  sc.Objects.push_back({ plane, Material() });
  sc.Objects.push_back({ ball, Material() });
  Light l;
  l.Position = V3(1.0, 0.5, 3.0);
  sc.Lights.push_back(l);
  sc.Ambient = V3(0, 0, 0);
  sc.Shadows = true;
  const V3 eye(0, -8, 6);
  const V3 shadowed = l.Position + (3.0 / 2.0) * (ball.Center - l.Position); // z = 0
  EXPECT_NEAR(shadowed.Z, 0.0, 1e-15);
  EXPECT_EQ(ShadePoint(sc, 0, shadowed, eye).X, 0.0);
  EXPECT_GT(ShadePoint(sc, 0, V3(2.5, 2.5, 0), eye).X, 0.0);
  sc.Shadows = false;
  EXPECT_GT(ShadePoint(sc, 0, shadowed, eye).X, 0.0);
  // The lit side of the sphere itself is not shadowed by the sphere.
  const V3 top = ball.Center + Normalize(l.Position - ball.Center);
  sc.Shadows = true;
  EXPECT_GT(ShadePoint(sc, 1, top, eye).X, 0.0);
}

TEST(StudyTruth, PixelRaysMatchVTKPerspective)
{
  Camera cam;
  cam.Position = V3(0, 0, 5);
  cam.FocalPoint = V3(0, 0, 0);
  cam.ViewUp = V3(0, 1, 0);
  cam.ViewAngle = 30.0;
  const int w = 201, h = 101;
  // The centre pixel looks at the focal point.
  EXPECT_NEAR(Length(PixelRay(cam, 100, 50, w, h) - V3(0, 0, -1)), 0.0, 1e-15);
  // Pixel (0, 0) is at the bottom-left: negative x and y.
  const V3 bl = PixelRay(cam, 0, 0, w, h);
  EXPECT_LT(bl.X, 0.0);
  EXPECT_LT(bl.Y, 0.0);
  // The top row's centre is (h - 1) / h of the half view angle up (vertical angle).
  const V3 top = PixelRay(cam, 100, h - 1, w, h);
  const double pi = vtkShadingCore::Pi;
  EXPECT_NEAR(top.Y / -top.Z, std::tan(15.0 * pi / 180.0) * (h - 1.0) / h, 1e-14);
  // The right column: the aspect w/h times as far.
  const V3 right = PixelRay(cam, w - 1, 50, w, h);
  EXPECT_NEAR(right.X / -right.Z, std::tan(15.0 * pi / 180.0) * (w - 1.0) / h, 1e-14);
}

// The independent model against the project's vtkBlinnPhongCore.h on random inputs.
TEST(StudyTruth, ModelMatchesBlinnPhongCore)
{
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int lit = 0, unlit = 0;
  for (int k = 0; k < 20000; ++k)
  {
    const V3 p = 2.0 * RandomUnit(rng);
    const V3 n = RandomUnit(rng);
    const V3 eye = p + (1.0 + 5.0 * u(rng)) * RandomUnit(rng);
    Material m;
    m.Ka = V3(u(rng), u(rng), u(rng));
    m.Kd = V3(u(rng), u(rng), u(rng));
    m.Ks = V3(u(rng), u(rng), u(rng));
    m.P = k % 50 == 0 ? 0.0 : 200.0 * u(rng);
    const V3 ia(u(rng), u(rng), u(rng));
    std::vector<Light> lights(1 + k % 3);
    std::vector<vtkShadingCore::BlinnPhongLight> core(lights.size());
    for (size_t li = 0; li < lights.size(); ++li)
    {
      Light& l = lights[li];
      l.Positional = (k + li) % 2 == 0;
      l.Position = p + (0.5 + 4.0 * u(rng)) * RandomUnit(rng);
      l.ToLight = RandomUnit(rng);
      l.DiffuseI = (3.0 * u(rng)) * V3(u(rng), u(rng), u(rng));
      l.SpecularI = (3.0 * u(rng)) * V3(u(rng), u(rng), u(rng));
      vtkShadingCore::BlinnPhongLight& c = core[li];
      c.Positional = l.Positional;
      c.Position = glm::dvec3(l.Position.X, l.Position.Y, l.Position.Z);
      c.ToLight = glm::dvec3(l.ToLight.X, l.ToLight.Y, l.ToLight.Z);
      c.DiffuseI = glm::dvec3(l.DiffuseI.X, l.DiffuseI.Y, l.DiffuseI.Z);
      c.SpecularI = glm::dvec3(l.SpecularI.X, l.SpecularI.Y, l.SpecularI.Z);
      const V3 toL = l.Positional ? Normalize(l.Position - p) : l.ToLight;
      (Dot(n, toL) > 0.0 ? lit : unlit)++;
    }
    vtkShadingCore::BlinnPhongMaterial cm;
    cm.Ambient = glm::dvec3(m.Ka.X, m.Ka.Y, m.Ka.Z);
    cm.Diffuse = glm::dvec3(m.Kd.X, m.Kd.Y, m.Kd.Z);
    cm.Specular = glm::dvec3(m.Ks.X, m.Ks.Y, m.Ks.Z);
    cm.Power = m.P;
    const V3 mine = Radiance(p, n, eye, m, lights, ia);
    const glm::dvec3 theirs =
      vtkShadingCore::BlinnPhong(glm::dvec3(p.X, p.Y, p.Z), glm::dvec3(n.X, n.Y, n.Z),
        glm::dvec3(eye.X, eye.Y, eye.Z), cm, core, glm::dvec3(ia.X, ia.Y, ia.Z));
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(mine[c], theirs[c], 1e-12 * (1.0 + std::abs(theirs[c]))) << "case " << k;
    }
  }
  EXPECT_GT(lit, 5000);
  EXPECT_GT(unlit, 5000);
}

// Hand-computed values of the model (one light, no clamping).
TEST(StudyTruth, ModelByHand)
{
  Material m;
  m.Ka = V3(0.1, 0.2, 0.3);
  m.Kd = V3(0.5, 0.5, 0.5);
  m.Ks = V3(1.0, 1.0, 1.0);
  m.P = 2.0;
  Light l;
  l.Positional = true;
  l.Position = V3(0, 0, 2); // r = 2 above the point: I/r^2 = 4/4 = 1
  l.DiffuseI = V3(4, 4, 4);
  l.SpecularI = V3(4, 4, 4);
  // Eye along the normal too: n.l = 1, h = n, n.h = 1.
  const V3 c = Radiance(V3(0, 0, 0), V3(0, 0, 1), V3(0, 0, 5), m, { l }, V3(1, 1, 1));
  EXPECT_NEAR(c.X, 0.1 + 0.5 + 1.0, 1e-15);
  EXPECT_NEAR(c.Z, 0.3 + 0.5 + 1.0, 1e-15);
  // Eye at 90 degrees from the light: h at 45 degrees, n.h = cos 45, ^2 = 0.5.
  const V3 c2 = Radiance(V3(0, 0, 0), V3(0, 0, 1), V3(5, 0, 0), m, { l }, V3(0, 0, 0));
  EXPECT_NEAR(c2.X, 0.5 + 0.5, 1e-15);
  // Light behind the surface: ambient only, no highlight.
  l.Position = V3(0, 0, -2);
  const V3 c3 = Radiance(V3(0, 0, 0), V3(0, 0, 1), V3(0, 0, 5), m, { l }, V3(1, 1, 1));
  EXPECT_NEAR(c3.X, 0.1, 1e-15);
}
