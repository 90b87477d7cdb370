// SPDX-License-Identifier: BSD-3-Clause
/**
 * What vtkshading-study writes from the shading study's rows: results.csv, report.md (with the
 * verdict of vtkShadingStudyVerdict.h and part 1's normals report), figure8.png,
 * error_vs_time.png and ao_error_vs_time.png.
 */
#ifndef vtkShadingStudyReport_h
#define vtkShadingStudyReport_h

#include "vtkShadingStudy.h"

#include <string>
#include <vector>

namespace vtkShadingStudy
{

/// Figure 8: flat / Gouraud / Phong on spheres at the tessellation `levels` (one row of tiles
/// each), each tile labelled with its row's error and time.
void WriteFigure8(
  const std::vector<Row>& rows, const std::vector<int>& levels, const std::string& path);

/// error_vs_time.png: RMSE against total time, log-log, one curve per frequency (sphere, area
/// weighting), and the Pareto front of every sphere configuration.
void WritePlot(const std::vector<Row>& rows, const std::string& path);

/// ao_error_vs_time.png: the AO sweep's RMSE against frame time (rays + draw), log-log, one
/// curve per frequency.
void WriteAOPlot(const std::vector<Row>& rows, const std::string& path);

/// results.csv: a header line, then one line per row.
void WriteCsv(const std::vector<Row>& rows, const std::string& path);

/// What report.md says besides the rows.
struct ReportInfo
{
  StudyMode Mode = StudyMode::Quick;
  double WallS = 0.0;             ///< the study's wall time so far (s)
  std::string GLRenderer;         ///< the OpenGL renderer string
  double TruthMs = 0.0;           ///< the analytic surfaces' truth images (ms)
  int BunnySubdivisions = 0;      ///< the finest bunny row's Loop subdivisions (the reference: + 1)
  int AOSamples = 0;              ///< AO rays per shading point
  int AOReferenceSamples = 0;     ///< the AO sweep's reference samples
  long long AOSweepTriangles = 0; ///< the AO sweep's level
  int Frames = 0;                 ///< timed frames per GPU configuration
  std::string Verdict;            ///< Verdict()
  std::string Convergence;        ///< ConvergenceTable()
  std::string NormalsReport;      ///< part 1's Markdown (RunNormalsStudy)
};

/// report.md: environment, verdict, method, the normals report and the table of the rows.
void WriteReport(const std::vector<Row>& rows, const ReportInfo& info, const std::string& path);

} // namespace vtkShadingStudy

#endif
