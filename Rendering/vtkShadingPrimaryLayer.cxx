// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingPrimaryLayer.h"

#include "vtkShadingRayService.h"

namespace vtkShadingCore
{

RTCIntersectContext* PrimaryLayer::Begin(const float* opacity, int32_t layer)
{
  rtcInitIntersectContext(&this->Ctx.Embree);
  this->Ctx.Opacity = opacity;
  this->Ctx.Layer = layer;
  return &this->Ctx.Embree;
}

void PrimaryLayer::IntersectFilter(const RTCFilterFunctionNArguments* args)
{
  const Context& c = *reinterpret_cast<const Context*>(args->context);
  for (unsigned int i = 0; i < args->N; ++i)
  {
    const unsigned int geom = RTCHitN_geomID(args->hit, args->N, i);
    const bool keep = c.Layer == RayService::AllMeshes ||
      (c.Layer == RayService::OpaqueMeshes ? !(c.Opacity[geom] < 1.0f)
                                           : geom == static_cast<unsigned int>(c.Layer));
    if (args->valid[i] == -1 && !keep)
    {
      args->valid[i] = 0;
    }
  }
}

} // namespace vtkShadingCore
