// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingTransmission.h"

#include <algorithm>
#include <cmath>

namespace vtkShadingCore
{

RTCIntersectContext* TransmissionQuery::Begin(std::vector<RTCRay>& rays, const float* opacity)
{
  this->Opacity = opacity;
  this->Passed.assign(rays.size(), 1.0f);
  if (this->Crossed.size() < rays.size())
  {
    this->Crossed.resize(rays.size());
  }
  for (size_t r = 0; r < rays.size(); ++r)
  {
    rays[r].id = static_cast<unsigned int>(r);
    this->Crossed[r].clear();
  }
  rtcInitIntersectContext(&this->Ctx.Embree);
  this->Ctx.Query = this;
  return &this->Ctx.Embree;
}

void TransmissionQuery::OcclusionFilter(const RTCFilterFunctionNArguments* args)
{
  TransmissionQuery& q = *reinterpret_cast<const Context*>(args->context)->Query;
  for (unsigned int i = 0; i < args->N; ++i)
  {
    if (args->valid[i] != -1)
    {
      continue;
    }
    const unsigned int geom = RTCHitN_geomID(args->hit, args->N, i);
    const float t = RTCRayN_tfar(args->ray, args->N, i);
    const unsigned int id = RTCRayN_id(args->ray, args->N, i);
    std::vector<Crossing>& crossed = q.Crossed[id];
    const bool counted = std::any_of(crossed.begin(), crossed.end(),
      [&](const Crossing& c)
      { return c.Geometry == geom && std::fabs(c.T - t) <= 1e-5f * std::max(c.T, t); });
    if (!counted)
    {
      crossed.push_back(Crossing{ geom, t });
      q.Passed[id] *= 1.0f - q.Opacity[geom];
    }
    if (q.Passed[id] > 0.0f)
    {
      args->valid[i] = 0; // not occluded yet: look further
    }
  }
}

} // namespace vtkShadingCore
