// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-bench-visibility: throughput of vtkLightVisibility (light as data, at the points)
 * against raw Embree rtcOccluded1M on the same rays, in one run.
 *
 * Scene: the shipped bunny, Loop-subdivided four times (941 k triangles), on a triangulated
 * 720 x 720 ground plane, appended into one receiver mesh (about 1 M points) with vtkVertexNormals
 * normals; the receivers occlude themselves (no port 1). Three configurations: 1 positional light,
 * 4 positional lights (cone angle 180), and ambient occlusion with 16 rays and no light.
 *
 * For each configuration (medians of repeated runs, round-robin):
 *   - cold: the wall time of vtkLightVisibility::Update() after the receivers changed, everything
 *     included (copying the points, BVH build, shading points, rays, arrays);
 *   - filter: Update() re-executed on the same geometry (the filter keeps its scene: rays and
 *     arrays), per million receiver points, and its rays (GetNumberOfRaysLastExecute()) per second;
 *   - stage: vtkShadingCore::RayService::ComputeVisibility over the same shading points in blocks
 *     of 256 (the filter's stage 3 without the arrays), on a service built once;
 *   - raw rtcOccluded1M: the same rays in chunks of M, in vtkSMPTools::For, on a plain Embree
 *     scene of the same re-centred float vertices;
 * and, for context, the BVH build of the same triangles (RayService::SetScene, which the filter
 * runs when its geometry changes). The rays are reconstructed as the filter builds them, through
 * the same ray service: SetScene of the same triangles with the same lights,
 * RayService::VertexShadePoint per point, then RayService::OcclusionRays (stored as RTCRay arrays,
 * untimed). The program exits with status 1 unless the filter, the stage and the reconstruction
 * trace exactly as many rays and the raw trace agrees with the filter's LightVisibility and
 * AmbientOcclusion on all but 0.1 % of them.
 *
 * Usage: vtkshading-bench-visibility [--quick] [--reps N] [--chunk M] [--threads N]
 */
#include "vtkLightVisibility.h"
#include "vtkShadingBenchEmbree.h"
#include "vtkShadingRayService.h"
#include "vtkShadingTiming.h"
#include "vtkVertexNormals.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using vtkShadingCore::RayService;
using vtkShadingExamples::CPUModel;
using vtkShadingExamples::Median;
using vtkShadingExamples::TimeMs;

struct Args
{
  bool Quick = false;
  int Reps = 5;
  int Chunk = 256;
};

Args ParseArgs(int argc, char* argv[])
{
  Args a;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      a.Quick = true;
    }
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
    {
      a.Reps = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--chunk") && i + 1 < argc)
    {
      a.Chunk = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      vtkSMPTools::Initialize(std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--quick] [--reps N] [--chunk M] [--threads N]\n", argv[0]);
      std::exit(2);
    }
  }
  if (a.Quick)
  {
    a.Reps = std::min(a.Reps, 2);
  }
  return a;
}

// The receivers: the bunny (Loop-subdivided `levels` times) on a `res` x `res` ground plane
// (y up), one mesh with vtkVertexNormals normals.
vtkSmartPointer<vtkPolyData> MakeReceivers(int levels, int res, double bounds[6])
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputConnection(reader->GetOutputPort());
  loop->SetNumberOfSubdivisions(levels);
  loop->Update();
  loop->GetOutput()->GetBounds(bounds);
  const double mx = 0.5 * (bounds[0] + bounds[1]), mz = 0.5 * (bounds[4] + bounds[5]);
  const double extent = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double half = 0.75 * extent, y0 = bounds[2] - 1e-3 * extent;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(mx - half, y0, mz + half);
  plane->SetPoint1(mx + half, y0, mz + half);
  plane->SetPoint2(mx - half, y0, mz - half);
  plane->SetResolution(res, res);
  vtkNew<vtkTriangleFilter> ground;
  ground->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkAppendPolyData> append;
  append->AddInputConnection(loop->GetOutputPort());
  append->AddInputConnection(ground->GetOutputPort());
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputConnection(append->GetOutputPort());
  normals->Update();
  return normals->GetOutput();
}

// The scene vtkLightVisibility builds for `receivers` (at the points, no occluders): its
// triangles, its unit normals, its lights (positional, unrestricted, shadows on) and AO.
vtkShadingCore::ReferenceScene FilterScene(
  vtkPolyData* receivers, const std::vector<vtkLight*>& lights, int aoSamples)
{
  vtkShadingCore::ReferenceMesh m;
  vtkDataArray* normals = receivers->GetPointData()->GetNormals();
  const vtkIdType np = receivers->GetNumberOfPoints();
  m.Points.resize(np);
  m.Normals.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3], n[3];
    receivers->GetPoint(i, p);
    normals->GetTuple(i, n);
    m.Points[i] = glm::dvec3(p[0], p[1], p[2]);
    const glm::dvec3 nv(n[0], n[1], n[2]);
    m.Normals[i] = nv / std::sqrt(glm::dot(nv, nv)); // as the filter normalises them
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = receivers->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    m.Triangles.emplace_back(
      static_cast<uint32_t>(ids[0]), static_cast<uint32_t>(ids[1]), static_cast<uint32_t>(ids[2]));
  }
  vtkShadingCore::ReferenceScene scene;
  scene.Meshes.push_back(std::move(m));
  for (vtkLight* light : lights)
  {
    vtkShadingCore::BlinnPhongLight l;
    const double* p = light->GetPosition();
    l.Positional = true;
    l.Position = glm::dvec3(p[0], p[1], p[2]);
    l.DiffuseI = glm::dvec3(light->GetIntensity());
    l.ShadowAttenuation = 1.0;
    scene.Lights.push_back(l);
  }
  scene.Shadows = !lights.empty();
  scene.Terms.Ambient = aoSamples > 0;
  scene.AOSamples = aoSamples;
  return scene;
}

// One configuration: its filter, its ray service and shading points (for the stage), and the
// reconstructed rays (for raw Embree) with, per ray, its point and light slot (-1: AO).
struct Config
{
  std::string Name;
  int Lights = 0;
  int AO = 0;
  vtkNew<vtkLightVisibility> Filter;
  RayService Service;
  std::vector<vtkShadingCore::ShadePoint> Points;
  std::vector<RTCRay> Rays;
  std::vector<float> TFar0;
  std::vector<uint32_t> RayPoint;
  std::vector<int32_t> RaySlot;
  long long ServiceRays = 0;
  std::vector<double> FilterMs, ColdMs, StageMs, RawMs;
  std::vector<unsigned char> Occluded; // of the last raw trace
};

// Shading points as the filter makes them, and their occlusion rays (the filter's order).
void Reconstruct(Config& c, vtkIdType np)
{
  c.Points.resize(static_cast<size_t>(np));
  vtkShadingCore::RayCounts counts;
  std::vector<vtkShadingCore::OcclusionRay> pointRays;
  for (vtkIdType i = 0; i < np; ++i)
  {
    c.Points[i] = c.Service.VertexShadePoint(0, static_cast<uint32_t>(i), false, glm::dvec3(0.0));
    pointRays.clear();
    c.Service.OcclusionRays(c.Points[i], pointRays, counts);
    for (const vtkShadingCore::OcclusionRay& o : pointRays)
    {
      c.Rays.push_back(vtkShadingBench::ToRTCRay(o));
      c.TFar0.push_back(o.TFar);
      c.RayPoint.push_back(static_cast<uint32_t>(i));
      c.RaySlot.push_back(o.Slot);
    }
  }
}

// The stage: ComputeVisibility over the points in blocks of 256 per call. Returns ms.
double RunStage(Config& c, long long& rays)
{
  const int stride = std::max(1, c.Service.GetVisibilityStride());
  const vtkIdType n = static_cast<vtkIdType>(c.Points.size());
  std::atomic<long long> total(0);
  const double ms = TimeMs(
    [&]
    {
      vtkSMPTools::For(0, n, 1024,
        [&](vtkIdType p0, vtkIdType p1)
        {
          std::vector<float> values(256 * static_cast<size_t>(stride));
          std::vector<float*> out(256);
          for (size_t k = 0; k < out.size(); ++k)
          {
            out[k] = values.data() + k * stride;
          }
          vtkShadingCore::RayCounts counts;
          for (vtkIdType p = p0; p < p1; p += 256)
          {
            const size_t m = static_cast<size_t>(std::min<vtkIdType>(256, p1 - p));
            c.Service.ComputeVisibility(c.Points.data() + p, out.data(), m, counts);
          }
          total += counts.Total();
        });
    });
  rays = total;
  return ms;
}

// Raw rtcOccluded1M over the stored rays (tfar restored first, untimed). Returns ms.
double RunRaw(RTCScene rtc, Config& c, int chunk)
{
  std::vector<RTCRay>& rays = c.Rays;
  for (size_t i = 0; i < rays.size(); ++i)
  {
    rays[i].tfar = c.TFar0[i];
  }
  const vtkIdType nChunks = static_cast<vtkIdType>((rays.size() + chunk - 1) / chunk);
  const double ms = TimeMs(
    [&]
    {
      vtkSMPTools::For(0, nChunks,
        [&](vtkIdType c0, vtkIdType c1)
        {
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          for (vtkIdType k = c0; k < c1; ++k)
          {
            const size_t b = static_cast<size_t>(k) * chunk;
            const size_t e = std::min(rays.size(), b + chunk);
            rtcOccluded1M(rtc, &ctx, rays.data() + b, static_cast<unsigned>(e - b), sizeof(RTCRay));
          }
        });
    });
  c.Occluded.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i)
  {
    c.Occluded[i] = !(rays[i].tfar >= 0.0f) ? 1 : 0; // Embree sets tfar to -inf on a hit
  }
  return ms;
}

// Rays on which the raw trace and the filter's arrays disagree: a light's visibility (1 where
// its ray exists and is not occluded), and AO's unoccluded count per point.
long long Disagreements(Config& c, int nLights, int aoSamples)
{
  vtkPolyData* out = c.Filter->GetOutput();
  const vtkIdType np = out->GetNumberOfPoints();
  long long bad = 0;
  std::vector<float> expected(static_cast<size_t>(np) * std::max(1, nLights), 0.0f);
  std::vector<int> open(static_cast<size_t>(np), 0);
  for (size_t r = 0; r < c.Rays.size(); ++r)
  {
    if (c.RaySlot[r] >= 0)
    {
      expected[c.RayPoint[r] * nLights + c.RaySlot[r]] = c.Occluded[r] ? 0.0f : 1.0f;
    }
    else
    {
      open[c.RayPoint[r]] += c.Occluded[r] ? 0 : 1;
    }
  }
  if (nLights > 0)
  {
    auto* vis = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("LightVisibility"));
    for (vtkIdType i = 0; i < np && vis; ++i)
    {
      for (int l = 0; l < nLights; ++l)
      {
        bad += vis->GetTypedComponent(i, l) != expected[i * nLights + l] ? 1 : 0;
      }
    }
    bad += vis ? 0 : np * nLights;
  }
  if (aoSamples > 0)
  {
    auto* ao = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("AmbientOcclusion"));
    for (vtkIdType i = 0; i < np && ao; ++i)
    {
      bad += std::llround(std::fabs(ao->GetValue(i) * aoSamples - open[i]));
    }
    bad += ao ? 0 : np * aoSamples;
  }
  return bad;
}

// Four unrestricted point lights above the bunny of bounds b (the first alone: the 1-light case).
std::vector<vtkSmartPointer<vtkLight>> MakeLights(const double b[6])
{
  const glm::dvec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]), mid = 0.5 * (lo + hi);
  const double extent = glm::length(hi - lo);
  const glm::dvec3 offsets[4] = { { -0.35, 0.9, 0.25 }, { 0.4, 0.75, -0.2 }, { 0.1, 1.2, 0.6 },
    { -0.6, 0.6, -0.5 } };
  std::vector<vtkSmartPointer<vtkLight>> lights;
  for (const glm::dvec3& o : offsets)
  {
    auto light = vtkSmartPointer<vtkLight>::New();
    const glm::dvec3 p = glm::dvec3(mid.x, hi.y, mid.z) + extent * o;
    light->SetPositional(true);
    light->SetConeAngle(180.0);
    light->SetPosition(p.x, p.y, p.z);
    light->SetIntensity(extent * extent);
    lights.push_back(light);
  }
  return lights;
}

// A configuration: its filter on `receivers` with the first c.Lights lights and c.AO samples,
// the ray service of the same scene, and the reconstructed rays.
void SetUp(Config& c, vtkPolyData* receivers, const std::vector<vtkSmartPointer<vtkLight>>& lights)
{
  std::vector<vtkLight*> used;
  for (int l = 0; l < c.Lights; ++l)
  {
    used.push_back(lights[l]);
    c.Filter->AddLight(lights[l]);
  }
  c.Filter->SetInputData(receivers);
  c.Filter->SetAmbientOcclusionSamples(c.AO);
  c.Service.SetScene(FilterScene(receivers, used, c.AO));
  Reconstruct(c, receivers->GetNumberOfPoints());
}

// The table (medians) and the checks: false when a check fails.
bool Report(std::vector<Config>& configs, vtkIdType np)
{
  std::printf("cold: Update() after the receivers changed (BVH build included); filter: Update()"
              " re-executed on the same geometry (the scene is kept); stage: "
              "RayService::ComputeVisibility alone; filt/raw, stage/raw: Mrays/s over raw's\n");
  std::printf("| %-16s | %9s | %9s | %9s | %10s | %11s | %10s | %11s | %8s | %10s |\n",
    "configuration", "rays", "cold ms", "filter ms", "ms / M pts", "filter Mr/s", "stage Mr/s",
    "raw 1M Mr/s", "filt/raw", "stage/raw");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|\n", std::string(18, '-').c_str(),
    std::string(11, '-').c_str(), std::string(11, '-').c_str(), std::string(11, '-').c_str(),
    std::string(12, '-').c_str(), std::string(13, '-').c_str(), std::string(12, '-').c_str(),
    std::string(13, '-').c_str(), std::string(10, '-').c_str(), std::string(12, '-').c_str());
  bool ok = true;
  std::string notes;
  auto mrays = [](long long n, double ms) { return ms > 0.0 ? n / (ms * 1e3) : 0.0; };
  for (Config& c : configs)
  {
    const long long filterRays = c.Filter->GetNumberOfRaysLastExecute();
    const long long nRays = static_cast<long long>(c.Rays.size());
    const double filterMs = Median(c.FilterMs), stageMs = Median(c.StageMs);
    const double rawRate = mrays(nRays, Median(c.RawMs));
    const double stageRate = mrays(c.ServiceRays, stageMs);
    std::printf(
      "| %-16s | %9lld | %9.1f | %9.1f | %10.1f | %11.2f | %10.2f | %11.2f | %7.1f%% | %9.1f%% |\n",
      c.Name.c_str(), filterRays, Median(c.ColdMs), filterMs, filterMs * 1e6 / np,
      mrays(filterRays, filterMs), stageRate, rawRate,
      rawRate > 0.0 ? 100.0 * mrays(filterRays, filterMs) / rawRate : 0.0,
      rawRate > 0.0 ? 100.0 * stageRate / rawRate : 0.0);
    if (filterRays != nRays || c.ServiceRays != nRays)
    {
      std::fprintf(stderr,
        "FAIL %s: the filter traced %lld rays, the stage %lld, the reconstruction gave %lld\n",
        c.Name.c_str(), filterRays, c.ServiceRays, nRays);
      ok = false;
    }
    const long long bad = Disagreements(c, c.Lights, c.AO);
    if (static_cast<double>(bad) > 1e-3 * std::max<long long>(1, nRays))
    {
      std::fprintf(stderr,
        "FAIL %s: %lld of %lld rays disagree between the filter and raw Embree\n", c.Name.c_str(),
        bad, nRays);
      ok = false;
    }
    notes += (notes.empty() ? "" : ", ") + c.Name + " " + std::to_string(bad) + " of " +
      std::to_string(nRays);
  }
  std::printf(
    "rays on which the filter's arrays and raw rtcOccluded1M disagree: %s\n", notes.c_str());
  return ok;
}

} // namespace

int main(int argc, char* argv[])
{
  const Args args = ParseArgs(argc, argv);
  std::printf("vtkshading-bench-visibility (SMP backend %s, Embree %s)\n",
    vtkSMPTools::GetBackend(), RTC_VERSION_STRING);
  const int levels = args.Quick ? 2 : 4, res = args.Quick ? 60 : 720;
  double b[6];
  const vtkSmartPointer<vtkPolyData> receivers = MakeReceivers(levels, res, b);
  const vtkIdType np = receivers->GetNumberOfPoints();
  const std::vector<vtkSmartPointer<vtkLight>> lights = MakeLights(b);
  std::vector<Config> configs(3);
  const char* names[3] = { "1 light", "4 lights", "AO 16 (no light)" };
  const int nLights[3] = { 1, 4, 0 }, aoSamples[3] = { 0, 0, 16 };
  for (int k = 0; k < 3; ++k)
  {
    configs[k].Name = names[k];
    configs[k].Lights = nLights[k];
    configs[k].AO = aoSamples[k];
    SetUp(configs[k], receivers, lights);
  }
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device)
  {
    std::fprintf(stderr, "Embree device creation failed\n");
    return 1;
  }
  RTCScene raw = vtkShadingBench::BuildRawScene(
    device, { configs[0].Service.GetScene().Meshes[0] }, configs[0].Service.GetCenter());

  // Round-robin: every variant of every configuration once per round, and a BVH build of the
  // same triangles (RayService::SetScene on a fresh service, as the filter does); round 0 warms
  // up.
  const vtkShadingCore::ReferenceScene triangles = FilterScene(receivers, {}, 0);
  std::vector<double> builds;
  for (int r = 0; r < args.Reps + 1; ++r)
  {
    const double buildMs = TimeMs([&] { RayService().SetScene(triangles); });
    if (r > 0)
    {
      builds.push_back(buildMs);
    }
    for (Config& c : configs)
    {
      receivers->Modified(); // new geometry: the filter rebuilds its scene
      const double coldMs = TimeMs([&] { c.Filter->Update(); });
      c.Filter->Modified(); // re-executed on the same geometry: the scene is kept
      const double filterMs = TimeMs([&] { c.Filter->Update(); });
      const double stageMs = RunStage(c, c.ServiceRays);
      const double rawMs = RunRaw(raw, c, args.Chunk);
      if (r > 0)
      {
        c.FilterMs.push_back(filterMs);
        c.ColdMs.push_back(coldMs);
        c.StageMs.push_back(stageMs);
        c.RawMs.push_back(rawMs);
      }
    }
  }
  rtcReleaseScene(raw);
  rtcReleaseDevice(device);

  std::printf(
    "\nreceivers: %lld points, %lld triangles (bunny Loop x%d on a %d x %d plane), "
    "self-occluding; BVH build (RayService::SetScene of these triangles, as the filter does when "
    "the geometry changes; median) %.1f ms\n",
    static_cast<long long>(np), static_cast<long long>(receivers->GetNumberOfPolys()), levels, res,
    res, Median(builds));
  std::printf("rays for raw Embree: reconstructed through vtkShadingCore::RayService (SetScene of "
              "the same triangles and lights, VertexShadePoint per point, OcclusionRays), traced "
              "with rtcOccluded1M in chunks of %d on a plain Embree scene; %d timed rounds "
              "(medians)\n",
    args.Chunk, args.Reps);
  const bool ok = Report(configs, np);
  std::printf("threads (vtkSMPTools estimate): %d; CPU: %s\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(), CPUModel().c_str());
  return ok ? 0 : 1;
}
