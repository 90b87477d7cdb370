// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-bench-normals: speed of vtkVertexNormals in every weighting against
 * vtkTriangleMeshPointNormals and vtkPolyDataNormals (splitting and consistency off), in one run.
 *
 * Meshes: vtkSphereSource at theta = phi = 1500 (4.49 M triangles), the same sphere with its
 * points randomly renumbered (poor locality), the shipped bunny, and the bunny after three Loop
 * subdivisions. For each filter:
 *   cold  = first Update() of a fresh filter, after malloc_trim(0) so freed memory goes back to
 *           the OS and the output pages are touched fresh (as in a new process);
 *   warm  = median of repeated Update() of the same filter after Modified();
 *   warm* = vtkVertexNormals only: warm with the topology cache invalidated each time.
 * Ratios are against vtkTriangleMeshPointNormals measured in the same run.
 *
 * Interleaved ratios (the numbers issue 14 asks for): TMPN, a second TMPN (the A/A control) and
 * vtkVertexNormals in each weighting, all warm (Modified() + Update() on the same input), timed
 * round by round in a rotating order; each sample is the mean of a batch of Updates long enough
 * for the clock; a round's ratio is TMPN's sample over the filter's. Printed: the median ratio
 * over the rounds and its min..max. Once for the 4.49 M-triangle sphere and as a size sweep over
 * vtkSphereSource resolutions 6, 12, 24, ..., 768 and 1500 (48 to 4.49 M triangles).
 *
 * The header names the kernels vtkVertexNormals runs (AVX where the CPU has it);
 * VTKSHADING_NORMALS_SIMD=sse2 measures the SSE2 baseline instead.
 *
 * Usage: vtkshading-bench-normals [--quick] [--reps N] [--threads N] [--rounds N]
 *                                 [--sweep-only] [--no-sweep]
 */
#include "vtkShadingAnalyticMeshes.h"
#include "vtkShadingTiming.h"
#include "vtkVertexNormals.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkTriangleMeshPointNormals.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
using vtkShadingExamples::Median;
using vtkShadingExamples::TimeMs;

struct Row
{
  std::string Method;
  double Cold, Warm, WarmNoCache;
};

template <typename Filter>
Row Measure(const std::string& name, vtkPolyData* mesh, int reps,
  const std::function<void(Filter*)>& setup, bool noCache)
{
  Row row{ name, 0, 0, -1 };
  std::vector<double> cold;
  for (int i = 0; i < 3; ++i)
  {
    malloc_trim(0);
    vtkNew<Filter> f;
    setup(f);
    f->SetInputData(mesh);
    cold.push_back(TimeMs([&] { f->Update(); }));
  }
  row.Cold = Median(cold);
  vtkNew<Filter> f;
  setup(f);
  f->SetInputData(mesh);
  f->Update();
  std::vector<double> warm;
  for (int i = 0; i < reps; ++i)
  {
    f->Modified();
    warm.push_back(TimeMs([&] { f->Update(); }));
  }
  row.Warm = Median(warm);
  if (noCache)
  {
    std::vector<double> nc;
    for (int i = 0; i < reps; ++i)
    {
      mesh->GetPolys()->Modified();
      f->Modified();
      nc.push_back(TimeMs([&] { f->Update(); }));
    }
    row.WarmNoCache = Median(nc);
  }
  return row;
}

// The filters of the interleaved comparison: TMPN twice (A/A), then the four weightings.
struct Contender
{
  std::string Name;
  vtkSmartPointer<vtkPolyDataAlgorithm> Filter;
};

std::vector<Contender> MakeContenders(vtkPolyData* mesh)
{
  std::vector<Contender> c;
  c.push_back({ "TMPN", vtkSmartPointer<vtkTriangleMeshPointNormals>::New() });
  c.push_back({ "TMPN (A/A)", vtkSmartPointer<vtkTriangleMeshPointNormals>::New() });
  for (int w : { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA, vtkVertexNormals::ANGLE,
         vtkVertexNormals::MAX })
  {
    auto f = vtkSmartPointer<vtkVertexNormals>::New();
    f->SetWeighting(w);
    c.push_back({ vtkVertexNormals::GetWeightingAsString(w), f });
  }
  for (Contender& k : c)
  {
    k.Filter->SetInputData(mesh);
    k.Filter->Update();
  }
  return c;
}

// Mean ms of one warm Update, over a batch of `batch` Updates.
double BatchMs(vtkPolyDataAlgorithm* f, int batch)
{
  const double t = TimeMs(
    [&]
    {
      for (int i = 0; i < batch; ++i)
      {
        f->Modified();
        f->Update();
      }
    });
  return t / batch;
}

// Ratios TMPN / filter per round: median and min..max over `rounds` rounds (index 0 unused).
struct RatioStats
{
  std::vector<double> Median, Lo, Hi;
  double BaseUs = 0; // TMPN's median time per Update (us)
};

RatioStats InterleavedRatios(vtkPolyData* mesh, int rounds)
{
  std::vector<Contender> c = MakeContenders(mesh);
  const size_t n = c.size();
  // A batch long enough (about 2 ms of TMPN) for the clock and the scheduler's noise.
  const double once = BatchMs(c[0].Filter, 1);
  const int batch = std::max(1, std::min(2000, static_cast<int>(2.0 / std::max(once, 1e-4))));
  std::vector<std::vector<double>> ratios(n), base;
  std::vector<double> baseMs;
  // Round -1 warms every contender up and is not counted (measured: its first batches ran at
  // 0.4 to 0.5 of the later rounds' speed, A/A included).
  for (int r = -1; r < rounds; ++r)
  {
    std::vector<double> t(n);
    for (size_t k = 0; k < n; ++k)
    {
      const size_t i = (k + static_cast<size_t>(r + 1)) % n; // rotate who goes first
      t[i] = BatchMs(c[i].Filter, batch);
    }
    if (r < 0)
    {
      continue;
    }
    baseMs.push_back(t[0]);
    for (size_t i = 1; i < n; ++i)
    {
      ratios[i].push_back(t[0] / t[i]);
    }
  }
  RatioStats s;
  s.Median.assign(n, 0);
  s.Lo.assign(n, 0);
  s.Hi.assign(n, 0);
  for (size_t i = 1; i < n; ++i)
  {
    s.Median[i] = Median(ratios[i]);
    s.Lo[i] = *std::min_element(ratios[i].begin(), ratios[i].end());
    s.Hi[i] = *std::max_element(ratios[i].begin(), ratios[i].end());
  }
  s.BaseUs = 1e3 * Median(baseMs);
  return s;
}

void PrintRatioHeader(const char* first)
{
  std::printf("| %-8s | %9s | %10s | %-17s | %-17s | %-17s | %-17s | %-17s |\n", first, "triangles",
    "TMPN us", "A/A", "Uniform", "Area", "Angle", "Max");
  std::printf("|----------|-----------|------------|-------------------|-------------------|"
              "-------------------|-------------------|-------------------|\n");
}

void PrintRatioRow(const std::string& label, vtkPolyData* mesh, const RatioStats& s)
{
  std::printf("| %-8s | %9lld | %10.1f |", label.c_str(),
    static_cast<long long>(mesh->GetNumberOfPolys()), s.BaseUs);
  for (size_t i = 1; i < s.Median.size(); ++i)
  {
    std::printf(" %5.2f (%5.2f-%5.2f) |", s.Median[i], s.Lo[i], s.Hi[i]);
  }
  std::printf("\n");
  std::fflush(stdout);
}

vtkSmartPointer<vtkPolyData> SphereMesh(int res)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(res);
  sphere->SetPhiResolution(res);
  sphere->Update();
  return sphere->GetOutput();
}

// The size sweep: x TMPN per weighting from 48 triangles to 4.49 M.
void Sweep(int rounds, bool quick)
{
  std::printf("\nSize sweep, vtkSphereSource resolution r (2 r (r - 2) triangles), warm Updates, "
              "%d interleaved rounds, %d threads: x TMPN, median (min-max)\n",
    rounds, vtkSMPTools::GetEstimatedNumberOfThreads());
  PrintRatioHeader("r");
  const std::vector<int> res = quick ? std::vector<int>{ 6, 12, 24, 48 }
                                     : std::vector<int>{ 6, 12, 24, 48, 96, 192, 384, 768, 1500 };
  for (int r : res)
  {
    auto mesh = SphereMesh(r);
    PrintRatioRow(std::to_string(r), mesh,
      InterleavedRatios(mesh, r >= 768 ? std::max(3, rounds / 3) : rounds));
  }
}

void Bench(const std::string& meshName, vtkPolyData* mesh, int reps, bool withPolyDataNormals)
{
  const double mtri = mesh->GetNumberOfPolys() / 1e6;
  std::vector<Row> rows;
  const int ws[] = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA, vtkVertexNormals::ANGLE,
    vtkVertexNormals::MAX };
  rows.push_back(Measure<vtkTriangleMeshPointNormals>(
    "vtkTriangleMeshPointNormals", mesh, reps, [](vtkTriangleMeshPointNormals*) {}, false));
  for (int w : ws)
  {
    rows.push_back(Measure<vtkVertexNormals>(
      std::string("vtkVertexNormals ") + vtkVertexNormals::GetWeightingAsString(w), mesh, reps,
      [w](vtkVertexNormals* f) { f->SetWeighting(w); }, true));
  }
  if (withPolyDataNormals)
  {
    rows.push_back(Measure<vtkPolyDataNormals>(
      "vtkPolyDataNormals", mesh, std::max(1, reps / 3),
      [](vtkPolyDataNormals* f)
      {
        f->SplittingOff();
        f->ConsistencyOff();
      },
      false));
  }
  const Row& base = rows[0];
  std::printf("\n%s: %lld points, %.3f M triangles, %d threads\n", meshName.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()), mtri,
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("| %-30s | %9s | %9s | %9s | %9s | %8s | %8s |\n", "method", "cold ms", "warm ms",
    "warm* ms", "Mtri/s", "x TMPN", "cold x");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(32, '-').c_str(),
    std::string(11, '-').c_str(), std::string(11, '-').c_str(), std::string(11, '-').c_str(),
    std::string(11, '-').c_str(), std::string(10, '-').c_str(), std::string(10, '-').c_str());
  for (const Row& r : rows)
  {
    char nc[32] = "-";
    if (r.WarmNoCache >= 0)
    {
      std::snprintf(nc, sizeof(nc), "%.2f", r.WarmNoCache);
    }
    std::printf("| %-30s | %9.2f | %9.2f | %9s | %9.1f | %8.2f | %8.2f |\n", r.Method.c_str(),
      r.Cold, r.Warm, nc, mtri / (r.Warm * 1e-3), base.Warm / r.Warm, base.Cold / r.Cold);
  }
  std::printf("(Mtri/s and 'x TMPN' from warm times; 'cold x' = TMPN cold / cold; warm* = "
              "vtkVertexNormals with its topology cache invalidated every run)\n");
}
}

int main(int argc, char* argv[])
{
  bool quick = false, sweepOnly = false, sweep = true;
  int reps = 9, rounds = 9;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
      reps = 3;
    }
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
    {
      reps = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc)
    {
      rounds = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--sweep-only"))
    {
      sweepOnly = true;
    }
    else if (!std::strcmp(argv[i], "--no-sweep"))
    {
      sweep = false;
    }
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      vtkSMPTools::Initialize(std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--quick] [--reps N] [--threads N] [--rounds N] [--sweep-only] [--no-sweep]\n",
        argv[0]);
      return 2;
    }
  }
  std::printf("vtkshading-bench-normals (SMP backend %s, %s, vtkVertexNormals kernels %s)\n",
    vtkSMPTools::GetBackend(), vtkShadingExamples::CPUModel().c_str(),
    vtkVertexNormals::GetKernelInstructionSet());
  if (quick)
  {
    rounds = std::min(rounds, 3);
  }
  if (sweep)
  {
    Sweep(rounds, quick);
  }
  if (sweepOnly)
  {
    return 0;
  }
  const int res = quick ? 300 : 1500;
  vtkSmartPointer<vtkPolyData> sphere = SphereMesh(res);
  std::printf("\nInterleaved, vtkSphereSource %dx%d, %d rounds: x TMPN, median (min-max)\n", res,
    res, rounds);
  PrintRatioHeader("mesh");
  PrintRatioRow("sphere", sphere, InterleavedRatios(sphere, rounds));
  Bench("vtkSphereSource " + std::to_string(res) + "x" + std::to_string(res), sphere, reps, true);
  Bench("same sphere, points randomly renumbered", vtkShadingExamples::PermutePoints(sphere), reps,
    false);

  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  reader->Update();
  Bench("Stanford bunny (shipped)", reader->GetOutput(), reps * 5, true);
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputConnection(reader->GetOutputPort());
  loop->SetNumberOfSubdivisions(quick ? 1 : 3);
  loop->Update();
  Bench(std::string("bunny, Loop-subdivided ") + (quick ? "once" : "3 times"), loop->GetOutput(),
    reps, false);
  return 0;
}
