// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-bench-rays: throughput of the shadow stage of vtkBlinnPhongPass (the CPU
 * RayService::ComputeVisibility over the shading points, in vtkSMPTools::For, as
 * vtkBlinnPhongPass::TraceVisibility runs it) against raw Embree on the same rays, in one run.
 *
 * Scene: the shipped bunny, Loop-subdivided twice (58.8 k triangles) with vtkVertexNormals
 * normals, on a triangulated 90 x 90 ground plane (16.2 k triangles), lit by two positional
 * lights above it, shadows on. The shading points are those of the Fragment frequency: one
 * primary ray per pixel centre of a W x H image (RayService::TracePrimary), the
 * points that hit kept.
 *
 * Figures (medians of repeated runs):
 *   - BVH build: RayService::SetScene (and, for context, a plain Embree scene of the
 *     same float vertices at the same build quality);
 *   - primary rays: TracePrimary a row at a time (rtcIntersect1M), as the pass;
 *   - stage: the batched ComputeVisibility over all shading points, blocks of M points per call
 *     (their rays traced with rtcOccluded1M), as the pass; and one point per call, for context;
 *   - raw rtcOccluded1M: the same occlusion rays (from vtkShadingCore::OcclusionRays),
 *     precomputed as RTCRay arrays and traced in chunks of M rays in vtkSMPTools::For, on a plain
 *     Embree scene of the same re-centred vertices; with the incoherent (default) and the
 *     coherent context flag;
 *   - raw rtcOccluded1: the same precomputed rays one at a time, in the same loop shape.
 * The variants run round-robin, once each per round (medians over the rounds), so that the
 * load of a shared machine weighs on them alike. The stage and the raw traces must agree on the
 * number of occluded rays (within 0.1 %) and trace exactly as many rays, or the program exits with
 * status 1.
 *
 * Usage: vtkshading-bench-rays [--quick] [--size N] [--reps N] [--chunk M] [--threads N]
 */
#include "vtkShadingBenchEmbree.h"
#include "vtkShadingFloat.h"
#include "vtkShadingRayService.h"
#include "vtkShadingTiming.h"
#include "vtkVertexNormals.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
using vtkShadingCore::RayService;
using vtkShadingExamples::CPUModel;
using vtkShadingExamples::Median;
using vtkShadingExamples::TimeMs;

// A triangulated vtkPolyData with point normals as a ReferenceMesh (world coordinates).
vtkShadingCore::ReferenceMesh ToMesh(vtkPolyData* pd, const glm::dvec3& diffuse)
{
  vtkShadingCore::ReferenceMesh m;
  vtkPoints* pts = pd->GetPoints();
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  const vtkIdType np = pd->GetNumberOfPoints();
  m.Points.resize(np);
  m.Normals.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3], n[3] = { 0.0, 0.0, 1.0 };
    pts->GetPoint(i, p);
    if (normals)
    {
      normals->GetTuple(i, n);
    }
    m.Points[i] = glm::dvec3(p[0], p[1], p[2]);
    m.Normals[i] = glm::dvec3(n[0], n[1], n[2]);
  }
  vtkCellArray* polys = pd->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts == 3)
    {
      m.Triangles.emplace_back(static_cast<uint32_t>(ids[0]), static_cast<uint32_t>(ids[1]),
        static_cast<uint32_t>(ids[2]));
    }
  }
  m.Material.Diffuse = diffuse;
  m.Material.Ambient = glm::dvec3(0.1);
  return m;
}

struct RawResult
{
  double Ms = 0.0;
  long long Occluded = 0;
};

// One timed trace of `rays` (tfar restored from `tfar0` first, untimed) in chunks of `chunk`
// rays over vtkSMPTools::For; `stream`: rtcOccluded1M, else rtcOccluded1 ray by ray.
RawResult TraceRaw(RTCScene rtc, std::vector<RTCRay>& rays, const std::vector<float>& tfar0,
  int chunk, bool stream, RTCIntersectContextFlags flags, std::vector<unsigned char>* occluded)
{
  const vtkIdType nChunks = static_cast<vtkIdType>((rays.size() + chunk - 1) / chunk);
  for (size_t i = 0; i < rays.size(); ++i)
  {
    rays[i].tfar = tfar0[i];
  }
  RawResult result;
  result.Ms = TimeMs(
    [&]
    {
      vtkSMPTools::For(0, nChunks,
        [&](vtkIdType c0, vtkIdType c1)
        {
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          ctx.flags = flags;
          for (vtkIdType c = c0; c < c1; ++c)
          {
            const size_t b = static_cast<size_t>(c) * chunk;
            const size_t e = std::min(rays.size(), b + chunk);
            if (stream)
            {
              rtcOccluded1M(
                rtc, &ctx, rays.data() + b, static_cast<unsigned>(e - b), sizeof(RTCRay));
            }
            else
            {
              for (size_t i = b; i < e; ++i)
              {
                rtcOccluded1(rtc, &ctx, &rays[i]);
              }
            }
          }
        });
    });
  if (occluded)
  {
    occluded->resize(rays.size());
  }
  for (size_t i = 0; i < rays.size(); ++i)
  {
    const bool hit = !(rays[i].tfar >= 0.0f); // Embree sets tfar to -inf on a hit
    result.Occluded += hit ? 1 : 0;
    if (occluded)
    {
      (*occluded)[i] = hit ? 1 : 0;
    }
  }
  return result;
}

}

int main(int argc, char* argv[])
{
  bool quick = false;
  int size = 1024, reps = 9, chunk = 256;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      size = std::max(8, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
    {
      reps = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--chunk") && i + 1 < argc)
    {
      chunk = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      vtkSMPTools::Initialize(std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(
        stderr, "usage: %s [--quick] [--size N] [--reps N] [--chunk M] [--threads N]\n", argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    size = std::min(size, 128);
    reps = std::min(reps, 3);
  }
  std::printf("vtkshading-bench-rays (SMP backend %s, Embree %s)\n", vtkSMPTools::GetBackend(),
    RTC_VERSION_STRING);

  // The scene: the bunny, Loop-subdivided twice, with vtkVertexNormals, on a ground plane.
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputConnection(reader->GetOutputPort());
  loop->SetNumberOfSubdivisions(2);
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputConnection(loop->GetOutputPort());
  normals->Update();
  vtkPolyData* bunny = normals->GetOutput();
  double b[6];
  bunny->GetBounds(b);
  const glm::dvec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const glm::dvec3 mid = 0.5 * (lo + hi);
  const double extent = glm::length(hi - lo);
  // The plane under the bunny (y up), its normal +y, 1.5 bunny diagonals on a side.
  const double half = 0.75 * extent, y0 = lo.y - 1e-3 * extent;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(mid.x - half, y0, mid.z + half);
  plane->SetPoint1(mid.x + half, y0, mid.z + half);
  plane->SetPoint2(mid.x - half, y0, mid.z - half);
  plane->SetResolution(90, 90);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();

  vtkShadingCore::ReferenceScene scene;
  scene.Meshes.push_back(ToMesh(bunny, glm::dvec3(0.8, 0.75, 0.7)));
  scene.Meshes.push_back(ToMesh(triangles->GetOutput(), glm::dvec3(0.6)));
  for (glm::dvec3& n : scene.Meshes[1].Normals)
  {
    n = glm::dvec3(0.0, 1.0, 0.0);
  }
  const glm::dvec3 lightOffsets[2] = { glm::dvec3(-0.35, 0.9, 0.25), glm::dvec3(0.4, 0.75, -0.2) };
  for (const glm::dvec3& o : lightOffsets)
  {
    vtkShadingCore::BlinnPhongLight light;
    light.Positional = true;
    light.Position = glm::dvec3(mid.x, hi.y, mid.z) + extent * o;
    light.DiffuseI = glm::dvec3(0.6 * extent * extent);
    light.SpecularI = glm::dvec3(0.0);
    scene.Lights.push_back(light);
  }
  scene.Ambient = glm::dvec3(0.2);
  scene.Shadows = true;
  size_t totalTriangles = 0;
  for (const vtkShadingCore::ReferenceMesh& m : scene.Meshes)
  {
    totalTriangles += m.Triangles.size();
  }

  // BVH build: SetScene, median of 5 (after one warm-up build).
  RayService tracer;
  tracer.SetScene(scene);
  std::vector<double> builds;
  for (int r = 0; r < (quick ? 2 : 5); ++r)
  {
    builds.push_back(TimeMs([&] { tracer.SetScene(scene); }));
  }
  const double buildMs = Median(builds);
  const int stride = tracer.GetVisibilityStride();

  // The raw Embree scene of the same vertices (own device, built the same way).
  const glm::dvec3 center = tracer.GetCenter();
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device)
  {
    std::fprintf(stderr, "Embree device creation failed\n");
    return 1;
  }
  RTCScene raw = vtkShadingBench::BuildRawScene(device, scene.Meshes, center);
  std::vector<double> rawBuilds;
  for (int r = 0; r < (quick ? 2 : 5); ++r)
  {
    rawBuilds.push_back(TimeMs(
      [&] { rtcReleaseScene(vtkShadingBench::BuildRawScene(device, scene.Meshes, center)); }));
  }
  const double rawBuildMs = Median(rawBuilds);

  // Shading points of the Fragment frequency: primary rays through the pixel centres.
  const int w = size, h = size;
  const glm::dvec3 eye = mid + extent * glm::dvec3(0.55, 0.55, 1.0);
  const glm::dvec3 focal = mid - glm::dvec3(0.0, 0.15 * extent, 0.0);
  const glm::dvec3 f = glm::normalize(focal - eye);
  const glm::dvec3 right = glm::normalize(glm::cross(f, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 up = glm::cross(right, f);
  const double tanHalf = std::tan(0.5 * vtkShadingCore::Radians(40.0));
  std::vector<vtkShadingCore::ShadePoint> pixelPoints(static_cast<size_t>(w) * h);
  std::vector<unsigned char> pixelHit(pixelPoints.size(), 0);
  std::atomic<long long> primary(0);
  // As vtkBlinnPhongPass::TraceVisibility: a row of primary rays at a time (rtcIntersect1M).
  const double primaryMs = TimeMs(
    [&]
    {
      vtkSMPTools::For(0, h,
        [&](vtkIdType j0, vtkIdType j1)
        {
          vtkShadingCore::RayCounts c;
          std::vector<glm::dvec3> origins(w, eye), directions(w);
          std::vector<vtkShadingCore::PrimaryHit> hits(w);
          for (vtkIdType j = j0; j < j1; ++j)
          {
            for (int i = 0; i < w; ++i)
            {
              const double x = (2.0 * (i + 0.5) / w - 1.0) * tanHalf;
              const double y = (2.0 * (j + 0.5) / h - 1.0) * tanHalf;
              directions[i] = glm::normalize(f + x * right + y * up);
            }
            const size_t row = static_cast<size_t>(j) * w;
            tracer.TracePrimary(origins.data(), directions.data(), w, hits.data(), c);
            for (int i = 0; i < w; ++i)
            {
              if (hits[i].Mesh >= 0)
              {
                const uint64_t key = static_cast<uint64_t>(row + i) | (uint64_t(1) << 63);
                pixelPoints[row + i] = tracer.FragmentShadePoint(hits[i], eye, key);
                pixelHit[row + i] = 1;
              }
            }
          }
          primary += c.Primary;
        });
    });
  std::vector<vtkShadingCore::ShadePoint> points;
  points.reserve(pixelPoints.size());
  for (size_t k = 0; k < pixelPoints.size(); ++k)
  {
    if (pixelHit[k])
    {
      points.push_back(pixelPoints[k]);
    }
  }
  pixelPoints.clear();
  pixelPoints.shrink_to_fit();
  const vtkIdType nPoints = static_cast<vtkIdType>(points.size());

  // The same rays for raw Embree, built once (untimed) by the renderer itself.
  std::vector<RTCRay> rays;
  std::vector<size_t> slots;
  rays.reserve(points.size() * scene.Lights.size());
  slots.reserve(rays.capacity());
  vtkShadingCore::RayCounts rawCounts;
  std::vector<vtkShadingCore::OcclusionRay> pointRays;
  for (size_t p = 0; p < points.size(); ++p)
  {
    pointRays.clear();
    tracer.OcclusionRays(points[p], pointRays, rawCounts);
    for (const vtkShadingCore::OcclusionRay& o : pointRays)
    {
      rays.push_back(vtkShadingBench::ToRTCRay(o));
      slots.push_back(p * stride + o.Slot);
    }
  }
  const long long rawSkipped = rawCounts.Skipped;
  std::vector<float> tfar0(rays.size());
  for (size_t i = 0; i < rays.size(); ++i)
  {
    tfar0[i] = rays[i].tfar;
  }

  // The shadow stage: ComputeVisibility over the points, as the pass runs it (blocks of
  // `chunk` points per call, their rays traced with rtcOccluded1M); and, for context, one point
  // per call.
  std::vector<float> visibility(points.size() * stride, 1.0f);
  long long stageRays = 0, stageSkipped = 0;
  auto runStage = [&](size_t block)
  {
    std::atomic<long long> shadow(0), skipped(0);
    std::fill(visibility.begin(), visibility.end(), 1.0f);
    const double ms = TimeMs(
      [&]
      {
        vtkSMPTools::For(0, nPoints,
          [&](vtkIdType p0, vtkIdType p1)
          {
            vtkShadingCore::RayCounts c;
            std::vector<float*> out(block);
            for (vtkIdType p = p0; p < p1; p += static_cast<vtkIdType>(block))
            {
              const size_t n = std::min<size_t>(block, static_cast<size_t>(p1 - p));
              for (size_t k = 0; k < n; ++k)
              {
                out[k] = visibility.data() + (p + k) * stride;
              }
              tracer.ComputeVisibility(points.data() + p, out.data(), n, c);
            }
            shadow += c.Shadow;
            skipped += c.Skipped;
          });
      });
    stageRays = shadow;
    stageSkipped = skipped;
    return ms;
  };

  // Every variant once per round, round-robin, so that a load change on a shared machine hits
  // them alike; round 0 warms the caches and the thread pool and is not timed.
  enum
  {
    Stage,
    Raw1M,
    Raw1MCoherent,
    Raw1,
    StagePointByPoint,
    NumberOfVariants
  };
  std::vector<double> times[NumberOfVariants];
  RawResult last[NumberOfVariants];
  std::vector<unsigned char> occluded1M;
  for (int r = 0; r < reps + 1; ++r)
  {
    double ms[NumberOfVariants];
    ms[StagePointByPoint] = runStage(1);
    ms[Stage] = runStage(static_cast<size_t>(chunk));
    last[Raw1M] =
      TraceRaw(raw, rays, tfar0, chunk, true, RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT, &occluded1M);
    last[Raw1MCoherent] =
      TraceRaw(raw, rays, tfar0, chunk, true, RTC_INTERSECT_CONTEXT_FLAG_COHERENT, nullptr);
    last[Raw1] =
      TraceRaw(raw, rays, tfar0, chunk, false, RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT, nullptr);
    for (int v = Raw1M; v <= Raw1; ++v)
    {
      ms[v] = last[v].Ms;
    }
    if (r > 0)
    {
      for (int v = 0; v < NumberOfVariants; ++v)
      {
        times[v].push_back(ms[v]);
      }
    }
  }
  const double stageMs = Median(times[Stage]);
  long long stageOccluded = 0;
  for (float v : visibility)
  {
    stageOccluded += v == 0.0f ? 1 : 0;
  }
  RawResult r1M = last[Raw1M], r1MCoherent = last[Raw1MCoherent], r1 = last[Raw1];
  r1M.Ms = Median(times[Raw1M]);
  r1MCoherent.Ms = Median(times[Raw1MCoherent]);
  r1.Ms = Median(times[Raw1]);
  // Ray by ray: does the stage's visibility of that light agree with the raw trace?
  long long mismatches = 0;
  for (size_t i = 0; i < rays.size(); ++i)
  {
    mismatches += (visibility[slots[i]] == 0.0f) != (occluded1M[i] != 0) ? 1 : 0;
  }
  rtcReleaseScene(raw);
  rtcReleaseDevice(device);

  const long long nRays = static_cast<long long>(rays.size());
  auto mrays = [](long long n, double ms) { return ms > 0.0 ? n / (ms * 1e3) : 0.0; };
  const double stageRate = mrays(stageRays, stageMs);
  const double rate1M = mrays(nRays, r1M.Ms);
  std::printf("\nscene: %zu triangles (bunny %zu, plane %zu), %zu positional lights, shadows on\n",
    totalTriangles, scene.Meshes[0].Triangles.size(), scene.Meshes[1].Triangles.size(),
    scene.Lights.size());
  std::printf("image %d x %d (Fragment frequency), %lld primary rays in %.1f ms, %d timed runs, "
              "rtcOccluded1M chunks of %d rays\n",
    w, h, static_cast<long long>(primary), primaryMs, reps, chunk);
  std::printf("| %-44s | %16s |\n", "figure", "value");
  std::printf("|%s|%s|\n", std::string(46, '-').c_str(), std::string(18, '-').c_str());
  auto rowF = [](const char* name, double v, const char* fmt)
  {
    char buf[64];
    std::snprintf(buf, sizeof(buf), fmt, v);
    std::printf("| %-44s | %16s |\n", name, buf);
  };
  auto rowS = [](const char* name, const std::string& v)
  { std::printf("| %-44s | %16s |\n", name, v.c_str()); };
  rowF("BVH build, RayService::SetScene (ms)", buildMs, "%.2f");
  rowF("BVH build, plain Embree scene (ms)", rawBuildMs, "%.2f");
  rowS("shading points (pixels hit)", std::to_string(points.size()));
  rowS("shadow rays (stage RayCounts)", std::to_string(stageRays));
  rowS("shadow rays (raw, vtkShadingCore::OcclusionRays)", std::to_string(nRays));
  rowS("skipped non-finite rays (stage / raw)",
    std::to_string(stageSkipped) + " / " + std::to_string(rawSkipped));
  rowS("occluded rays (stage)", std::to_string(stageOccluded));
  rowS("occluded rays (raw rtcOccluded1M)", std::to_string(r1M.Occluded));
  rowS("occluded rays (raw rtcOccluded1)", std::to_string(r1.Occluded));
  rowS("per-ray disagreements stage vs raw 1M", std::to_string(mismatches));
  rowF("primary rays Mrays/s (rtcIntersect1M, rows)",
    primaryMs > 0 ? primary / (primaryMs * 1e3) : 0.0, "%.2f");
  rowF("stage time (ms)", stageMs, "%.2f");
  rowF("stage Mrays/s", stageRate, "%.2f");
  rowF("raw rtcOccluded1M Mrays/s (incoherent)", rate1M, "%.2f");
  rowF("raw rtcOccluded1M Mrays/s (coherent flag)", mrays(nRays, r1MCoherent.Ms), "%.2f");
  rowF("raw rtcOccluded1 Mrays/s", mrays(nRays, r1.Ms), "%.2f");
  rowF("stage, one point per call, Mrays/s", mrays(stageRays, Median(times[StagePointByPoint])),
    "%.2f");
  rowF("stage / raw rtcOccluded1M (%)", rate1M > 0.0 ? 100.0 * stageRate / rate1M : 0.0, "%.1f");
  const double rate1 = mrays(nRays, r1.Ms);
  rowF("stage / raw rtcOccluded1 (%)", rate1 > 0.0 ? 100.0 * stageRate / rate1 : 0.0, "%.1f");
  rowS(
    "threads (vtkSMPTools estimate)", std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()));
  std::printf("CPU: %s\n", CPUModel().c_str());

  bool ok = true;
  if (stageRays != nRays)
  {
    std::fprintf(stderr, "FAIL: the stage traced %lld shadow rays, OcclusionRays gave %lld\n",
      stageRays, nRays);
    ok = false;
  }
  const long long diff = std::llabs(stageOccluded - r1M.Occluded);
  if (static_cast<double>(diff) > 1e-3 * std::max<long long>(1, r1M.Occluded))
  {
    std::fprintf(stderr, "FAIL: occluded rays differ: stage %lld, raw rtcOccluded1M %lld\n",
      stageOccluded, r1M.Occluded);
    ok = false;
  }
  return ok ? 0 : 1;
}
