// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-study: the project's main job. It shows what accuracy costs in time.
 *
 * Part 1 (vertex normals): every weighting of vtkVertexNormals, and VTK's vtkPolyDataNormals and
 * vtkTriangleMeshPointNormals, against the analytic normals of a sphere, a torus and an
 * ellipsoid (regular and jittered meshes), then the shipped bunny (normals_accuracy.md/csv).
 *
 * Part 2 (shading, the accuracy-cost study): every shading frequency of vtkBlinnPhongPass at
 * several tessellations and every normal weighting, on an analytic sphere, torus and ellipsoid
 * (error against the exact truth image of vtkShadingStudyTruth.h) and on the bunny (error against
 * the Fragment image of its finest Loop subdivision); the falloff scene (a sphere on a plane
 * under a near point light) with and without shadows and ambient occlusion on the CPU reference
 * renderer, and an AO sweep (1 to 64 samples on the GPU pass against 1024); float (GPU)
 * against double (CPU reference, and normals from double points).
 *
 * Writes DIR/report.md, DIR/results.csv, DIR/figure8.png, DIR/error_vs_time.png,
 * DIR/ao_error_vs_time.png and DIR/normals_accuracy.md/csv, and prints DIR last. Progress goes
 * to stderr.
 * Usage: vtkshading-study [--out DIR] [--full | --smoke]
 *
 * The parts, one file each: the command line and the modes' plans (vtkShadingStudyArguments),
 * the scenes and meshes (vtkShadingStudyScenes), the timed renderers (vtkShadingStudyMeasure),
 * the configurations (vtkShadingStudyRuns), the verdict (vtkShadingStudyVerdict) and the files
 * written (vtkShadingStudyReport); part 1 is vtkShadingStudyNormals.cxx.
 */
#include "vtkShadingDisplay.h"
#include "vtkShadingStudy.h"
#include "vtkShadingStudyArguments.h"
#include "vtkShadingStudyReport.h"
#include "vtkShadingStudyRuns.h"
#include "vtkShadingStudyScenes.h"
#include "vtkShadingStudyVerdict.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace vtkShadingStudy;

int main(int argc, char* argv[])
{
  StudyOptions options;
  if (!ParseArguments(argc, argv, options))
  {
    return 2;
  }
  const std::string& out = options.Out;
  if (!MakeOutputFolder(out))
  {
    return 1;
  }
  const double wallStart = NowMs();
  void* display = vtkshade::OpenDisplay();
  if (!display)
  {
    std::fprintf(stderr, "vtkshading-study: no X display (run it under xvfb-run -a)\n");
    return 1;
  }

  // Part 1: the vertex normals.
  ReportInfo info;
  info.NormalsReport = RunNormalsStudy(out, options.Mode);

  // Part 2: the shading study.
  auto study = std::unique_ptr<Study>(new Study);
  study->Plan = PlanFor(options.Mode);
  const StudyPlan& plan = study->Plan;
  vtkSmartPointer<vtkPolyData> bunny = Bunny();
  RunShadingStudy(*study, bunny);

  // Outputs.
  const std::vector<int> figLevels(
    plan.Levels.begin(), plan.Levels.begin() + std::min<size_t>(3, plan.Levels.size()));
  WriteFigure8(study->Rows, figLevels, out + "/figure8.png");
  WritePlot(study->Rows, out + "/error_vs_time.png");
  WriteAOPlot(study->Rows, out + "/ao_error_vs_time.png");
  WriteCsv(study->Rows, out + "/results.csv");

  info.Mode = options.Mode;
  info.WallS = (NowMs() - wallStart) / 1000.0;
  info.GLRenderer = study->GLRenderer;
  info.TruthMs = study->TruthMs;
  info.BunnySubdivisions = plan.BunnySubdivisions;
  info.AOSamples = plan.AOSamples;
  info.AOReferenceSamples = plan.AOReferenceSamples;
  for (const Row& r : study->Rows)
  {
    info.AOSweepTriangles = r.Effects == "ao" ? r.Triangles : info.AOSweepTriangles;
  }
  info.Frames = plan.Frames;
  info.Verdict = Verdict(study->Rows, plan.Surfaces);
  info.Convergence = ConvergenceTable(study->Rows, plan.Surfaces);
  WriteReport(study->Rows, info, out + "/report.md");

  std::printf("## Verdict\n\n%s\n", info.Verdict.c_str());
  std::printf("## Convergence with tessellation\n\n%s\n", info.Convergence.c_str());
  std::printf("study: %zu configurations in %.0f s\n", study->Rows.size(), info.WallS);
  study.reset(); // its render window goes before the display connection
  vtkshade::CloseDisplay(display);
  char real[4096];
  std::printf("%s\n", realpath(out.c_str(), real) ? real : out.c_str());
  return 0;
}
