// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingTiming.h"

#include <algorithm>
#include <chrono>
#include <fstream>

namespace vtkShadingExamples
{

double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string CPUModel()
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

} // namespace vtkShadingExamples
