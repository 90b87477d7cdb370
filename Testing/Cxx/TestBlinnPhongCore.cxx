// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the VTK-free Blinn-Phong model (vtkBlinnPhongCore.h), hard cases included.
#include "vtkBlinnPhongCore.h"
#include "vtkShadingFloat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vtkShadingCore;
using glm::dvec3;

namespace
{
bool Finite(const dvec3& c)
{
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}
BlinnPhongLight PointLight(const dvec3& pos, double intensity = 1.0)
{
  BlinnPhongLight l;
  l.Positional = true;
  l.Position = pos;
  l.DiffuseI = l.SpecularI = dvec3(intensity);
  return l;
}
BlinnPhongMaterial Material(double ka, double kd, double ks, double p)
{
  BlinnPhongMaterial m;
  m.Ambient = dvec3(ka);
  m.Diffuse = dvec3(kd);
  m.Specular = dvec3(ks);
  m.Power = p;
  return m;
}
const dvec3 kUp(0, 0, 1);
}

TEST(BlinnPhongCore, MatchesTheSeedFormula)
{
  // Point at the origin, normal +z, light at (1, 0, 2), eye at (-1, 0, 3).
  const dvec3 p(0.0), eye(-1, 0, 3), lp(1, 0, 2);
  const BlinnPhongMaterial m = Material(0.2, 0.6, 0.3, 120.0);
  const dvec3 ia(0.5, 0.25, 1.0);
  const dvec3 c = BlinnPhong(p, kUp, eye, m, { PointLight(lp, 2.0) }, ia);
  const dvec3 l = glm::normalize(lp - p), v = glm::normalize(eye - p);
  const dvec3 h = glm::normalize(l + v);
  const double r2 = glm::dot(lp - p, lp - p);
  for (int k = 0; k < 3; ++k)
  {
    const double expected = 0.2 * ia[k] + 0.6 * (2.0 / r2) * std::max(0.0, l.z) +
      0.3 * (2.0 / r2) * std::pow(std::max(0.0, h.z), 120.0);
    EXPECT_NEAR(c[k], expected, 1e-14);
  }
}

TEST(BlinnPhongCore, TermsCanBeLeftOut)
{
  const BlinnPhongMaterial m = Material(0.2, 0.6, 0.3, 10.0);
  const std::vector<BlinnPhongLight> lights = { PointLight({ 0.3, 0.1, 2.0 }) };
  const dvec3 eye(0.0, 0.0, 5.0), ia(1.0);
  const dvec3 all = BlinnPhong(dvec3(0.0), kUp, eye, m, lights, ia);
  const dvec3 a = BlinnPhong(dvec3(0.0), kUp, eye, m, lights, ia, { true, false, false });
  const dvec3 d = BlinnPhong(dvec3(0.0), kUp, eye, m, lights, ia, { false, true, false });
  const dvec3 s = BlinnPhong(dvec3(0.0), kUp, eye, m, lights, ia, { false, false, true });
  EXPECT_NEAR(a.x, 0.2, 1e-15);
  EXPECT_GT(d.x, 0.0);
  EXPECT_GT(s.x, 0.0);
  EXPECT_NEAR(all.x, a.x + d.x + s.x, 1e-15);
}

TEST(BlinnPhongCore, InverseSquareFalloff)
{
  const BlinnPhongMaterial m = Material(0.0, 1.0, 0.0, 1.0);
  // Light straight above at heights 1, 2, 4: n.l = 1, radiance ratio 4 per doubling.
  double previous = 0.0;
  for (double hgt : { 4.0, 2.0, 1.0 })
  {
    const double c =
      BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 10), m, { PointLight({ 0, 0, hgt }) }, dvec3(0.0)).x;
    EXPECT_NEAR(c, 1.0 / (hgt * hgt), 1e-15);
    if (previous > 0.0)
    {
      EXPECT_NEAR(c / previous, 4.0, 1e-12);
    }
    previous = c;
  }
  // Directional lights do not fall off; VTK attenuation uses 1/(c0 + c1 r + c2 r^2).
  BlinnPhongLight sun;
  sun.ToLight = kUp;
  EXPECT_NEAR(BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 10), m, { sun }, dvec3(0.0)).x, 1.0, 1e-15);
  BlinnPhongLight vtkStyle = PointLight({ 0, 0, 2 });
  vtkStyle.Mode = Falloff::VTKAttenuation;
  vtkStyle.Attenuation = dvec3(1.0, 0.5, 0.25);
  EXPECT_NEAR(BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 10), m, { vtkStyle }, dvec3(0.0)).x,
    1.0 / (1.0 + 1.0 + 1.0), 1e-15);
}

TEST(BlinnPhongCore, LightOnTheSurfaceStaysFinite)
{
  const BlinnPhongMaterial m = Material(0.1, 0.7, 0.5, 100.0);
  // Exactly at the point: no direction, adds nothing.
  const dvec3 at =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 1), m, { PointLight(dvec3(0.0)) }, dvec3(1.0));
  EXPECT_EQ(at, dvec3(0.1));
  // Just above: the clamp keeps it finite (and large); just beside in the plane: n.l = 0.
  const dvec3 above =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 1), m, { PointLight({ 0, 0, 1e-9 }) }, dvec3(0.0));
  EXPECT_TRUE(Finite(above));
  EXPECT_NEAR(above.x,
    0.7 / (kDefaultMinDistance * kDefaultMinDistance) +
      0.5 / (kDefaultMinDistance * kDefaultMinDistance),
    1e-3 * above.x);
  EXPECT_EQ(Clamp01(above), dvec3(1.0));
  const dvec3 beside =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 1), m, { PointLight({ 1e-9, 0, 0 }) }, dvec3(0.0));
  EXPECT_EQ(beside, dvec3(0.0));
}

TEST(BlinnPhongCore, OppositeLightAndViewHasNoHighlight)
{
  // l = -v: the light straight above, the eye straight below (seeing the back).
  const BlinnPhongMaterial m = Material(0.0, 0.0, 1.0, 50.0);
  const dvec3 c =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, -3), m, { PointLight({ 0, 0, 3 }) }, dvec3(0.0));
  EXPECT_EQ(c, dvec3(0.0));
  // And with a tilted normal so that n.l > 0 and l = -v exactly.
  const dvec3 n = glm::normalize(dvec3(0.0, 0.3, 1.0));
  EXPECT_EQ(BlinnPhong(dvec3(0.0), n, dvec3(0, 0, -3), m, { PointLight({ 0, 0, 3 }) }, dvec3(0.0)),
    dvec3(0.0));
}

TEST(BlinnPhongCore, ExponentEdgeCases)
{
  EXPECT_EQ(SpecularPower(0.0, 0.0), 1.0);
  EXPECT_EQ(SpecularPower(-0.5, 0.0), 1.0);
  EXPECT_EQ(SpecularPower(0.0, 0.5), 0.0); // n.h = 0 with fractional p
  EXPECT_EQ(SpecularPower(-1e-300, 2.5), 0.0);
  EXPECT_EQ(SpecularPower(0.999, 1e4), std::pow(0.999, 1e4));
  EXPECT_GE(SpecularPower(0.5, 1e4), 0.0);
  EXPECT_TRUE(std::isfinite(SpecularPower(1.0, 1e4)));
  // p = 0 lights the whole lit side with ks; p = 1e4 leaves only the mirror direction.
  const BlinnPhongMaterial m0 = Material(0.0, 0.0, 1.0, 0.0);
  const dvec3 c0 =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 5, 1), m0, { PointLight({ 1, 0, 1 }) }, dvec3(0.0));
  EXPECT_NEAR(c0.x, 0.5, 1e-15); // I/r^2 = 1/2, power term 1
  const BlinnPhongMaterial m4 = Material(0.0, 0.0, 1.0, 1e4);
  const dvec3 c4 =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 5, 1), m4, { PointLight({ 1, 0, 1 }) }, dvec3(0.0));
  EXPECT_TRUE(Finite(c4));
  EXPECT_LT(c4.x, 1e-300);
}

TEST(BlinnPhongCore, NoHighlightBehindTheSurface)
{
  // Light below the plane, eye above near the mirror direction of the light's reflection: the
  // raw formula would give a highlight through max(0, n.h); the model gives none.
  const BlinnPhongMaterial m = Material(0.0, 0.5, 1.0, 2.0);
  const dvec3 c =
    BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 2), m, { PointLight({ 0.2, 0, -0.05 }) }, dvec3(0.0));
  EXPECT_EQ(c, dvec3(0.0));
}

TEST(BlinnPhongCore, FarLightsAndOffsetsStayAccurate)
{
  const BlinnPhongMaterial m = Material(0.0, 1.0, 0.5, 30.0);
  const dvec3 near = BlinnPhong(
    dvec3(0.0), kUp, dvec3(0.5, 0, 4), m, { PointLight({ 0.3, 0.2, 1e6 }, 1e12) }, dvec3(0.0));
  EXPECT_TRUE(Finite(near));
  EXPECT_NEAR(near.x,
    1.0 * 1.0 +
      0.5 *
        SpecularPower(
          glm::normalize(glm::normalize(dvec3(0.3, 0.2, 1e6)) + glm::normalize(dvec3(0.5, 0, 4))).z,
          30.0),
    1e-6);
  // The same configuration translated by 1e5 gives the same radiance to 1e-9.
  const dvec3 o(1e5, -1e5, 1e5);
  const std::vector<BlinnPhongLight> l0 = { PointLight({ 0.3, 0.2, 2.0 }) };
  const std::vector<BlinnPhongLight> l1 = { PointLight(o + dvec3(0.3, 0.2, 2.0)) };
  const dvec3 a = BlinnPhong(dvec3(0.0), kUp, dvec3(0.5, 0, 4), m, l0, dvec3(0.0));
  const dvec3 b = BlinnPhong(o, kUp, o + dvec3(0.5, 0, 4), m, l1, dvec3(0.0));
  EXPECT_NEAR(a.x, b.x, 1e-9);
}

TEST(BlinnPhongCore, SpotConesFollowVTK)
{
  BlinnPhongLight s = PointLight({ 0, 0, 1 });
  s.Spot = true;
  s.SpotDirection = dvec3(0, 0, -1);
  s.CosCone = std::cos(Radians(30.0));
  s.SpotExponent = 2.0;
  const BlinnPhongMaterial m = Material(0.0, 1.0, 0.0, 1.0);
  const double inside = BlinnPhong(dvec3(0.0), kUp, dvec3(0, 0, 3), m, { s }, dvec3(0.0)).x;
  EXPECT_NEAR(inside, 1.0, 1e-15);
  const double outside = BlinnPhong(dvec3(1, 0, 0), kUp, dvec3(0, 0, 3), m, { s }, dvec3(0.0)).x;
  EXPECT_EQ(outside, 0.0); // 45 degrees off the axis
}

TEST(BlinnPhongCore, ZeroLengthNormalFallsBack)
{
  EXPECT_EQ(SafeNormalize(dvec3(0.0), kUp), kUp);
  EXPECT_EQ(SafeNormalize(dvec3(1e-30, 0, 0), kUp), kUp);
  EXPECT_EQ(SafeNormalize(dvec3(0, 3, 4), kUp), dvec3(0, 0.6, 0.8));
}
