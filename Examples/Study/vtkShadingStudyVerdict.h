// SPDX-License-Identifier: BSD-3-Clause
/**
 * The verdict of vtkshading-study: what the rows of the shading study say, in sentences (the
 * "Verdict" section of report.md and of the printed output), and the row queries it is built
 * from, which the plots share.
 */
#ifndef vtkShadingStudyVerdict_h
#define vtkShadingStudyVerdict_h

#include "vtkShadingStudy.h"

#include <string>
#include <vector>

namespace vtkShadingStudy
{

/// The GPU row (float, no effects) of a surface, frequency, weighting and triangle count, or null.
const Row* Find(const std::vector<Row>& rows, const std::string& surface,
  const std::string& frequency, const std::string& weighting, long long tris);

/// The GPU rows (float, no effects) of one surface, frequency and weighting, by triangle count.
std::vector<const Row*> Curve(const std::vector<Row>& rows, const std::string& surface,
  const std::string& frequency, const std::string& weighting);

/// The AO sweep's rows (GPU pass, falloff scene, effects "ao") of a frequency, by sample count.
std::vector<const Row*> AOSweep(const std::vector<Row>& rows, const std::string& frequency);

/// The verdict's AO sample count: the smallest whose RMSE is within this factor of the RMSE at
/// the sweep's largest count.
constexpr double kAOFactor = 2.0;

/// Non-dominated rows (no other row is both faster and more accurate), by time.
std::vector<const Row*> Pareto(std::vector<const Row*> rows);

/// The weighting a frequency's curves use: "face" for Face, else "area".
std::string WeightingFor(const std::string& frequency);

/// The least-squares slope of log(interior RMSE) against log(triangles) over `series` (NaN for
/// fewer than two usable rows).
double ConvergenceSlope(const std::vector<const Row*>& series);

/// The convergence slopes of every (surface, frequency, weighting) series: a Markdown table.
std::string ConvergenceTable(
  const std::vector<Row>& rows, const std::vector<std::string>& surfaces);

/// The verdict: one Markdown list item a line.
std::string Verdict(const std::vector<Row>& rows, const std::vector<std::string>& surfaces);

} // namespace vtkShadingStudy

#endif
