// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingReference.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vtkShadingCore
{

struct ReferenceRenderer::Internals
{
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  ReferenceScene Data;
  glm::dvec3 Center{ 0.0 };
  // Concatenated triangles: mesh index and triangle index within the mesh.
  std::vector<int32_t> TriMesh;
  std::vector<int32_t> TriLocal;

  void Release()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
      this->Scene = nullptr;
    }
  }
  ~Internals()
  {
    this->Release();
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
    }
  }
};

ReferenceRenderer::ReferenceRenderer()
  : Internal(new Internals)
{
}

ReferenceRenderer::~ReferenceRenderer() = default;

void ReferenceRenderer::SetScene(const ReferenceScene& scene)
{
  Internals& in = *this->Internal;
  in.Release();
  in.Data = scene;
  in.TriMesh.clear();
  in.TriLocal.clear();
  if (!in.Device)
  {
    in.Device = rtcNewDevice(nullptr);
    if (!in.Device)
    {
      throw std::runtime_error("vtkShadingReference: Embree device creation failed");
    }
  }
  // Re-centre on the bounding-box centre of all finite points.
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const ReferenceMesh& m : scene.Meshes)
  {
    for (const glm::dvec3& p : m.Points)
    {
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
  }
  in.Center = lo.x <= hi.x ? 0.5 * (lo + hi) : glm::dvec3(0.0);
  in.Scene = rtcNewScene(in.Device);
  rtcSetSceneBuildQuality(in.Scene, RTC_BUILD_QUALITY_HIGH);
  int32_t meshIndex = 0;
  for (const ReferenceMesh& m : scene.Meshes)
  {
    RTCGeometry geom = rtcNewGeometry(in.Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // 3 floats per vertex plus 16 bytes of padding that Embree may read past the last vertex.
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.Points.size() + 2));
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      const glm::dvec3 q = m.Points[i] - in.Center;
      v[3 * i] = static_cast<float>(q.x);
      v[3 * i + 1] = static_cast<float>(q.y);
      v[3 * i + 2] = static_cast<float>(q.z);
    }
    std::fill(v + 3 * m.Points.size(), v + 3 * (m.Points.size() + 2), 0.0f);
    unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.Triangles.size()));
    for (size_t t = 0; t < m.Triangles.size(); ++t)
    {
      idx[3 * t] = m.Triangles[t].x;
      idx[3 * t + 1] = m.Triangles[t].y;
      idx[3 * t + 2] = m.Triangles[t].z;
      in.TriMesh.push_back(meshIndex);
      in.TriLocal.push_back(static_cast<int32_t>(t));
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(in.Scene, geom, static_cast<unsigned>(meshIndex));
    rtcReleaseGeometry(geom);
    ++meshIndex;
  }
  rtcCommitScene(in.Scene);
  ++this->BVHBuilds;
}

namespace
{
glm::dvec3 FaceNormal(const ReferenceMesh& m, const glm::u32vec3& t)
{
  const glm::dvec3 c = glm::cross(m.Points[t.y] - m.Points[t.x], m.Points[t.z] - m.Points[t.x]);
  const double l2 = glm::dot(c, c);
  return l2 > 0.0 ? c / std::sqrt(l2) : glm::dvec3(0.0, 0.0, 1.0);
}

// Flips n to face the eye (VTK's two-sided lighting) when `facing` points away from it.
glm::dvec3 TowardEye(
  const glm::dvec3& n, const glm::dvec3& facing, const glm::dvec3& p, const glm::dvec3& eye)
{
  return glm::dot(facing, eye - p) < 0.0 ? -n : n;
}
}

glm::dvec3 ReferenceRenderer::FaceColor(int32_t triangle, const glm::dvec3& eye) const
{
  const Internals& in = *this->Internal;
  const ReferenceMesh& m = in.Data.Meshes[in.TriMesh[triangle]];
  const glm::u32vec3 t = m.Triangles[in.TriLocal[triangle]];
  const glm::dvec3 centroid = (m.Points[t.x] + m.Points[t.y] + m.Points[t.z]) / 3.0;
  const glm::dvec3 fn = FaceNormal(m, t);
  const glm::dvec3 n = TowardEye(fn, fn, centroid, eye);
  return Clamp01(BlinnPhong(centroid, n, eye, m.Material, in.Data.Lights, in.Data.Ambient,
    in.Data.Terms, in.Data.MinDistance));
}

ReferenceImage ReferenceRenderer::Render(
  const ReferenceCamera& camera, int width, int height, ShadingFrequency frequency) const
{
  const Internals& in = *this->Internal;
  ReferenceImage img;
  img.Width = std::max(0, width);
  img.Height = std::max(0, height);
  const size_t n = static_cast<size_t>(img.Width) * img.Height;
  img.RGB.assign(3 * n, 0.0f);
  img.Triangle.assign(n, -1);
  img.Mesh.assign(n, -1);
  if (!in.Scene || n == 0)
  {
    return img;
  }
  const glm::dvec3 eye = camera.Position;
  const glm::dvec3 f = glm::normalize(camera.FocalPoint - camera.Position);
  const glm::dvec3 r = glm::normalize(glm::cross(f, camera.ViewUp));
  const glm::dvec3 u = glm::cross(r, f);
  const double t = std::tan(0.5 * camera.ViewAngle * 3.14159265358979323846 / 180.0);
  const double aspect = static_cast<double>(img.Width) / img.Height;
  const glm::dvec3 origin = eye - in.Center;
  std::vector<glm::dvec3> faceCache(in.TriMesh.size(), glm::dvec3(-1.0));

  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (int j = 0; j < img.Height; ++j)
  {
    for (int i = 0; i < img.Width; ++i)
    {
      const size_t pix = static_cast<size_t>(j) * img.Width + i;
      float* out = &img.RGB[3 * pix];
      for (int k = 0; k < 3; ++k)
      {
        out[k] = static_cast<float>(in.Data.Background[k]);
      }
      const double x = (2.0 * (i + 0.5) / img.Width - 1.0) * t * aspect;
      const double y = (2.0 * (j + 0.5) / img.Height - 1.0) * t;
      const glm::dvec3 dir = glm::normalize(f + x * r + y * u);
      RTCRayHit rh;
      rh.ray.org_x = static_cast<float>(origin.x);
      rh.ray.org_y = static_cast<float>(origin.y);
      rh.ray.org_z = static_cast<float>(origin.z);
      rh.ray.dir_x = static_cast<float>(dir.x);
      rh.ray.dir_y = static_cast<float>(dir.y);
      rh.ray.dir_z = static_cast<float>(dir.z);
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.time = 0.0f;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      if (!(std::isfinite(rh.ray.org_x) && std::isfinite(rh.ray.org_y) &&
            std::isfinite(rh.ray.org_z) && std::isfinite(rh.ray.dir_x) &&
            std::isfinite(rh.ray.dir_y) && std::isfinite(rh.ray.dir_z)))
      {
        ++img.SkippedRays;
        continue;
      }
      ++img.Rays;
      rtcIntersect1(in.Scene, &ctx, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
      {
        continue;
      }
      const int32_t meshIndex = static_cast<int32_t>(rh.hit.geomID);
      const ReferenceMesh& m = in.Data.Meshes[meshIndex];
      int32_t global = 0;
      for (int32_t k = 0; k < meshIndex; ++k)
      {
        global += static_cast<int32_t>(in.Data.Meshes[k].Triangles.size());
      }
      global += static_cast<int32_t>(rh.hit.primID);
      img.Triangle[pix] = global;
      img.Mesh[pix] = meshIndex;
      const glm::u32vec3 tri = m.Triangles[rh.hit.primID];
      const double b1 = rh.hit.u, b2 = rh.hit.v, b0 = 1.0 - b1 - b2;
      glm::dvec3 c;
      if (frequency == ShadingFrequency::Face)
      {
        glm::dvec3& cached = faceCache[global];
        if (cached.x < 0.0)
        {
          cached = this->FaceColor(global, eye);
        }
        c = cached;
      }
      else
      {
        const glm::dvec3 fn = FaceNormal(m, tri);
        const glm::dvec3 p = b0 * m.Points[tri.x] + b1 * m.Points[tri.y] + b2 * m.Points[tri.z];
        if (frequency == ShadingFrequency::Vertex)
        {
          c = glm::dvec3(0.0);
          const unsigned ids[3] = { tri.x, tri.y, tri.z };
          const double w[3] = { b0, b1, b2 };
          for (int k = 0; k < 3; ++k)
          {
            const glm::dvec3& pv = m.Points[ids[k]];
            const glm::dvec3 nv = SafeNormalize(m.Normals[ids[k]], fn);
            const glm::dvec3 col = Clamp01(BlinnPhong(pv, TowardEye(nv, nv, pv, eye), eye,
              m.Material, in.Data.Lights, in.Data.Ambient, in.Data.Terms, in.Data.MinDistance));
            c += w[k] * col;
          }
        }
        else
        {
          const glm::dvec3 ni =
            b0 * m.Normals[tri.x] + b1 * m.Normals[tri.y] + b2 * m.Normals[tri.z];
          const glm::dvec3 nn = TowardEye(SafeNormalize(ni, fn), fn, p, eye);
          c = Clamp01(BlinnPhong(p, nn, eye, m.Material, in.Data.Lights, in.Data.Ambient,
            in.Data.Terms, in.Data.MinDistance));
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        out[k] = static_cast<float>(c[k]);
      }
    }
  }
  return img;
}

} // namespace vtkShadingCore
