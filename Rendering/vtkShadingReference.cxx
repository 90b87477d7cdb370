// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingReference.h"

#include "vtkShadingFloat.h"
#include "vtkShadingTestHooks.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

namespace vtkShadingCore
{

glm::dvec3 ReferenceRenderer::Shade(
  const ShadePoint& sp, const glm::dvec3& eye, ReferenceImage& img) const
{
  const ReferenceScene& sc = this->Rays.GetScene();
  const ReferenceMesh& m = sc.Meshes[sp.Mesh];
  Visibility v;
  std::vector<double> lights;
  const int stride = this->Rays.GetVisibilityStride();
  if (stride > 0)
  {
    float values[64];
    std::vector<float> many; // only for scenes with more than 63 shadowed lights
    float* out = values;
    if (stride > 64)
    {
      many.resize(static_cast<size_t>(stride));
      out = many.data();
    }
    RayCounts counts;
    this->Rays.ComputeVisibility(&sp, &out, 1, counts);
    img.ShadowRays += counts.Shadow;
    img.AORays += counts.AO;
    img.SkippedRays += counts.Skipped;
    if (sc.Shadows)
    {
      lights.assign(out, out + sc.Lights.size());
      v.Lights = lights.data();
    }
    if (sc.AOSamples > 0 && sc.Terms.Ambient)
    {
      v.Ambient = out[stride - 1];
    }
  }
  return BlinnPhong(
    sp.P, sp.N, eye, m.Material, sc.Lights, sc.Ambient, sc.Terms, sc.MinDistance, v);
}

namespace
{
// The image loop's state: the camera frame, and the Face and Vertex colours computed once per
// triangle / vertex side and reused.
struct ImageLoop
{
  const ReferenceRenderer& Renderer;
  const RayService& Rays;
  ShadingFrequency Frequency;
  glm::dvec3 Eye, Forward, Right, Up;
  double TanHalf, Aspect;
  std::vector<glm::dvec3> FaceCache;
  std::vector<std::vector<glm::dvec3>> VertexCache;

  ImageLoop(const ReferenceRenderer& renderer, const ReferenceCamera& camera,
    const ReferenceImage& img, ShadingFrequency frequency)
    : Renderer(renderer)
    , Rays(renderer.GetRayService())
    , Frequency(frequency)
    , Eye(camera.Position)
    , Forward(glm::normalize(camera.FocalPoint - camera.Position))
  {
    this->Right = glm::normalize(glm::cross(this->Forward, camera.ViewUp));
    this->Up = glm::cross(this->Right, this->Forward);
    this->TanHalf = std::tan(0.5 * Radians(camera.ViewAngle));
    this->Aspect = static_cast<double>(img.Width) / img.Height;
    const ReferenceScene& sc = this->Rays.GetScene();
    this->FaceCache.assign(
      static_cast<size_t>(this->Rays.GetNumberOfTriangles()), glm::dvec3(-1.0));
    this->VertexCache.resize(sc.Meshes.size());
    for (size_t k = 0; k < sc.Meshes.size(); ++k)
    {
      this->VertexCache[k].assign(2 * sc.Meshes[k].Points.size(), glm::dvec3(-1.0));
    }
  }

  glm::dvec3 PixelDirection(const ReferenceImage& img, int i, int j) const
  {
    const double x = (2.0 * (i + 0.5) / img.Width - 1.0) * this->TanHalf * this->Aspect;
    const double y = (2.0 * (j + 0.5) / img.Height - 1.0) * this->TanHalf;
    return glm::normalize(this->Forward + x * this->Right + y * this->Up);
  }

  glm::dvec3 FaceColor(int32_t global, ReferenceImage& img)
  {
    glm::dvec3& cached = this->FaceCache[global];
    if (cached.x < 0.0)
    {
      cached =
        Clamp01(this->Renderer.Shade(this->Rays.FaceShadePoint(global, this->Eye), this->Eye, img));
    }
    return cached;
  }

  // As the GPU: each vertex is shaded with n for front-facing triangles and with -n for
  // back-facing ones (the fragment stage picks with gl_FrontFacing); the unclamped radiances are
  // interpolated and the result clamped.
  glm::dvec3 VertexColor(const PrimaryHit& hit, ReferenceImage& img)
  {
    const ReferenceMesh& m = this->Rays.GetScene().Meshes[hit.Mesh];
    const glm::u32vec3 tri = m.Triangles[hit.Triangle];
    const glm::dvec3 fn = FaceNormal(m, tri);
    const glm::dvec3 centroid = (m.Points[tri.x] + m.Points[tri.y] + m.Points[tri.z]) / 3.0;
    const bool back = glm::dot(fn, this->Eye - centroid) < 0.0;
    glm::dvec3 c(0.0);
    const unsigned ids[3] = { tri.x, tri.y, tri.z };
    for (int k = 0; k < 3; ++k)
    {
      glm::dvec3& cached = this->VertexCache[hit.Mesh][2 * ids[k] + (back ? 1 : 0)];
      if (cached.x < 0.0)
      {
        cached = this->Renderer.Shade(
          this->Rays.VertexShadePoint(hit.Mesh, ids[k], back, fn), this->Eye, img);
      }
      c += hit.B[k] * cached;
    }
    return Clamp01(c);
  }

  glm::dvec3 Color(const PrimaryHit& hit, size_t pix, ReferenceImage& img)
  {
    switch (this->Frequency)
    {
      case ShadingFrequency::Face:
        return this->FaceColor(
          this->Rays.GetFirstTriangle(hit.Mesh) + static_cast<int32_t>(hit.Triangle), img);
      case ShadingFrequency::Vertex:
        return this->VertexColor(hit, img);
      default:
      {
        const uint64_t key = static_cast<uint64_t>(pix) | (uint64_t(1) << 63);
        return Clamp01(
          this->Renderer.Shade(this->Rays.FragmentShadePoint(hit, this->Eye, key), this->Eye, img));
      }
    }
  }
};
}

ReferenceImage ReferenceRenderer::Render(
  const ReferenceCamera& camera, int width, int height, ShadingFrequency frequency) const
{
  ReferenceImage img;
  const long long w = std::max(0, width), h = std::max(0, height);
  if (w * h > kMaxReferencePixels)
  {
    img.Error = "an image of " + std::to_string(w) + " x " + std::to_string(h) +
      " pixels is over the reference renderer's limit of " + std::to_string(kMaxReferencePixels) +
      " pixels";
    return img;
  }
  try
  {
    TestHooks::MaybeFailAllocation();
    img.Width = static_cast<int>(w);
    img.Height = static_cast<int>(h);
    const size_t n = static_cast<size_t>(w * h);
    const glm::dvec3 background = Clamp01(this->Rays.GetScene().Background);
    img.RGB.resize(3 * n);
    for (size_t p = 0; p < n; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        img.RGB[3 * p + k] = static_cast<float>(background[k]);
      }
    }
    img.Triangle.assign(n, -1);
    img.Mesh.assign(n, -1);
    if (this->Rays.HasScene() && n > 0)
    {
      this->Trace(camera, frequency, img);
    }
  }
  catch (const std::bad_alloc&)
  {
    const std::string error =
      "out of memory for an image of " + std::to_string(w) + " x " + std::to_string(h) + " pixels";
    img = ReferenceImage();
    img.Error = error;
  }
  return img;
}

void ReferenceRenderer::Trace(
  const ReferenceCamera& camera, ShadingFrequency frequency, ReferenceImage& img) const
{
  ImageLoop loop(*this, camera, img, frequency);
  const std::vector<glm::dvec3> origins(static_cast<size_t>(img.Width), camera.Position);
  std::vector<glm::dvec3> directions(static_cast<size_t>(img.Width));
  std::vector<PrimaryHit> hits(static_cast<size_t>(img.Width));
  for (int j = 0; j < img.Height; ++j)
  {
    for (int i = 0; i < img.Width; ++i)
    {
      directions[i] = loop.PixelDirection(img, i, j);
    }
    RayCounts counts;
    this->Rays.TracePrimary(origins.data(), directions.data(), hits.size(), hits.data(), counts);
    img.Rays += counts.Primary;
    img.SkippedRays += counts.Skipped;
    for (int i = 0; i < img.Width; ++i)
    {
      const PrimaryHit& hit = hits[i];
      if (hit.Mesh < 0)
      {
        continue;
      }
      const size_t pix = static_cast<size_t>(j) * img.Width + i;
      img.Triangle[pix] =
        this->Rays.GetFirstTriangle(hit.Mesh) + static_cast<int32_t>(hit.Triangle);
      img.Mesh[pix] = hit.Mesh;
      const glm::dvec3 c = loop.Color(hit, pix, img);
      for (int k = 0; k < 3; ++k)
      {
        img.RGB[3 * pix + k] = static_cast<float>(c[k]);
      }
    }
  }
}

} // namespace vtkShadingCore
