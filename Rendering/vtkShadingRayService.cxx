// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingRayService.h"
#include "vtkShadingRayServiceInternals.h"

#include "vtkShadingFloat.h"
#include "vtkShadingPrimaryLayer.h"
#include "vtkShadingSampling.h"
#include "vtkShadingTestHooks.h"
#include "vtkShadingTransmission.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkShadingCore
{

namespace
{
const char* EmbreeErrorName(RTCError code)
{
  switch (code)
  {
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

// Embree's device error callback: the message goes to the service's error handler.
void OnEmbreeError(void* user, RTCError code, const char* message)
{
  const auto* in = static_cast<const RayService::ErrorHandler*>(user);
  if (in && *in)
  {
    (*in)(std::string("Embree: ") + EmbreeErrorName(code) + (message ? ": " : "") +
      (message ? message : ""));
  }
}
}

bool RayService::Internals::EnsureDevice()
{
  if (!this->Device)
  {
    const bool injected = TestHooks::Injected(TestHooks::DeviceCreation);
    this->Device = injected ? nullptr : rtcNewDevice(nullptr);
    if (!this->Device)
    {
      this->Report(std::string("Embree device creation failed (") +
        (injected ? "injected fault" : EmbreeErrorName(rtcGetDeviceError(nullptr))) + ")");
      return false;
    }
    ++TestHooks::LiveEmbreeDevices();
    rtcSetDeviceErrorFunction(this->Device, &OnEmbreeError, &this->OnError);
    this->FilterSupported =
      rtcGetDeviceProperty(this->Device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) != 0;
  }
  return true;
}

// Re-centres on the bounding-box centre of all finite points.
void RayService::Internals::Recentre(const ReferenceScene& scene)
{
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
  this->Center = lo.x <= hi.x ? 0.5 * (lo + hi) : glm::dvec3(0.0);
  this->Diagonal = lo.x <= hi.x ? glm::length(hi - lo) : 1.0;
}

void RayService::Internals::AddMesh(const ReferenceMesh& m, int32_t meshIndex)
{
  this->TriFirst.push_back(static_cast<int32_t>(this->TriMesh.size()));
  RTCGeometry geom = rtcNewGeometry(this->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // 3 floats per vertex plus 16 bytes of padding that Embree may read past the last vertex.
  float* v = static_cast<float*>(rtcSetNewGeometryBuffer(
    geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.Points.size() + 2));
  unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
    geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.Triangles.size()));
  if (v && idx)
  {
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      const glm::vec3 q = this->EmbreeVertex(m.Points[i]);
      v[3 * i] = q.x;
      v[3 * i + 1] = q.y;
      v[3 * i + 2] = q.z;
    }
    std::fill(v + 3 * m.Points.size(), v + 3 * (m.Points.size() + 2), 0.0f);
    for (size_t t = 0; t < m.Triangles.size(); ++t)
    {
      idx[3 * t] = m.Triangles[t].x;
      idx[3 * t + 1] = m.Triangles[t].y;
      idx[3 * t + 2] = m.Triangles[t].z;
    }
  }
  for (size_t t = 0; t < m.Triangles.size(); ++t)
  {
    this->TriMesh.push_back(meshIndex);
    this->TriLocal.push_back(static_cast<int32_t>(t));
  }
  const double a = std::isfinite(m.Opacity) ? std::min(1.0, std::max(0.0, m.Opacity)) : 1.0;
  this->Opacity.push_back(static_cast<float>(a));
  if (a < 1.0 && !this->FilterSupported)
  {
    this->Report("This Embree has no filter functions: translucent occluders block all light.");
  }
  if (this->Transmission)
  {
    // Translucent meshes transmit occlusion rays; primary rays may skip meshes (PrimaryLayer).
    rtcSetGeometryIntersectFilterFunction(geom, &PrimaryLayer::IntersectFilter);
    if (a < 1.0)
    {
      rtcSetGeometryOccludedFilterFunction(geom, &TransmissionQuery::OcclusionFilter);
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(this->Scene, geom, static_cast<unsigned>(meshIndex));
  rtcReleaseGeometry(geom);
}

RayService::RayService()
  : Internal(new Internals)
{
}

RayService::~RayService() = default;

void RayService::SetErrorHandler(ErrorHandler handler)
{
  this->Internal->OnError = std::move(handler);
}

bool RayService::SetScene(const ReferenceScene& scene)
{
  Internals& in = *this->Internal;
  in.ReleaseScene();
  in.ForgetShadowCulling();
  std::vector<Internals::Facing>().swap(in.Facings);
  std::vector<ShadowCulling::Ball>().swap(in.MeshBalls);
  in.MeshBallsBuilt = false;
  in.Data = scene;
  in.TriMesh.clear();
  in.TriLocal.clear();
  in.TriFirst.clear();
  in.Opacity.clear();
  in.Transmission = false;
  for (size_t k = 0; k < scene.Meshes.size(); ++k)
  {
    const ReferenceMesh& m = scene.Meshes[k];
    const size_t np = m.Points.size();
    const bool normalsOk = m.Normals.size() == np;
    const auto bad = std::find_if(m.Triangles.begin(), m.Triangles.end(),
      [np](const glm::u32vec3& t) { return t.x >= np || t.y >= np || t.z >= np; });
    if (!normalsOk || bad != m.Triangles.end() || np > 0xFFFFFFF0u)
    {
      in.Report("mesh " + std::to_string(k) + ": " +
        (normalsOk
            ? "triangle " + std::to_string(bad - m.Triangles.begin()) +
              " has a vertex id out of range [0, " + std::to_string(np) + ")"
            : std::to_string(m.Normals.size()) + " normals for " + std::to_string(np) + " points"));
      in.Data.Meshes.clear(); // nothing of it is ever indexed
      return false;
    }
  }
  if (!in.EnsureDevice())
  {
    in.Data.Meshes.clear();
    return false;
  }
  in.Recentre(scene);
  rtcGetDeviceError(in.Device); // forget an earlier error: only this build's count below
  in.Scene = rtcNewScene(in.Device);
  if (!in.Scene)
  {
    in.Data.Meshes.clear();
    return false; // the device's error function has reported why
  }
  ++TestHooks::LiveEmbreeScenes();
  rtcSetSceneBuildQuality(in.Scene, RTC_BUILD_QUALITY_HIGH);
  in.Transmission = in.FilterSupported &&
    std::any_of(scene.Meshes.begin(), scene.Meshes.end(),
      [](const ReferenceMesh& m) { return m.Opacity < 1.0; });
  for (size_t k = 0; k < scene.Meshes.size(); ++k)
  {
    in.AddMesh(scene.Meshes[k], static_cast<int32_t>(k));
  }
  rtcCommitScene(in.Scene);
  const bool injected = TestHooks::Injected(TestHooks::SceneCommit);
  if (rtcGetDeviceError(in.Device) != RTC_ERROR_NONE || injected)
  {
    if (injected)
    {
      in.Report("Embree scene commit failed (injected fault)");
    }
    in.ReleaseScene(); // reported by the error function; no half-built scene is traced
    in.Data.Meshes.clear();
    in.TriMesh.clear();
    in.TriLocal.clear();
    in.TriFirst.clear();
    return false;
  }
  ++this->BVHBuilds;
  return true;
}

void RayService::SetLighting(const ReferenceScene& lighting)
{
  Internals& in = *this->Internal;
  ReferenceScene& d = in.Data;
  d.Lights = lighting.Lights;
  d.Ambient = lighting.Ambient;
  d.Background = lighting.Background;
  d.Terms = lighting.Terms;
  d.MinDistance = lighting.MinDistance;
  d.Shadows = lighting.Shadows;
  d.AOSamples = lighting.AOSamples;
  d.AODistance = lighting.AODistance;
  if (!in.CullingKey.empty() && in.ShadowCullingKey() != in.CullingKey)
  {
    in.ForgetClassification(); // other lights: their pairs are classified again
  }
}

const ReferenceScene& RayService::GetScene() const
{
  return this->Internal->Data;
}

bool RayService::HasScene() const
{
  return this->Internal->Scene != nullptr;
}

namespace
{
// Hands `rays` to one of Embree's stream queries, `trace(ctx, first, count)`, 256 at a time.
// `context`: the query's context (default: a plain one).
template <typename Ray, typename Trace>
void TraceInChunks(std::vector<Ray>& rays, Trace&& trace, RTCIntersectContext* context = nullptr)
{
  RTCIntersectContext plain;
  rtcInitIntersectContext(&plain);
  RTCIntersectContext* ctx = context ? context : &plain;
  constexpr size_t chunk = 256;
  for (size_t b = 0; b < rays.size(); b += chunk)
  {
    trace(ctx, rays.data() + b, static_cast<unsigned int>(std::min(chunk, rays.size() - b)));
  }
}

// What one occlusion ray stands for: its point, the light's slot (-1 for AO) and the light's
// factor when the ray is occluded.
struct OcclusionTarget
{
  uint32_t Point;
  int32_t Slot;
  float Blocked;
  bool Proved = false; // shadow culling proved it blocked: not to be traced
};

// The occlusion rays of one shading point, in order: one towards each light that casts a shadow
// and lights the point (n.l > 0), then the AO rays. `emit(org, dir, tfar, target)` gets each
// finite ray (re-centred frame); non-finite rays are counted in `skipped` and not emitted (their
// point stays unshadowed). `unblocked`: the point's triangle's row of shadow culling (one cell
// mask per light; null: none): a light whose mask covers the point's cell needs no ray.
// `umbra`: the row of cells proved blocked: such a ray is emitted with target.Proved (its value
// is the blocked one; it is not to be traced).
template <typename Emit>
void EmitOcclusionRays(const ReferenceScene& scene, double aoDistance, const glm::dvec3& center,
  const ShadePoint& sp, uint32_t point, const uint32_t* unblocked, const uint32_t* umbra,
  RayCounts& counts, Emit&& emit)
{
  const glm::dvec3 pLocal = sp.P - center;
  // The point's error bound covers its own arithmetic, but Embree's float triangle test at a
  // ray origin on the surface errs by about eps times the coordinates' magnitude in every
  // direction: a surface with an exact float coordinate (a plane at local z = 0) has a zero
  // bound along its normal, and its rays would start on it. The bound is made isotropic (its
  // largest component in each) and at least 4 eps |p|inf.
  const double floor = 4.0 * std::numeric_limits<float>::epsilon() *
    std::max({ std::fabs(pLocal.x), std::fabs(pLocal.y), std::fabs(pLocal.z) });
  const glm::dvec3 error(std::max({ floor, sp.Error.x, sp.Error.y, sp.Error.z }));
  auto send = [&](const glm::dvec3& org, const glm::dvec3& dir, double tfar, int slot,
                float blocked, bool proved)
  {
    const float tf = RayExtent(tfar);
    if (!IsInEmbreeRange(org) || !IsInEmbreeRange(dir) || !IsValidRayExtent(tf))
    {
      ++counts.Skipped;
      return;
    }
    counts.Culled += proved ? 1 : 0;
    counts.Umbra += proved ? 1 : 0;
    emit(org, dir, tf, OcclusionTarget{ point, slot, blocked, proved });
  };
  auto covers = [&](const uint32_t* masks, size_t li) { return CellCovered(masks, li, sp.Cell); };
  if (scene.Shadows)
  {
    for (size_t li = 0; li < scene.Lights.size(); ++li)
    {
      const BlinnPhongLight& light = scene.Lights[li];
      glm::dvec3 l;
      double tfar;
      if (!NeedsShadowRay(light, sp.P, sp.N, scene.MinDistance, l, tfar))
      {
        continue; // casts no shadow, or adds nothing here: no ray needed
      }
      if (covers(unblocked, li))
      {
        ++counts.Culled; // nothing can block it: visible
        continue;
      }
      // In an umbra the ray is built (it may be out of range, hence skipped) but not traced.
      send(OffsetRayOrigin(pLocal, error, sp.Ng, l), l, tfar, static_cast<int>(li),
        BlockedFactor(light), covers(umbra, li));
    }
  }
  if (scene.AOSamples > 0 && scene.Terms.Ambient)
  {
    const CosineHemisphere hemisphere(sp.N, sp.Key, scene.AOSamples);
    for (int s = 0; s < scene.AOSamples; ++s)
    {
      const glm::dvec3 w = hemisphere(s);
      send(OffsetRayOrigin(pLocal, error, sp.Ng, w), w, aoDistance, -1, 1.0f, false);
    }
  }
}

RTCRay MakeOcclusionRay(const glm::dvec3& org, const glm::dvec3& dir, float tfar)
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
  return ray;
}
}

int RayService::GetVisibilityStride() const
{
  const ReferenceScene& sc = this->Internal->Data;
  return (sc.Shadows ? static_cast<int>(sc.Lights.size()) : 0) +
    (sc.AOSamples > 0 && sc.Terms.Ambient ? 1 : 0);
}

void RayService::ComputeVisibility(
  const ShadePoint* points, float* const* out, size_t n, RayCounts& counts) const
{
  const Internals& in = *this->Internal;
  const ReferenceScene& sc = in.Data;
  const int stride = this->GetVisibilityStride();
  if (stride == 0 || n == 0)
  {
    return;
  }
  for (size_t i = 0; i < n; ++i)
  {
    std::fill(out[i], out[i] + stride, 1.0f);
  }
  if (!in.Scene)
  {
    return;
  }
  const bool ao = sc.AOSamples > 0 && sc.Terms.Ambient;
  // Per-thread buffers, kept between calls (no allocation per block).
  thread_local std::vector<RTCRay> rays;
  thread_local std::vector<OcclusionTarget> targets;
  thread_local std::vector<uint32_t> traced; // AO rays traced per point (the others: skipped)
  rays.clear();
  targets.clear();
  traced.assign(ao ? n : 0, 0);
  const double aoDistance = in.AODistance();
  const size_t lights = sc.Lights.size();
  const size_t culled = lights > 0 ? in.Unblocked.size() / lights : 0; // triangles classified
  for (size_t i = 0; i < n; ++i)
  {
    const int32_t tri = points[i].Triangle;
    const bool known = tri >= 0 && static_cast<size_t>(tri) < culled;
    const size_t at = static_cast<size_t>(tri) * lights;
    const uint32_t* row = known ? in.Unblocked.data() + at : nullptr;
    const uint32_t* umbra = known && !in.Umbra.empty() ? in.Umbra.data() + at : nullptr;
    EmitOcclusionRays(sc, aoDistance, in.Center, points[i], static_cast<uint32_t>(i), row, umbra,
      counts,
      [&](const glm::dvec3& org, const glm::dvec3& dir, float tfar, const OcclusionTarget& t)
      {
        if (t.Proved)
        {
          out[t.Point][t.Slot] = ShadowValue(t.Blocked, 0.0f); // what its ray would find
          return;
        }
        rays.push_back(MakeOcclusionRay(org, dir, tfar));
        targets.push_back(t);
      });
  }
  // Every ray of the batch, then one rtcOccluded1M per chunk: Embree traces them in packets.
  thread_local TransmissionQuery transmission;
  TraceInChunks(
    rays,
    [&](RTCIntersectContext* ctx, RTCRay* first, unsigned int count)
    { rtcOccluded1M(in.Scene, ctx, first, count, sizeof(RTCRay)); },
    in.Transmission ? transmission.Begin(rays, in.Opacity.data()) : nullptr);
  thread_local std::vector<float> open;
  open.assign(ao ? n : 0, 0.0f);
  for (size_t r = 0; r < rays.size(); ++r)
  {
    const OcclusionTarget& t = targets[r];
    // Embree sets tfar to -inf on a hit; else the ray carries its transmission (1: nothing).
    const float passed =
      !(rays[r].tfar >= 0.0f) ? 0.0f : (in.Transmission ? transmission.Transmission(r) : 1.0f);
    if (t.Slot >= 0)
    {
      ++counts.Shadow;
      if (passed < 1.0f)
      {
        out[t.Point][t.Slot] = ShadowValue(t.Blocked, passed);
      }
    }
    else
    {
      ++counts.AO;
      open[t.Point] += passed;
      ++traced[t.Point];
    }
  }
  if (ao)
  {
    for (size_t i = 0; i < n; ++i)
    {
      // A skipped AO ray (not finite, or out of Embree's range) counts as unoccluded, as a
      // skipped shadow ray leaves its light unshadowed.
      const uint32_t skipped = static_cast<uint32_t>(sc.AOSamples) - traced[i];
      out[i][stride - 1] =
        static_cast<float>(static_cast<double>(open[i] + skipped) / sc.AOSamples);
    }
  }
}

void RayService::OcclusionRays(
  const ShadePoint& sp, std::vector<OcclusionRay>& rays, RayCounts& counts) const
{
  const Internals& in = *this->Internal;
  EmitOcclusionRays(in.Data, in.AODistance(), in.Center, sp, 0, nullptr, nullptr, counts,
    [&](const glm::dvec3& org, const glm::dvec3& dir, float tfar, const OcclusionTarget& t)
    {
      OcclusionRay r;
      for (int k = 0; k < 3; ++k)
      {
        r.Origin[k] = static_cast<float>(org[k]);
        r.Direction[k] = static_cast<float>(dir[k]);
      }
      r.TFar = tfar;
      r.Slot = t.Slot;
      rays.push_back(r);
    });
}

bool RayService::HasTransmission() const
{
  return this->Internal->Transmission;
}

glm::dvec3 RayService::GetCenter() const
{
  return this->Internal->Center;
}

int32_t RayService::GetNumberOfTriangles() const
{
  return static_cast<int32_t>(this->Internal->TriMesh.size());
}

int32_t RayService::GetFirstTriangle(int32_t mesh) const
{
  return this->Internal->TriFirst[mesh];
}

int32_t RayService::GetEndTriangle(int32_t mesh) const
{
  const Internals& in = *this->Internal;
  return static_cast<size_t>(mesh) + 1 < in.TriFirst.size() ? in.TriFirst[mesh + 1]
                                                            : this->GetNumberOfTriangles();
}

std::array<uint32_t, 3> RayService::TriangleVertices(int32_t global) const
{
  const Internals& in = *this->Internal;
  const glm::u32vec3 t = in.Data.Meshes[in.TriMesh[global]].Triangles[in.TriLocal[global]];
  return { t.x, t.y, t.z };
}

namespace
{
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
  return IsInEmbreeRange(org) && IsInEmbreeRange(dir) &&
    (rh.ray.dir_x != 0.0f || rh.ray.dir_y != 0.0f || rh.ray.dir_z != 0.0f);
}
}

void RayService::TracePrimary(const glm::dvec3* origins, const glm::dvec3* directions, size_t n,
  PrimaryHit* hits, RayCounts& counts, int32_t layer) const
{
  const Internals& in = *this->Internal;
  std::fill(hits, hits + n, PrimaryHit());
  if (!in.Scene || n == 0)
  {
    return;
  }
  thread_local std::vector<RTCRayHit> rays;
  thread_local std::vector<uint32_t> index;
  rays.clear();
  index.clear();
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
  PrimaryLayer query; // the filters of a scene with translucent meshes read it
  TraceInChunks(
    rays,
    [&](RTCIntersectContext* ctx, RTCRayHit* first, unsigned int count)
    { rtcIntersect1M(in.Scene, ctx, first, count, sizeof(RTCRayHit)); },
    query.Begin(in.Opacity.data(), layer));
  for (size_t r = 0; r < rays.size(); ++r)
  {
    const RTCRayHit& rh = rays[r];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    {
      continue;
    }
    // Vertices within Embree's range can still overflow its float arithmetic (products of
    // coordinates near 1e18): a hit without finite barycentrics is no usable hit (counted as
    // skipped), so no NaN reaches the shading.
    if (!std::isfinite(rh.hit.u) || !std::isfinite(rh.hit.v) || !std::isfinite(rh.ray.tfar))
    {
      ++counts.Skipped;
      continue;
    }
    PrimaryHit& h = hits[index[r]];
    h.Mesh = static_cast<int32_t>(rh.hit.geomID);
    h.Triangle = rh.hit.primID;
    h.B[0] = 1.0 - double(rh.hit.u) - double(rh.hit.v);
    h.B[1] = rh.hit.u;
    h.B[2] = rh.hit.v;
  }
}

} // namespace vtkShadingCore
