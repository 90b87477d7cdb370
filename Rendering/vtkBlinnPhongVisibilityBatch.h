// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkBlinnPhongVisibilityBatch.h
 * @brief  How the visibility stage hands shading points to the ray service: in blocks of 256
 *         per vtkSMPTools task (their rays traced with rtcOccluded1M), the tasks' ray counts
 *         added up. Shared by the stage's files; private to the pass (not installed).
 */
#ifndef vtkBlinnPhongVisibilityBatch_h
#define vtkBlinnPhongVisibilityBatch_h

#include "vtkSMPTools.h"
#include "vtkShadingRayService.h"
#include "vtkType.h"

#include <mutex>
#include <vector>

namespace vtkBlinnPhongVisibility
{
using vtkShadingCore::RayCounts;
using vtkShadingCore::ShadePoint;

// Shading points go to the ray service in blocks (their rays are traced with rtcOccluded1M).
struct VisibilityBatch
{
  const vtkShadingCore::RayService& Rays;
  RayCounts Counts;
  std::vector<ShadePoint> Points;
  std::vector<float*> Out;
  static constexpr size_t Size = 256;

  explicit VisibilityBatch(const vtkShadingCore::RayService& rays)
    : Rays(rays)
  {
  }
  void Add(const ShadePoint& sp, float* out)
  {
    this->Points.push_back(sp);
    this->Out.push_back(out);
    if (this->Points.size() == Size)
    {
      this->Flush();
    }
  }
  void Flush()
  {
    this->Rays.ComputeVisibility(
      this->Points.data(), this->Out.data(), this->Points.size(), this->Counts);
    this->Points.clear();
    this->Out.clear();
  }
};

// Ray counts added up from the threads of one vtkSMPTools::For.
class SharedCounts
{
public:
  void Add(const RayCounts& c)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Total += c;
  }
  const RayCounts& Get() const { return this->Total; }

private:
  std::mutex Mutex;
  RayCounts Total;
};

// Runs body(batch, i0, i1) over [begin, end) with vtkSMPTools, a batch per task, and returns
// the rays of all of them.
template <typename Body>
RayCounts TraceInBlocks(
  const vtkShadingCore::RayService& rays, vtkIdType begin, vtkIdType end, Body&& body)
{
  SharedCounts total;
  vtkSMPTools::For(begin, end,
    [&](vtkIdType i0, vtkIdType i1)
    {
      VisibilityBatch batch(rays);
      body(batch, i0, i1);
      batch.Flush();
      total.Add(batch.Counts);
    });
  return total.Get();
}

} // namespace vtkBlinnPhongVisibility

#endif
