// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingReference.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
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
  double Diagonal = 1.0;
  // Concatenated triangles: mesh index and triangle index within the mesh.
  std::vector<int32_t> TriMesh;
  std::vector<int32_t> TriLocal;
  std::vector<int32_t> TriFirst;         // first concatenated triangle of each mesh
  std::vector<uint64_t> VertexKeyOffset; // first concatenated vertex of each mesh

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
  in.TriFirst.clear();
  in.VertexKeyOffset.clear();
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
  in.Diagonal = lo.x <= hi.x ? glm::length(hi - lo) : 1.0;
  in.Scene = rtcNewScene(in.Device);
  rtcSetSceneBuildQuality(in.Scene, RTC_BUILD_QUALITY_HIGH);
  int32_t meshIndex = 0;
  uint64_t vertexBase = 0;
  for (const ReferenceMesh& m : scene.Meshes)
  {
    in.TriFirst.push_back(static_cast<int32_t>(in.TriMesh.size()));
    in.VertexKeyOffset.push_back(vertexBase);
    vertexBase += m.Points.size();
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

namespace
{
// Hands `rays` to one of Embree's stream queries, `trace(ctx, first, count)`, 256 at a time.
template <typename Ray, typename Trace>
void TraceInChunks(std::vector<Ray>& rays, Trace&& trace)
{
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  constexpr size_t chunk = 256;
  for (size_t b = 0; b < rays.size(); b += chunk)
  {
    trace(&ctx, rays.data() + b, static_cast<unsigned int>(std::min(chunk, rays.size() - b)));
  }
}

// The float next to f towards +inf (up) or -inf (std::nextafter without the library call).
inline float NextFloat(float f, bool up)
{
  if (!(f == f) ||
    f == (up ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity()))
  {
    return f;
  }
  if (f == 0.0f)
  {
    return up ? std::numeric_limits<float>::denorm_min()
              : -std::numeric_limits<float>::denorm_min();
  }
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits = (f > 0.0f) == up ? bits + 1 : bits - 1;
  std::memcpy(&f, &bits, sizeof bits);
  return f;
}

// Moves a point (re-centred frame, double) off the surface along the geometric normal ng by its
// error bound `err` (per component), to the side of `w`, and rounds it to float away from the
// surface: the spawned ray cannot re-hit the surface it starts on.
glm::dvec3 OffsetOrigin(
  const glm::dvec3& p, const glm::dvec3& err, const glm::dvec3& ng, const glm::dvec3& w)
{
  const double d = std::fabs(ng.x) * err.x + std::fabs(ng.y) * err.y + std::fabs(ng.z) * err.z;
  glm::dvec3 offset = d * ng;
  if (glm::dot(w, ng) < 0.0)
  {
    offset = -offset;
  }
  glm::dvec3 po = p + offset;
  glm::dvec3 out;
  for (int k = 0; k < 3; ++k)
  {
    float f = static_cast<float>(po[k]);
    if (offset[k] != 0.0)
    {
      f = NextFloat(f, offset[k] > 0.0);
    }
    out[k] = f;
  }
  return out;
}

// Van der Corput radical inverse in base 2.
double RadicalInverse2(uint32_t i)
{
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return static_cast<double>(i) * (1.0 / 4294967296.0);
}

double HashUnit(uint64_t x)
{
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return static_cast<double>(x >> 11) * (1.0 / 9007199254740992.0);
}
}

// The occlusion rays of one shading point, in order: one towards each light that casts a shadow
// and lights the point (n.l > 0), then the AO rays. `emit(org, dir, tfar, slot, blocked)` gets
// each finite ray (re-centred frame): `slot` is the light's index, or -1 for AO, and `blocked`
// the light's factor when the ray is occluded. Non-finite rays are counted in `skipped` and not
// emitted (their point stays unshadowed).
template <typename Emit>
void EmitOcclusionRays(const ReferenceScene& scene, double aoDistance, const glm::dvec3& pWorld,
  const glm::dvec3& pLocal, const glm::dvec3& err, const glm::dvec3& ng, const glm::dvec3& n,
  uint64_t pointKey, long long& skipped, Emit&& emit)
{
  auto finite = [](const glm::dvec3& v)
  {
    const float x = static_cast<float>(v.x), y = static_cast<float>(v.y),
                z = static_cast<float>(v.z);
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
  };
  auto send = [&](
                const glm::dvec3& org, const glm::dvec3& dir, double tfar, int slot, float blocked)
  {
    const float tf =
      tfar < 3.0e38 ? static_cast<float>(tfar) : std::numeric_limits<float>::infinity();
    if (!finite(org) || !finite(dir) || !(tf >= 0.0f))
    {
      ++skipped;
      return;
    }
    emit(org, dir, tf, slot, blocked);
  };
  if (scene.Shadows)
  {
    for (size_t li = 0; li < scene.Lights.size(); ++li)
    {
      const BlinnPhongLight& light = scene.Lights[li];
      glm::dvec3 l;
      double atten, r;
      if (!(light.ShadowAttenuation > 0.0) ||
        !LightGeometry(light, pWorld, scene.MinDistance, l, atten, &r) || !(glm::dot(n, l) > 0.0))
      {
        continue; // casts no shadow, or adds nothing here: no ray needed
      }
      // Up to (just short of) a positional light; to infinity towards a directional one.
      const double tfar = light.Positional ? r * (1.0 - 1e-7) : r;
      send(OffsetOrigin(pLocal, err, ng, l), l, tfar, static_cast<int>(li),
        static_cast<float>(1.0 - std::min(1.0, light.ShadowAttenuation)));
    }
  }
  if (scene.AOSamples > 0 && scene.Terms.Ambient)
  {
    // Orthonormal frame around the shading normal.
    const glm::dvec3 t0 = std::fabs(n.x) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 tu = glm::normalize(glm::cross(t0, n));
    const glm::dvec3 tv = glm::cross(n, tu);
    const double r1 = HashUnit(pointKey * 2 + 1), r2 = HashUnit(pointKey * 2 + 2);
    for (int s = 0; s < scene.AOSamples; ++s)
    {
      double u = (s + 0.5) / scene.AOSamples + r1,
             v = RadicalInverse2(static_cast<uint32_t>(s)) + r2;
      u -= std::floor(u);
      v -= std::floor(v);
      // Cosine-weighted: r = sqrt(u), phi = 2 pi v.
      const double r = std::sqrt(u), phi = 2.0 * 3.14159265358979323846 * v;
      const glm::dvec3 w =
        r * std::cos(phi) * tu + r * std::sin(phi) * tv + std::sqrt(std::max(0.0, 1.0 - u)) * n;
      send(OffsetOrigin(pLocal, err, ng, w), w, aoDistance, -1, 1.0f);
    }
  }
}

// Error bound (per component, re-centred frame) of sum_k b_k q_k with float vertices q_k.
static glm::dvec3 ErrorBound(const glm::dvec3 q[3], const double b[3])
{
  const double eps = std::numeric_limits<float>::epsilon();
  glm::dvec3 sum(0.0), mag(0.0);
  for (int k = 0; k < 3; ++k)
  {
    sum += b[k] * q[k];
    mag += std::fabs(b[k]) * glm::abs(q[k]);
  }
  return 4.0 * eps * mag + 2.0 * eps * glm::abs(sum);
}

glm::dvec3 ReferenceRenderer::Shade(
  const ShadePoint& sp, const glm::dvec3& eye, ReferenceImage& img) const
{
  const Internals& in = *this->Internal;
  const ReferenceScene& sc = in.Data;
  const ReferenceMesh& m = sc.Meshes[sp.Mesh];
  Visibility v;
  std::vector<double> lights;
  const int stride = this->GetVisibilityStride();
  if (stride > 0)
  {
    float values[64];
    std::vector<float> many;
    float* out = values;
    if (stride > 64)
    {
      many.resize(stride);
      out = many.data();
    }
    RayCounts counts;
    this->ComputeVisibility(&sp, &out, 1, counts);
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

void ReferenceRenderer::SetLighting(const ReferenceScene& lighting)
{
  ReferenceScene& d = this->Internal->Data;
  d.Lights = lighting.Lights;
  d.Ambient = lighting.Ambient;
  d.Background = lighting.Background;
  d.Terms = lighting.Terms;
  d.MinDistance = lighting.MinDistance;
  d.Shadows = lighting.Shadows;
  d.AOSamples = lighting.AOSamples;
  d.AODistance = lighting.AODistance;
}

int ReferenceRenderer::GetVisibilityStride() const
{
  const ReferenceScene& sc = this->Internal->Data;
  return (sc.Shadows ? static_cast<int>(sc.Lights.size()) : 0) +
    (sc.AOSamples > 0 && sc.Terms.Ambient ? 1 : 0);
}

void ReferenceRenderer::ComputeVisibility(const ShadePoint& sp, float* out, RayCounts& counts) const
{
  this->ComputeVisibility(&sp, &out, 1, counts);
}

void ReferenceRenderer::ComputeVisibility(
  const ShadePoint* points, float* const* out, size_t n, RayCounts& counts) const
{
  const Internals& in = *this->Internal;
  const ReferenceScene& sc = in.Data;
  const int stride = this->GetVisibilityStride();
  if (!in.Scene || stride == 0 || n == 0)
  {
    return;
  }
  const bool ao = sc.AOSamples > 0 && sc.Terms.Ambient;
  const double aoDistance = sc.AODistance > 0.0 ? sc.AODistance : 0.1 * in.Diagonal;
  // Every ray of the batch, then one rtcOccluded1M per chunk: Embree traces them in packets.
  struct Target
  {
    uint32_t Point;
    int32_t Slot; // light index, -1 for AO
    float Blocked;
  };
  // Per-thread buffers, kept between calls (no allocation per block).
  thread_local std::vector<RTCRay> rays;
  thread_local std::vector<Target> targets;
  thread_local std::vector<uint32_t> open;
  rays.clear();
  targets.clear();
  open.assign(ao ? n : 0, 0);
  for (size_t i = 0; i < n; ++i)
  {
    std::fill(out[i], out[i] + stride, 1.0f);
    const ShadePoint& sp = points[i];
    EmitOcclusionRays(sc, aoDistance, sp.P, sp.P - in.Center, sp.Error, sp.Ng, sp.N, sp.Key,
      counts.Skipped,
      [&](const glm::dvec3& org, const glm::dvec3& dir, float tfar, int slot, float blocked)
      {
        RTCRay ray;
        ray.org_x = static_cast<float>(org.x);
        ray.org_y = static_cast<float>(org.y);
        ray.org_z = static_cast<float>(org.z);
        ray.dir_x = static_cast<float>(dir.x);
        ray.dir_y = static_cast<float>(dir.y);
        ray.dir_z = static_cast<float>(dir.z);
        ray.tnear = 0.0f;
        ray.tfar = tfar;
        ray.time = 0.0f;
        ray.mask = 0xFFFFFFFFu;
        ray.id = 0;
        ray.flags = 0;
        rays.push_back(ray);
        targets.push_back({ static_cast<uint32_t>(i), slot, blocked });
      });
  }
  TraceInChunks(rays,
    [&](RTCIntersectContext* ctx, RTCRay* first, unsigned int count)
    { rtcOccluded1M(in.Scene, ctx, first, count, sizeof(RTCRay)); });
  for (size_t r = 0; r < rays.size(); ++r)
  {
    const Target& t = targets[r];
    const bool occluded = !(rays[r].tfar >= 0.0f); // Embree sets tfar to -inf on a hit
    if (t.Slot >= 0)
    {
      ++counts.Shadow;
      if (occluded)
      {
        out[t.Point][t.Slot] = t.Blocked;
      }
    }
    else
    {
      ++counts.AO;
      open[t.Point] += occluded ? 0 : 1;
    }
  }
  if (ao)
  {
    for (size_t i = 0; i < n; ++i)
    {
      out[i][stride - 1] = static_cast<float>(static_cast<double>(open[i]) / sc.AOSamples);
    }
  }
}

void ReferenceRenderer::OcclusionRays(
  const ShadePoint& sp, std::vector<OcclusionRay>& rays, RayCounts& counts) const
{
  const Internals& in = *this->Internal;
  const ReferenceScene& sc = in.Data;
  const double aoDistance = sc.AODistance > 0.0 ? sc.AODistance : 0.1 * in.Diagonal;
  EmitOcclusionRays(sc, aoDistance, sp.P, sp.P - in.Center, sp.Error, sp.Ng, sp.N, sp.Key,
    counts.Skipped,
    [&](const glm::dvec3& org, const glm::dvec3& dir, float tfar, int slot, float)
    {
      OcclusionRay r;
      for (int k = 0; k < 3; ++k)
      {
        r.Origin[k] = static_cast<float>(org[k]);
        r.Direction[k] = static_cast<float>(dir[k]);
      }
      r.TFar = tfar;
      r.Slot = slot;
      rays.push_back(r);
    });
}

glm::dvec3 ReferenceRenderer::GetCenter() const
{
  return this->Internal->Center;
}

int32_t ReferenceRenderer::GetNumberOfTriangles() const
{
  return static_cast<int32_t>(this->Internal->TriMesh.size());
}

int32_t ReferenceRenderer::GetFirstTriangle(int32_t mesh) const
{
  return this->Internal->TriFirst[mesh];
}

std::array<uint32_t, 3> ReferenceRenderer::TriangleVertices(int32_t global) const
{
  const Internals& in = *this->Internal;
  const glm::u32vec3 t = in.Data.Meshes[in.TriMesh[global]].Triangles[in.TriLocal[global]];
  return { t.x, t.y, t.z };
}

uint64_t ReferenceRenderer::VertexKey(int32_t mesh, uint32_t vertex, bool back) const
{
  return (2 * (this->Internal->VertexKeyOffset[mesh] + vertex) + (back ? 1 : 0)) |
    (uint64_t(1) << 62);
}

namespace
{
// The float (re-centred) vertices of a triangle, as Embree stores them.
void LocalCorners(
  const ReferenceMesh& m, const glm::u32vec3& tri, const glm::dvec3& center, glm::dvec3 q[3])
{
  const unsigned ids[3] = { tri.x, tri.y, tri.z };
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 d = m.Points[ids[k]] - center;
    q[k] = glm::dvec3(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  }
}
}

ReferenceRenderer::ShadePoint ReferenceRenderer::FaceShadePoint(
  int32_t global, const glm::dvec3& eye) const
{
  const Internals& in = *this->Internal;
  const int32_t meshIndex = in.TriMesh[global];
  const ReferenceMesh& m = in.Data.Meshes[meshIndex];
  const glm::u32vec3 tri = m.Triangles[in.TriLocal[global]];
  glm::dvec3 q[3];
  LocalCorners(m, tri, in.Center, q);
  const glm::dvec3 fn = FaceNormal(m, tri);
  const double third[3] = { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
  ShadePoint sp;
  sp.Mesh = meshIndex;
  sp.P = (m.Points[tri.x] + m.Points[tri.y] + m.Points[tri.z]) / 3.0;
  sp.Ng = fn;
  sp.N = TowardEye(fn, fn, sp.P, eye);
  sp.Error = ErrorBound(q, third);
  sp.Key = static_cast<uint64_t>(global);
  return sp;
}

ReferenceRenderer::ShadePoint ReferenceRenderer::VertexShadePoint(
  int32_t mesh, uint32_t vertex, bool back, const glm::dvec3& fallback) const
{
  const Internals& in = *this->Internal;
  const ReferenceMesh& m = in.Data.Meshes[mesh];
  const glm::dvec3 d = m.Points[vertex] - in.Center;
  const glm::dvec3 q(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  const double one[3] = { 1.0, 0.0, 0.0 };
  const glm::dvec3 qv[3] = { q, q, q };
  ShadePoint sp;
  sp.Mesh = mesh;
  sp.P = m.Points[vertex];
  const glm::dvec3 nv = SafeNormalize(m.Normals[vertex], fallback);
  sp.N = back ? -nv : nv;
  sp.Ng = sp.N; // a vertex has no face: offset along its normal
  sp.Error = ErrorBound(qv, one);
  sp.Key = this->VertexKey(mesh, vertex, back);
  return sp;
}

namespace
{
struct PrimaryHit
{
  int32_t Mesh = -1;
  uint32_t Triangle = 0;
  double B[3] = { 0.0, 0.0, 0.0 };
};

// A primary ray (re-centred origin, unit direction) for Embree; false when it is not finite or
// has no direction (Debian's Embree aborts on such rays).
bool MakePrimaryRay(const glm::dvec3& org, const glm::dvec3& dir, RTCRayHit& rh)
{
  rh.ray.org_x = static_cast<float>(org.x);
  rh.ray.org_y = static_cast<float>(org.y);
  rh.ray.org_z = static_cast<float>(org.z);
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
  return std::isfinite(rh.ray.org_x) && std::isfinite(rh.ray.org_y) &&
    std::isfinite(rh.ray.org_z) && std::isfinite(rh.ray.dir_x) && std::isfinite(rh.ray.dir_y) &&
    std::isfinite(rh.ray.dir_z) &&
    (rh.ray.dir_x != 0.0f || rh.ray.dir_y != 0.0f || rh.ray.dir_z != 0.0f);
}

// One primary ray (re-centred origin, unit direction); false when it is not finite or misses.
bool TracePrimary(RTCScene scene, const glm::dvec3& org, const glm::dvec3& dir, PrimaryHit& hit,
  ReferenceRenderer::RayCounts& counts)
{
  RTCRayHit rh;
  if (!MakePrimaryRay(org, dir, rh))
  {
    ++counts.Skipped;
    return false;
  }
  ++counts.Primary;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect1(scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
  {
    return false;
  }
  hit.Mesh = static_cast<int32_t>(rh.hit.geomID);
  hit.Triangle = rh.hit.primID;
  hit.B[1] = rh.hit.u;
  hit.B[2] = rh.hit.v;
  hit.B[0] = 1.0 - hit.B[1] - hit.B[2];
  return true;
}

ReferenceRenderer::ShadePoint FragmentPoint(const ReferenceMesh& m, int32_t meshIndex,
  const glm::u32vec3& tri, const double b[3], const glm::dvec3& center, const glm::dvec3& eye,
  uint64_t key)
{
  glm::dvec3 q[3];
  LocalCorners(m, tri, center, q);
  const glm::dvec3 fn = FaceNormal(m, tri);
  ReferenceRenderer::ShadePoint sp;
  sp.Mesh = meshIndex;
  sp.P = b[0] * m.Points[tri.x] + b[1] * m.Points[tri.y] + b[2] * m.Points[tri.z];
  const glm::dvec3 ni = b[0] * m.Normals[tri.x] + b[1] * m.Normals[tri.y] + b[2] * m.Normals[tri.z];
  sp.N = TowardEye(SafeNormalize(ni, fn), fn, sp.P, eye);
  sp.Ng = fn;
  sp.Error = ErrorBound(q, b);
  sp.Key = key;
  return sp;
}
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
  // Face and Vertex colours are computed once per triangle / vertex and reused.
  std::vector<glm::dvec3> faceCache(in.TriMesh.size(), glm::dvec3(-1.0));
  std::vector<std::vector<glm::dvec3>> vertexCache(in.Data.Meshes.size());
  for (size_t k = 0; k < in.Data.Meshes.size(); ++k)
  {
    vertexCache[k].assign(2 * in.Data.Meshes[k].Points.size(), glm::dvec3(-1.0));
  }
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
      PrimaryHit hit;
      RayCounts counts;
      const bool found = TracePrimary(in.Scene, origin, dir, hit, counts);
      img.Rays += counts.Primary;
      img.SkippedRays += counts.Skipped;
      if (!found)
      {
        continue;
      }
      const int32_t meshIndex = hit.Mesh;
      const ReferenceMesh& m = in.Data.Meshes[meshIndex];
      const int32_t global = in.TriFirst[meshIndex] + static_cast<int32_t>(hit.Triangle);
      img.Triangle[pix] = global;
      img.Mesh[pix] = meshIndex;
      const glm::u32vec3 tri = m.Triangles[hit.Triangle];
      glm::dvec3 c;
      const glm::dvec3 fn = FaceNormal(m, tri);
      if (frequency == ShadingFrequency::Face)
      {
        glm::dvec3& cached = faceCache[global];
        if (cached.x < 0.0)
        {
          cached = Clamp01(this->Shade(this->FaceShadePoint(global, eye), eye, img));
        }
        c = cached;
      }
      else if (frequency == ShadingFrequency::Vertex)
      {
        // As the GPU: each vertex is shaded with n for front-facing triangles and with -n for
        // back-facing ones (the fragment stage picks with gl_FrontFacing).
        const glm::dvec3 centroid = (m.Points[tri.x] + m.Points[tri.y] + m.Points[tri.z]) / 3.0;
        const bool back = glm::dot(fn, eye - centroid) < 0.0;
        c = glm::dvec3(0.0);
        const unsigned ids[3] = { tri.x, tri.y, tri.z };
        for (int k = 0; k < 3; ++k)
        {
          glm::dvec3& cached = vertexCache[meshIndex][2 * ids[k] + (back ? 1 : 0)];
          if (cached.x < 0.0)
          {
            cached = this->Shade(this->VertexShadePoint(meshIndex, ids[k], back, fn), eye, img);
          }
          c += hit.B[k] * cached;
        }
        // Unclamped vertex radiance is interpolated and the result clamped, as on the GPU.
        c = Clamp01(c);
      }
      else
      {
        const uint64_t key = static_cast<uint64_t>(pix) | (uint64_t(1) << 63);
        c = Clamp01(
          this->Shade(FragmentPoint(m, meshIndex, tri, hit.B, in.Center, eye, key), eye, img));
      }
      for (int k = 0; k < 3; ++k)
      {
        out[k] = static_cast<float>(c[k]);
      }
    }
  }
  return img;
}

void ReferenceRenderer::FragmentShadePoints(const glm::dvec3* origins, const glm::dvec3* directions,
  const uint64_t* keys, size_t n, ShadePoint* points, unsigned char* hit, RayCounts& counts) const
{
  const Internals& in = *this->Internal;
  std::fill(hit, hit + n, 0);
  if (!in.Scene || n == 0)
  {
    return;
  }
  std::vector<RTCRayHit> rays;
  std::vector<uint32_t> index;
  rays.reserve(n);
  index.reserve(n);
  for (size_t i = 0; i < n; ++i)
  {
    RTCRayHit rh;
    if (!MakePrimaryRay(origins[i] - in.Center, directions[i], rh))
    {
      ++counts.Skipped;
      continue;
    }
    rays.push_back(rh);
    index.push_back(static_cast<uint32_t>(i));
  }
  counts.Primary += static_cast<long long>(rays.size());
  TraceInChunks(rays,
    [&](RTCIntersectContext* ctx, RTCRayHit* first, unsigned int count)
    { rtcIntersect1M(in.Scene, ctx, first, count, sizeof(RTCRayHit)); });
  for (size_t r = 0; r < rays.size(); ++r)
  {
    const RTCRayHit& rh = rays[r];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    {
      continue;
    }
    const size_t i = index[r];
    const int32_t mesh = static_cast<int32_t>(rh.hit.geomID);
    const ReferenceMesh& m = in.Data.Meshes[mesh];
    const double b[3] = { 1.0 - double(rh.hit.u) - double(rh.hit.v), rh.hit.u, rh.hit.v };
    points[i] =
      FragmentPoint(m, mesh, m.Triangles[rh.hit.primID], b, in.Center, origins[i], keys[i]);
    hit[i] = 1;
  }
}

} // namespace vtkShadingCore
