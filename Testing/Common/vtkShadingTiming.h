// SPDX-License-Identifier: BSD-3-Clause
/**
 * Timing helpers shared by the benchmarks and the study: wall-clock milliseconds, medians, and
 * the CPU's model name (for reports).
 */
#ifndef vtkShadingTiming_h
#define vtkShadingTiming_h

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <vector>

namespace vtkShadingTest
{

/// Milliseconds on the steady clock.
inline double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

/// Wall time (ms) of one call of f.
template <typename F>
double TimeMs(F&& f)
{
  const double t0 = NowMs();
  f();
  return NowMs() - t0;
}

/// The median (the mean of the two middle values for an even count; 0 for none).
inline double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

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
inline std::string CPUModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, 10, "model name") == 0)
    {
      const size_t colon = line.find(':');
      const size_t start =
        colon == std::string::npos ? colon : line.find_first_not_of(' ', colon + 1);
      return start == std::string::npos ? line : line.substr(start);
    }
  }
  return "unknown";
}

} // namespace vtkShadingTest

#endif
