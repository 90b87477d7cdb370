// SPDX-License-Identifier: BSD-3-Clause
/**
 * Timing helpers of the study and the benchmarks: wall-clock milliseconds on the steady clock,
 * the time of a call, medians, and the CPU's model name (for reports).
 *
 *   const double ms = vtkShadingExamples::MedianMs([&] { filter->Update(); }, 5);
 *
 * (Namespace vtkShadingExamples; they were in Testing/Common before.)
 */
#ifndef vtkShadingTiming_h
#define vtkShadingTiming_h

#include <string>
#include <vector>

namespace vtkShadingExamples
{

/// Milliseconds on the steady clock (an arbitrary origin: only differences mean something).
double NowMs();

/// Wall time (ms) of one call of f.
template <typename F>
double TimeMs(F&& f)
{
  const double t0 = NowMs();
  f();
  return NowMs() - t0;
}

/// The median (the mean of the two middle values for an even count; 0 for none).
double Median(std::vector<double> v);

/// Median wall time (ms) of `reps` calls of f.
template <typename F>
double MedianMs(F&& f, int reps)
{
  std::vector<double> t;
  for (int i = 0; i < reps; ++i)
  {
    t.push_back(TimeMs(f));
  }
  return Median(t);
}

/// The "model name" of /proc/cpuinfo, or "unknown".
std::string CPUModel();

} // namespace vtkShadingExamples

#endif
