// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingTransmission.h
 * @brief  VTK-free: occlusion rays through translucent meshes, as the ray service traces them
 *         (an Embree occlusion filter function and the per-ray state it keeps).
 *
 * A ray that crosses surfaces of opacities a1, a2, ... carries T = prod(1 - ai). The filter is
 * set only on the translucent meshes: each new crossing multiplies the ray's T by 1 - a and is
 * rejected, so that Embree looks further; an opaque mesh (no filter) or a T that reaches 0
 * occludes the ray. Hits of one mesh at the same distance (relative 1e-5) are one crossing:
 * the same triangle reported again (a high-quality BVH's spatial splits may report it more than
 * once) or the triangles sharing the edge or vertex the ray goes through.
 *
 *   thread_local TransmissionQuery query;
 *   RTCIntersectContext* ctx = query.Begin(rays, opacities); // sets the rays' ids
 *   rtcOccluded1M(scene, ctx, rays.data(), n, sizeof(RTCRay));
 *   float t = query.Transmission(r); // of ray r when it is not occluded
 *
 * Private to the core (only vtkShadingRayService.cxx includes it).
 */
#ifndef vtkShadingTransmission_h
#define vtkShadingTransmission_h

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

namespace vtkShadingCore
{

class TransmissionQuery
{
public:
  /// Gets `rays` ready (ray r gets id r, transmission 1) for meshes of opacities `opacity`
  /// (by geometry id), and returns the context to trace them with.
  RTCIntersectContext* Begin(std::vector<RTCRay>& rays, const float* opacity);
  /// What ray r carries through the translucent surfaces it crossed.
  float Transmission(size_t r) const { return this->Passed[r]; }
  /// The occlusion filter function of the translucent meshes.
  static void OcclusionFilter(const RTCFilterFunctionNArguments* args);

private:
  struct Crossing
  {
    unsigned int Geometry;
    float T;
  };
  struct Context
  {
    RTCIntersectContext Embree; // first: Embree hands the filter a pointer to it
    TransmissionQuery* Query;
  };
  Context Ctx{};
  const float* Opacity = nullptr;
  std::vector<float> Passed;
  std::vector<std::vector<Crossing>> Crossed;
};

} // namespace vtkShadingCore

#endif
