// SPDX-License-Identifier: BSD-3-Clause
// The CPU reference renderer: frequency semantics on pixels, agreement with the model, hard cases.
#include "vtkBlinnPhongCore.h"
#include "vtkShadingFloat.h"
#include "vtkShadingReference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

using namespace vtkShadingCore;
using glm::dvec3;

namespace
{
const double kPi = vtkShadingCore::Pi;

// A UV sphere with exact vertex normals (pole fans, vtkSphereSource order).
ReferenceMesh UVSphere(int nTheta, int nPhi, double radius = 1.0, dvec3 center = dvec3(0.0))
{
  ReferenceMesh m;
  auto add = [&](double th, double ph)
  {
    const dvec3 n(std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph));
    m.Points.push_back(center + radius * n);
    m.Normals.push_back(n);
  };
  add(0, 0);
  add(0, kPi);
  const int rings = nPhi - 2;
  for (int i = 0; i < nTheta; ++i)
  {
    for (int j = 0; j < rings; ++j)
    {
      add(2 * kPi * i / nTheta, kPi * (j + 1) / (nPhi - 1));
    }
  }
  auto ring = [&](int i, int j) { return static_cast<unsigned>(2 + (i % nTheta) * rings + j); };
  for (int i = 0; i < nTheta; ++i)
  {
    m.Triangles.push_back({ 0u, ring(i, 0), ring(i + 1, 0) });
    m.Triangles.push_back({ 1u, ring(i + 1, rings - 1), ring(i, rings - 1) });
    for (int j = 0; j + 1 < rings; ++j)
    {
      m.Triangles.push_back({ ring(i, j), ring(i, j + 1), ring(i + 1, j) });
      m.Triangles.push_back({ ring(i + 1, j), ring(i, j + 1), ring(i + 1, j + 1) });
    }
  }
  return m;
}

// A square [-s, s]^2 in the plane z = z0 (two triangles), normal +z.
ReferenceMesh Square(double s, dvec3 offset = dvec3(0.0))
{
  ReferenceMesh m;
  m.Points = { offset + dvec3(-s, -s, 0), offset + dvec3(s, -s, 0), offset + dvec3(s, s, 0),
    offset + dvec3(-s, s, 0) };
  m.Normals.assign(4, dvec3(0, 0, 1));
  m.Triangles = { { 0u, 1u, 2u }, { 0u, 2u, 3u } };
  return m;
}

BlinnPhongMaterial Shiny(double p = 60.0)
{
  BlinnPhongMaterial mat;
  mat.Ambient = dvec3(0.1);
  mat.Diffuse = dvec3(0.6, 0.5, 0.4);
  mat.Specular = dvec3(0.5);
  mat.Power = p;
  return mat;
}

BlinnPhongLight Point(dvec3 pos, double intensity)
{
  BlinnPhongLight l;
  l.Positional = true;
  l.Position = pos;
  l.DiffuseI = l.SpecularI = dvec3(intensity);
  return l;
}

ReferenceCamera LookAt(dvec3 pos, dvec3 focal, double angle = 30.0)
{
  ReferenceCamera c;
  c.Position = pos;
  c.FocalPoint = focal;
  c.ViewUp = dvec3(0, 1, 0);
  c.ViewAngle = angle;
  return c;
}

double MeanAbsDiff(const ReferenceImage& a, const ReferenceImage& b)
{
  double s = 0.0;
  long long n = 0;
  for (size_t p = 0; p < a.Triangle.size(); ++p)
  {
    if (a.Triangle[p] < 0 || b.Triangle[p] < 0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      s += std::fabs(a.RGB[3 * p + k] - b.RGB[3 * p + k]);
    }
    n += 3;
  }
  return n ? s / n : 0.0;
}

bool AllFinite(const ReferenceImage& img)
{
  for (float v : img.RGB)
  {
    if (!std::isfinite(v) || v < 0.0f || v > 1.0f)
    {
      return false;
    }
  }
  return true;
}
}

TEST(ShadingReference, FaceModeGivesOneColourPerTriangle)
{
  ReferenceScene scene;
  scene.Meshes = { UVSphere(12, 8) };
  scene.Meshes[0].Material = Shiny();
  scene.Lights = { Point({ 2, 2, 4 }, 20.0) };
  scene.Ambient = dvec3(0.3);
  ReferenceRenderer r;
  r.SetScene(scene);
  EXPECT_EQ(r.GetNumberOfBVHBuilds(), 1);
  const ReferenceImage img =
    r.Render(LookAt({ 0, 0, 5 }, dvec3(0.0)), 160, 120, ShadingFrequency::Face);
  std::map<int, std::vector<float>> colour;
  int triangles = 0;
  for (int j = 0; j < img.Height; ++j)
  {
    for (int i = 0; i < img.Width; ++i)
    {
      const int t = img.TriangleAt(i, j);
      if (t < 0)
      {
        continue;
      }
      const float* c = img.Pixel(i, j);
      auto it = colour.find(t);
      if (it == colour.end())
      {
        colour[t] = { c[0], c[1], c[2] };
        ++triangles;
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(c[k], it->second[k]);
      }
    }
  }
  EXPECT_GT(triangles, 30);
  EXPECT_EQ(img.SkippedRays, 0);
}

TEST(ShadingReference, VertexAndFragmentDifferOnACoarseSphere)
{
  ReferenceScene scene;
  scene.Meshes = { UVSphere(12, 8) };
  scene.Meshes[0].Material = Shiny(80.0);
  scene.Lights = { Point({ 1, 1.5, 4 }, 6.0) }; // bright, but below saturation
  ReferenceRenderer r;
  r.SetScene(scene);
  const ReferenceCamera cam = LookAt({ 0, 0, 5 }, dvec3(0.0));
  const ReferenceImage face = r.Render(cam, 160, 120, ShadingFrequency::Face);
  const ReferenceImage vert = r.Render(cam, 160, 120, ShadingFrequency::Vertex);
  const ReferenceImage frag = r.Render(cam, 160, 120, ShadingFrequency::Fragment);
  EXPECT_GT(MeanAbsDiff(vert, frag), 2.0 / 255.0);
  EXPECT_GT(MeanAbsDiff(face, vert), 2.0 / 255.0);
  EXPECT_GT(MeanAbsDiff(face, frag), 2.0 / 255.0);
  // The fragment image has a brighter peak: Gouraud misses highlights between vertices.
  float peakV = 0, peakF = 0;
  for (size_t p = 0; p < frag.RGB.size(); ++p)
  {
    peakV = std::max(peakV, vert.RGB[p]);
    peakF = std::max(peakF, frag.RGB[p]);
  }
  EXPECT_LT(peakF, 1.0f);
  EXPECT_GT(peakF, peakV);
}

TEST(ShadingReference, FragmentPixelsEqualTheModelAtTheHitPoint)
{
  ReferenceScene scene;
  scene.Meshes = { Square(2.0) };
  scene.Meshes[0].Material = Shiny(40.0);
  scene.Lights = { Point({ 0.3, -0.2, 1.5 }, 3.0) };
  scene.Ambient = dvec3(0.2, 0.1, 0.05);
  ReferenceRenderer r;
  r.SetScene(scene);
  const ReferenceCamera cam = LookAt({ 0, 0, 4 }, dvec3(0.0));
  const int w = 101, h = 101;
  for (ShadingFrequency f : { ShadingFrequency::Fragment, ShadingFrequency::Vertex })
  {
    const ReferenceImage img = r.Render(cam, w, h, f);
    // Pixel centre ray -> exact hit on z = 0.
    const double t = std::tan(15.0 * kPi / 180.0);
    double worst = 0.0;
    for (int j = 5; j < h; j += 9)
    {
      for (int i = 5; i < w; i += 9)
      {
        const double x = (2.0 * (i + 0.5) / w - 1.0) * t, y = (2.0 * (j + 0.5) / h - 1.0) * t;
        const dvec3 p = dvec3(0, 0, 4) + 4.0 * dvec3(x, y, -1.0);
        const dvec3 c = Clamp01(BlinnPhong(
          p, dvec3(0, 0, 1), cam.Position, scene.Meshes[0].Material, scene.Lights, scene.Ambient));
        for (int k = 0; k < 3; ++k)
        {
          worst = std::max(worst, std::fabs(c[k] - img.Pixel(i, j)[k]));
        }
      }
    }
    if (f == ShadingFrequency::Fragment)
    {
      EXPECT_LT(worst, 1e-5);
    }
    else
    {
      EXPECT_GT(worst, 0.05); // Gouraud over two big triangles cannot follow the highlight
    }
  }
}

TEST(ShadingReference, SpecularLobeNarrowsAsPGrows)
{
  double previous = 1e9;
  for (double p : { 5.0, 20.0, 80.0, 320.0 })
  {
    ReferenceScene scene;
    scene.Meshes = { Square(3.0) };
    scene.Meshes[0].Material.Ambient = dvec3(0.0);
    scene.Meshes[0].Material.Diffuse = dvec3(0.0);
    scene.Meshes[0].Material.Specular = dvec3(1.0);
    scene.Meshes[0].Material.Power = p;
    scene.Lights = { Point({ 0, 0, 3 }, 9.0) };
    ReferenceRenderer r;
    r.SetScene(scene);
    const ReferenceImage img =
      r.Render(LookAt({ 0, 0, 3.0001 }, dvec3(0.0), 60.0), 201, 201, ShadingFrequency::Fragment);
    // Width of the lobe: pixels on the middle row above half the peak.
    float peak = 0.0f;
    for (int i = 0; i < img.Width; ++i)
    {
      peak = std::max(peak, img.Pixel(i, 100)[0]);
    }
    int wide = 0;
    for (int i = 0; i < img.Width; ++i)
    {
      wide += img.Pixel(i, 100)[0] > 0.5f * peak ? 1 : 0;
    }
    EXPECT_LT(wide, previous) << "p = " << p;
    EXPECT_GT(wide, 2) << "p = " << p; // resolved by the image
    previous = wide;
  }
}

TEST(ShadingReference, HardCasesGiveFiniteDefinedPixels)
{
  struct Case
  {
    const char* What;
    ReferenceMesh Mesh;
    BlinnPhongLight Light;
    ReferenceCamera Camera;
    double Power;
  };
  BlinnPhongLight onSurface = Point({ 0.1, 0.1, 0.0 }, 1.0);
  BlinnPhongLight far = Point({ 0.0, 0.0, 1e6 }, 1e12);
  BlinnPhongLight behind = Point({ 0.0, 0.0, -1.0 }, 5.0);
  const dvec3 off(1e5, -1e5, 1e5);
  std::vector<Case> cases = {
    { "light on the surface", Square(2.0), onSurface, LookAt({ 0, 0, 4 }, dvec3(0.0)), 50.0 },
    { "light at 1e6", Square(2.0), far, LookAt({ 0, 0, 4 }, dvec3(0.0)), 50.0 },
    { "light behind", Square(2.0), behind, LookAt({ 0, 0, 4 }, dvec3(0.0)), 50.0 },
    { "p = 0", Square(2.0), Point({ 0, 0, 1 }, 1.0), LookAt({ 0, 0, 4 }, dvec3(0.0)), 0.0 },
    { "p = 1e4", Square(2.0), Point({ 0, 0, 1 }, 1.0), LookAt({ 0, 0, 4 }, dvec3(0.0)), 1e4 },
    { "offset 1e5", Square(2.0, off), Point(off + dvec3(0.3, 0.2, 1.5), 3.0),
      LookAt(off + dvec3(0, 0, 4), off), 40.0 },
  };
  for (Case& c : cases)
  {
    ReferenceScene scene;
    scene.Meshes = { c.Mesh };
    scene.Meshes[0].Material = Shiny(c.Power);
    scene.Lights = { c.Light };
    scene.Ambient = dvec3(0.25);
    ReferenceRenderer r;
    r.SetScene(scene);
    for (ShadingFrequency f :
      { ShadingFrequency::Face, ShadingFrequency::Vertex, ShadingFrequency::Fragment })
    {
      const ReferenceImage img = r.Render(c.Camera, 41, 41, f);
      EXPECT_TRUE(AllFinite(img)) << c.What;
      EXPECT_EQ(img.SkippedRays, 0) << c.What;
      // The centre pixel equals the model at the exact point under it (Fragment), and the
      // light behind the surface leaves only the ambient term everywhere.
      const dvec3 centre = c.Mesh.Points[0] + dvec3(2.0, 2.0, 0.0);
      if (f == ShadingFrequency::Fragment)
      {
        const dvec3 expected = Clamp01(BlinnPhong(centre, dvec3(0, 0, 1), c.Camera.Position,
          scene.Meshes[0].Material, scene.Lights, scene.Ambient));
        for (int k = 0; k < 3; ++k)
        {
          EXPECT_NEAR(img.Pixel(20, 20)[k], expected[k], 2e-3) << c.What;
        }
      }
      if (c.Light.Position.z < 0.0)
      {
        for (int j = 0; j < img.Height; ++j)
        {
          for (int i = 0; i < img.Width; ++i)
          {
            if (img.TriangleAt(i, j) >= 0)
            {
              EXPECT_NEAR(img.Pixel(i, j)[0], 0.1 * 0.25, 1e-6) << c.What;
            }
          }
        }
      }
    }
  }
}

TEST(ShadingReference, ZeroLengthInterpolatedNormalFallsBackToTheFace)
{
  // Opposite vertex normals on one triangle: their interpolation vanishes inside it.
  ReferenceScene scene;
  ReferenceMesh m;
  m.Points = { { -1, -1, 0 }, { 1, -1, 0 }, { 0, 1, 0 } };
  m.Normals = { { 0, 0, 1 }, { 0, 0, -1 }, { 0, 0, 1 } };
  m.Triangles = { { 0u, 1u, 2u } };
  m.Material = Shiny();
  scene.Meshes = { m };
  scene.Lights = { Point({ 0, 0, 2 }, 4.0) };
  ReferenceRenderer r;
  r.SetScene(scene);
  const ReferenceImage img =
    r.Render(LookAt({ 0, 0, 4 }, dvec3(0.0)), 81, 81, ShadingFrequency::Fragment);
  EXPECT_TRUE(AllFinite(img));
}

// The rasterizer's triangle at a pixel, rebuilt on the CPU (RayService::HitOnTriangle): the same
// triangle and barycentrics as the traced hit of the same ray (to float precision), near the
// origin and 1e5 away from it; a ray just outside the triangle is clamped onto it; bad ids and
// rays give no hit, a ray in the triangle's plane its centroid.
TEST(ShadingReference, HitOnTriangleMatchesTheTracedHit)
{
  for (const double offset : { 0.0, 1e5 })
  {
    const dvec3 c(offset, -offset, 0.5 * offset);
    ReferenceScene scene;
    scene.Meshes.push_back(Square(2.0, c + dvec3(0, 0, -1)));
    scene.Meshes.push_back(UVSphere(32, 16, 0.7, c));
    RayService rays;
    ASSERT_TRUE(rays.SetScene(scene));
    const dvec3 eye = c + dvec3(0.3, -0.4, 5.0);
    int checked = 0;
    for (int j = 0; j < 24; ++j)
    {
      for (int i = 0; i < 24; ++i)
      {
        const dvec3 target = c + dvec3(-1.5 + 3.0 * i / 23.0, -1.5 + 3.0 * j / 23.0, 0.0);
        const dvec3 d = glm::normalize(target - eye);
        PrimaryHit traced;
        RayCounts counts;
        rays.TracePrimary(&eye, &d, 1, &traced, counts);
        if (traced.Mesh < 0)
        {
          continue;
        }
        const int32_t global = rays.GetFirstTriangle(traced.Mesh) + int32_t(traced.Triangle);
        const PrimaryHit h = rays.HitOnTriangle(global, eye, d);
        ASSERT_EQ(h.Mesh, traced.Mesh);
        ASSERT_EQ(h.Triangle, traced.Triangle);
        for (int k = 0; k < 3; ++k)
        {
          EXPECT_NEAR(h.B[k], traced.B[k], 2e-5) << offset << " pixel " << i << "," << j;
        }
        const ShadePoint a = rays.FragmentShadePoint(h, eye, 1),
                         b = rays.FragmentShadePoint(traced, eye, 1);
        EXPECT_LT(glm::length(a.P - b.P), 1e-5);
        ++checked;
      }
    }
    EXPECT_GT(checked, 400);
    // Triangle 0 of the square (corners 0, 1, 2) lies below its diagonal y = x; a ray through a
    // point just above it is clamped onto triangle 0.
    const dvec3 outside = c + dvec3(-1.0, -0.9, -1.0);
    const dvec3 down(0.0, 0.0, -1.0);
    const dvec3 from = outside + dvec3(0.0, 0.0, 3.0);
    const PrimaryHit clamped = rays.HitOnTriangle(0, from, down);
    ASSERT_EQ(clamped.Mesh, 0);
    EXPECT_NEAR(clamped.B[0] + clamped.B[1] + clamped.B[2], 1.0, 1e-12);
    for (double b : clamped.B)
    {
      EXPECT_GE(b, 0.0);
    }
    EXPECT_EQ(rays.HitOnTriangle(-1, from, down).Mesh, -1);
    EXPECT_EQ(rays.HitOnTriangle(rays.GetNumberOfTriangles(), from, down).Mesh, -1);
    const dvec3 nan(std::nan(""), 0.0, 0.0);
    EXPECT_EQ(rays.HitOnTriangle(0, nan, down).Mesh, -1);
    EXPECT_EQ(rays.HitOnTriangle(0, from, nan).Mesh, -1);
    const PrimaryHit edgeOn = rays.HitOnTriangle(0, c + dvec3(-5.0, 0.0, -1.0), dvec3(1, 0, 0));
    ASSERT_EQ(edgeOn.Mesh, 0);
    EXPECT_NEAR(edgeOn.B[0], 1.0 / 3.0, 1e-12);
  }
}
