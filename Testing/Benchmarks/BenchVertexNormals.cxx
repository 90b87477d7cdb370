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
 * Usage: vtkshading-bench-normals [--quick] [--reps N] [--threads N]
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
  bool quick = false;
  int reps = 9;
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
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
    {
      vtkSMPTools::Initialize(std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--quick] [--reps N] [--threads N]\n", argv[0]);
      return 2;
    }
  }
  std::printf("vtkshading-bench-normals (SMP backend %s)\n", vtkSMPTools::GetBackend());
  const int res = quick ? 300 : 1500;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(res);
  sphere->SetPhiResolution(res);
  sphere->Update();
  Bench("vtkSphereSource " + std::to_string(res) + "x" + std::to_string(res), sphere->GetOutput(),
    reps, true);
  Bench("same sphere, points randomly renumbered",
    vtkShadingExamples::PermutePoints(sphere->GetOutput()), reps, false);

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
