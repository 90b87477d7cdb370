// SPDX-License-Identifier: BSD-3-Clause
/**
 * The configurations of vtkshading-study's shading part (part 2), in the order they run: the
 * analytic surfaces, the bunny, the falloff scene (effects) and float against double. Each
 * renders with the GPU pass or the CPU reference (vtkShadingStudyMeasure.h), compares with its
 * truth and appends one Row per configuration.
 */
#ifndef vtkShadingStudyRuns_h
#define vtkShadingStudyRuns_h

#include "vtkShadingStudy.h"
#include "vtkShadingStudyArguments.h"
#include "vtkShadingStudyMeasure.h"

#include <map>
#include <string>
#include <vector>

class vtkPolyData;

namespace vtkShadingStudy
{

/// The shading study's state: its plan, the GPU scene, the rows measured so far.
struct Study
{
  StudyPlan Plan;
  std::vector<Row> Rows;
  Progress Bar;
  GpuScene Gpu;
  std::map<std::string, Frame> Truths; ///< the analytic surfaces' truth images
  double TruthMs = 0.0;                ///< the time to compute them (ms)
  std::string GLRenderer;              ///< set by RunShadingStudy

  /// The normals' repetitions for a mesh of `tris` triangles.
  int NormalsReps(long long tris) const { return tris > 200000 ? 1 : 3; }

  /// One level on the GPU pass: Face once (weighting "face"), then Vertex and Fragment with each
  /// weighting, each compared with `truth` (named `reference` in the rows).
  void GpuLevel(
    const SceneSpec& spec, vtkPolyData* mesh, const Frame& truth, const std::string& reference);
};

/// Runs part 2 with `study.Plan` on `bunny` (the shipped mesh): plans the progress line, then
/// every configuration.
void RunShadingStudy(Study& study, vtkPolyData* bunny);

} // namespace vtkShadingStudy

#endif
